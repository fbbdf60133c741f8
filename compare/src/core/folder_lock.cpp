#include "rampart/compare/core/folder_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <string>
#include <system_error>
#include <utility>

#include "rampart/compare/core/output.hpp"

namespace rampart::compare {
namespace {

namespace fs = std::filesystem;

// The process id the holder wrote, trimmed; a best-effort read.
std::string recorded_owner(int fd) {
  char buf[32] = {};
  const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
  std::string s(buf, n > 0 ? static_cast<std::size_t>(n) : 0);
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

}  // namespace

std::optional<FolderLock> FolderLock::try_take(const fs::path& dir,
                                               std::string* owner) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  const fs::path file = dir / kFileName;
  // O_CLOEXEC only acts on exec: forked workers of the owner inherit the
  // descriptor, so the folder stays owned while they still write in it.
  const int fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
  if (fd < 0) {
    throw OutputError("cannot open '" + file.string() +
                      "': " + std::generic_category().message(errno));
  }
  int rc;
  while ((rc = ::flock(fd, LOCK_EX | LOCK_NB)) != 0 && errno == EINTR) {
  }
  if (rc != 0) {
    const int err = errno;
    if (owner) *owner = recorded_owner(fd);
    ::close(fd);
    if (err == EWOULDBLOCK) return std::nullopt;
    throw OutputError("cannot lock '" + file.string() +
                      "': " + std::generic_category().message(err));
  }
  // Only the holder writes the file, so the id read back is the holder's.
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd, 0) == 0) (void)!::pwrite(fd, pid.data(), pid.size(), 0);
  return FolderLock(fd);
}

FolderLock::FolderLock(FolderLock&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)) {}

FolderLock& FolderLock::operator=(FolderLock&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = std::exchange(other.fd_, -1);
  }
  return *this;
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace rampart::compare
