#include "rampart/compare/core/out_dir_check.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <string>
#include <system_error>

#include "rampart/compare/core/output.hpp"

namespace rampart::compare {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void refuse_dir(std::string_view option, const fs::path& dir,
                             const std::string& rule) {
  std::string key(option);
  while (!key.empty() && key.front() == '-') key.erase(key.begin());
  throw InputError(Invalid{std::string(option), dir.string(), rule}, key);
}

// The nearest path of `dir`'s ancestry (itself included) that exists;
// throws when one of them exists but is not a folder.
fs::path nearest_existing(std::string_view option, const fs::path& dir) {
  fs::path p = fs::absolute(dir).lexically_normal();
  if (!p.has_filename() && p.has_parent_path() && p != p.root_path())
    p = p.parent_path();  // "a/b/" names "a/b"
  for (;;) {
    std::error_code ec;
    const fs::file_status st = fs::status(p, ec);
    if (fs::exists(st)) {
      if (!fs::is_directory(st))
        refuse_dir(option, dir,
                   p.string() + " is not a folder, so no folder can be " +
                       "made in it");
      return p;
    }
    if (!p.has_parent_path() || p.parent_path() == p)
      refuse_dir(option, dir, "no part of the path exists");
    p = p.parent_path();
  }
}

// Creates and removes an empty folder in `where`; the reason when it
// cannot be created.
std::string probe(const fs::path& where) {
  static std::atomic<unsigned> counter{0};
  const fs::path name =
      where / (".rampart-probe-" + std::to_string(::getpid()) + "-" +
               std::to_string(counter++));
  if (::mkdir(name.c_str(), 0700) != 0) return std::strerror(errno);
  ::rmdir(name.c_str());
  return {};
}

}  // namespace

OutDirCheck check_out_dir(const fs::path& dir, std::string_view option) {
  if (dir.empty()) refuse_dir(option, dir, "must name a folder");
  OutDirCheck out;
  out.dir = dir;
  out.existing = nearest_existing(option, dir);
  std::error_code ec;
  out.exists = fs::equivalent(out.existing, fs::absolute(dir), ec);
  const std::string why = probe(out.existing);
  if (!why.empty())
    refuse_dir(option, dir,
               "no folder can be " +
                   std::string(out.exists ? "written in " : "created in ") +
                   out.existing.string() + " (" + why + ")");
  return out;
}

}  // namespace rampart::compare
