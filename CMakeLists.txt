cmake_minimum_required(VERSION 3.25)
project(rampart VERSION 0.1.0 LANGUAGES CXX)

# Release by default: the physics runs and benchmarks are meaningless in Debug.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

add_compile_options(-Wall -Wextra -Wpedantic)
option(RAMPART_WERROR "Treat warnings as errors" OFF)
if(RAMPART_WERROR)
  add_compile_options(-Werror)
endif()

# Sanitizers over everything the project compiles (libraries, tests, the
# command line): -DRAMPART_SANITIZE=address,undefined (`make test-sanitize`,
# build-asan/). The Debian libraries (Box2D, CGAL, GLPK, ...) are not
# instrumented; ASan still checks every access our code makes.
set(RAMPART_SANITIZE "" CACHE STRING
    "sanitizers to build with, e.g. address,undefined (empty: none)")
if(RAMPART_SANITIZE)
  add_compile_options(-fsanitize=${RAMPART_SANITIZE} -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=${RAMPART_SANITIZE})
endif()

# The fuzz targets (fuzz/) as libFuzzer binaries: clang only, every project
# source instrumented for coverage. Off: each target is a corpus replay.
option(RAMPART_FUZZ "Build the fuzz targets with libFuzzer (clang)" OFF)
if(RAMPART_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "RAMPART_FUZZ needs clang (libFuzzer)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(CGAL 5.5 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
# The tests need GoogleTest; the demo does not (`make test` installs it).
find_package(GTest)

add_subdirectory(base)
add_subdirectory(packing)
add_subdirectory(dem)
add_subdirectory(dlo)
add_subdirectory(theory)
add_subdirectory(compare)
add_subdirectory(bench)

if(GTest_FOUND)
  enable_testing()
  add_subdirectory(tests)
else()
  message(STATUS "rampart: no GoogleTest found; the tests are not built "
                 "(`make test` installs what they need)")
endif()
add_subdirectory(fuzz)
