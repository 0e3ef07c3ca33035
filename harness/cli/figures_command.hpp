// `criminowl figures`: regenerates the figures of "Principles of Rendering: Criminowl" from the
// library, as labelled PNGs in one directory (docs/figures.md says what each shows and how it is
// made). The wood slices are the C++ mirror in double on the CPU; the owl is the renderer's.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace criminowl::cli {

// Every tile's side, rendered or sliced, in pixels: room for a caption at the small end; at the
// large end the biggest sheet (3 x 2 tiles of 2048^2) takes about 300 MiB in float.
constexpr int kFigureTileMin = 32;
constexpr int kFigureTileMax = 2048;

struct FiguresArgs {
  std::string out;                // the directory (created when its parent exists)
  int width = 480, height = 360;  // each rendered tile (figures 4, 5, tessellation)
  int slice = 320;                // each wood slice tile, square (figures 2, 3)
  std::vector<std::string> only;  // figure names (fig2_noise_layers or fig2, ...); all when empty
  std::string env = "builtin";    // builtin | uniform:R,G,B | FILE, as `render --env`
};

// Makes the figures, each into the temporary of its file, and renames them all at the end: all
// appear or none (AtomicFileSet). Prints one progress line per figure to stderr and the summary
// (files, sizes, renderer) to `out`. Throws UsageError naming the option for a bad one, before
// any work.
int figures(const FiguresArgs& args, std::ostream& out);

}  // namespace criminowl::cli
