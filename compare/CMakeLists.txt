# Debian's OpenMPI, for `rampart sweep --mpi`.
find_package(MPI REQUIRED COMPONENTS CXX)

add_library(rampart_compare STATIC
  src/case_file.cpp
  src/case_schema.cpp
  src/presets.cpp
  src/output.cpp
  src/pack_job.cpp
  src/dlo_job.cpp
  src/dem_wall_job.cpp
  src/voronoi_backfill.cpp
  src/scene_groups.cpp
  src/dem_biaxial_job.cpp
  src/small_strain_fit.cpp
  src/biaxial_study.cpp
  src/dlo_blocks_job.cpp
  src/earth_pressure.cpp
  src/characteristics.cpp
  src/statistics.cpp
  src/design_check.cpp
  src/strength_source.cpp
  src/cairo_render.cpp
  src/plot.cpp
  src/worker_pool.cpp
  src/report.cpp
  src/compare_job.cpp
  src/run_scene.cpp
  src/study.cpp
  src/sweep.cpp
  src/tradeoff.cpp
  src/tradeoff_knobs.cpp
  src/tradeoff_tables.cpp
  src/sweep_mpi.cpp
  src/study_report.cpp
  src/friction_series.cpp
  src/particle_map.cpp
  src/map_frame.cpp
  src/field_maps.cpp
)
target_include_directories(rampart_compare
  PUBLIC include ${CMAKE_BINARY_DIR}/generated
  PRIVATE src)
target_link_libraries(rampart_compare
  PUBLIC rampart_packing rampart_dem rampart_dlo nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::TOMLPP PkgConfig::CAIRO MPI::MPI_CXX)

add_executable(rampart cli/main.cpp)
target_link_libraries(rampart PRIVATE rampart_compare CLI11::CLI11)
set_target_properties(rampart PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
