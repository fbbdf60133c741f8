#include "rampart/compare/core/output.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <system_error>
#include <utility>
#include <vector>

#include "rampart/base/version.hpp"

namespace rampart::compare {
namespace {

namespace fs = std::filesystem;

std::string errno_text(int err) { return std::generic_category().message(err); }

// Closes the descriptor and removes the temporary file unless released, so
// every early exit of write_file_atomic cleans up after itself.
class TempFile {
 public:
  TempFile(fs::path path, int fd) : path_(std::move(path)), fd_(fd) {}
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  ~TempFile() {
    if (fd_ >= 0) ::close(fd_);
    if (!released_) ::unlink(path_.c_str());
  }
  int fd() const { return fd_; }
  const fs::path& path() const { return path_; }
  // Returns close()'s errno, or 0.
  int close() {
    const int rc = ::close(std::exchange(fd_, -1));
    return rc == 0 ? 0 : errno;
  }
  void release() { released_ = true; }

 private:
  fs::path path_;
  int fd_;
  bool released_ = false;
};

// Unique per process and call, so concurrent writers of the same target
// (threads or processes) never share a temporary file. O_EXCL guards the
// rest; the leading dot keeps it out of casual listings.
TempFile create_temp_beside(const fs::path& target) {
  static std::atomic<unsigned> counter{0};
  const fs::path dir = target.has_parent_path() ? target.parent_path() : ".";
  for (int attempt = 0;; ++attempt) {
    // Appending, not "." + name: GCC 12 warns falsely on that (PR 105651).
    std::string name = ".";
    name += target.filename().string();
    name +=
        ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
    const fs::path tmp = dir / name;
    // 0666 so the umask decides the final permissions, as for any file.
    const int fd =
        ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) return TempFile(tmp, fd);
    if (errno != EEXIST || attempt > 100) {
      throw OutputError("cannot write '" + target.string() +
                        "': creating a temporary file in '" + dir.string() +
                        "' failed: " + errno_text(errno));
    }
  }
}

void write_all(const TempFile& tmp, std::string_view content,
               const fs::path& target) {
  const char* data = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(tmp.fd(), data, left);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      throw OutputError("cannot write '" + target.string() +
                        "': writing failed: " + errno_text(errno));
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
}

// The test hook of write_file_atomic (output.hpp): never returns when the
// environment names this file. Sleeping, not raising, so the test decides
// how the run ends (SIGKILL, as the kernel or a scheduler would).
void pause_if_asked(const fs::path& target) {
  const char* name = std::getenv("RAMPART_TEST_PAUSE_BEFORE_RENAME");
  if (name == nullptr || target.filename() != name) return;
  for (;;) ::pause();
}

// The writer's process id in a temporary file's name `.NAME.tmp-PID-N`, or
// 0 when the name is not one of write_file_atomic's.
pid_t temporary_owner(const std::string& name) {
  const std::size_t at = name.rfind(".tmp-");
  if (name.empty() || name[0] != '.' || at == std::string::npos || at == 0)
    return 0;
  const char* p = name.c_str() + at + 5;
  const char* end = name.c_str() + name.size();
  long long pid = 0, counter = 0;
  const auto [dash, e1] = std::from_chars(p, end, pid);
  if (e1 != std::errc() || dash == end || *dash != '-' || pid <= 0) return 0;
  const auto [last, e2] = std::from_chars(dash + 1, end, counter);
  if (e2 != std::errc() || last != end) return 0;
  return static_cast<pid_t>(pid);
}

// A process that may still write (kill(pid, 0) succeeds or is refused by
// permission) and is not a zombie (dead, waiting for its parent to reap
// it: a killed run's process whose parent died with it can stay one where
// nothing reaps orphans); a reused pid only keeps a dead writer's file a
// while longer.
bool process_alive(pid_t pid) {
  if (::kill(pid, 0) != 0 && errno != EPERM) return false;
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  const std::string text{std::istreambuf_iterator<char>(stat), {}};
  const std::size_t close = text.rfind(')');
  return close == std::string::npos || close + 2 >= text.size() ||
         text[close + 2] != 'Z';
}

// Best effort: makes the rename itself durable. Failure only weakens the
// guarantee after a power loss, never correctness, so it is not reported.
void sync_directory(const fs::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

std::string_view exit_code_name(ExitCode code) {
  switch (code) {
    case ExitCode::kOk:
      return "ok";
    case ExitCode::kFailure:
      return "failure";
    case ExitCode::kInvalidInput:
      return "invalid_input";
    case ExitCode::kSolveFailed:
      return "solve_failed";
    case ExitCode::kWarnings:
      return "warnings";
    case ExitCode::kFolderOwned:
      return "folder_owned";
  }
  return "failure";
}

Error::Error(ExitCode code, const std::string& message)
    : std::runtime_error(message), code_(code) {}

InputError::InputError(const std::string& message, std::string key)
    : Error(ExitCode::kInvalidInput, message), key_(std::move(key)) {}

InputError::InputError(const Invalid& why, std::string key,
                       std::string_view where)
    : InputError(std::string(where) + why.message(), std::move(key)) {}

SolveError::SolveError(const std::string& message)
    : Error(ExitCode::kSolveFailed, message) {}

WarningsError::WarningsError(const std::string& message)
    : Error(ExitCode::kWarnings, message) {}

OutputError::OutputError(const std::string& message)
    : Error(ExitCode::kFailure, message) {}

ExitCode exit_code_of(const std::exception& e) {
  if (const auto* error = dynamic_cast<const Error*>(&e)) {
    return error->exit_code();
  }
  return ExitCode::kFailure;
}

std::string fnv1a_hex(std::string_view text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char ch : text) {
    h ^= ch;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string format_number(double value) {
  std::array<char, 64> buf;
  const auto [end, ec] =
      std::to_chars(buf.data(), buf.data() + buf.size(), value);
  // 64 bytes always hold the shortest form of a double.
  if (ec != std::errc()) return "nan";
  return std::string(buf.data(), end);
}

void write_file_atomic(const fs::path& path, std::string_view content) {
  if (path.filename().empty()) {
    throw OutputError("cannot write '" + path.string() + "': not a file name");
  }
  TempFile tmp = create_temp_beside(path);
  write_all(tmp, content, path);
  // Without fsync a crash after the rename can expose an empty file, which
  // is exactly the truncation the rename is meant to rule out.
  if (::fsync(tmp.fd()) != 0) {
    throw OutputError("cannot write '" + path.string() +
                      "': flushing to disk failed: " + errno_text(errno));
  }
  pause_if_asked(path);
  if (const int err = tmp.close(); err != 0) {
    throw OutputError("cannot write '" + path.string() +
                      "': closing failed: " + errno_text(err));
  }
  if (::rename(tmp.path().c_str(), path.c_str()) != 0) {
    throw OutputError("cannot write '" + path.string() +
                      "': renaming the temporary file into place failed: " +
                      errno_text(errno));
  }
  tmp.release();
  sync_directory(tmp.path().parent_path());
}

void write_json_atomic(const fs::path& path, const nlohmann::json& value) {
  // Replacing invalid UTF-8 (say, from a file name in a message) beats
  // throwing away a finished run's results over it.
  write_file_atomic(path, value.dump(2, ' ', false,
                                     nlohmann::json::error_handler_t::replace) +
                              "\n");
}

int remove_stale_temporaries(const fs::path& dir) {
  std::error_code ec;
  int removed = 0;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end;
       it.increment(ec)) {
    const pid_t owner = temporary_owner(it->path().filename().string());
    if (owner == 0 || process_alive(owner)) continue;
    std::error_code rm;
    if (fs::remove(it->path(), rm)) ++removed;
  }
  return removed;
}

void prepare_output_dir(const fs::path& dir, EarlierSummary earlier) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) {
    throw OutputError("output folder '" + dir.string() +
                      "' exists and is not a directory");
  }
  fs::create_directories(dir, ec);
  if (ec) {
    throw OutputError("cannot create output folder '" + dir.string() +
                      "': " + ec.message());
  }
  // The marker first: from here on the folder reads as unfinished.
  std::vector<const char*> stale = {"error.json"};
  if (earlier == EarlierSummary::kRemove)
    stale.insert(stale.begin(), "summary.json");
  for (const char* name : stale) {
    fs::remove(dir / name, ec);
    if (ec) {
      throw OutputError("cannot remove stale '" + (dir / name).string() +
                        "': " + ec.message());
    }
  }
  (void)remove_stale_temporaries(dir);
}

fs::path write_error_file(const fs::path& dir, ExitCode exit_code,
                          std::string_view message, std::string_view key) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) {
    throw OutputError("cannot create output folder '" + dir.string() +
                      "': " + ec.message());
  }
  // An earlier run's marker must not outlive this failure; if it cannot
  // be removed the folder would lie, so that is the error reported.
  fs::remove(dir / "summary.json", ec);
  if (ec) {
    throw OutputError("cannot remove stale '" +
                      (dir / "summary.json").string() + "': " + ec.message());
  }
  nlohmann::json error = {
      {"exit_code", static_cast<int>(exit_code)},
      {"kind", exit_code_name(exit_code)},
      {"message", message},
  };
  if (!key.empty()) error["key"] = key;
  error["rampart_version"] = kVersion;
  const fs::path path = dir / "error.json";
  write_json_atomic(path, error);
  return path;
}

fs::path write_error_file(const fs::path& dir, const std::exception& error) {
  const auto* input = dynamic_cast<const InputError*>(&error);
  return write_error_file(dir, exit_code_of(error), error.what(),
                          input != nullptr ? input->key() : std::string{});
}

std::optional<nlohmann::json> read_json_file(
    const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

}  // namespace rampart::compare
