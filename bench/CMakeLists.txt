# Benchmarks (Google Benchmark). Built with the release preset so that they keep compiling;
# never run as tests (tests do not time things).
find_package(benchmark REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(glm REQUIRED)
find_package(assimp 5 REQUIRED)
add_executable(orient_bench bench_fk.cpp bench_batch.cpp bench_crowd.cpp bench_playback.cpp bench_skinning.cpp bench_ik.cpp
                            bench_import.cpp call_overhead.cpp)
target_link_libraries(orient_bench PRIVATE orient::orient orient::batch orient::assimp orient_warnings benchmark::benchmark
                                           Eigen3::Eigen glm::glm assimp::assimp)
target_compile_definitions(orient_bench PRIVATE ORIENT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Fixed work for instruction counting under callgrind (scripts/instructions.py).
add_executable(orient_instructions instructions.cpp)
target_link_libraries(orient_instructions PRIVATE orient::orient orient::batch orient_warnings)

# The scalar fast tier's and the peers' instruction counts (scripts/instructions.py): no libhwy.
add_executable(orient_scalar_instructions scalar_instructions.cpp)
target_link_libraries(orient_scalar_instructions PRIVATE orient::orient orient_warnings Eigen3::Eigen glm::glm)
