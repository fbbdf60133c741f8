# The layer that ties the engines together, in rooms (sub-folders of
# include/rampart/compare and src): core <- case, figures, biaxial <- jobs
# <- pipeline <- study <- tradeoff <- cli. A room includes only rooms below
# it; tests/architecture/check_rooms.cmake enforces the order (see
# docs/architecture.md).

# Debian's OpenMPI, for `rampart sweep --mpi`.
find_package(MPI REQUIRED COMPONENTS CXX)

# The built-in default case is cases/compare.toml, embedded at configure
# time (re-run when the file changes).
file(READ ${CMAKE_SOURCE_DIR}/cases/compare.toml RAMPART_DEFAULT_CASE)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${CMAKE_SOURCE_DIR}/cases/compare.toml)
configure_file(src/case/default_case.hpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/generated/rampart/compare/case/default_case.hpp @ONLY)

add_library(rampart_compare STATIC
  src/biaxial/biaxial_study.cpp
  src/biaxial/small_strain_fit.cpp
  src/case/case_file.cpp
  src/case/toml_depth.cpp
  src/case/case_schema.cpp
  src/case/presets.cpp
  src/case/quantity.cpp
  src/case/inertial_rates.cpp
  src/core/csv.cpp
  src/core/folder_lock.cpp
  src/core/out_dir_check.cpp
  src/core/output.cpp
  src/core/scene_plan.cpp
  src/core/run_time_model.cpp
  src/core/statistics.cpp
  src/core/warnings.cpp
  src/core/worker_pool.cpp
  src/figures/biaxial_curves.cpp
  src/figures/cairo_render.cpp
  src/figures/field_maps.cpp
  src/figures/inline_svg.cpp
  src/figures/map_frame.cpp
  src/figures/particle_map.cpp
  src/figures/plot.cpp
  src/figures/report.cpp
  src/jobs/case_keys.cpp
  src/jobs/dem_biaxial_job.cpp
  src/jobs/dem_wall_job.cpp
  src/jobs/dlo_blocks_job.cpp
  src/jobs/dlo_job.cpp
  src/jobs/pack_job.cpp
  src/jobs/scene_groups.cpp
  src/jobs/strength_source.cpp
  src/jobs/voronoi_backfill.cpp
  src/pipeline/compare_design.cpp
  src/pipeline/compare_figures.cpp
  src/pipeline/compare_warnings.cpp
  src/pipeline/compare_job.cpp
  src/pipeline/compare_plan.cpp
  src/pipeline/dem_seeds.cpp
  src/pipeline/friction_series.cpp
  src/pipeline/run_scene.cpp
  src/pipeline/scene_plan.cpp
  src/study/study.cpp
  src/study/study_report.cpp
  src/study/sweep.cpp
  src/study/sweep_mpi.cpp
  src/tradeoff/tradeoff.cpp
  src/tradeoff/tradeoff_knobs.cpp
  src/tradeoff/tradeoff_plan.cpp
  src/tradeoff/tradeoff_tables.cpp
)
target_include_directories(rampart_compare
  PUBLIC include ${CMAKE_CURRENT_BINARY_DIR}/generated
  PRIVATE src)
target_link_libraries(rampart_compare
  PUBLIC rampart_base rampart_packing rampart_dem rampart_dlo rampart_theory
         nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::TOMLPP PkgConfig::CAIRO MPI::MPI_CXX)

# The command line as a library, so the CLI fuzz target (fuzz/) builds the
# very parser `rampart` runs; the executable is main.cpp over it.
add_library(rampart_cli STATIC
  src/cli/app.cpp
  src/cli/command.cpp
  src/cli/case_options.cpp
  src/cli/run_command.cpp
  src/cli/pack_command.cpp
  src/cli/compare_command.cpp
  src/cli/supervisor.cpp
  src/cli/sweep_command.cpp
  src/cli/tradeoff_command.cpp
  src/cli/dem_wall_command.cpp
  src/cli/dem_biaxial_command.cpp
  src/cli/dem_biaxial_study_command.cpp
  src/cli/theory_command.cpp
  src/cli/case_keys_command.cpp
  src/cli/dlo_wall_command.cpp
  src/cli/dlo_blocks_command.cpp
  src/cli/dlo_footing_command.cpp
  src/cli/suggest.cpp
  src/cli/version_text.cpp
)
add_dependencies(rampart_cli rampart_git_commit)
target_link_libraries(rampart_cli PUBLIC rampart_compare CLI11::CLI11)
target_include_directories(rampart_cli PUBLIC src)

add_executable(rampart src/cli/main.cpp)
target_link_libraries(rampart PRIVATE rampart_cli)
set_target_properties(rampart PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
