# Closed-form and characteristics earth-pressure theory: Rankine, Coulomb,
# Powrie/Lancellotta, the Sokolovskii characteristics and the EC7 design
# coefficients. It needs nothing of the project beyond the ground floor
# (and nlohmann_json for the coefficient table's JSON form).
add_library(rampart_theory STATIC
  src/earth_pressure.cpp
  src/characteristics.cpp
  src/design_check.cpp
  src/coefficient_table.cpp
)
target_include_directories(rampart_theory PUBLIC include PRIVATE src)
target_link_libraries(rampart_theory
  PUBLIC rampart_base nlohmann_json::nlohmann_json)
