// criminowl harness: everything a user needs to check their own shader function against its C++
// mirror (README, "Test your own shader function"; examples/downstream/ is that example):
//   define, Tolerance, FunctionSpec, Registry        harness/core/registry.hpp
//   ShaderLibrary                                    harness/core/shader.hpp
//   GpuRunner, CheckOptions, Backend, check,
//   format_table                                     harness/core/engine.hpp
//   shared_headless_context                          harness/core/gl_context.hpp
//   criminowl_register_checks (criminowl::check_main's
//   main() calls it)                                 harness/check_main/check_main.hpp
// Installed as <criminowl/harness.hpp>; link criminowl::harness (find_package(criminowl)).
#pragma once

#include "harness/core/engine.hpp"
#include "harness/core/gl_context.hpp"
#include "harness/core/registry.hpp"
#include "harness/core/shader.hpp"
#include "harness/check_main/check_main.hpp"
