# The reference check must fail on a tree that cites a document outside the
# repository: writes a small tree per kind of reference and expects
# check_references.cmake to reject each one, to accept the same tree
# without it, and to leave build trees, out/ and .git/ alone. With git on
# the machine, also a git work tree: a tracked file is read, an untracked
# one is not.
#   cmake -DCHECK=<check_references.cmake> -DWORK=<scratch dir> -P check_references_detects.cmake
cmake_minimum_required(VERSION 3.25)

# The names are put together here so that this file cites nothing itself.
set(design "design")
set(methods "methods")
set(up "..")
set(section "§")

function(expect_verdict name should_fail)
  execute_process(COMMAND ${CMAKE_COMMAND} -DROOT=${WORK}/${name} -P ${CHECK}
                  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
  if(should_fail AND rc EQUAL 0)
    message(FATAL_ERROR "${name}: the check accepted a tree that cites an outside document")
  elseif(NOT should_fail AND NOT rc EQUAL 0)
    message(FATAL_ERROR "${name}: the check rejected a sound tree:\n${err}")
  endif()
  if(should_fail AND NOT err MATCHES "${ARGN}")
    message(FATAL_ERROR "${name}: the check did not name the offender ${ARGN}:\n${err}")
  endif()
endfunction()

# tree <name> [<file> <text>]: a sound tree, plus `text` written into `file`.
function(tree name)
  file(REMOVE_RECURSE ${WORK}/${name})
  file(WRITE ${WORK}/${name}/README.md "# x\nSee docs/methods/dem.md and docs/architecture.md.\n")
  file(WRITE ${WORK}/${name}/dem/src/wall.cpp "// The wall (Li 2020, ch. 7, eq 7.7).\n")
  if(ARGC GREATER 2)
    file(WRITE ${WORK}/${name}/${ARGV1} "${ARGV2}")
  endif()
endfunction()

tree(sound)
expect_verdict(sound FALSE)
tree(design_brief docs/guide.md "Keys follow ${design}.md section 5.\n")
expect_verdict(design_brief TRUE "docs/guide.md")
tree(design_upper src/a.hpp "// see ${design}.MD\n")
expect_verdict(design_upper TRUE "src/a.hpp")
tree(methods_brief cases/wall.toml "# ${methods}.md §3.5\n[scene]\n")
expect_verdict(methods_brief TRUE "cases/wall.toml")
tree(shared_folder tests/t.cpp "// ${up}/shared/spec\n")
expect_verdict(shared_folder TRUE "tests/t.cpp")
tree(section_form dem/src/b.cpp "constexpr double v = 0.005;  // m/s (${methods} ${section}3.4)\n")
expect_verdict(section_form TRUE "dem/src/b.cpp")
tree(design_section compare/src/x.hpp "// Progress (${design} ${section}4)\n")
expect_verdict(design_section TRUE "compare/src/x.hpp")
tree(message_form compare/src/jobs/j.cpp "\"the limit 1e-3 (${methods} 3.4): K\"\n")
expect_verdict(message_form TRUE "compare/src/jobs/j.cpp")
# Outputs, build trees and git's own files are not the repository's text.
tree(outside_sources out/demo/notes.txt "${design}.md\n")
file(WRITE ${WORK}/outside_sources/build-debug/CMakeCache.txt "x\n")
file(WRITE ${WORK}/outside_sources/build-debug/tests/fixture.md "${methods}.md\n")
file(WRITE ${WORK}/outside_sources/.git/description "${up}/shared\n")
expect_verdict(outside_sources FALSE)

find_program(GIT_EXECUTABLE git)
if(GIT_EXECUTABLE)
  tree(git_tracked docs/page.md "from ${methods}.md\n")
  execute_process(COMMAND ${GIT_EXECUTABLE} init -q WORKING_DIRECTORY ${WORK}/git_tracked
                  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
  if(rc EQUAL 0)
    execute_process(COMMAND ${GIT_EXECUTABLE} add -A WORKING_DIRECTORY ${WORK}/git_tracked
                    OUTPUT_QUIET ERROR_QUIET)
    expect_verdict(git_tracked TRUE "docs/page.md")
    tree(git_untracked)
    execute_process(COMMAND ${GIT_EXECUTABLE} init -q WORKING_DIRECTORY ${WORK}/git_untracked
                    OUTPUT_QUIET ERROR_QUIET)
    execute_process(COMMAND ${GIT_EXECUTABLE} add -A WORKING_DIRECTORY ${WORK}/git_untracked
                    OUTPUT_QUIET ERROR_QUIET)
    file(WRITE ${WORK}/git_untracked/scratch.txt "${design}.md\n")
    expect_verdict(git_untracked FALSE)
  endif()
endif()
message(STATUS "the reference check rejects every tree that cites an outside document")
