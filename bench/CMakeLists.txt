# Benchmarks (Google Benchmark). Built with the release preset so that they keep compiling;
# never run as tests (tests do not time things).
find_package(benchmark REQUIRED)
add_executable(orient_bench bench_fk.cpp)
target_link_libraries(orient_bench PRIVATE orient::orient orient_warnings benchmark::benchmark)
