# Checks the module map of docs/architecture.md on a source tree:
#   cmake -DROOT=<tree> -P check_rooms.cmake
# Fails (a FATAL_ERROR, listing every offending include) when
#   - base/ includes any other part of the project;
#   - theory/ includes packing, dem, dlo or compare;
#   - packing/, dem/ or dlo/ include compare, or dem and dlo include each
#     other, or packing includes either;
#   - a compare/ source sits outside a room, or a room includes a room
#     that is not below it in the order
#       core < case, figures, biaxial < jobs < pipeline < study < tradeoff < cli
#     (case, figures and biaxial stand side by side and do not include
#     each other).
cmake_minimum_required(VERSION 3.25)
if(NOT ROOT)
  message(FATAL_ERROR "usage: cmake -DROOT=<source tree> -P check_rooms.cmake")
endif()

set(rank_core 0)
set(rank_case 1)
set(rank_figures 1)
set(rank_biaxial 1)
set(rank_jobs 2)
set(rank_pipeline 3)
set(rank_study 4)
set(rank_tradeoff 5)
set(rank_cli 6)
set(rooms core case figures biaxial jobs pipeline study tradeoff cli)

set(violations "")

# The project headers a file includes, as written between the quotes.
function(project_includes file out)
  file(STRINGS "${file}" lines REGEX "^[ \t]*#[ \t]*include[ \t]*\"")
  set(result "")
  foreach(line IN LISTS lines)
    string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*\"([^\"]+)\".*" "\\1" inc "${line}")
    list(APPEND result "${inc}")
  endforeach()
  set(${out} "${result}" PARENT_SCOPE)
endfunction()

# Engines and theory: which project prefixes each may not include.
function(check_module module forbidden_regex)
  file(GLOB_RECURSE files "${ROOT}/${module}/*.hpp" "${ROOT}/${module}/*.cpp"
       "${ROOT}/${module}/*.hpp.in")
  foreach(f IN LISTS files)
    project_includes("${f}" incs)
    foreach(inc IN LISTS incs)
      if(inc MATCHES "${forbidden_regex}")
        file(RELATIVE_PATH rel "${ROOT}" "${f}")
        set(violations "${violations}\n  ${rel} includes ${inc}")
      endif()
    endforeach()
  endforeach()
  set(violations "${violations}" PARENT_SCOPE)
endfunction()

check_module(base "^rampart/(packing|dem|dlo|theory|compare)/")
check_module(packing "^rampart/(dem|dlo|theory|compare)/")
check_module(dem "^rampart/(dlo|theory|compare)/")
check_module(dlo "^rampart/(dem|theory|compare)/")
check_module(theory "^rampart/(packing|dem|dlo|compare)/")

# compare/: every source in a room, every include downward.
file(GLOB_RECURSE compare_files "${ROOT}/compare/*.hpp" "${ROOT}/compare/*.cpp"
     "${ROOT}/compare/*.hpp.in")
foreach(f IN LISTS compare_files)
  file(RELATIVE_PATH rel "${ROOT}/compare" "${f}")
  if(rel MATCHES "^include/rampart/compare/([a-z_]+)/[^/]+$")
    set(room "${CMAKE_MATCH_1}")
  elseif(rel MATCHES "^src/([a-z_]+)/[^/]+$")
    set(room "${CMAKE_MATCH_1}")
  else()
    set(violations "${violations}\n  compare/${rel} is not in a room")
    continue()
  endif()
  if(NOT room IN_LIST rooms)
    set(violations "${violations}\n  compare/${rel}: '${room}' is not a room")
    continue()
  endif()
  project_includes("${f}" incs)
  foreach(inc IN LISTS incs)
    set(target "")
    if(inc MATCHES "^rampart/compare/([a-z_]+)/")
      set(target "${CMAKE_MATCH_1}")
    elseif(inc MATCHES "^rampart/compare/")
      set(violations "${violations}\n  compare/${rel} includes ${inc}, which is in no room")
      continue()
    elseif(inc MATCHES "^([a-z_]+)/[^/]+$")
      set(target "${CMAKE_MATCH_1}")  # a private header of a room
    endif()
    if(target STREQUAL "" OR target STREQUAL room)
      continue()
    endif()
    if(NOT target IN_LIST rooms)
      set(violations "${violations}\n  compare/${rel} includes ${inc}: '${target}' is not a room")
    elseif(NOT rank_${target} LESS rank_${room})
      set(violations "${violations}\n  compare/${rel} (room ${room}) includes ${inc} (room ${target}, not below it)")
    endif()
  endforeach()
endforeach()

if(violations)
  message(FATAL_ERROR "the module map is broken:${violations}")
endif()
message(STATUS "module map holds")
