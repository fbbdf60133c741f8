#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "rampart/base/version.hpp"
#include "rampart/compare/core/csv.hpp"
#include "rampart/compare/core/folder_lock.hpp"
#include "rampart/compare/core/output.hpp"

namespace rampart::compare {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> listing(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) {
    names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

class OutputTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("rampart_output_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST(ExitCodes, FollowTheCommandLineContract) {
  EXPECT_EQ(static_cast<int>(ExitCode::kOk), 0);
  EXPECT_EQ(static_cast<int>(ExitCode::kFailure), 1);
  EXPECT_EQ(static_cast<int>(ExitCode::kInvalidInput), 2);
  EXPECT_EQ(static_cast<int>(ExitCode::kSolveFailed), 3);
  EXPECT_EQ(exit_code_name(ExitCode::kInvalidInput), "invalid_input");
}

TEST(ExitCodes, ErrorsCarryTheirCode) {
  const InputError input("wall.friction = 1.3: must be in [0, 1]",
                         "wall.friction");
  const SolveError solve("LP infeasible");
  const OutputError output("disk full");
  EXPECT_EQ(input.exit_code(), ExitCode::kInvalidInput);
  EXPECT_EQ(input.key(), "wall.friction");
  EXPECT_EQ(solve.exit_code(), ExitCode::kSolveFailed);
  EXPECT_EQ(output.exit_code(), ExitCode::kFailure);
  EXPECT_EQ(exit_code_of(input), ExitCode::kInvalidInput);
  EXPECT_EQ(exit_code_of(solve), ExitCode::kSolveFailed);
  EXPECT_EQ(exit_code_of(std::runtime_error("x")), ExitCode::kFailure);
  const Error& base = input;
  EXPECT_STREQ(base.what(), "wall.friction = 1.3: must be in [0, 1]");
}

TEST(FormatNumber, IsShortestAndRoundTrips) {
  EXPECT_EQ(format_number(0.1), "0.1");
  EXPECT_EQ(format_number(1.0), "1");
  EXPECT_EQ(format_number(-2.5), "-2.5");
  for (double v : {0.1 + 0.2, 1.0 / 3.0, 5e-324, 2.2250738585072014e-308,
                   std::numeric_limits<double>::max(), -0.0, 123456789.0123}) {
    EXPECT_EQ(std::strtod(format_number(v).c_str(), nullptr), v) << v;
  }
  EXPECT_EQ(format_number(std::numeric_limits<double>::infinity()), "inf");
}

TEST_F(OutputTest, AtomicWriteCreatesAndReplacesLeavingNoTempFile) {
  const fs::path path = dir_ / "summary.json";
  write_file_atomic(path, "first\n");
  EXPECT_EQ(read(path), "first\n");
  write_file_atomic(path, "second, longer content\n");
  EXPECT_EQ(read(path), "second, longer content\n");
  write_file_atomic(path, "");
  EXPECT_EQ(read(path), "");
  EXPECT_EQ(listing(dir_), std::vector<std::string>{"summary.json"});
}

TEST_F(OutputTest, AtomicWriteFailureThrowsAndLeavesNothing) {
  EXPECT_THROW(write_file_atomic(dir_ / "missing" / "a.txt", "x"), OutputError);
  // Renaming a file over a directory fails even for root, so this exercises
  // the clean-up after a temporary file exists.
  fs::create_directory(dir_ / "taken");
  try {
    write_file_atomic(dir_ / "taken", "x");
    FAIL() << "no OutputError";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("taken"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("renaming"), std::string::npos);
  }
  EXPECT_EQ(listing(dir_), std::vector<std::string>{"taken"});
  EXPECT_TRUE(fs::is_empty(dir_ / "taken"));
}

TEST_F(OutputTest, JsonIsPrettyWithTrailingNewline) {
  const nlohmann::json j = {{"b", {1, 2}}, {"a", 0.1}};
  write_json_atomic(dir_ / "x.json", j);
  const std::string text = read(dir_ / "x.json");
  EXPECT_EQ(text, j.dump(2) + "\n");
  EXPECT_NE(text.find("\n  \"a\": 0.1"), std::string::npos);
  EXPECT_EQ(nlohmann::json::parse(text), j);
}

TEST_F(OutputTest, CsvWritesAtomically) {
  CsvWriter csv({"a", "b"});
  csv.add_row({1.5, -2});
  csv.write(dir_ / "series.csv");
  EXPECT_EQ(read(dir_ / "series.csv"), "a,b\n1.5,-2\n");
  EXPECT_EQ(listing(dir_), std::vector<std::string>{"series.csv"});
}

TEST_F(OutputTest, PrepareOutputDirCreatesAndClearsStaleError) {
  const fs::path out = dir_ / "a" / "b";
  prepare_output_dir(out);
  EXPECT_TRUE(fs::is_directory(out));
  write_error_file(out, ExitCode::kSolveFailed, "blow-up");
  write_file_atomic(out / "keep.txt", "keep");
  prepare_output_dir(out);
  EXPECT_EQ(listing(out), std::vector<std::string>{"keep.txt"});
  write_file_atomic(dir_ / "file", "x");
  EXPECT_THROW(prepare_output_dir(dir_ / "file"), OutputError);
}

TEST_F(OutputTest, ErrorFileRecordsCodeMessageKeyAndVersion) {
  const fs::path out = dir_ / "run";
  const fs::path path = write_error_file(
      out,
      InputError("wall.friction = 1.3: must be in [0, 1]", "wall.friction"));
  EXPECT_EQ(path, out / "error.json");
  const nlohmann::json j = nlohmann::json::parse(read(path));
  EXPECT_EQ(j["exit_code"], 2);
  EXPECT_EQ(j["kind"], "invalid_input");
  EXPECT_EQ(j["message"], "wall.friction = 1.3: must be in [0, 1]");
  EXPECT_EQ(j["key"], "wall.friction");
  EXPECT_EQ(j["rampart_version"], kVersion);

  write_error_file(out, std::runtime_error("bad \xff byte"));
  const nlohmann::json other = nlohmann::json::parse(read(path));
  EXPECT_EQ(other["exit_code"], 1);
  EXPECT_FALSE(other.contains("key"));
  EXPECT_EQ(listing(out), std::vector<std::string>{"error.json"});
}

// The start of a run (docs/user-guide.md, "The output folder"): the earlier
// completion marker, error.json and the temporary files of dead writers
// go; a live writer's temporary file and every other file stay.
TEST_F(OutputTest, PreparingAFolderClearsTheEarlierMarkerAndDeadTemporaries) {
  for (const char* name : {"summary.json", "error.json", "series.csv"})
    write_file_atomic(dir_ / name, "x");
  // A writer that has exited: a child's pid, reaped.
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ASSERT_GT(child, 0);
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  const std::string dead = ".summary.json.tmp-" + std::to_string(child) + "-0";
  const std::string live =
      ".series.csv.tmp-" + std::to_string(::getpid()) + "-7";
  for (const std::string& name :
       {dead, live, std::string(".notes.tmp-x"), std::string(".tmp-1-1")})
    std::ofstream(dir_ / name) << "partial";
  prepare_output_dir(dir_);
  EXPECT_EQ(listing(dir_),
            (std::vector<std::string>{".notes.tmp-x", live, ".tmp-1-1",
                                      "series.csv"}));

  // Writing beside a run's results keeps its marker.
  write_file_atomic(dir_ / "summary.json", "x");
  write_file_atomic(dir_ / "error.json", "x");
  prepare_output_dir(dir_, EarlierSummary::kKeep);
  EXPECT_TRUE(fs::exists(dir_ / "summary.json"));
  EXPECT_FALSE(fs::exists(dir_ / "error.json"));
}

// A failure recorded in a folder that held an earlier success: the old
// summary.json goes before error.json is written.
TEST_F(OutputTest, AnErrorFileReplacesTheEarlierSummary) {
  write_file_atomic(dir_ / "summary.json", "{}\n");
  write_error_file(dir_, SolveError("LP infeasible"));
  EXPECT_EQ(listing(dir_), std::vector<std::string>{"error.json"});
  EXPECT_EQ(read_json_file(dir_ / "error.json")->at("exit_code"), 3);
}

// One owner at a time, even within one process (flock is per open file
// description); the owner's pid is recorded; the lock goes with its holder.
TEST_F(OutputTest, AFolderLockHasOneOwnerAndIsReleasedWithIt) {
  std::string owner;
  {
    std::optional<FolderLock> first = FolderLock::try_take(dir_ / "run");
    ASSERT_TRUE(first);
    EXPECT_FALSE(FolderLock::try_take(dir_ / "run", &owner));
    EXPECT_EQ(owner, std::to_string(::getpid()));
    // A forked child sees the folder owned too.
    const pid_t child = ::fork();
    if (child == 0) ::_exit(FolderLock::try_take(dir_ / "run") ? 1 : 0);
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  }
  EXPECT_TRUE(FolderLock::try_take(dir_ / "run"));
  EXPECT_EQ(listing(dir_ / "run"), std::vector<std::string>{".lock"});
}

}  // namespace
}  // namespace rampart::compare
