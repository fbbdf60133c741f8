# The DEM engine layer over Debian's Box2D 2.4.1. Box2D is linked
# privately: no public header includes it (the World is a pimpl).
find_path(BOX2D_INCLUDE_DIR box2d/box2d.h REQUIRED)
find_library(BOX2D_LIBRARY box2d REQUIRED)

add_library(rampart_dem STATIC
  src/run_status.cpp
  src/library_version.cpp
  src/options.cpp
  src/polygon_pieces.cpp
  src/contact_recorder.cpp
  src/contact_collection.cpp
  src/blow_up_guard.cpp
  src/world.cpp
  src/world_compact.cpp
  src/deposition.cpp
  src/ramps.cpp
  src/scene_options.cpp
  src/scene_skeleton.cpp
  src/wall_measurements.cpp
  src/wall_scene.cpp
  src/wall_scene_stages.cpp
  src/tensors.cpp
  src/frame_builder.cpp
  src/biaxial_measurements.cpp
  src/biaxial_scene.cpp
  src/biaxial_scene_stages.cpp
  src/results_json.cpp
)
# The installed package's version, for --version: Box2D 2.4.1's own
# b2_version still says 2.4.0.
find_package(box2d CONFIG QUIET)
if(box2d_VERSION)
  set_source_files_properties(src/library_version.cpp PROPERTIES
    COMPILE_DEFINITIONS "RAMPART_BOX2D_PACKAGE_VERSION=\"${box2d_VERSION}\"")
endif()
target_include_directories(rampart_dem PUBLIC include PRIVATE src)
target_include_directories(rampart_dem SYSTEM PRIVATE ${BOX2D_INCLUDE_DIR})
# nlohmann_json is public: the results' to_json are declared beside them.
target_link_libraries(rampart_dem
  PUBLIC rampart_packing nlohmann_json::nlohmann_json
  PRIVATE ${BOX2D_LIBRARY})
