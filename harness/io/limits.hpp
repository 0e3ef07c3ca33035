// criminowl harness: the limits on every size that comes from input, in one place.
//
// Each is checked before the memory it governs is reserved, and exceeding it is an error that
// names the limit and its value: a 1 GB single-line CSV, a 100000 x 100000 EXR header, an OBJ of
// a billion vertices or a JSON nested 100000 deep is refused at once, not after the allocation
// fails (or succeeds and swaps). The values are far above any real input of the harness, so they
// only ever stop broken or hostile files.
#pragma once

#include <cstddef>
#include <cstdint>

namespace criminowl::harness::limits {

// CSV (eval --in, check --expected): one row of 4096 numbers of 64 characters is 256 KiB.
constexpr size_t kCsvLineBytes = size_t(1) << 20;  // 1 MiB per line
constexpr size_t kCsvColumns = 4096;
// 1e8 rows of 16 components are 12.8 GB of doubles: beyond that, split the file.
constexpr size_t kCsvRows = 100'000'000;

// OBJ (mesh --load, render --mesh): the owl is 40k vertices; 2^24 is 400 times more.
constexpr size_t kObjFileBytes = size_t(1) << 30;  // 1 GiB per file, checked before it is read
constexpr size_t kObjVertices = size_t(1) << 24;
constexpr size_t kObjFaces = size_t(1) << 25;
constexpr size_t kObjSequenceFiles = 100'000;

// Images (environments, --env FILE): 16384^2 is an equirect of 16k, 4 GiB as RGBA float.
constexpr int kImageSide = 16384;
constexpr int kImageChannels = 16;                    // RGBA plus extra channels (only the first four are read)
constexpr uint64_t kImageValues = uint64_t(1) << 30;  // width x height x channels: 4 GiB of float

// Parameter JSON (--params): the full parameter file is 4 KiB, nested 3 deep.
constexpr size_t kJsonBytes = size_t(1) << 20;  // 1 MiB
constexpr int kJsonDepth = 64;

// GLSL (--source and its includes): the whole library is 200 KiB.
constexpr size_t kGlslFileBytes = size_t(4) << 20;       // 4 MiB per file
constexpr size_t kGlslExpandedBytes = size_t(16) << 20;  // 16 MiB after #include expansion

// Renders: width x height x msaa samples, 2^27 = 4096 x 4096 x 8 (about 2.7 GB of framebuffer).
constexpr uint64_t kRenderSamples = uint64_t(1) << 27;

}  // namespace criminowl::harness::limits
