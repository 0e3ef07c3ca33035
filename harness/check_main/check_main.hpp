// criminowl harness: a ready-made main() that checks a user's shader functions against their C++
// mirrors (library criminowl::check_main; docs/shader_check.md).
//
// A file of registrations defines this one function; criminowl::check_main supplies main(), which
// builds a Registry, calls it, checks every registered function on cpu64, cpu32, gl and gl-frag,
// prints the renderer and the accuracy table, and exits 0 when every row passes, 1 when a check
// fails its tolerance, 2 on bad usage or any error ("<program>: error: <message>" on stderr):
//
//   #include <criminowl/harness.hpp>
//   #include "user/register_vignette.hpp"
//
//   void criminowl_register_checks(criminowl::harness::Registry& registry) {
//     registry.add(vignette_spec());
//   }
//
// CMake: criminowl_add_shader_check(<name> SOURCES <file> GLSL_DIRS <dir>) builds it and adds its
// ctest entry. Options: [NAME...] --glsl-dir DIR, --backend B, --samples N, --seed S,
// --tolerance T, --csv FILE, --list, --help (the program's --help lists them).
//
// A plain function and not a macro: the signature is checked here like any other declaration, the
// definition reads, formats and debugs as ordinary C++, and a missing one is a link error naming it.
#pragma once

#include "harness/core/registry.hpp"

// Defined once by the user's program: adds the functions to check (Registry::add, define<>).
void criminowl_register_checks(criminowl::harness::Registry& registry);
