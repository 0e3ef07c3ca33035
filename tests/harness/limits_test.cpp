// Limits before allocation (harness/io/limits.hpp): a size that comes from input is refused at
// once, naming the limit, before the memory it would take is reserved. The hostile inputs are
// made cheaply: an endless line from a stream that never ends, sparse files that claim gigabytes
// on no disk, image headers without pixels.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <streambuf>
#include <string>

#include "harness/core/shader.hpp"
#include "harness/io/csv.hpp"
#include "harness/io/image_io.hpp"
#include "harness/io/limits.hpp"
#include "harness/io/obj_io.hpp"
#include "harness/owl/render_params.hpp"
#include "tests/support/temp_folder.hpp"

using namespace criminowl::harness;
namespace fs = std::filesystem;
using Catch::Matchers::Contains;

namespace {

// Paths as strings, as the readers take them.
struct Folder : criminowl::test::TempFolder {
  Folder() : TempFolder("criminowl-bounds") {}
  std::string write(const std::string& name, const std::string& text) const {
    return TempFolder::write(name, text).string();
  }
  std::string sparse(const std::string& name, std::uintmax_t size) const {
    return TempFolder::sparse(name, size).string();
  }
};

// A stream of one line that never ends: reading it whole would never finish.
class EndlessLine : public std::streambuf {
 public:
  EndlessLine() {
    buffer_.assign(4096, '7');
    setg(buffer_.data(), buffer_.data(), buffer_.data() + buffer_.size());
  }
  size_t served = 0;

 protected:
  int_type underflow() override {
    served += buffer_.size();
    setg(buffer_.data(), buffer_.data(), buffer_.data() + buffer_.size());
    return traits_type::to_int_type(buffer_[0]);
  }

 private:
  std::string buffer_;
};

template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("limits: a CSV line that never ends is refused at the line limit", "[limits]") {
  EndlessLine endless;
  std::istream in(&endless);
  const std::string error = error_of([&] { CsvReader reader(in, "endless.csv"); });
  CHECK_THAT(error, Contains("endless.csv:1: the line is longer than 1048576 bytes (the CSV line limit)"));
  // Refused within a chunk of the limit: nothing like the whole stream was held.
  CHECK(endless.served <= limits::kCsvLineBytes + 8192);
}

TEST_CASE("limits: a CSV header of too many columns is refused naming the limit", "[limits]") {
  std::string header;
  for (size_t c = 0; c <= limits::kCsvColumns; ++c) header += (c ? ",c" : "c") + std::to_string(c);
  std::istringstream in(header + "\n");
  CHECK_THAT(error_of([&] { CsvReader reader(in, "wide.csv"); }),
             Contains("wide.csv:1: 4097 columns, more than 4096 (the CSV column limit)"));
}

TEST_CASE("limits: an OBJ file past the size limit is refused before it is read", "[limits]") {
  Folder dir;
  const std::string path = dir.sparse("huge.obj", std::uintmax_t(limits::kObjFileBytes) + 1);
  CHECK_THAT(error_of([&] { read_obj(path); }), Contains("more than the OBJ file limit of 1073741824"));
}

TEST_CASE("limits: an image header of 100000 x 100000 is refused before its pixels", "[limits]") {
  Folder dir;
  // Binary PPM: the header alone, no pixels. OpenImageIO reads the size from it.
  const std::string ppm = dir.write("huge.ppm", "P6\n100000 100000\n255\n");
  CHECK_THAT(error_of([&] { read_image(ppm); }), Contains("100000 x 100000 is larger than the image limit of 16384"));
  // Within the limits, the same truncated file is read and found short.
  const std::string small = dir.write("small.ppm", "P6\n64 64\n255\n");
  const std::string short_error = error_of([&] { read_image(small); });
  CHECK_THAT(short_error, Contains("small.ppm"));
  CHECK_THAT(short_error, !Contains("limit"));
}

TEST_CASE("limits: a parameter JSON nested 100000 deep, or past 1 MiB, is refused at once", "[limits]") {
  Folder dir;
  const std::string deep = dir.write("deep.json", std::string(100000, '['));
  CHECK_THAT(error_of([&] { load_params(deep); }), Contains("nested deeper than 64 levels"));
  const std::string big = dir.sparse("big.json", limits::kJsonBytes + 1);
  CHECK_THAT(error_of([&] { load_params(big); }), Contains("more than the parameter file limit of 1048576"));
  CHECK_THAT(error_of([&] { load_params(dir.root.string()); }), Contains("is a directory"));
}

TEST_CASE("limits: a GLSL file past 4 MiB is refused before it is read", "[limits]") {
  Folder dir;
  dir.sparse("huge.glsl", limits::kGlslFileBytes + 1);
  const ShaderLibrary library({dir.root});
  CHECK_THAT(error_of([&] { library.expand("#version 450\n#include \"huge.glsl\"\n", "root"); }),
             Contains("more than the GLSL file limit of 4194304"));
}
