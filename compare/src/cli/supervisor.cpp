#include "cli/supervisor.hpp"

#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rampart/base/version.hpp"
#include "rampart/compare/core/output.hpp"

namespace rampart::cli {
namespace {

namespace fs = std::filesystem;

volatile sig_atomic_t g_signal = 0;

void record_signal(int sig) { g_signal = sig; }

constexpr int kForwarded[] = {SIGINT, SIGTERM, SIGHUP};

// The folders under `out` (itself excluded) that hold a summary.json, as
// paths relative to it, in sorted order; at most `limit` of them listed,
// all counted.
nlohmann::json finished_runs(const fs::path& out, std::size_t limit,
                             std::size_t* count) {
  std::vector<std::string> found;
  std::error_code ec;
  fs::recursive_directory_iterator it(out, ec), end;
  for (; !ec && it != end; it.increment(ec)) {
    if (it.depth() > 3) it.disable_recursion_pending();
    if (it->path().filename() == "summary.json" &&
        it->path().parent_path() != out)
      found.push_back(
          it->path().parent_path().lexically_relative(out).string());
  }
  std::sort(found.begin(), found.end());
  *count = found.size();
  if (found.size() > limit) found.resize(limit);
  return found;
}

void write_interrupted(const fs::path& out, int sig, bool asked) {
  std::size_t count = 0;
  const nlohmann::json finished = finished_runs(out, 1000, &count);
  const std::string name = sigabbrev_np(sig) ? sigabbrev_np(sig) : "?";
  nlohmann::json record = {
      {"exit_code", 128 + sig},
      {"kind", asked ? "interrupted" : "killed"},
      {"status", asked ? "interrupted" : "killed"},
      {"signal", "SIG" + name},
      {"message",
       std::string(asked ? "interrupted by SIG" : "killed by SIG") + name +
           " before the run finished; " + std::to_string(count) + " sub-run" +
           (count == 1 ? "" : "s") +
           " had finished (\"finished\"), and the same command takes them "
           "as they are"},
      {"finished", finished},
      {"finished_count", count},
      {"rampart_version", kVersion}};
  try {
    fs::create_directories(out);
    compare::write_json_atomic(out / "error.json", record);
  } catch (const std::exception&) {
    // The message below still says what happened.
  }
  std::cerr << "rampart: " << record["message"].get<std::string>() << "; "
            << (out / "error.json").string() << "\n";
}

}  // namespace

int run_supervised(const fs::path& out, const std::function<int()>& body) {
  std::cout.flush();
  std::fflush(nullptr);
  // The handlers go in before the fork, so no signal falls between; the
  // child takes the default actions back.
  struct sigaction act {
  }, previous[3];
  act.sa_handler = record_signal;  // no SA_RESTART: waitpid returns EINTR
  sigemptyset(&act.sa_mask);
  for (int i = 0; i < 3; ++i) sigaction(kForwarded[i], &act, &previous[i]);
  const pid_t parent = getpid();
  const pid_t child = fork();
  if (child < 0) {  // no process to spare: run unguarded
    for (int i = 0; i < 3; ++i) sigaction(kForwarded[i], &previous[i], nullptr);
    return body();
  }
  if (child == 0) {
    for (int i = 0; i < 3; ++i) sigaction(kForwarded[i], &previous[i], nullptr);
    if (prctl(PR_SET_PDEATHSIG, SIGKILL) != 0 || getppid() != parent)
      _exit(static_cast<int>(compare::ExitCode::kFailure));
    const int code = body();
    std::cout.flush();
    std::fflush(nullptr);
    _exit(code);
  }
  int status = 0;
  bool passed_on = false;
  while (waitpid(child, &status, 0) < 0) {
    if (errno != EINTR) return static_cast<int>(compare::ExitCode::kFailure);
    if (g_signal != 0 && !passed_on) {
      kill(child, g_signal);
      passed_on = true;
    }
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  const int sig = g_signal != 0 ? static_cast<int>(g_signal) : WTERMSIG(status);
  write_interrupted(out, sig, g_signal != 0);
  return 128 + sig;
}

}  // namespace rampart::cli
