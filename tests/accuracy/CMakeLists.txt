# The accuracy suite: a program that measures, asserts the targets and writes the table.
add_executable(orient_accuracy accuracy.cpp)
target_link_libraries(orient_accuracy PRIVATE orient::orient orient_warnings Eigen3::Eigen glm::glm)
find_package(Threads REQUIRED)
target_link_libraries(orient_accuracy PRIVATE Threads::Threads)
# The test writes its table into the build tree; docs/accuracy.md is written only by
# scripts/accuracy.sh, so that running the tests never changes a tracked file.
add_test(NAME accuracy COMMAND orient_accuracy ${PROJECT_BINARY_DIR}/accuracy.md)
set_tests_properties(accuracy PROPERTIES TIMEOUT 1200)
