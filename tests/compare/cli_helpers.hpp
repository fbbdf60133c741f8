// Running the rampart executable from a test: exit code and output.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <system_error>
#include <vector>

namespace rampart_test {

namespace fs = std::filesystem;

struct CliRun {
  int code = -1;
  std::string out;  // stdout and stderr together
};

// A shell command line, its output and exit code.
inline CliRun run_shell(const std::string& command) {
  const std::string cmd = command + " 2>&1";
  CliRun r;
  FILE* pipe = popen(cmd.c_str(), "r");
  std::array<char, 4096> buf;
  while (std::size_t n = fread(buf.data(), 1, buf.size(), pipe))
    r.out.append(buf.data(), n);
  const int status = pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// `prefix` goes before the binary (e.g. "mpirun -n 2 ").
inline CliRun run_command(const std::string& prefix, const std::string& args) {
  return run_shell(prefix + std::string(RAMPART_BINARY) + " " + args);
}

inline CliRun rampart(const std::string& args) { return run_command("", args); }

// The folders fresh_dir() handed out in this process; removed at exit when
// every test of the process passed (a failure leaves them to look at).
struct ScratchFolders {
  std::vector<fs::path> made;
  ~ScratchFolders() {
    if (!::testing::UnitTest::GetInstance()->Passed()) return;
    std::error_code ec;
    for (const fs::path& d : made) fs::remove_all(d, ec);
  }
};

inline ScratchFolders& scratch_folders() {
  static ScratchFolders folders;
  return folders;
}

inline fs::path fresh_dir(const std::string& name) {
  // Named by the process too: ctest runs tests in parallel processes, and
  // two of them sharing a folder would clear each other's files.
  const fs::path d = fs::temp_directory_path() /
                     ("rampart_cli_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  scratch_folders().made.push_back(d);
  return d;
}

inline nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

inline std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace rampart_test
