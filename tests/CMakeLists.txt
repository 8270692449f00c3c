find_package(GTest REQUIRED)
find_package(rapidcheck REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(glm REQUIRED)
include(GoogleTest)

add_library(orient_test_support INTERFACE)
target_include_directories(orient_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(orient_test_support INTERFACE orient::orient GTest::gtest GTest::gtest_main)

add_executable(orient_unit_tests
  unit/test_align.cpp unit/test_average.cpp unit/test_axis_angle.cpp unit/test_charconv.cpp unit/test_construct.cpp unit/test_curves.cpp unit/test_euler.cpp unit/test_euler_filter.cpp unit/test_interop.cpp unit/test_interpolate.cpp
  unit/test_lecture.cpp unit/test_long_double.cpp unit/test_numeric.cpp unit/test_quat.cpp unit/test_fast.cpp unit/test_rotation_matrix.cpp unit/test_track.cpp
  unit/test_conventions.cpp unit/test_convert.cpp unit/test_mat3.cpp unit/test_mrp.cpp unit/test_random.cpp unit/test_result.cpp unit/test_rigid.cpp unit/test_vec3.cpp)
if(ORIENT_CHECKED)
  target_sources(orient_unit_tests PRIVATE unit/test_checked.cpp unit/test_checked_without_macro.cpp)
endif()
target_link_libraries(orient_unit_tests PRIVATE orient_test_support orient_warnings Eigen3::Eigen glm::glm)
# test_numeric.cpp tests the private helpers of src/numeric.hpp.
target_include_directories(orient_unit_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
gtest_discover_tests(orient_unit_tests DISCOVERY_TIMEOUT 60)

# Animation: its own binary, since it counts allocations with a replaced operator new.
add_executable(orient_anim_tests unit/anim/allocations.cpp unit/anim/test_blend.cpp unit/anim/test_clip.cpp
                                 unit/anim/test_compressed_clip.cpp unit/anim/test_ik.cpp
                                 unit/anim/test_skeleton.cpp unit/anim/test_skinning.cpp unit/anim/test_transform.cpp)
target_link_libraries(orient_anim_tests PRIVATE orient_test_support orient_warnings glm::glm)
target_compile_definitions(orient_anim_tests PRIVATE ORIENT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(orient_anim_tests DISCOVERY_TIMEOUT 60)

# File formats: fixtures in data/, and the real files in ../shared/data/bvh when present.
add_executable(orient_io_tests io/test_bvh.cpp io/test_bvh_animation.cpp io/test_bvh_report.cpp io/test_retarget.cpp)
target_link_libraries(orient_io_tests PRIVATE orient_test_support orient_warnings)
target_compile_definitions(orient_io_tests PRIVATE ORIENT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  ORIENT_SHARED_BVH_DIR="${PROJECT_SOURCE_DIR}/../shared/data/bvh")
gtest_discover_tests(orient_io_tests DISCOVERY_TIMEOUT 60)

# glTF: exported files are checked with the Khronos glTF-Validator, which scripts/test.sh
# installs from npm into the build directory.
find_package(TinyGLTF REQUIRED)
add_executable(orient_gltf_tests io/test_gltf.cpp)
target_link_libraries(orient_gltf_tests PRIVATE orient_test_support orient_warnings orient::gltf TinyGLTF::TinyGLTF)
target_compile_definitions(orient_gltf_tests PRIVATE ORIENT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  ORIENT_SHARED_BVH_DIR="${PROJECT_SOURCE_DIR}/../shared/data/bvh"
  ORIENT_GLTF_VALIDATOR_DIR="${PROJECT_BINARY_DIR}/gltf-validator")
gtest_discover_tests(orient_gltf_tests DISCOVERY_TIMEOUT 60)

# FBX and Collada through assimp: the fixtures in data/fbx against the BVH clips they were made from.
# The importer boundary is also tested on scenes built in memory (its private header, and assimp's).
find_package(assimp 5 REQUIRED)
add_executable(orient_assimp_tests io/test_assimp.cpp io/test_assimp_scene.cpp)
target_link_libraries(orient_assimp_tests PRIVATE orient_test_support orient_warnings orient::assimp assimp::assimp)
target_include_directories(orient_assimp_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(orient_assimp_tests PRIVATE ORIENT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  ORIENT_SHARED_BVH_DIR="${PROJECT_SOURCE_DIR}/../shared/data/bvh")
gtest_discover_tests(orient_assimp_tests DISCOVERY_TIMEOUT 60)

# Batch kernels on every SIMD target this machine supports.
add_executable(orient_batch_tests batch/test_batch.cpp batch/test_batch_convert.cpp batch/test_batch_rows.cpp
                                  batch/test_crowd.cpp batch/test_ik_batch.cpp)
target_link_libraries(orient_batch_tests PRIVATE orient_test_support orient_warnings orient::batch hwy::hwy)
gtest_discover_tests(orient_batch_tests DISCOVERY_TIMEOUT 60)

# The BVH variant generator as a program (tests/support/bvh_variants.hpp): the Python suite and
# the fuzzers' seed corpora take their variants from it.
add_executable(orient_bvh_variants variants/make_bvh_variants.cpp)
target_link_libraries(orient_bvh_variants PRIVATE orient_test_support orient_warnings)
target_compile_definitions(orient_bvh_variants PRIVATE ORIENT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  ORIENT_SHARED_BVH_DIR="${PROJECT_SOURCE_DIR}/../shared/data/bvh")

add_executable(orient_property_tests property/test_properties.cpp)
target_link_libraries(orient_property_tests PRIVATE orient_test_support orient_warnings rapidcheck rapidcheck_gtest)
# A fixed seed, so that runs are reproducible; run the binary with RC_PARAMS="seed=N" for others.
gtest_discover_tests(orient_property_tests DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "RC_PARAMS=seed=20261212 max_success=1000")

# Every public header compiles on its own (its includes are complete): one translation unit per
# header, each including only that header, built with the project's warnings as part of `all`.
file(GLOB_RECURSE orient_public_headers RELATIVE ${PROJECT_SOURCE_DIR}/include CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/include/orient/*.hpp)
set(orient_header_units "")
foreach(header ${orient_public_headers})
  string(MAKE_C_IDENTIFIER ${header} unit)
  set(file ${CMAKE_CURRENT_BINARY_DIR}/headers/${unit}.cpp)
  file(CONFIGURE OUTPUT ${file} CONTENT "#include <${header}>\n")
  list(APPEND orient_header_units ${file})
endforeach()
add_library(orient_headers_alone OBJECT ${orient_header_units})
target_link_libraries(orient_headers_alone PRIVATE orient::orient orient_warnings Eigen3::Eigen glm::glm)

# The accuracy suite measures (and asserts) errors against long-double references; under the
# sanitizers it would measure the same arithmetic again at several times the cost (its one large
# file alone took five minutes to compile under ASan), so the asan preset leaves it out
# (ORIENT_BUILD_ACCURACY=OFF) and the release and clang runs keep it.
option(ORIENT_BUILD_ACCURACY "Build and run the accuracy suite" ON)
if(ORIENT_BUILD_ACCURACY)
  add_subdirectory(accuracy)
endif()
if(ORIENT_BUILD_TOOLS)
  add_subdirectory(cli)
endif()
add_subdirectory(package)

# The documentation's code: every C++ line of docs/coming_from.md, compiled into one program that
# compares each orient call with GLM's, Eigen's or a value it must give (tests/docs/).
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/docs/coming_from.md
                                                             ${CMAKE_CURRENT_SOURCE_DIR}/docs/snippets.cmake)
set(DOC ${PROJECT_SOURCE_DIR}/docs/coming_from.md)
set(OUT ${CMAKE_CURRENT_BINARY_DIR}/coming_from_snippets.cpp)
include(docs/snippets.cmake)
add_executable(coming_from_snippets ${OUT})
target_include_directories(coming_from_snippets PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/docs)
target_link_libraries(coming_from_snippets PRIVATE orient::orient Eigen3::Eigen glm::glm)
add_test(NAME coming_from_snippets COMMAND coming_from_snippets)

# libFuzzer targets (Clang presets), one per parser: the BVH reader, the glTF importer (.gltf
# and .glb, with an external buffer), the command line's row reader (`orient convert`) and the
# key-file reader of `orient interpolate`. Each runs for a bounded time as a test, seeded with
# the project's files, the generated BVH variants (orient_bvh_variants) and the regression
# inputs kept in tests/fuzz/corpus/<target>/; new inputs go to a corpus in the build directory,
# never into the source tree. An input slower than 1 s is a failure (a hang), as is a leak.
if(ORIENT_FUZZ)
  set(orient_fuzz_flags -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all)
  set(orient_fuzz_link -fsanitize=fuzzer,address,undefined)
  # The code under test, instrumented once so that coverage guides every search through it:
  # the readers' library sources and the command line's (all but main.cpp and the demo).
  find_package(CLI11 REQUIRED)
  find_package(nlohmann_json 3 REQUIRED)
  find_package(TinyGLTF REQUIRED)
  set(orient_cli_dir ${PROJECT_SOURCE_DIR}/tools/orient)
  add_library(orient_fuzz_code STATIC
    ${PROJECT_SOURCE_DIR}/src/io/bvh.cpp ${PROJECT_SOURCE_DIR}/src/io/bvh_read.cpp ${PROJECT_SOURCE_DIR}/src/io/bvh_write.cpp
    ${PROJECT_SOURCE_DIR}/src/io/bvh_report.cpp ${PROJECT_SOURCE_DIR}/src/io/bvh_animation.cpp
    ${PROJECT_SOURCE_DIR}/src/io/gltf.cpp ${PROJECT_SOURCE_DIR}/src/io/gltf_read.cpp
    ${PROJECT_SOURCE_DIR}/src/io/assimp.cpp ${PROJECT_SOURCE_DIR}/src/io/assimp_scene.cpp
    ${orient_cli_dir}/bvh.cpp ${orient_cli_dir}/common.cpp ${orient_cli_dir}/convert.cpp ${orient_cli_dir}/curve_build.cpp
    ${orient_cli_dir}/files.cpp ${orient_cli_dir}/gltf.cpp
    ${orient_cli_dir}/interpolate.cpp ${orient_cli_dir}/numbers.cpp ${orient_cli_dir}/representation.cpp
    ${orient_cli_dir}/svg.cpp)
  target_compile_options(orient_fuzz_code PRIVATE ${orient_fuzz_flags})
  target_link_libraries(orient_fuzz_code PUBLIC orient::orient CLI11::CLI11 nlohmann_json::nlohmann_json
                                                TinyGLTF::TinyGLTF assimp::assimp)
  # fuzz_assimp builds scenes with tests/support/ai_scene.hpp for src/io/assimp_scene.hpp.
  target_include_directories(orient_fuzz_code PUBLIC ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
  set(orient_fuzz_time 20)  # seconds per target per run (ctest runs two at a time)
  foreach(target bvh gltf rows keys assimp)
    add_executable(fuzz_${target} fuzz/fuzz_${target}.cpp)
    target_compile_options(fuzz_${target} PRIVATE ${orient_fuzz_flags})
    target_link_options(fuzz_${target} PRIVATE ${orient_fuzz_link})
    target_link_libraries(fuzz_${target} PRIVATE orient_fuzz_code)
    set(corpus ${CMAKE_CURRENT_BINARY_DIR}/fuzz_corpus/${target})
    set(seeds ${CMAKE_CURRENT_BINARY_DIR}/fuzz_seeds/${target})
    add_test(NAME fuzz_${target}_short
             COMMAND ${CMAKE_COMMAND} -DFUZZ_TARGET=${target} -DFUZZER=$<TARGET_FILE:fuzz_${target}>
                     -DVARIANTS=$<TARGET_FILE:orient_bvh_variants> -DTOOL=$<TARGET_FILE:orient_cli>
                     -DSOURCE=${PROJECT_SOURCE_DIR} -DCORPUS=${corpus} -DSEEDS=${seeds} -DSECONDS=${orient_fuzz_time}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run_fuzzer.cmake)
    set_tests_properties(fuzz_${target}_short PROPERTIES TIMEOUT 300)
  endforeach()
endif()

# Compile-fail tests (tests/compile_fail/): what must not compile, each with the diagnostic the
# user sees, beside the accepted form, which must compile.
function(orient_compile_fail_test name expect)
  cmake_parse_arguments(arg "" "CASES" "" ${ARGN})
  add_test(NAME compile_fail_${name}
           COMMAND ${CMAKE_COMMAND} -DCOMPILER=${CMAKE_CXX_COMPILER} -DCASES=${arg_CASES}
                   -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/${name}.cpp
                   "-DINCLUDES=${PROJECT_SOURCE_DIR}/include;${PROJECT_BINARY_DIR}/include" "-DEXPECT=${expect}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/expect_failure.cmake)
endfunction()
orient_compile_fail_test(discarded_result "nodiscard")
orient_compile_fail_test(deprecated_euler_name "use orient::intrinsic::XYZ")
orient_compile_fail_test(positional_quat "no positional constructor: write Quat<T>::from_wxyz")
orient_compile_fail_test(sampler_of_temporary "deleted (function|constructor)")
orient_compile_fail_test(deprecated_names "deprecated" CASES 6)
if(NOT ORIENT_CHECKED)
  orient_compile_fail_test(checked_in_one_file "ORIENT_CHECKED is a property of orient's build")
endif()
