#include "harness/io/image_io.hpp"
#include "harness/io/limits.hpp"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace criminowl::harness {

namespace fs = std::filesystem;

namespace {

// OpenImageIO's messages can span lines; one line reads better after "criminowl: error:".
std::string one_line(std::string message) {
  std::replace(message.begin(), message.end(), '\n', ' ');
  while (!message.empty() && message.back() == ' ') message.pop_back();
  return message.empty() ? "unknown OpenImageIO error" : message;
}

void check_shape(const std::string& path, int width, int height, int channels, const float* data) {
  if (width <= 0 || height <= 0) throw ImageError("cannot write " + path + ": empty image");
  if (channels < 1 || channels > 4)
    throw ImageError("cannot write " + path + ": " + std::to_string(channels) + " channels (1 to 4)");
  if (data == nullptr) throw ImageError("cannot write " + path + ": no data");
}

// Writes through OpenImageIO into the file's temporary (OpenImageIO picks the writer by the
// target's extension, which the temporary keeps).
void write_oiio(AtomicFile& file, const OIIO::ImageSpec& spec, const void* data, OIIO::TypeDesc data_type) {
  const std::string& path = file.path();
  auto out = OIIO::ImageOutput::create(path);
  if (!out) throw ImageError("cannot write " + path + ": " + one_line(OIIO::geterror()));
  if (!(out->open(file.temp_path(), spec) && out->write_image(data_type, data) && out->close()))
    throw ImageError("cannot write " + path + ": " + one_line(out->geterror()));
}

// One image file, whole or not at all: AtomicFile's errors as ImageError.
template <class Write>
void write_whole(const std::string& path, Write write) {
  try {
    AtomicFile file(path);
    write(file);
    file.commit();
  } catch (const ImageError&) {
    throw;
  } catch (const std::runtime_error& e) {
    throw ImageError(e.what());
  }
}

}  // namespace

Image read_image(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw ImageError("cannot read " + path + ": no such file");
  if (fs::is_directory(path, ec)) throw ImageError("cannot read " + path + ": is a directory");
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe) throw ImageError("cannot read " + path + ": " + std::strerror(errno));
  }
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw ImageError("cannot read " + path + ": " + one_line(OIIO::geterror()));
  const auto& spec = in->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
    throw ImageError("cannot read " + path + ": empty image");
  if (spec.depth > 1) throw ImageError("cannot read " + path + ": volume images are not supported");
  // From the header, before any pixel is allocated.
  if (spec.width > limits::kImageSide || spec.height > limits::kImageSide)
    throw ImageError("cannot read " + path + ": " + std::to_string(spec.width) + " x " + std::to_string(spec.height) +
                     " is larger than the image limit of " + std::to_string(limits::kImageSide) + " on a side");
  if (spec.nchannels > limits::kImageChannels)
    throw ImageError("cannot read " + path + ": " + std::to_string(spec.nchannels) +
                     " channels, more than the limit of " + std::to_string(limits::kImageChannels));
  if (uint64_t(spec.width) * uint64_t(spec.height) * uint64_t(spec.nchannels) > limits::kImageValues)
    throw ImageError("cannot read " + path + ": " + std::to_string(spec.width) + " x " + std::to_string(spec.height) +
                     " x " + std::to_string(spec.nchannels) + " values, more than the image limit of 2^30");
  Image image;
  image.width = spec.width;
  image.height = spec.height;
  image.channels = spec.nchannels;
  image.texels.resize(size_t(spec.width) * size_t(spec.height) * size_t(spec.nchannels));
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, image.texels.data())) {
    throw ImageError("cannot read " + path + ": " + one_line(in->geterror()) + " (truncated or corrupt?)");
  }
  // OpenImageIO can leave an error pending on a partial read while still returning true.
  if (in->has_error()) throw ImageError("cannot read " + path + ": " + one_line(in->geterror()));
  return image;
}

void write_exr(AtomicFile& file, int width, int height, int channels, const float* data) {
  check_shape(file.path(), width, height, channels, data);
  OIIO::ImageSpec spec(width, height, channels, OIIO::TypeDesc::FLOAT);
  spec.attribute("compression", "zip");
  write_oiio(file, spec, data, OIIO::TypeDesc::FLOAT);
}

void write_png(AtomicFile& file, int width, int height, int channels, const float* data) {
  check_shape(file.path(), width, height, channels, data);
  const size_t n = size_t(width) * size_t(height) * size_t(channels);
  std::vector<unsigned char> bytes(n);
  for (size_t i = 0; i < n; ++i) {
    const float v = data[i];
    // NaN maps to 0: a display value must be something.
    const float clamped = v >= 0.0f ? std::min(v, 1.0f) : 0.0f;
    bytes[i] = static_cast<unsigned char>(std::lround(clamped * 255.0f));
  }
  OIIO::ImageSpec spec(width, height, channels, OIIO::TypeDesc::UINT8);
  write_oiio(file, spec, bytes.data(), OIIO::TypeDesc::UINT8);
}

void write_exr(const std::string& path, int width, int height, int channels, const float* data) {
  check_shape(path, width, height, channels, data);  // before a temporary is made
  write_whole(path, [&](AtomicFile& file) { write_exr(file, width, height, channels, data); });
}

void write_png(const std::string& path, int width, int height, int channels, const float* data) {
  check_shape(path, width, height, channels, data);
  write_whole(path, [&](AtomicFile& file) { write_png(file, width, height, channels, data); });
}

}  // namespace criminowl::harness
