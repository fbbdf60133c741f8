# The ground floor every module stands on: the degrees/radians helper, the
# validation vocabulary and the version. Header-only; it includes nothing of
# the project.
configure_file(version.hpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/generated/rampart/base/version.hpp @ONLY)
add_library(rampart_base INTERFACE)
target_include_directories(rampart_base INTERFACE
  ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_BINARY_DIR}/generated)

# The commit, refreshed at every build (base/cmake/git_commit.cmake); made
# once here so the header exists before the first build.
set(RAMPART_GIT_COMMIT_HEADER
    ${CMAKE_CURRENT_BINARY_DIR}/generated/rampart/base/git_commit.hpp)
execute_process(COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR}
                -DOUT=${RAMPART_GIT_COMMIT_HEADER}
                -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/git_commit.cmake)
add_custom_target(rampart_git_commit
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR}
          -DOUT=${RAMPART_GIT_COMMIT_HEADER}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/git_commit.cmake
  BYPRODUCTS ${RAMPART_GIT_COMMIT_HEADER}
  VERBATIM)
