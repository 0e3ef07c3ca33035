// The machine a benchmark ran on (bench.hpp Device): GL_RENDERER and GL_VERSION, the CPU's model
// name and thread count, and the results folder's name made from the renderer.
#include <algorithm>
#include <cctype>
#include <fstream>
#include <string>
#include <thread>

#include "bench/bench.hpp"
#include "harness/core/gl_context.hpp"

namespace criminowl::bench {

namespace h = criminowl::harness;

namespace {

std::string cpu_model() {
  std::ifstream info("/proc/cpuinfo");
  std::string line;
  while (std::getline(info, line)) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) {
        std::string m = line.substr(colon + 1);
        m.erase(0, m.find_first_not_of(" \t"));
        return m;
      }
    }
  }
  return "unknown CPU";
}

// "llvmpipe (LLVM 15.0.6, 256 bits)" -> "llvmpipe-llvm15"; "NVIDIA GeForce RTX 4090/PCIe/SSE2" ->
// "nvidia-geforce-rtx-4090".
std::string device_slug(const std::string& renderer) {
  std::string name = renderer.substr(0, renderer.find_first_of("(/"));
  const auto llvm = renderer.find("LLVM ");
  if (llvm != std::string::npos) {
    size_t end = llvm + 5;
    while (end < renderer.size() && std::isdigit(static_cast<unsigned char>(renderer[end]))) ++end;
    name += " llvm" + renderer.substr(llvm + 5, end - llvm - 5);
  }
  std::string slug;
  for (char c : name) {
    if (std::isalnum(static_cast<unsigned char>(c)))
      slug += char(std::tolower(static_cast<unsigned char>(c)));
    else if (!slug.empty() && slug.back() != '-')
      slug += '-';
  }
  while (!slug.empty() && slug.back() == '-') slug.pop_back();
  return slug.empty() ? "unknown-device" : slug;
}

}  // namespace

Device detect_device(const h::GlContext& gl) {
  Device device;
  device.renderer = gl.renderer();
  device.gl_version = gl.version();
  device.cpu = cpu_model();
  device.cores = std::max(1u, std::thread::hardware_concurrency());
  device.slug = device_slug(device.renderer);
  return device;
}

std::string device_line(const Device& d) {
  return d.renderer + " | " + d.gl_version + " | " + d.cpu + " (" + std::to_string(d.cores) + " threads)";
}

}  // namespace criminowl::bench
