# One bounded libFuzzer run (ctest's fuzz_<target>_short): gathers the seeds into SEEDS, runs
# FUZZER for SECONDS over CORPUS (new inputs, in the build tree) and SEEDS, and fails on any
# crash, hang (an input slower than 1 s), leak or sanitizer report. Variables: FUZZ_TARGET, FUZZER,
# VARIANTS (the BVH variant generator), TOOL (the orient CLI), SOURCE, CORPUS, SEEDS, SECONDS.
file(REMOVE_RECURSE ${SEEDS})
file(MAKE_DIRECTORY ${SEEDS} ${CORPUS})
# The regression inputs kept in the source tree (every defect a fuzzer found, and hand seeds).
file(GLOB kept ${SOURCE}/tests/fuzz/corpus/${FUZZ_TARGET}/*)
file(COPY ${kept} DESTINATION ${SEEDS})
set(max_len 65536)
if(FUZZ_TARGET STREQUAL "bvh")
  file(GLOB files ${SOURCE}/data/bvh/*.bvh)
  file(COPY ${files} DESTINATION ${SEEDS})
  # The generated variants (tests/support/bvh_variants.hpp), those small enough to be inputs.
  execute_process(COMMAND ${VARIANTS} ${SEEDS}/variants RESULT_VARIABLE rc OUTPUT_QUIET)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the variant generator failed: ${rc}")
  endif()
  file(GLOB variants ${SEEDS}/variants/*.bvh)
  foreach(v ${variants})
    file(SIZE ${v} size)
    if(size LESS ${max_len})
      file(COPY ${v} DESTINATION ${SEEDS})
    endif()
  endforeach()
  file(REMOVE_RECURSE ${SEEDS}/variants)
elseif(FUZZ_TARGET STREQUAL "gltf")
  set(max_len 262144)
  file(GLOB files ${SOURCE}/data/gltf/*.gltf)
  file(COPY ${files} DESTINATION ${SEEDS})
  # .glb files the tool writes from the bundled BVH files and two generated variants.
  execute_process(COMMAND ${VARIANTS} ${SEEDS}/variants ${SOURCE}/data/bvh RESULT_VARIABLE rc OUTPUT_QUIET)
  foreach(name walk01 mixed_orders.frames2 walk01.ft125-1 zero_frames mixed_orders)
    set(in ${SOURCE}/data/bvh/${name}.bvh)
    if(NOT EXISTS ${in})
      set(in ${SEEDS}/variants/${name}.bvh)
    endif()
    execute_process(COMMAND ${TOOL} bvh to-gltf ${in} ${SEEDS}/${name}.glb RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
  endforeach()
  execute_process(COMMAND ${TOOL} bvh to-gltf ${SOURCE}/data/bvh/mixed_orders.bvh ${SEEDS}/mixed_orders_external.gltf
                  OUTPUT_QUIET ERROR_QUIET)
  file(REMOVE_RECURSE ${SEEDS}/variants)
endif()
set(ENV{ASAN_OPTIONS} "detect_leaks=1")
execute_process(COMMAND ${FUZZER} -max_total_time=${SECONDS} -max_len=${max_len} -rss_limit_mb=2048 -timeout=1
                        -print_final_stats=1 ${CORPUS} ${SEEDS}
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "fuzz_${FUZZ_TARGET}: libFuzzer stopped with ${rc}: a crash, hang, leak or sanitizer report "
                      "(its input is in the working directory as crash-*, timeout-* or leak-*; fix it and keep the "
                      "input in tests/fuzz/corpus/${FUZZ_TARGET}/)")
endif()
