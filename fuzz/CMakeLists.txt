# Fuzz targets (docs/validation.md, "Fuzzing"): each feeds its bytes to one
# reader and the checks a run makes before computing, never a simulation.
#   case_loader     a case file: load, schema, the scene's module options
#   study_loader    a study file: read, expand, every case checked
#   packing_reader  a packing.json: read and checked
#   cli_parser      a command line: the real parser, case and study loaded
# With RAMPART_FUZZ (clang) each is a libFuzzer binary (fuzz/run_campaign.sh);
# otherwise each is a plain program replaying its corpus, fuzz/corpus/<name>/,
# as a ctest (label fuzz).
set(RAMPART_FUZZ_TARGETS case_loader study_loader packing_reader cli_parser)

add_library(rampart_fuzz_support STATIC fuzz_support.cpp)
target_link_libraries(rampart_fuzz_support PUBLIC rampart_compare)
target_compile_definitions(rampart_fuzz_support PRIVATE
  RAMPART_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

foreach(name IN LISTS RAMPART_FUZZ_TARGETS)
  if(RAMPART_FUZZ)
    add_executable(fuzz_${name} ${name}_fuzz.cpp)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(fuzz_${name} ${name}_fuzz.cpp replay_main.cpp)
    add_test(NAME fuzz.${name}_corpus
             COMMAND fuzz_${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
    set_tests_properties(fuzz.${name}_corpus PROPERTIES LABELS fuzz TIMEOUT 300)
  endif()
  target_link_libraries(fuzz_${name} PRIVATE rampart_fuzz_support)
endforeach()
target_link_libraries(fuzz_cli_parser PRIVATE rampart_cli)
