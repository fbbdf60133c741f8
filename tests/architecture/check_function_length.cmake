# No function in the project's libraries is longer than MAX lines (tests
# and benchmarks aside): Universal Ctags lists every C++ function with its
# first and last line.
#   cmake -DROOT=<tree> -DCTAGS=<ctags> [-DMAX=200] -P check_function_length.cmake
cmake_minimum_required(VERSION 3.25)
if(NOT ROOT OR NOT CTAGS)
  message(FATAL_ERROR "usage: cmake -DROOT=<tree> -DCTAGS=<ctags> -P check_function_length.cmake")
endif()
if(NOT MAX)
  set(MAX 200)
endif()

set(dirs "")
foreach(d base packing dem dlo theory compare)
  if(EXISTS "${ROOT}/${d}")
    list(APPEND dirs "${d}")
  endif()
endforeach()
execute_process(COMMAND "${CTAGS}" --fields=+ne --excmd=number -o - --c++-kinds=f
                        --languages=C++ -R ${dirs}
                WORKING_DIRECTORY "${ROOT}"
                OUTPUT_VARIABLE tags RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ctags failed: ${err}")
endif()

# A tag line holds ';"' (the field separator), which a CMake list would
# split on: turn every ';' into ',' before splitting into lines.
string(REPLACE ";" "," tags "${tags}")
string(REPLACE "\n" ";" lines "${tags}")
set(long "")
set(count 0)
foreach(line IN LISTS lines)
  if(line MATCHES "^([^\t]+)\t([^\t]+)\t.*\tline:([0-9]+).*\tend:([0-9]+)")
    math(EXPR count "${count} + 1")
    math(EXPR length "${CMAKE_MATCH_4} - ${CMAKE_MATCH_3} + 1")
    if(length GREATER MAX)
      set(long "${long}\n  ${CMAKE_MATCH_2}: ${CMAKE_MATCH_1} is ${length} lines")
    endif()
  endif()
endforeach()
if(count EQUAL 0)
  message(FATAL_ERROR "ctags listed no functions with their extent (is it Universal Ctags?)")
endif()
if(long)
  message(FATAL_ERROR "functions over ${MAX} lines:${long}")
endif()
message(STATUS "${count} functions, none over ${MAX} lines")
