# Limit analysis: the LP core with its backends, and the DLO formulations.
# Backend libraries (CHOLMOD, GLPK, Ipopt) stay private to this module.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_path(GLPK_INCLUDE_DIR glpk.h REQUIRED)
find_library(GLPK_LIBRARY glpk REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)

add_library(rampart_dlo STATIC
  src/lp_model.cpp
  src/library_versions.cpp
  src/lp_solvers.cpp
  src/glpk_backend.cpp
  src/ipopt_backend.cpp
  src/interior_point.cpp
  src/normal_equations.cpp
  src/problem.cpp
  src/scenes.cpp
  src/layout.cpp
  src/dlo_solver.cpp
  src/mechanism.cpp
  src/blocks.cpp
  src/block_wall.cpp
  src/block_mechanism.cpp
  src/results_json.cpp
)
target_include_directories(rampart_dlo PUBLIC include PRIVATE src ${CHOLMOD_INCLUDE_DIR} ${GLPK_INCLUDE_DIR})
target_link_libraries(rampart_dlo
  PUBLIC rampart_packing nlohmann_json::nlohmann_json
  PRIVATE ${CHOLMOD_LIBRARY} ${GLPK_LIBRARY} PkgConfig::IPOPT ${CMAKE_DL_LIBS})
