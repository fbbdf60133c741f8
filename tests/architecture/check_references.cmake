# Every reference in the repository can be followed by its reader: no file
# cites the planning documents that stayed outside the repository (the
# design brief, the methods brief, the folder shared beside the clone) or
# the short section forms they were cited by. Cite the source itself
# (Li 2020 by chapter and equation, papers by author and year) or a page
# of docs/ instead.
#   cmake -DROOT=<tree> -P check_references.cmake
# Fails (a FATAL_ERROR listing every offending file and line) when a file
# matches one of the patterns below. Which files: `git ls-files` when ROOT
# is the top of a git work tree (tracked files only); otherwise every file
# under ROOT except .git/, out/ and build trees (any folder holding a
# CMakeCache.txt). Binary figures are skipped. The patterns are regular
# expressions written so that this file does not match them itself.
cmake_minimum_required(VERSION 3.25)
if(NOT ROOT)
  message(FATAL_ERROR "usage: cmake -DROOT=<source tree> -P check_references.cmake")
endif()
get_filename_component(root "${ROOT}" REALPATH)

set(patterns
    "[Dd][Ee][Ss][Ii][Gg][Nn]\\.[Mm][Dd]"         # the design brief
    "[Mm][Ee][Tt][Hh][Oo][Dd][Ss]\\.[Mm][Dd]"     # the methods brief
    "\\.\\./+shared"                              # the folder beside the clone
    "[Mm]ethods §"                                # a section of either, by
    "[Dd]esign §"                                 #   name and section sign
    "\\([Mm]ethods [0-9]")                        #   or in parentheses
list(JOIN patterns "|" any_pattern)

# The files to read, relative to root.
set(files "")
set(tracked FALSE)
find_program(GIT_EXECUTABLE git)
if(GIT_EXECUTABLE)
  execute_process(COMMAND "${GIT_EXECUTABLE}" -C "${root}" rev-parse --show-toplevel
                  OUTPUT_VARIABLE top RESULT_VARIABLE rc
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(rc EQUAL 0)
    get_filename_component(top "${top}" REALPATH)
    if(top STREQUAL root)
      execute_process(COMMAND "${GIT_EXECUTABLE}" -c core.quotepath=off -C "${root}" ls-files
                      OUTPUT_VARIABLE listing RESULT_VARIABLE rc ERROR_QUIET)
      if(rc EQUAL 0)
        set(tracked TRUE)
        string(REPLACE "\n" ";" files "${listing}")
      endif()
    endif()
  endif()
endif()
if(NOT tracked)
  file(GLOB_RECURSE files LIST_DIRECTORIES false RELATIVE "${root}" "${root}/*")
  file(GLOB_RECURSE caches LIST_DIRECTORIES false RELATIVE "${root}" "${root}/*CMakeCache.txt")
  set(skipped "^(\\.git|out)/")
  foreach(cache IN LISTS caches)
    get_filename_component(tree "${cache}" DIRECTORY)
    if(tree STREQUAL "")
      message(FATAL_ERROR "${root} is a build tree, not a source tree")
    endif()
    string(REGEX REPLACE "([][.+*?^$()|\\\\])" "\\\\\\1" tree "${tree}")
    string(APPEND skipped "|^${tree}/")
  endforeach()
  list(FILTER files EXCLUDE REGEX "${skipped}")
endif()
list(FILTER files EXCLUDE REGEX "\\.(png|pdf|jpg|jpeg|gif|ico|gz|xz|zip)$")

set(offenders "")
set(count 0)
foreach(f IN LISTS files)
  if(f STREQUAL "" OR NOT EXISTS "${root}/${f}" OR IS_DIRECTORY "${root}/${f}")
    continue()
  endif()
  file(STRINGS "${root}/${f}" hits REGEX "${any_pattern}" ENCODING UTF-8)
  foreach(line IN LISTS hits)
    string(STRIP "${line}" line)
    string(APPEND offenders "\n  ${f}: ${line}")
    math(EXPR count "${count} + 1")
  endforeach()
endforeach()

if(count GREATER 0)
  message(FATAL_ERROR
          "${count} line(s) cite documents that are not in the repository; "
          "cite the source (Li 2020, chapter and equation; papers by author "
          "and year) or a page of docs/ instead:${offenders}")
endif()
list(LENGTH files n)
message(STATUS "no file of ${n} cites a document outside the repository")
