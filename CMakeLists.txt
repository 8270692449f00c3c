cmake_minimum_required(VERSION 3.25)
project(orient VERSION 0.1.0 DESCRIPTION "3D orientation: representations, conversions, interpolation"
        LANGUAGES CXX)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

option(ORIENT_BUILD_TESTS "Build orient's tests" ${PROJECT_IS_TOP_LEVEL})
option(ORIENT_BUILD_TOOLS "Build the orient command-line tool" ${PROJECT_IS_TOP_LEVEL})
option(ORIENT_BUILD_EXAMPLES "Build the examples" ${PROJECT_IS_TOP_LEVEL})
option(ORIENT_WERROR "Treat warnings in orient's own code as errors" OFF)
option(ORIENT_CHECKED "Check documented preconditions with ORIENT_ASSERT" OFF)
option(ORIENT_BUILD_BENCHMARKS "Build the benchmarks (Google Benchmark)" OFF)
option(ORIENT_FUZZ "Build the libFuzzer targets (Clang) and run a short fuzz session as a test" OFF)
# The core library needs nothing but the standard library; these three need Debian packages.
option(ORIENT_WITH_GLTF "Build orient::gltf (glTF import and export; needs tinygltf and nlohmann-json)" ON)
option(ORIENT_WITH_ASSIMP "Build orient::assimp (FBX, Collada and other formats in; needs assimp)" ON)
option(ORIENT_WITH_BATCH "Build orient::batch (SIMD kernels and crowds; needs Google Highway)" ON)
# The Python package (python/, docs/python.md): needs pybind11, Python's headers, and both of the above.
option(ORIENT_WITH_PYTHON "Build the Python package orient (needs pybind11-dev and python3-dev)" OFF)
# Highway targets left out of the batch kernels, e.g. "HWY_SSSE3|HWY_SSE4" (default: none). The
# sanitizer preset compiles fewer targets: each one is a full copy of the kernels, and under
# ASan they dominate the build.
set(ORIENT_BATCH_DISABLED_TARGETS "" CACHE STRING "Highway targets not compiled into orient_batch")

if(NOT CMAKE_CXX_STANDARD)
  set(CMAKE_CXX_STANDARD 20)
endif()
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

# Strict warnings for orient's own targets only (never propagated to users).
add_library(orient_warnings INTERFACE)
target_compile_options(orient_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion -Wold-style-cast
  -Wnon-virtual-dtor -Woverloaded-virtual -Wnull-dereference -Wimplicit-fallthrough
  $<$<BOOL:${ORIENT_WERROR}>:-Werror>)

configure_file(cmake/version.hpp.in ${PROJECT_BINARY_DIR}/include/orient/version.hpp @ONLY)
# Checked or not is a property of the build, not of each translation unit (docs/design.md §4).
if(ORIENT_CHECKED)
  set(ORIENT_CHECKED_BUILD 1)
else()
  set(ORIENT_CHECKED_BUILD 0)
endif()
configure_file(cmake/config.hpp.in ${PROJECT_BINARY_DIR}/include/orient/config.hpp @ONLY)

add_library(orient
  src/align.cpp
  src/anim/blend.cpp
  src/anim/clip.cpp
  src/anim/compressed_clip.cpp
  src/anim/ik.cpp
  src/anim/retarget.cpp
  src/anim/skeleton.cpp
  src/anim/skinning.cpp
  src/average.cpp
  src/axis_angle.cpp
  src/bezier_squad.cpp
  src/bspline.cpp
  src/construct.cpp
  src/davenport.cpp
  src/conventions.cpp
  src/euler.cpp
  src/euler_filter.cpp
  src/groups.cpp
  src/hermite.cpp
  src/interpolate.cpp
  src/interpolating_spline.cpp
  src/io/bvh.cpp
  src/io/bvh_animation.cpp
  src/io/bvh_read.cpp
  src/io/bvh_report.cpp
  src/io/bvh_write.cpp
  src/quat.cpp
  src/rigid.cpp
  src/rotation_matrix.cpp
  src/track.cpp)
add_library(orient::orient ALIAS orient)
target_compile_features(orient PUBLIC cxx_std_20)
target_include_directories(orient PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(orient PRIVATE $<BUILD_INTERFACE:orient_warnings>)
target_compile_definitions(orient PUBLIC $<$<BOOL:${ORIENT_CHECKED}>:ORIENT_CHECKED>)
set_target_properties(orient PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
                                        POSITION_INDEPENDENT_CODE ON)

set(ORIENT_INSTALLED_TARGETS orient)

# glTF import and export: a library of its own, so that the core needs nothing but the standard
# library. tinygltf (Debian's libtinygltf-dev) stays private to it.
if(ORIENT_WITH_GLTF)
  find_package(TinyGLTF REQUIRED)
  find_package(nlohmann_json 3 REQUIRED)
  add_library(orient_gltf src/io/gltf.cpp src/io/gltf_read.cpp)
  add_library(orient::gltf ALIAS orient_gltf)
  target_link_libraries(orient_gltf PUBLIC orient PRIVATE TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json
                                                          $<BUILD_INTERFACE:orient_warnings>)
  set_target_properties(orient_gltf PROPERTIES EXPORT_NAME gltf VERSION ${PROJECT_VERSION}
                                               SOVERSION ${PROJECT_VERSION_MAJOR} POSITION_INDEPENDENT_CODE ON)
  list(APPEND ORIENT_INSTALLED_TARGETS orient_gltf)
endif()

# FBX, Collada and the other formats assimp reads (Debian's libassimp-dev, a shared library):
# a library of its own like orient::gltf, assimp private to it.
if(ORIENT_WITH_ASSIMP)
  find_package(assimp 5 REQUIRED)
  add_library(orient_assimp src/io/assimp.cpp src/io/assimp_scene.cpp)
  add_library(orient::assimp ALIAS orient_assimp)
  target_link_libraries(orient_assimp PUBLIC orient PRIVATE assimp::assimp $<BUILD_INTERFACE:orient_warnings>)
  set_target_properties(orient_assimp PROPERTIES EXPORT_NAME assimp VERSION ${PROJECT_VERSION}
                                                 SOVERSION ${PROJECT_VERSION_MAJOR} POSITION_INDEPENDENT_CODE ON)
  list(APPEND ORIENT_INSTALLED_TARGETS orient_assimp)
endif()

# Batched SIMD kernels (Google Highway, dynamic dispatch) and crowds: a library of their own;
# Highway stays private to it (docs/design.md: SIMD only in src/batch/, behind a plain span API).
if(ORIENT_WITH_BATCH)
  find_package(hwy REQUIRED)
  find_package(Threads REQUIRED)
  add_library(orient_batch src/batch/api.cpp src/batch/kernels.cpp src/batch/crowd.cpp src/batch/crowd_kernels.cpp
                           src/batch/ik_kernels.cpp)
  add_library(orient::batch ALIAS orient_batch)
  target_include_directories(orient_batch PRIVATE ${PROJECT_SOURCE_DIR}/src)  # for HWY_TARGET_INCLUDE
  if(ORIENT_BATCH_DISABLED_TARGETS)  # PUBLIC in the build tree: the batch tests visit the same targets
    target_compile_definitions(orient_batch PUBLIC
      "$<BUILD_INTERFACE:HWY_DISABLED_TARGETS=(${ORIENT_BATCH_DISABLED_TARGETS})>")
  endif()
  target_link_libraries(orient_batch PUBLIC orient Threads::Threads PRIVATE hwy::hwy $<BUILD_INTERFACE:orient_warnings>)
  set_target_properties(orient_batch PROPERTIES EXPORT_NAME batch VERSION ${PROJECT_VERSION}
                                                SOVERSION ${PROJECT_VERSION_MAJOR} POSITION_INDEPENDENT_CODE ON)
  list(APPEND ORIENT_INSTALLED_TARGETS orient_batch)
endif()

if(ORIENT_BUILD_TOOLS AND NOT (ORIENT_WITH_GLTF AND ORIENT_WITH_ASSIMP))
  message(FATAL_ERROR "the orient tool exports glTF and reads FBX: configure with ORIENT_WITH_GLTF=ON and "
                      "ORIENT_WITH_ASSIMP=ON, or ORIENT_BUILD_TOOLS=OFF")
endif()
if((ORIENT_BUILD_TESTS OR ORIENT_BUILD_BENCHMARKS) AND NOT (ORIENT_WITH_GLTF AND ORIENT_WITH_BATCH AND ORIENT_WITH_ASSIMP))
  message(FATAL_ERROR "the tests and benchmarks cover orient::gltf, orient::assimp and orient::batch: configure with "
                      "ORIENT_WITH_GLTF, ORIENT_WITH_ASSIMP and ORIENT_WITH_BATCH, or without tests and benchmarks")
endif()

if(ORIENT_WITH_PYTHON AND NOT (ORIENT_WITH_GLTF AND ORIENT_WITH_BATCH AND ORIENT_WITH_ASSIMP))
  message(FATAL_ERROR "the Python package binds orient::gltf, orient::assimp and orient::batch: configure with all three")
endif()

if(ORIENT_BUILD_TESTS)
  enable_testing()  # before the examples, which register themselves as tests
endif()
if(ORIENT_BUILD_TOOLS)
  add_subdirectory(tools/orient)
endif()
if(ORIENT_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(ORIENT_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(ORIENT_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(ORIENT_WITH_PYTHON)
  add_subdirectory(python)
endif()

# Installation and the CMake package: find_package(orient CONFIG REQUIRED) → orient::orient, and
# orient::gltf and orient::batch where they were built (also as COMPONENTS gltf batch).
# `cmake --install` builds what it installs first, so that an install after building only some
# targets (scripts/demo.sh builds the tool alone) does not stop half-way without the headers,
# the other libraries and the package files.
set(ORIENT_INSTALL_BUILDS ${ORIENT_INSTALLED_TARGETS})
if(ORIENT_BUILD_TOOLS)
  list(APPEND ORIENT_INSTALL_BUILDS orient_cli)
endif()
list(JOIN ORIENT_INSTALL_BUILDS " " ORIENT_INSTALL_BUILDS)
install(CODE "execute_process(COMMAND \"${CMAKE_COMMAND}\" --build \"${PROJECT_BINARY_DIR}\" --target ${ORIENT_INSTALL_BUILDS}
                              RESULT_VARIABLE orient_build_rc)
  if(NOT orient_build_rc EQUAL 0)
    message(FATAL_ERROR \"orient: building the installed targets failed; nothing was installed\")
  endif()")
install(TARGETS ${ORIENT_INSTALLED_TARGETS} EXPORT orientTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
set(ORIENT_OPTIONAL_HEADERS "")
if(NOT ORIENT_WITH_GLTF)
  list(APPEND ORIENT_OPTIONAL_HEADERS PATTERN gltf.hpp EXCLUDE)
endif()
if(NOT ORIENT_WITH_ASSIMP)
  list(APPEND ORIENT_OPTIONAL_HEADERS PATTERN assimp.hpp EXCLUDE)
endif()
if(NOT ORIENT_WITH_BATCH)
  list(APPEND ORIENT_OPTIONAL_HEADERS PATTERN batch.hpp EXCLUDE PATTERN batch EXCLUDE)
endif()
install(DIRECTORY include/orient DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} ${ORIENT_OPTIONAL_HEADERS})
install(FILES ${PROJECT_BINARY_DIR}/include/orient/version.hpp ${PROJECT_BINARY_DIR}/include/orient/config.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/orient)
set(ORIENT_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/orient)
install(EXPORT orientTargets NAMESPACE orient:: DESTINATION ${ORIENT_CMAKE_DIR})
configure_package_config_file(cmake/orientConfig.cmake.in ${PROJECT_BINARY_DIR}/orientConfig.cmake
  INSTALL_DESTINATION ${ORIENT_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/orientConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/orientConfig.cmake ${PROJECT_BINARY_DIR}/orientConfigVersion.cmake
  DESTINATION ${ORIENT_CMAKE_DIR})
