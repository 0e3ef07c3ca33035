// The same check without a test framework: criminowl_add_shader_check(vignette_check ...) in
// CMakeLists.txt builds this file with criminowl::check_main, whose main() calls the function below
// and checks vignette on cpu64, cpu32, gl and gl-frag. The GLSL directory reaches it on the ctest
// command line (--glsl-dir <this folder>/glsl); run ./vignette_check --help for the options.
#include <criminowl/harness.hpp>

#include "user/register_vignette.hpp"

void criminowl_register_checks(criminowl::harness::Registry& registry) { registry.add(vignette_spec()); }
