# One short program per concept; each is built and run as a test.
foreach(name conversions gimbal_lock interpolation compare_curves)
  add_executable(example_${name} ${name}.cpp)
  target_link_libraries(example_${name} PRIVATE orient::orient orient_warnings)
  if(ORIENT_BUILD_TESTS)
    add_test(NAME example_${name} COMMAND example_${name})
  endif()
endforeach()
