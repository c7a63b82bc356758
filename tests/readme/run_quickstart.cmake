# Extracts the C++ block after "<!-- quickstart -->" from README.md, compiles it against the
# runtime headers and runs it: the README's code must compile and work.
# -DREADME=... -DINCLUDE=... -DCXX=... -DWORK=...
file(READ ${README} text)
string(FIND "${text}" "<!-- quickstart -->" at)
if(at EQUAL -1)
  message(FATAL_ERROR "${README}: no <!-- quickstart --> marker")
endif()
string(SUBSTRING "${text}" ${at} -1 rest)
string(REGEX MATCH "```cpp\n(.*)" block "${rest}")
string(FIND "${CMAKE_MATCH_1}" "```" end)
if(end EQUAL -1)
  message(FATAL_ERROR "${README}: the quickstart block is not closed")
endif()
string(SUBSTRING "${CMAKE_MATCH_1}" 0 ${end} code)
file(MAKE_DIRECTORY ${WORK})
file(WRITE ${WORK}/quickstart.cpp "${code}")
execute_process(COMMAND ${CXX} -std=c++20 -O2 -Wall -Wextra -Werror -I${INCLUDE}
                        ${WORK}/quickstart.cpp -o ${WORK}/quickstart
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the README quickstart does not compile:\n${err}")
endif()
execute_process(COMMAND ${WORK}/quickstart RESULT_VARIABLE rc OUTPUT_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the README quickstart failed (${rc}): ${out}")
endif()
message(STATUS "README quickstart: ${out}")
