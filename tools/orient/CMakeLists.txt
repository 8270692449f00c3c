find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_executable(orient_cli main.cpp bvh.cpp common.cpp convert.cpp curve_build.cpp demo.cpp demo_mocap.cpp edit.cpp fbx.cpp files.cpp ik.cpp gltf.cpp interpolate.cpp numbers.cpp representation.cpp svg.cpp)
set_target_properties(orient_cli PROPERTIES OUTPUT_NAME orient RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(orient_cli PRIVATE orient::orient orient::gltf orient::assimp orient_warnings CLI11::CLI11 nlohmann_json::nlohmann_json)
install(TARGETS orient_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The clip `orient demo` tours when none is given: share/orient/cmu_walk.bvh beside bin/, in the
# install tree and, copied there, in the build tree (no source path is compiled in).
configure_file(${PROJECT_SOURCE_DIR}/data/bvh/cmu_walk.bvh ${PROJECT_BINARY_DIR}/share/orient/cmu_walk.bvh COPYONLY)
install(FILES ${PROJECT_SOURCE_DIR}/data/bvh/cmu_walk.bvh DESTINATION ${CMAKE_INSTALL_DATADIR}/orient)
# The script `orient gltf validate` runs in node (the validator itself comes from npm).
configure_file(validate_gltf.cjs ${PROJECT_BINARY_DIR}/share/orient/validate_gltf.cjs COPYONLY)
install(FILES validate_gltf.cjs DESTINATION ${CMAKE_INSTALL_DATADIR}/orient)
