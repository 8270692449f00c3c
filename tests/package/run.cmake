# cmake -P script: install BUILD_DIR to a scratch prefix, configure the consumer against the
# prefix (CONSUMER_ARGS, e.g. -DCORE_ONLY=ON), build it, run it; with CORE_OF_FULL, also consume
# the core alone where the other components' dependencies are missing. With SOURCE_DIR set, first
# configures a core-only orient (no glTF, no batch, no tests) in WORK_DIR and installs that
# instead, without building it first (the install builds what it installs).
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
function(step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "step failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  message("${out}")
endfunction()
if(SOURCE_DIR)
  set(BUILD_DIR ${WORK_DIR}/orient)
  step(${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${BUILD_DIR} -DCMAKE_BUILD_TYPE=Release -DORIENT_WITH_GLTF=OFF
       -DORIENT_WITH_BATCH=OFF -DORIENT_BUILD_TESTS=OFF -DORIENT_BUILD_TOOLS=OFF -DORIENT_BUILD_EXAMPLES=OFF
       -DCMAKE_CXX_COMPILER=${CXX})
  # Not built before installing: `cmake --install` builds what it installs.
endif()
step(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
foreach(f orientConfig.cmake orientConfigVersion.cmake orientTargets.cmake)
  if(NOT EXISTS ${prefix}/lib/cmake/orient/${f})
    message(FATAL_ERROR "${f} not installed")
  endif()
endforeach()
if(SOURCE_DIR AND (EXISTS ${prefix}/include/orient/io/gltf.hpp OR EXISTS ${prefix}/include/orient/batch.hpp))
  message(FATAL_ERROR "a core-only install has the headers of orient::gltf or orient::batch")
endif()
step(${CMAKE_COMMAND} -S ${CONSUMER_DIR} -B ${WORK_DIR}/build -DCMAKE_PREFIX_PATH=${prefix} ${CONSUMER_ARGS}
     -DCMAKE_CXX_COMPILER=${CXX} "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${LINK_FLAGS}")
step(${CMAKE_COMMAND} --build ${WORK_DIR}/build)
step(${WORK_DIR}/build/consumer)
# With CORE_OF_FULL: the same package consumed for orient::orient alone where Highway, tinygltf
# and nlohmann-json cannot be found; then asking for the batch component must fail, naming hwy.
if(CORE_OF_FULL)
  set(without -DCMAKE_DISABLE_FIND_PACKAGE_hwy=ON -DCMAKE_DISABLE_FIND_PACKAGE_TinyGLTF=ON
              -DCMAKE_DISABLE_FIND_PACKAGE_nlohmann_json=ON)
  step(${CMAKE_COMMAND} -S ${CONSUMER_DIR} -B ${WORK_DIR}/core -DCMAKE_PREFIX_PATH=${prefix} -DCORE_OF_FULL=ON
       ${without} -DCMAKE_CXX_COMPILER=${CXX} "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${LINK_FLAGS}")
  step(${CMAKE_COMMAND} --build ${WORK_DIR}/core)
  step(${WORK_DIR}/core/consumer)
  execute_process(COMMAND ${CMAKE_COMMAND} -S ${CONSUMER_DIR} -B ${WORK_DIR}/want_batch -DCMAKE_PREFIX_PATH=${prefix}
                          -DWANT_BATCH=ON ${without} -DCMAKE_CXX_COMPILER=${CXX}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(rc EQUAL 0 OR NOT out MATCHES "hwy")
    message(FATAL_ERROR "find_package(orient COMPONENTS batch) without Highway must fail naming hwy:\n${out}")
  endif()
  message("core of the full package without its components' dependencies: ok")
endif()
# The installed tool finds its bundled clip under share/orient/, wherever the prefix is.
if(EXISTS ${prefix}/bin/orient)
  step(${prefix}/bin/orient demo --out ${WORK_DIR}/demo)
  if(NOT EXISTS ${prefix}/share/orient/cmu_walk.bvh OR NOT EXISTS ${WORK_DIR}/demo/clip.glb)
    message(FATAL_ERROR "the installed orient demo did not find share/orient/cmu_walk.bvh or wrote nothing")
  endif()
endif()
