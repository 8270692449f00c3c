find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_executable(orient_cli main.cpp bvh.cpp convert.cpp demo.cpp files.cpp interpolate.cpp numbers.cpp representation.cpp svg.cpp)
set_target_properties(orient_cli PROPERTIES OUTPUT_NAME orient RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(orient_cli PRIVATE orient::orient orient::gltf orient_warnings CLI11::CLI11 nlohmann_json::nlohmann_json)
install(TARGETS orient_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
