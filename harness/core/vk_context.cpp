#include "harness/core/vk_context.hpp"

#define VK_NO_PROTOTYPES
#include <vulkan/vulkan.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <sstream>

#if defined(__unix__) || defined(__APPLE__)
#include <dlfcn.h>
#endif

namespace criminowl::harness {

namespace {

std::string result_name(VkResult r) {
  switch (r) {
    case VK_SUCCESS: return "VK_SUCCESS";
    case VK_ERROR_OUT_OF_HOST_MEMORY: return "VK_ERROR_OUT_OF_HOST_MEMORY";
    case VK_ERROR_OUT_OF_DEVICE_MEMORY: return "VK_ERROR_OUT_OF_DEVICE_MEMORY";
    case VK_ERROR_INITIALIZATION_FAILED: return "VK_ERROR_INITIALIZATION_FAILED";
    case VK_ERROR_DEVICE_LOST: return "VK_ERROR_DEVICE_LOST";
    case VK_ERROR_LAYER_NOT_PRESENT: return "VK_ERROR_LAYER_NOT_PRESENT";
    case VK_ERROR_EXTENSION_NOT_PRESENT: return "VK_ERROR_EXTENSION_NOT_PRESENT";
    case VK_ERROR_FEATURE_NOT_PRESENT: return "VK_ERROR_FEATURE_NOT_PRESENT";
    case VK_ERROR_INCOMPATIBLE_DRIVER: return "VK_ERROR_INCOMPATIBLE_DRIVER";
    case VK_ERROR_TOO_MANY_OBJECTS: return "VK_ERROR_TOO_MANY_OBJECTS";
    case VK_TIMEOUT: return "VK_TIMEOUT";
    default: return "VkResult " + std::to_string(int(r));
  }
}

// A Vulkan create-info or query structure: zeroed, with its type set.
template <class T>
T make(VkStructureType type) {
  T t{};
  t.sType = type;
  return t;
}

std::string version_text(uint32_t v) {
  return std::to_string(VK_API_VERSION_MAJOR(v)) + "." + std::to_string(VK_API_VERSION_MINOR(v)) + "." +
         std::to_string(VK_API_VERSION_PATCH(v));
}

// The entry points criminowl uses, loaded from the loader at run time.
struct Api {
  PFN_vkGetInstanceProcAddr GetInstanceProcAddr = nullptr;
  PFN_vkCreateInstance CreateInstance = nullptr;
  PFN_vkEnumerateInstanceVersion EnumerateInstanceVersion = nullptr;
// clang-format off
#define CRIMINOWL_VK_INSTANCE_FUNCTIONS(X) \
  X(DestroyInstance) \
  X(EnumeratePhysicalDevices) \
  X(GetPhysicalDeviceProperties) \
  X(GetPhysicalDeviceProperties2) \
  X(GetPhysicalDeviceFeatures2) \
  X(GetPhysicalDeviceQueueFamilyProperties) \
  X(GetPhysicalDeviceMemoryProperties) \
  X(CreateDevice) \
  X(GetDeviceProcAddr)
#define CRIMINOWL_VK_DEVICE_FUNCTIONS(X) \
  X(DestroyDevice) \
  X(GetDeviceQueue) \
  X(CreateBuffer) \
  X(DestroyBuffer) \
  X(GetBufferMemoryRequirements) \
  X(AllocateMemory) \
  X(FreeMemory) \
  X(BindBufferMemory) \
  X(MapMemory) \
  X(UnmapMemory) \
  X(FlushMappedMemoryRanges) \
  X(InvalidateMappedMemoryRanges) \
  X(CreateShaderModule) \
  X(DestroyShaderModule) \
  X(CreateDescriptorSetLayout) \
  X(DestroyDescriptorSetLayout) \
  X(CreatePipelineLayout) \
  X(DestroyPipelineLayout) \
  X(CreateComputePipelines) \
  X(DestroyPipeline) \
  X(CreateDescriptorPool) \
  X(DestroyDescriptorPool) \
  X(AllocateDescriptorSets) \
  X(UpdateDescriptorSets) \
  X(CreateCommandPool) \
  X(DestroyCommandPool) \
  X(AllocateCommandBuffers) \
  X(BeginCommandBuffer) \
  X(EndCommandBuffer) \
  X(ResetCommandBuffer) \
  X(CmdBindPipeline) \
  X(CmdBindDescriptorSets) \
  X(CmdPushConstants) \
  X(CmdDispatch) \
  X(CmdPipelineBarrier) \
  X(QueueSubmit) \
  X(CreateFence) \
  X(DestroyFence) \
  X(WaitForFences) \
  X(ResetFences)
// clang-format on
#define CRIMINOWL_VK_DECLARE(name) PFN_vk##name name = nullptr;
  CRIMINOWL_VK_INSTANCE_FUNCTIONS(CRIMINOWL_VK_DECLARE)
  CRIMINOWL_VK_DEVICE_FUNCTIONS(CRIMINOWL_VK_DECLARE)
#undef CRIMINOWL_VK_DECLARE
};

void check(const Api&, VkResult r, const std::string& call, const std::string& what) {
  if (r != VK_SUCCESS) throw VulkanError(what + ": " + call + " failed (" + result_name(r) + ")");
}

struct Buffer {
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkDeviceSize bytes = 0;
  void* mapped = nullptr;
  bool coherent = false;
};

}  // namespace

struct ComputeProgram::Impl {
  const Api* api = nullptr;
  VkDevice device = VK_NULL_HANDLE;
  VkShaderModule module = VK_NULL_HANDLE;
  VkDescriptorSetLayout set_layout = VK_NULL_HANDLE;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VkPipeline pipeline = VK_NULL_HANDLE;
  VkDescriptorPool pool = VK_NULL_HANDLE;
  VkDescriptorSet set = VK_NULL_HANDLE;
  int buffers = 0;
  size_t push_bytes = 0;
  ~Impl() {
    if (!api) return;
    if (pipeline) api->DestroyPipeline(device, pipeline, nullptr);
    if (layout) api->DestroyPipelineLayout(device, layout, nullptr);
    if (set_layout) api->DestroyDescriptorSetLayout(device, set_layout, nullptr);
    if (pool) api->DestroyDescriptorPool(device, pool, nullptr);  // frees the set
    if (module) api->DestroyShaderModule(device, module, nullptr);
  }
};

ComputeProgram::ComputeProgram() = default;
ComputeProgram::ComputeProgram(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ComputeProgram::ComputeProgram(ComputeProgram&&) noexcept = default;
ComputeProgram& ComputeProgram::operator=(ComputeProgram&&) noexcept = default;
ComputeProgram::~ComputeProgram() = default;

std::string VulkanDeviceInfo::describe() const { return name + " | Vulkan " + api_version + " | " + driver; }

namespace {

class Device final : public VulkanDevice {
 public:
  Device() {
    load_loader();
    make_instance();
    pick_device();
    make_device();
  }
  // The process's device lives until exit (shared_vulkan_device never destroys it): a driver torn
  // down by a static destructor, after others of its own, is a classic crash at exit.
  ~Device() override = default;

  const VulkanDeviceInfo& info() const override { return info_; }

  ComputeProgram compile(const std::vector<uint32_t>& spirv, int buffers, size_t push_constant_bytes,
                         const std::string& what) override {
    std::lock_guard<std::mutex> lock(mutex_);
    auto p = std::make_unique<ComputeProgram::Impl>();
    p->api = &api_;
    p->device = device_;
    p->buffers = buffers;
    p->push_bytes = push_constant_bytes;
    auto module = make<VkShaderModuleCreateInfo>(VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO);
    module.codeSize = spirv.size() * sizeof(uint32_t);
    module.pCode = spirv.data();
    check(api_, api_.CreateShaderModule(device_, &module, nullptr, &p->module), "vkCreateShaderModule", what);
    std::vector<VkDescriptorSetLayoutBinding> bindings(static_cast<size_t>(buffers));
    for (int i = 0; i < buffers; ++i) {
      bindings[size_t(i)] = {uint32_t(i), VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr};
    }
    auto set_layout = make<VkDescriptorSetLayoutCreateInfo>(VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO);
    set_layout.bindingCount = uint32_t(buffers);
    set_layout.pBindings = bindings.data();
    check(api_, api_.CreateDescriptorSetLayout(device_, &set_layout, nullptr, &p->set_layout),
          "vkCreateDescriptorSetLayout", what);
    VkPushConstantRange range{VK_SHADER_STAGE_COMPUTE_BIT, 0, uint32_t(push_constant_bytes)};
    auto layout = make<VkPipelineLayoutCreateInfo>(VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO);
    layout.setLayoutCount = 1;
    layout.pSetLayouts = &p->set_layout;
    layout.pushConstantRangeCount = push_constant_bytes ? 1 : 0;
    layout.pPushConstantRanges = &range;
    check(api_, api_.CreatePipelineLayout(device_, &layout, nullptr, &p->layout), "vkCreatePipelineLayout", what);
    auto pipeline = make<VkComputePipelineCreateInfo>(VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO);
    pipeline.stage = make<VkPipelineShaderStageCreateInfo>(VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO);
    pipeline.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
    pipeline.stage.module = p->module;
    pipeline.stage.pName = "main";
    pipeline.layout = p->layout;
    check(api_, api_.CreateComputePipelines(device_, VK_NULL_HANDLE, 1, &pipeline, nullptr, &p->pipeline),
          "vkCreateComputePipelines", what);
    VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, uint32_t(buffers)};
    auto pool = make<VkDescriptorPoolCreateInfo>(VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO);
    pool.maxSets = 1;
    pool.poolSizeCount = 1;
    pool.pPoolSizes = &size;
    check(api_, api_.CreateDescriptorPool(device_, &pool, nullptr, &p->pool), "vkCreateDescriptorPool", what);
    auto allocate = make<VkDescriptorSetAllocateInfo>(VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO);
    allocate.descriptorPool = p->pool;
    allocate.descriptorSetCount = 1;
    allocate.pSetLayouts = &p->set_layout;
    check(api_, api_.AllocateDescriptorSets(device_, &allocate, &p->set), "vkAllocateDescriptorSets", what);
    return ComputeProgram(std::move(p));
  }

  void dispatch(const ComputeProgram& program, std::vector<std::vector<uint32_t>*> data,
                const std::vector<uint32_t>& push, uint32_t groups, const std::string& what) override {
    std::lock_guard<std::mutex> lock(mutex_);
    const ComputeProgram::Impl* p = program.impl();
    if (!p || p->device != device_) throw std::invalid_argument(what + ": not a program of this Vulkan device");
    if (int(data.size()) != p->buffers)
      throw std::invalid_argument(what + ": " + std::to_string(data.size()) + " buffers for a program of " +
                                  std::to_string(p->buffers));
    if (push.size() * 4 != p->push_bytes) throw std::invalid_argument(what + ": push constants of the wrong size");
    if (buffers_.size() < data.size()) buffers_.resize(data.size());
    std::vector<VkDescriptorBufferInfo> infos(data.size());
    std::vector<VkWriteDescriptorSet> writes(data.size());
    for (size_t i = 0; i < data.size(); ++i) {
      const VkDeviceSize bytes = std::max<VkDeviceSize>(4, data[i]->size() * 4);
      reserve(buffers_[i], bytes, what);
      std::memcpy(buffers_[i].mapped, data[i]->data(), data[i]->size() * 4);
      if (!buffers_[i].coherent) flush(buffers_[i], what);
      infos[i] = {buffers_[i].buffer, 0, bytes};
      writes[i] = make<VkWriteDescriptorSet>(VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET);
      writes[i].dstSet = p->set;
      writes[i].dstBinding = uint32_t(i);
      writes[i].descriptorCount = 1;
      writes[i].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
      writes[i].pBufferInfo = &infos[i];
    }
    api_.UpdateDescriptorSets(device_, uint32_t(writes.size()), writes.data(), 0, nullptr);

    check(api_, api_.ResetCommandBuffer(commands_, 0), "vkResetCommandBuffer", what);
    auto begin = make<VkCommandBufferBeginInfo>(VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO);
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    check(api_, api_.BeginCommandBuffer(commands_, &begin), "vkBeginCommandBuffer", what);
    // The host's writes before the shader's reads (host writes are made visible by the submit;
    // the barrier states it), and the shader's writes before the host's reads.
    api_.CmdBindPipeline(commands_, VK_PIPELINE_BIND_POINT_COMPUTE, p->pipeline);
    api_.CmdBindDescriptorSets(commands_, VK_PIPELINE_BIND_POINT_COMPUTE, p->layout, 0, 1, &p->set, 0, nullptr);
    if (!push.empty())
      api_.CmdPushConstants(commands_, p->layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, uint32_t(push.size() * 4),
                            push.data());
    api_.CmdDispatch(commands_, groups, 1, 1);
    auto barrier = make<VkMemoryBarrier>(VK_STRUCTURE_TYPE_MEMORY_BARRIER);
    barrier.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
    barrier.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
    api_.CmdPipelineBarrier(commands_, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &barrier,
                            0, nullptr, 0, nullptr);
    check(api_, api_.EndCommandBuffer(commands_), "vkEndCommandBuffer", what);
    auto submit = make<VkSubmitInfo>(VK_STRUCTURE_TYPE_SUBMIT_INFO);
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &commands_;
    check(api_, api_.ResetFences(device_, 1, &fence_), "vkResetFences", what);
    check(api_, api_.QueueSubmit(queue_, 1, &submit, fence_), "vkQueueSubmit", what);
    check(api_, api_.WaitForFences(device_, 1, &fence_, VK_TRUE, UINT64_MAX), "vkWaitForFences", what);
    for (size_t i = 0; i < data.size(); ++i) {
      if (!buffers_[i].coherent) invalidate(buffers_[i], what);
      std::memcpy(data[i]->data(), buffers_[i].mapped, data[i]->size() * 4);
    }
  }

 private:
  void load_loader() {
#if defined(__unix__) || defined(__APPLE__)
#ifdef __APPLE__
    const char* names[] = {"libvulkan.1.dylib", "libMoltenVK.dylib"};
#else
    const char* names[] = {"libvulkan.so.1", "libvulkan.so"};
#endif
    for (const char* name : names)
      if ((library_ = ::dlopen(name, RTLD_NOW | RTLD_LOCAL))) break;
    if (!library_)
      throw VulkanUnavailable("no Vulkan loader: " + std::string(names[0]) +
                              " was not found (Debian: apt install libvulkan1 mesa-vulkan-drivers)");
    api_.GetInstanceProcAddr = reinterpret_cast<PFN_vkGetInstanceProcAddr>(::dlsym(library_, "vkGetInstanceProcAddr"));
#endif
    if (!api_.GetInstanceProcAddr) throw VulkanUnavailable("the Vulkan loader has no vkGetInstanceProcAddr");
    api_.CreateInstance =
        reinterpret_cast<PFN_vkCreateInstance>(api_.GetInstanceProcAddr(VK_NULL_HANDLE, "vkCreateInstance"));
    api_.EnumerateInstanceVersion = reinterpret_cast<PFN_vkEnumerateInstanceVersion>(
        api_.GetInstanceProcAddr(VK_NULL_HANDLE, "vkEnumerateInstanceVersion"));
    if (!api_.CreateInstance) throw VulkanUnavailable("the Vulkan loader has no vkCreateInstance");
  }

  void make_instance() {
    uint32_t loader_version = VK_API_VERSION_1_0;
    if (api_.EnumerateInstanceVersion) api_.EnumerateInstanceVersion(&loader_version);
    if (loader_version < VK_API_VERSION_1_1)
      throw VulkanUnavailable("the Vulkan loader is version " + version_text(loader_version) + "; criminowl needs 1.1");
    auto app = make<VkApplicationInfo>(VK_STRUCTURE_TYPE_APPLICATION_INFO);
    app.pApplicationName = "criminowl";
    app.pEngineName = "criminowl";
    app.apiVersion = VK_API_VERSION_1_1;
    auto create = make<VkInstanceCreateInfo>(VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO);
    create.pApplicationInfo = &app;
    const VkResult r = api_.CreateInstance(&create, nullptr, &instance_);
    if (r != VK_SUCCESS)
      throw VulkanUnavailable("no Vulkan driver: vkCreateInstance failed (" + result_name(r) +
                              "; Debian: apt install mesa-vulkan-drivers for lavapipe)");
#define CRIMINOWL_VK_LOAD(name)                                                                \
  api_.name = reinterpret_cast<PFN_vk##name>(api_.GetInstanceProcAddr(instance_, "vk" #name)); \
  if (!api_.name) throw VulkanUnavailable("the Vulkan instance has no vk" #name);
    CRIMINOWL_VK_INSTANCE_FUNCTIONS(CRIMINOWL_VK_LOAD)
#undef CRIMINOWL_VK_LOAD
  }

  void pick_device() {
    uint32_t count = 0;
    api_.EnumeratePhysicalDevices(instance_, &count, nullptr);
    std::vector<VkPhysicalDevice> devices(count);
    if (count) api_.EnumeratePhysicalDevices(instance_, &count, devices.data());
    devices.resize(count);
    if (devices.empty())
      throw VulkanUnavailable(
          "no Vulkan driver: the loader found no physical device (Debian: apt install "
          "mesa-vulkan-drivers for lavapipe)");
    auto compute_family = [&](VkPhysicalDevice d) -> int {
      uint32_t n = 0;
      api_.GetPhysicalDeviceQueueFamilyProperties(d, &n, nullptr);
      std::vector<VkQueueFamilyProperties> families(n);
      api_.GetPhysicalDeviceQueueFamilyProperties(d, &n, families.data());
      for (uint32_t i = 0; i < n; ++i)
        if (families[i].queueFlags & VK_QUEUE_COMPUTE_BIT) return int(i);
      return -1;
    };
    auto rank = [&](VkPhysicalDevice d) {
      VkPhysicalDeviceProperties p;
      api_.GetPhysicalDeviceProperties(d, &p);
      if (p.apiVersion < VK_API_VERSION_1_1 || compute_family(d) < 0) return 99;
      switch (p.deviceType) {
        case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 0;
        case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 1;
        case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
        case VK_PHYSICAL_DEVICE_TYPE_CPU: return 3;
        default: return 4;
      }
    };
    size_t chosen = 0;
    if (const char* pick = std::getenv("CRIMINOWL_VK_DEVICE"); pick && *pick) {
      char* end = nullptr;
      const unsigned long index = std::strtoul(pick, &end, 10);
      if (*end || index >= devices.size())
        throw VulkanUnavailable("CRIMINOWL_VK_DEVICE=" + std::string(pick) + " is not one of the " +
                                std::to_string(devices.size()) + " Vulkan devices (0 to " +
                                std::to_string(devices.size() - 1) + ")");
      chosen = index;
      if (rank(devices[chosen]) == 99)
        throw VulkanUnavailable("Vulkan device " + std::to_string(chosen) +
                                " has no compute queue or is older than 1.1");
    } else {
      for (size_t i = 1; i < devices.size(); ++i)
        if (rank(devices[i]) < rank(devices[chosen])) chosen = i;
      if (rank(devices[chosen]) == 99)
        throw VulkanUnavailable("no Vulkan 1.1 device with a compute queue among the " +
                                std::to_string(devices.size()) + " found");
    }
    physical_ = devices[chosen];
    family_ = uint32_t(compute_family(physical_));

    auto driver = make<VkPhysicalDeviceDriverProperties>(VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES);
    auto props = make<VkPhysicalDeviceProperties2>(VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2);
    props.pNext = &driver;
    api_.GetPhysicalDeviceProperties2(physical_, &props);
    info_.name = props.properties.deviceName;
    info_.api_version = version_text(props.properties.apiVersion);
    info_.driver = std::string(driver.driverName);
    if (driver.driverInfo[0]) info_.driver += std::string(info_.driver.empty() ? "" : " ") + driver.driverInfo;
    if (info_.driver.empty()) info_.driver = "driver " + version_text(props.properties.driverVersion);
    switch (props.properties.deviceType) {
      case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: info_.type = "discrete"; break;
      case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: info_.type = "integrated"; break;
      case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: info_.type = "virtual"; break;
      case VK_PHYSICAL_DEVICE_TYPE_CPU: info_.type = "cpu"; break;
      default: info_.type = "other"; break;
    }
    auto f16 =
        make<VkPhysicalDeviceShaderFloat16Int8Features>(VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SHADER_FLOAT16_INT8_FEATURES);
    auto storage16 =
        make<VkPhysicalDevice16BitStorageFeatures>(VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_16BIT_STORAGE_FEATURES);
    f16.pNext = &storage16;
    auto features = make<VkPhysicalDeviceFeatures2>(VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2);
    features.pNext = &f16;
    api_.GetPhysicalDeviceFeatures2(physical_, &features);
    info_.float16 = f16.shaderFloat16 == VK_TRUE;
    info_.float64 = features.features.shaderFloat64 == VK_TRUE;
    float16_storage_ = storage16.storageBuffer16BitAccess == VK_TRUE;
    api_.GetPhysicalDeviceMemoryProperties(physical_, &memory_);
  }

  void make_device() {
    const float priority = 1.0f;
    auto queue = make<VkDeviceQueueCreateInfo>(VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO);
    queue.queueFamilyIndex = family_;
    queue.queueCount = 1;
    queue.pQueuePriorities = &priority;
    // The arithmetic types the wrappers may use, where the device has them.
    auto storage16 =
        make<VkPhysicalDevice16BitStorageFeatures>(VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_16BIT_STORAGE_FEATURES);
    storage16.storageBuffer16BitAccess = float16_storage_ ? VK_TRUE : VK_FALSE;
    auto f16 =
        make<VkPhysicalDeviceShaderFloat16Int8Features>(VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SHADER_FLOAT16_INT8_FEATURES);
    f16.shaderFloat16 = info_.float16 ? VK_TRUE : VK_FALSE;
    f16.pNext = &storage16;
    auto features = make<VkPhysicalDeviceFeatures2>(VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2);
    features.features.shaderFloat64 = info_.float64 ? VK_TRUE : VK_FALSE;
    features.pNext = &f16;
    const char* f16_extension = "VK_KHR_shader_float16_int8";
    const char* storage_extension = "VK_KHR_16bit_storage";
    std::vector<const char*> extensions;
    VkPhysicalDeviceProperties p;
    api_.GetPhysicalDeviceProperties(physical_, &p);
    if (p.apiVersion < VK_API_VERSION_1_2) {  // core in 1.2; an extension before
      if (info_.float16) extensions.push_back(f16_extension);
    }
    if (float16_storage_ && p.apiVersion < VK_API_VERSION_1_1) extensions.push_back(storage_extension);
    auto create = make<VkDeviceCreateInfo>(VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO);
    create.pNext = &features;
    create.queueCreateInfoCount = 1;
    create.pQueueCreateInfos = &queue;
    create.enabledExtensionCount = uint32_t(extensions.size());
    create.ppEnabledExtensionNames = extensions.data();
    const VkResult r = api_.CreateDevice(physical_, &create, nullptr, &device_);
    if (r != VK_SUCCESS)
      throw VulkanUnavailable("the Vulkan device " + info_.name + " could not be made: vkCreateDevice failed (" +
                              result_name(r) + ")");
#define CRIMINOWL_VK_LOAD(name)                                                            \
  api_.name = reinterpret_cast<PFN_vk##name>(api_.GetDeviceProcAddr(device_, "vk" #name)); \
  if (!api_.name) throw VulkanUnavailable("the Vulkan device has no vk" #name);
    CRIMINOWL_VK_DEVICE_FUNCTIONS(CRIMINOWL_VK_LOAD)
#undef CRIMINOWL_VK_LOAD
    api_.GetDeviceQueue(device_, family_, 0, &queue_);
    auto pool = make<VkCommandPoolCreateInfo>(VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO);
    pool.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    pool.queueFamilyIndex = family_;
    check(api_, api_.CreateCommandPool(device_, &pool, nullptr, &pool_), "vkCreateCommandPool", "vulkan");
    auto allocate = make<VkCommandBufferAllocateInfo>(VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO);
    allocate.commandPool = pool_;
    allocate.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    allocate.commandBufferCount = 1;
    check(api_, api_.AllocateCommandBuffers(device_, &allocate, &commands_), "vkAllocateCommandBuffers", "vulkan");
    auto fence = make<VkFenceCreateInfo>(VK_STRUCTURE_TYPE_FENCE_CREATE_INFO);
    check(api_, api_.CreateFence(device_, &fence, nullptr, &fence_), "vkCreateFence", "vulkan");
  }

  // Host-visible memory for a storage buffer of at least `bytes`: coherent where the device has it.
  void reserve(Buffer& b, VkDeviceSize bytes, const std::string& what) {
    if (b.bytes >= bytes) return;
    release(b);
    auto create = make<VkBufferCreateInfo>(VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO);
    create.size = bytes;
    create.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    create.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    check(api_, api_.CreateBuffer(device_, &create, nullptr, &b.buffer), "vkCreateBuffer", what);
    VkMemoryRequirements needs;
    api_.GetBufferMemoryRequirements(device_, b.buffer, &needs);
    int type = -1;
    for (const VkMemoryPropertyFlags want :
         {VkMemoryPropertyFlags(VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT),
          VkMemoryPropertyFlags(VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT)}) {
      for (uint32_t i = 0; i < memory_.memoryTypeCount && type < 0; ++i)
        if ((needs.memoryTypeBits & (1u << i)) && (memory_.memoryTypes[i].propertyFlags & want) == want) type = int(i);
      if (type >= 0) break;
    }
    if (type < 0) throw VulkanError(what + ": the Vulkan device has no host-visible memory for a storage buffer");
    b.coherent = (memory_.memoryTypes[type].propertyFlags & VK_MEMORY_PROPERTY_HOST_COHERENT_BIT) != 0;
    auto allocate = make<VkMemoryAllocateInfo>(VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO);
    allocate.allocationSize = needs.size;
    allocate.memoryTypeIndex = uint32_t(type);
    check(api_, api_.AllocateMemory(device_, &allocate, nullptr, &b.memory), "vkAllocateMemory", what);
    check(api_, api_.BindBufferMemory(device_, b.buffer, b.memory, 0), "vkBindBufferMemory", what);
    check(api_, api_.MapMemory(device_, b.memory, 0, VK_WHOLE_SIZE, 0, &b.mapped), "vkMapMemory", what);
    b.bytes = bytes;
  }

  void release(Buffer& b) {
    if (b.mapped) api_.UnmapMemory(device_, b.memory);
    if (b.buffer) api_.DestroyBuffer(device_, b.buffer, nullptr);
    if (b.memory) api_.FreeMemory(device_, b.memory, nullptr);
    b = Buffer{};
  }

  void flush(const Buffer& b, const std::string& what) {
    auto range = make<VkMappedMemoryRange>(VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE);
    range.memory = b.memory;
    range.size = VK_WHOLE_SIZE;
    check(api_, api_.FlushMappedMemoryRanges(device_, 1, &range), "vkFlushMappedMemoryRanges", what);
  }
  void invalidate(const Buffer& b, const std::string& what) {
    auto range = make<VkMappedMemoryRange>(VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE);
    range.memory = b.memory;
    range.size = VK_WHOLE_SIZE;
    check(api_, api_.InvalidateMappedMemoryRanges(device_, 1, &range), "vkInvalidateMappedMemoryRanges", what);
  }

  void* library_ = nullptr;
  Api api_;
  VkInstance instance_ = VK_NULL_HANDLE;
  VkPhysicalDevice physical_ = VK_NULL_HANDLE;
  VkPhysicalDeviceMemoryProperties memory_{};
  uint32_t family_ = 0;
  bool float16_storage_ = false;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  VkCommandPool pool_ = VK_NULL_HANDLE;
  VkCommandBuffer commands_ = VK_NULL_HANDLE;
  VkFence fence_ = VK_NULL_HANDLE;
  std::vector<Buffer> buffers_;
  VulkanDeviceInfo info_;
  std::mutex mutex_;
};

struct Shared {
  std::once_flag once;
  VulkanDevice* device = nullptr;  // never destroyed (see ~Device)
  std::string error;
};

Shared& shared() {
  static Shared* s = new Shared;
  return *s;
}

}  // namespace

VulkanDevice& shared_vulkan_device() {
  Shared& s = shared();
  std::call_once(s.once, [&] {
    try {
      s.device = new Device();
    } catch (const VulkanUnavailable& e) {
      s.error = e.what();
    } catch (const std::exception& e) {
      s.error = std::string("Vulkan: ") + e.what();
    }
  });
  if (!s.device) throw VulkanUnavailable(s.error);
  return *s.device;
}

std::string vulkan_unavailable_reason() {
  try {
    shared_vulkan_device();
    return {};
  } catch (const VulkanUnavailable& e) {
    return e.what();
  }
}

}  // namespace criminowl::harness
