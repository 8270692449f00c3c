find_package(nlohmann_json 3 REQUIRED)
add_executable(orient_cli_tests test_cli.cpp test_conventions.cpp test_motion_files.cpp test_curves_cli.cpp
                                test_variants.cpp test_edges_cli.cpp test_transforms_cli.cpp test_edit_cli.cpp
                                test_fbx_cli.cpp)
target_link_libraries(orient_cli_tests PRIVATE orient_test_support orient_warnings orient::assimp nlohmann_json::nlohmann_json Eigen3::Eigen
                                               glm::glm)
target_compile_definitions(orient_cli_tests PRIVATE ORIENT_BIN="$<TARGET_FILE:orient_cli>"
  ORIENT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ORIENT_SHARED_BVH_DIR="${PROJECT_SOURCE_DIR}/../shared/data/bvh")
add_dependencies(orient_cli_tests orient_cli)
gtest_discover_tests(orient_cli_tests DISCOVERY_TIMEOUT 60)
