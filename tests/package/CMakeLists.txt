# Packaging: install this build to a scratch prefix, then configure, build and run a separate
# project that finds it with find_package(orient CONFIG REQUIRED COMPONENTS gltf batch) and
# links every documented target; then the core alone from that package where Highway, tinygltf and
# nlohmann-json are missing. In the release build, also a core-only orient (the standard library
# alone) built, installed and consumed the same way.
add_test(NAME package_consumer
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package_test
    -DCXX=${CMAKE_CXX_COMPILER}
    "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}"
    "-DLINK_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
    -DCORE_OF_FULL=ON
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run.cmake)
set_tests_properties(package_consumer PROPERTIES TIMEOUT 600
  PASS_REGULAR_EXPRESSION "batch and gltf: ok.*core of the full package without its components' dependencies: ok")
if(CMAKE_BUILD_TYPE STREQUAL "Release" AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND NOT CMAKE_CXX_FLAGS)
  add_test(NAME package_core_only
    COMMAND ${CMAKE_COMMAND}
      -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
      -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
      -DCONSUMER_ARGS=-DCORE_ONLY=ON
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package_core_test
      -DCXX=${CMAKE_CXX_COMPILER}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/run.cmake)
  set_tests_properties(package_core_only PROPERTIES TIMEOUT 900 PASS_REGULAR_EXPRESSION "consumer: ok")
endif()
