# One short program per concept; each is built and run as a test.
foreach(name conversions gimbal_lock interpolation compare_curves orbit_camera smooth_rotation dcc_euler)
  add_executable(example_${name} ${name}.cpp)
  target_link_libraries(example_${name} PRIVATE orient::orient orient_warnings)
  if(ORIENT_BUILD_TESTS)
    add_test(NAME example_${name} COMMAND example_${name})
  endif()
endforeach()

# The five tasks of an engine programmer (issue 28) include two that need the optional libraries:
# the BVH → sample → FK → blend → glTF pipeline (orient::gltf) and a batch conversion (orient::batch).
if(ORIENT_WITH_GLTF)
  add_executable(example_bvh_to_gltf bvh_to_gltf.cpp)
  target_link_libraries(example_bvh_to_gltf PRIVATE orient::orient orient::gltf orient_warnings)
  if(ORIENT_BUILD_TESTS)
    add_test(NAME example_bvh_to_gltf COMMAND example_bvh_to_gltf ${PROJECT_SOURCE_DIR}/data/bvh/cmu_walk.bvh
                                              ${CMAKE_CURRENT_BINARY_DIR}/cmu_walk_blended.glb)
  endif()
endif()
if(ORIENT_WITH_BATCH)
  add_executable(example_batch_convert batch_convert.cpp)
  target_link_libraries(example_batch_convert PRIVATE orient::orient orient::batch orient_warnings)
  if(ORIENT_BUILD_TESTS)
    add_test(NAME example_batch_convert COMMAND example_batch_convert)
  endif()
endif()
