# The length check must fail on a function one line too long and pass on
# one at the limit.
#   cmake -DCHECK=<check_function_length.cmake> -DCTAGS=<ctags> -DWORK=<dir> -P ...
cmake_minimum_required(VERSION 3.25)

function(tree name body_lines)
  file(REMOVE_RECURSE "${WORK}/${name}")
  set(body "")
  foreach(i RANGE 1 ${body_lines})
    string(APPEND body "  x += ${i};\n")
  endforeach()
  # The function spans its two signature lines plus the body.
  file(WRITE "${WORK}/${name}/dlo/src/long.cpp"
       "int long_one(int x) {\n${body}  return x;\n}\n")
endfunction()

function(verdict name should_fail)
  execute_process(COMMAND ${CMAKE_COMMAND} -DROOT=${WORK}/${name}
                          -DCTAGS=${CTAGS} -DMAX=10 -P ${CHECK}
                  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
  if(should_fail AND rc EQUAL 0)
    message(FATAL_ERROR "${name}: the check accepted an 11-line function")
  elseif(NOT should_fail AND NOT rc EQUAL 0)
    message(FATAL_ERROR "${name}: the check refused a 10-line function:\n${err}")
  endif()
endfunction()

tree(at_limit 7)      # 1 + 7 + 1 + 1 = 10 lines
verdict(at_limit FALSE)
tree(one_over 8)      # 11 lines
verdict(one_over TRUE)
message(STATUS "the length check refuses a function one line too long")
