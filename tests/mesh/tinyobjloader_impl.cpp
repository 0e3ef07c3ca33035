// tinyobjloader's implementation, compiled into criminowl_asan_tests only (CMakeLists.txt,
// CRIMINOWL_ASAN_TESTS) in place of the installed library, so that AddressSanitizer and UBSan
// instrument its parser too. (criminowl's strict scan rejects a malformed file before tinyobjloader
// sees it, so what runs instrumented there is its reading of the well-formed files: polygons, CRLF,
// groups, relative indices and the written owl sequences.) Its warnings are not ours (-w).
#define TINYOBJLOADER_IMPLEMENTATION
#include <tiny_obj_loader.h>
