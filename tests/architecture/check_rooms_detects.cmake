# The module-map check must fail on a tree that breaks the map: writes a
# small tree per kind of violation and expects check_rooms.cmake to reject
# each one, and to accept the same tree without the bad include.
#   cmake -DCHECK=<check_rooms.cmake> -DWORK=<scratch dir> -P check_rooms_detects.cmake
cmake_minimum_required(VERSION 3.25)

function(expect_verdict name should_fail)
  execute_process(COMMAND ${CMAKE_COMMAND} -DROOT=${WORK}/${name} -P ${CHECK}
                  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
  if(should_fail AND rc EQUAL 0)
    message(FATAL_ERROR "${name}: the check accepted a broken map")
  elseif(NOT should_fail AND NOT rc EQUAL 0)
    message(FATAL_ERROR "${name}: the check rejected a sound map:\n${err}")
  endif()
endfunction()

# tree <name> <file> <include>: one core header and one file including `inc`.
function(tree name file inc)
  file(REMOVE_RECURSE ${WORK}/${name})
  file(WRITE ${WORK}/${name}/compare/include/rampart/compare/core/output.hpp "#pragma once\n")
  file(WRITE ${WORK}/${name}/compare/include/rampart/compare/jobs/pack_job.hpp
       "#include \"rampart/compare/core/output.hpp\"\n")
  file(WRITE ${WORK}/${name}/${file} "#include \"${inc}\"\n")
endfunction()

tree(sound compare/src/pipeline/run.cpp rampart/compare/jobs/pack_job.hpp)
expect_verdict(sound FALSE)
tree(upward compare/src/core/output.cpp rampart/compare/jobs/pack_job.hpp)
expect_verdict(upward TRUE)
tree(sideways compare/src/case/case_file.cpp rampart/compare/figures/plot.hpp)
expect_verdict(sideways TRUE)
tree(private_upward compare/src/core/x.cpp pipeline/friction_series.hpp)
expect_verdict(private_upward TRUE)
tree(no_room compare/src/loose.cpp rampart/compare/core/output.hpp)
expect_verdict(no_room TRUE)
tree(engine_up dem/src/world.cpp rampart/compare/core/output.hpp)
expect_verdict(engine_up TRUE)
tree(theory_on_dlo theory/src/coulomb.cpp rampart/dlo/dlo.hpp)
expect_verdict(theory_on_dlo TRUE)
tree(dem_on_dlo dem/src/world.cpp rampart/dlo/lp.hpp)
expect_verdict(dem_on_dlo TRUE)
message(STATUS "the module-map check rejects every broken tree")
