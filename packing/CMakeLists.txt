add_library(rampart_packing STATIC
  src/geometry.cpp
  src/library_version.cpp
  src/packing.cpp
  src/seeds.cpp
  src/voronoi.cpp
  src/chamfer.cpp
  src/skin.cpp
  src/shapes.cpp
  src/descriptors.cpp
  src/imc.cpp
  src/dynamic_delaunay.cpp
  src/delaunay.cpp
  src/packing_io.cpp
  src/packing_check.cpp
  src/results_json.cpp
)
target_include_directories(rampart_packing
  PUBLIC include
  PRIVATE src)
# CGAL stays private: no public header includes it.
target_link_libraries(rampart_packing
  PUBLIC rampart_base nlohmann_json::nlohmann_json
  PRIVATE CGAL::CGAL)
