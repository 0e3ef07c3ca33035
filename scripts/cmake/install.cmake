# cmake --install: the mirror's headers, the GLSL library (share/criminowl/glsl), the harness
# libraries and headers (with criminowl::check_main and its CMake helper criminowl_add_shader_check),
# the criminowl CLI, the two CC0 test HDRIs (share/criminowl/hdri, for the
# demo), and the package config: find_package(criminowl [VERSION] [COMPONENTS mirror harness]).
# Nothing installed names the source or the build tree: the config finds itself through
# PACKAGE_PREFIX_DIR, the binaries their libraries through $ORIGIN, and the libraries the GLSL
# relative to themselves (harness/core/shader.cpp), so the install tree can be moved.
include(CMakePackageConfigHelpers)
set(CRIMINOWL_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/criminowl)

install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/criminowl DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT mirror)
install(TARGETS criminowl_mirror EXPORT criminowl-mirror-targets COMPONENT mirror)
install(EXPORT criminowl-mirror-targets NAMESPACE criminowl:: DESTINATION ${CRIMINOWL_CMAKE_DIR} COMPONENT mirror)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/glsl/ DESTINATION ${CMAKE_INSTALL_DATADIR}/criminowl/glsl COMPONENT mirror)
install(FILES ${PROJECT_SOURCE_DIR}/LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/criminowl COMPONENT mirror OPTIONAL)

if(CRIMINOWL_BUILD_HARNESS)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/harness DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/criminowl
    COMPONENT harness FILES_MATCHING PATTERN "*.hpp" PATTERN "cli" EXCLUDE PATTERN "demo" EXCLUDE)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/cpu_reference DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/criminowl
    COMPONENT harness FILES_MATCHING PATTERN "*.hpp")
  install(FILES ${PROJECT_SOURCE_DIR}/harness/harness.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/criminowl COMPONENT harness)
  install(TARGETS criminowl_cpu_reference criminowl_harness criminowl_check_main EXPORT criminowl-harness-targets
    COMPONENT harness LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(EXPORT criminowl-harness-targets NAMESPACE criminowl:: DESTINATION ${CRIMINOWL_CMAKE_DIR} COMPONENT harness)
  # criminowl_add_shader_check(), included by criminowlConfig.cmake with the harness component.
  install(FILES ${PROJECT_SOURCE_DIR}/scripts/cmake/criminowlShaderCheck.cmake DESTINATION ${CRIMINOWL_CMAKE_DIR}
    COMPONENT harness)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/tests/data/hdri/ DESTINATION ${CMAKE_INSTALL_DATADIR}/criminowl/hdri
    COMPONENT harness FILES_MATCHING PATTERN "*.exr" PATTERN "*.md")
  if(CRIMINOWL_BUILD_CLI)
    install(TARGETS criminowl RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT harness)
  endif()
endif()

configure_package_config_file(${PROJECT_SOURCE_DIR}/scripts/cmake/criminowlConfig.cmake.in
  ${PROJECT_BINARY_DIR}/criminowlConfig.cmake INSTALL_DESTINATION ${CRIMINOWL_CMAKE_DIR} PATH_VARS CMAKE_INSTALL_DATADIR)
# 0.x: a minor version may break the API, so only the same minor version is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/criminowlConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${PROJECT_BINARY_DIR}/criminowlConfig.cmake ${PROJECT_BINARY_DIR}/criminowlConfigVersion.cmake
  DESTINATION ${CRIMINOWL_CMAKE_DIR} COMPONENT mirror)

# cpack -G DEB: one package with both components; its dependencies are Debian 12's runtime
# libraries the harness links (and GLM's headers for the mirror).
set(CPACK_PACKAGE_NAME criminowl)
set(CPACK_PACKAGE_VENDOR "criminowl")
set(CPACK_PACKAGE_CONTACT "criminowl developers <criminowl@users.noreply.github.com>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
if(EXISTS ${PROJECT_SOURCE_DIR}/LICENSE)
  set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
endif()
set(CPACK_DEBIAN_PACKAGE_SECTION devel)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS OFF)
set(CPACK_DEBIAN_PACKAGE_DEPENDS
  "libglm-dev (>= 0.9.9), libepoxy-dev, libegl1, libegl-mesa0, libgl1-mesa-dri, libopenimageio2.4, libglfw3, nlohmann-json3-dev, libvulkan1")
# libvulkan1 is opened at run time (the vk backend); a Vulkan driver (mesa-vulkan-drivers, or the GPU vendor's) is
# recommended, not required: without one, vk is reported unavailable.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "mesa-vulkan-drivers")
# The Python module is built for one interpreter ABI (and needs numpy at run time).
if(TARGET criminowl_python)
  string(APPEND CPACK_DEBIAN_PACKAGE_DEPENDS ", python3 (>= ${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}), "
    "python3 (<< ${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}.999), python3-numpy")
endif()
include(CPack)
