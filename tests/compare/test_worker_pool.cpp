// Worker processes: every task runs in its own child, its exit code and
// message come back, and a gate can keep tasks from starting.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>
#include <string>

#include "rampart/compare/core/output.hpp"
#include "rampart/compare/core/worker_pool.hpp"

namespace rampart::compare {
namespace {

namespace fs = std::filesystem;

TEST(WorkerPool, GateKeepsTasksFromStarting) {
  const fs::path d = fs::temp_directory_path() / "rampart_worker_pool_gate";
  fs::remove_all(d);
  fs::create_directories(d);
  std::vector<std::function<void()>> tasks;
  for (int k = 0; k < 6; ++k)
    tasks.push_back([d, k] {
      if (k == 4) throw InputError("task 4 refuses");
      std::ofstream(d / std::to_string(k)) << k;
    });
  std::set<std::size_t> ended;
  const std::vector<TaskOutcome> out = run_in_processes(
      tasks, 2, [&](std::size_t t, const TaskOutcome&) { ended.insert(t); },
      [](std::size_t t) { return t % 2 == 0; });
  ASSERT_EQ(out.size(), 6u);
  for (std::size_t k = 0; k < 6; ++k) {
    if (k % 2) {
      EXPECT_EQ(out[k].exit_code, kNotStarted) << k;
      EXPECT_FALSE(fs::exists(d / std::to_string(k))) << k;
      EXPECT_FALSE(ended.count(k)) << k;
    } else {
      EXPECT_TRUE(ended.count(k)) << k;
    }
  }
  EXPECT_EQ(out[0].exit_code, 0);
  EXPECT_TRUE(fs::exists(d / "0"));
  EXPECT_EQ(out[4].exit_code, 2);  // InputError
  EXPECT_EQ(out[4].message, "task 4 refuses");
  // A gate that refuses everything: nothing starts, nothing hangs.
  const std::vector<TaskOutcome> none =
      run_in_processes(tasks, 2, nullptr, [](std::size_t) { return false; });
  for (const TaskOutcome& o : none) EXPECT_EQ(o.exit_code, kNotStarted);
}

}  // namespace
}  // namespace rampart::compare
