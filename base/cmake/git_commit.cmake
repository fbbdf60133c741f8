# Run at build time (cmake -P): writes OUT, a header holding the source
# tree's commit (`git describe --always --dirty`, "unknown" outside a git
# checkout), and rewrites it only when the commit changed, so that only
# what includes it is rebuilt.
execute_process(
  COMMAND git -c safe.directory=* -C "${SRC}" describe --always --dirty --abbrev=12
  OUTPUT_VARIABLE commit
  OUTPUT_STRIP_TRAILING_WHITESPACE
  ERROR_QUIET
  RESULT_VARIABLE rc)
# Without git (a bare machine has none): the commit the checkout's HEAD
# names, read from .git itself (a loose ref or packed-refs).
if((NOT rc EQUAL 0 OR commit STREQUAL "") AND EXISTS "${SRC}/.git/HEAD")
  file(STRINGS "${SRC}/.git/HEAD" head LIMIT_COUNT 1)
  if(head MATCHES "^ref: (.+)$")
    set(ref "${CMAKE_MATCH_1}")
    if(EXISTS "${SRC}/.git/${ref}")
      file(STRINGS "${SRC}/.git/${ref}" head LIMIT_COUNT 1)
    elseif(EXISTS "${SRC}/.git/packed-refs")
      file(STRINGS "${SRC}/.git/packed-refs" packed REGEX " ${ref}$")
      string(REGEX REPLACE " .*" "" head "${packed}")
    endif()
  endif()
  if(head MATCHES "^[0-9a-f]+$")
    string(SUBSTRING "${head}" 0 12 commit)
    set(rc 0)
  endif()
endif()
if(NOT rc EQUAL 0 OR commit STREQUAL "")
  set(commit "unknown")
endif()
set(text "// Generated at build time by base/cmake/git_commit.cmake.
#pragma once

namespace rampart {
inline constexpr const char* kGitCommit = \"${commit}\";
}  // namespace rampart
")
set(old "")
if(EXISTS "${OUT}")
  file(READ "${OUT}" old)
endif()
if(NOT old STREQUAL text)
  file(WRITE "${OUT}" "${text}")
endif()
