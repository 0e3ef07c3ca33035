#include "harness/core/spirv.hpp"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>
#include <spirv-tools/libspirv.hpp>

#include "harness/core/glsl_signature.hpp"

namespace criminowl::harness {

std::vector<uint32_t> compile_compute_spirv(const ShaderSource& source, const std::string& what) {
  std::vector<uint32_t> spirv;
  {
    std::lock_guard<std::mutex> lock(glslang_mutex());
    glslang::TShader shader(EShLangCompute);
    const char* text = source.text.c_str();
    const int length = int(source.text.size());
    shader.setStringsWithLengths(&text, &length, 1);
    shader.setEnvInput(glslang::EShSourceGlsl, EShLangCompute, glslang::EShClientVulkan, 100);
    shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_1);
    shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_3);
    const auto messages = EShMessages(EShMsgSpvRules | EShMsgVulkanRules | EShMsgEnhanced);
    if (!shader.parse(GetDefaultResources(), 450, ECoreProfile, false, false, messages))
      throw ShaderError(what + " (vk): the GLSL does not compile for Vulkan (glslang):\n" +
                        source.map_log(shader.getInfoLog()));
    glslang::TProgram program;
    program.addShader(&shader);
    if (!program.link(messages))
      throw ShaderError(what + " (vk): the GLSL does not link for Vulkan (glslang):\n" +
                        source.map_log(program.getInfoLog()));
    glslang::SpvOptions options;
    options.validate = false;  // spirv-tools validates below, with its message kept
    options.disableOptimizer = true;
    std::vector<unsigned int> words;
    glslang::GlslangToSpv(*program.getIntermediate(EShLangCompute), words, &options);
    spirv.assign(words.begin(), words.end());
  }
  spvtools::SpirvTools tools(SPV_ENV_VULKAN_1_1);
  std::string problems;
  tools.SetMessageConsumer([&](spv_message_level_t, const char*, const spv_position_t& at, const char* message) {
    problems += "  word " + std::to_string(at.index) + ": " + message + "\n";
  });
  if (!tools.Validate(spirv))
    throw ShaderError(what + " (vk): glslang's SPIR-V fails validation (spirv-tools, Vulkan 1.1):\n" + problems);
  return spirv;
}

}  // namespace criminowl::harness
