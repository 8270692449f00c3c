# The C++ blocks of a documentation page as one program (docs/coming_from.md): every ```cpp
# block, in order, inside main(), each preceded by a #line directive naming the page and the
# block's line, so that a compiler's error points at the page. Included by tests/CMakeLists.txt
# with DOC (the page) and OUT (the .cpp to write); the program's SAME(orient, theirs) checks are
# in snippet_support.hpp.
file(READ ${DOC} text)
set(body "")
set(at 0)
while(TRUE)
  string(SUBSTRING "${text}" ${at} -1 rest)
  string(FIND "${rest}" "```cpp\n" open)
  if(open EQUAL -1)
    break()
  endif()
  math(EXPR start "${at} + ${open} + 7")
  string(SUBSTRING "${text}" 0 ${start} before)
  string(REGEX MATCHALL "\n" newlines "${before}")
  list(LENGTH newlines line)
  math(EXPR line "${line} + 1")
  string(SUBSTRING "${text}" ${start} -1 rest)
  string(FIND "${rest}" "```" close)
  if(close EQUAL -1)
    message(FATAL_ERROR "${DOC}: a ```cpp block at line ${line} is not closed")
  endif()
  string(SUBSTRING "${rest}" 0 ${close} block)
  string(APPEND body "#line ${line} \"${DOC}\"\n${block}")
  math(EXPR at "${start} + ${close} + 3")
endwhile()
if(body STREQUAL "")
  message(FATAL_ERROR "${DOC} has no ```cpp block")
endif()
set(program "// Generated from ${DOC} by tests/docs/snippets.cmake: do not edit.
#include \"snippet_support.hpp\"

int main() {
${body}
    return orient::doc::report();
}
")
file(CONFIGURE OUTPUT ${OUT} CONTENT "${program}" @ONLY)
