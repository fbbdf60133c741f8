// Whether a path can be a command's output folder, found before anything
// runs, so an unusable --out stops a command at once instead of after the
// whole computation (docs/user-guide.md, "Checking a run first").
//
// The folder, or the nearest of its ancestors that exists, must be a
// directory in which a folder can be created: a uniquely named probe folder
// is created there and removed again at once. Permission bits alone do not
// tell (/proc grants them to root and refuses every mkdir; a read-only
// mount keeps its bits), so the probe asks the file system itself.
#pragma once

#include <filesystem>
#include <string_view>

namespace rampart::compare {

struct OutDirCheck {
  std::filesystem::path dir;       // as given
  std::filesystem::path existing;  // dir, or its nearest existing ancestor
  bool exists = false;             // dir itself exists (a folder)
};

// Checks that `dir` can be written; throws InputError (exit 2, key
// `option` without its dashes) naming the option, the path and the reason.
// Leaves nothing behind: the probe folder is removed before it returns.
OutDirCheck check_out_dir(const std::filesystem::path& dir,
                          std::string_view option = "--out");

}  // namespace rampart::compare
