// criminowl harness: a headless Vulkan compute device, and the compute programs it runs.
//
// The `vk` backend runs the generated compute wrapper as SPIR-V (harness/core/spirv.hpp) on a
// Vulkan device: no window system, no surface, one compute queue. The Vulkan loader is opened at
// run time (libvulkan.so.1), so the harness needs no Vulkan at link time and a machine without a
// loader or without a driver gets VulkanUnavailable, naming which, instead of a failed start.
//
//   VulkanDevice& vk = shared_vulkan_device();       // throws VulkanUnavailable
//   ComputeProgram program = vk.compile(spirv, 8);   // push constants of 8 bytes
//   vk.dispatch(program, {in_words, out_words}, push, groups);
//
// The device is the first of the physical devices with a compute queue, preferring a discrete,
// then an integrated GPU, then any other (lavapipe, a CPU device, on this project's CI);
// $CRIMINOWL_VK_DEVICE (an index into vkEnumeratePhysicalDevices) picks one by hand.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace criminowl::harness {

// No Vulkan here: no loader, no driver (no physical device with a compute queue), or a device
// that could not be made. The message says which.
struct VulkanUnavailable : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A Vulkan call that failed on a working device.
struct VulkanError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct VulkanDeviceInfo {
  std::string name;         // "llvmpipe (LLVM 15.0.6, 256 bits)"
  std::string driver;       // "llvmpipe Mesa 22.3.6 (LLVM 15.0.6)" (driverName and driverInfo)
  std::string api_version;  // "1.3.230"
  std::string type;         // "cpu", "discrete", "integrated", "virtual" or "other"
  bool float16 = false;     // shaderFloat16
  bool float64 = false;     // shaderFloat64
  // One line: "<name> | Vulkan <api> | <driver>".
  std::string describe() const;
};

// A compute pipeline over storage buffers at set 0, bindings 0, 1, ..., with push constants.
class ComputeProgram {
 public:
  ComputeProgram();
  ComputeProgram(ComputeProgram&&) noexcept;
  ComputeProgram& operator=(ComputeProgram&&) noexcept;
  ~ComputeProgram();
  struct Impl;
  Impl* impl() const { return impl_.get(); }
  explicit ComputeProgram(std::unique_ptr<Impl> impl);

 private:
  std::unique_ptr<Impl> impl_;
};

class VulkanDevice {
 public:
  virtual ~VulkanDevice() = default;
  VulkanDevice(const VulkanDevice&) = delete;
  VulkanDevice& operator=(const VulkanDevice&) = delete;

  virtual const VulkanDeviceInfo& info() const = 0;
  // A pipeline of the SPIR-V compute shader `spirv` (entry point "main"), whose buffers are
  // `buffers` storage buffers at bindings 0.. of set 0 and whose push constants are
  // `push_constant_bytes` long. `what` names it in errors.
  virtual ComputeProgram compile(const std::vector<uint32_t>& spirv, int buffers, size_t push_constant_bytes,
                                 const std::string& what) = 0;
  // Copies `buffers[i]` into binding i (the bytes each holds, at least 4), dispatches `groups` work
  // groups with the push constants, waits, and copies every binding back into its vector. The
  // device memory is kept between calls and grown as needed.
  virtual void dispatch(const ComputeProgram& program, std::vector<std::vector<uint32_t>*> buffers,
                        const std::vector<uint32_t>& push_constants, uint32_t groups, const std::string& what) = 0;

 protected:
  VulkanDevice() = default;
};

// The process's device, made on the first call and kept until exit. Throws VulkanUnavailable
// (each call, with the same message) where there is none.
VulkanDevice& shared_vulkan_device();

// Empty when shared_vulkan_device() works, else why not: for a default backend list that leaves
// vk out with a note.
std::string vulkan_unavailable_reason();

}  // namespace criminowl::harness
