// Ownership of a run folder by one live process: DIR/.lock held with
// flock() for as long as the owner runs. The kernel releases the lock when
// the owner's last descriptor closes, so a process that dies by any means
// (SIGKILL included) gives its folder up and a live one never does
// (docs/user-guide.md, "The output folder").
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace rampart::compare {

class FolderLock {
 public:
  // Takes DIR/.lock without waiting (creating it, and DIR, if needed) and
  // records this process's id in it. nullopt when another open description
  // holds it; then *owner (if given) is the id the holder recorded ("" if
  // none). Throws OutputError when the file cannot be created.
  static std::optional<FolderLock> try_take(const std::filesystem::path& dir,
                                            std::string* owner = nullptr);

  FolderLock(FolderLock&& other) noexcept;
  FolderLock& operator=(FolderLock&& other) noexcept;
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;
  ~FolderLock();  // releases the lock (the file stays)

  // The lock file's name inside the folder it guards.
  static constexpr const char* kFileName = ".lock";

 private:
  explicit FolderLock(int fd) : fd_(fd) {}
  int fd_ = -1;
};

}  // namespace rampart::compare
