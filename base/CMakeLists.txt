# The ground floor every module stands on: the degrees/radians helper, the
# validation vocabulary and the version. Header-only; it includes nothing of
# the project.
configure_file(version.hpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/generated/rampart/base/version.hpp @ONLY)
add_library(rampart_base INTERFACE)
target_include_directories(rampart_base INTERFACE
  ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_BINARY_DIR}/generated)
