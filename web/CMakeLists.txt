# orient compiled to WebAssembly for the page (docs/web.md). Configured by scripts/web.sh with
# Debian's emscripten (emcmake); the native build never sees this directory.
cmake_minimum_required(VERSION 3.25)
project(orient_web LANGUAGES CXX)

set(ORIENT_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/.. CACHE PATH "orient's source tree")
# The core library; the SIMD kernels need Highway, a host library. The glTF export is built
# below (it writes its JSON with nlohmann; tinygltf, a host library, is only for reading).
set(ORIENT_WITH_BATCH OFF CACHE BOOL "" FORCE)
set(ORIENT_WITH_GLTF OFF CACHE BOOL "" FORCE)
# assimp is a host library too (Debian builds none for WebAssembly): the page reads no FBX.
set(ORIENT_WITH_ASSIMP OFF CACHE BOOL "" FORCE)
add_subdirectory(${ORIENT_ROOT} orient EXCLUDE_FROM_ALL)

# nlohmann-json (header-only, Debian's nlohmann-json3-dev) for the JSON output: linked into the
# build tree, so that no other host header is on the path.
find_path(ORIENT_NLOHMANN_DIR nlohmann/json.hpp PATHS /usr/include NO_CMAKE_FIND_ROOT_PATH REQUIRED)
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/host-include)
file(CREATE_LINK ${ORIENT_NLOHMANN_DIR}/nlohmann ${CMAKE_BINARY_DIR}/host-include/nlohmann SYMBOLIC)

# The glTF export of `orient bvh to-gltf` (src/io/gltf.cpp; the import, with tinygltf, stays out).
add_library(orient_web_gltf STATIC ${ORIENT_ROOT}/src/io/gltf.cpp)
target_include_directories(orient_web_gltf PRIVATE ${CMAKE_BINARY_DIR}/host-include)
target_link_libraries(orient_web_gltf PUBLIC orient::orient PRIVATE orient_warnings)
target_compile_options(orient_web_gltf PRIVATE -O2)

set(cli ${ORIENT_ROOT}/tools/orient)
add_executable(orient_web src/bindings.cpp ${cli}/convert.cpp ${cli}/interpolate.cpp ${cli}/curve_build.cpp ${cli}/svg.cpp ${cli}/files.cpp ${cli}/common.cpp
                          ${cli}/numbers.cpp ${cli}/representation.cpp ${cli}/bvh.cpp ${cli}/edit.cpp ${cli}/ik.cpp src/mocap.cpp
                          src/edit.cpp)
target_include_directories(orient_web PRIVATE ${cli} ${CMAKE_BINARY_DIR}/host-include)
target_link_libraries(orient_web PRIVATE orient::orient orient_web_gltf orient_warnings)
target_compile_options(orient_web PRIVATE -O2)
target_link_options(orient_web PRIVATE -O2 -lembind -sMODULARIZE=1 -sEXPORT_ES6=1 -sEXPORT_NAME=createOrient
                    -sENVIRONMENT=web -sALLOW_MEMORY_GROWTH=1)
set_target_properties(orient_web PROPERTIES OUTPUT_NAME orient SUFFIX .mjs)
