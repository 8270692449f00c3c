# One compile-fail test (ctest's compile_fail_<name>): SOURCE must compile with -DORIENT_ACCEPTED
# (the accepted spelling, so that the test cannot pass for an unrelated reason: a missing
# header, a typo) and must fail without it, with a diagnostic matching EXPECT (what the user is
# told). With CASES (a count n), each of -DORIENT_CASE=1 … n must fail so, one at a time.
# Variables: COMPILER, SOURCE, INCLUDES (a ;-list), EXPECT, CASES.
set(flags -std=c++20 -fsyntax-only -Werror)
foreach(dir ${INCLUDES})
  list(APPEND flags -I${dir})
endforeach()
execute_process(COMMAND ${COMPILER} ${flags} -DORIENT_ACCEPTED ${SOURCE}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the accepted form of ${SOURCE} does not compile:\n${out}")
endif()
set(cases "")
if(CASES)
  foreach(k RANGE 1 ${CASES})
    list(APPEND cases -DORIENT_CASE=${k})
  endforeach()
else()
  set(cases -DORIENT_CASE=0)
endif()
foreach(case ${cases})
  execute_process(COMMAND ${COMPILER} ${flags} ${case} ${SOURCE} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE out)
  if(rc EQUAL 0)
    message(FATAL_ERROR "${SOURCE} (${case}) compiles, and must not")
  endif()
  if(NOT out MATCHES "${EXPECT}")
    message(FATAL_ERROR "${SOURCE} (${case}) fails to compile, but its diagnostic does not say '${EXPECT}':\n${out}")
  endif()
endforeach()
