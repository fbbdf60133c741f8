// Independent runs in parallel worker processes: each task runs in a
// forked child (its own address space, so Box2D worlds and solver state
// never meet), at most `jobs` at a time. A task reports through the files
// it writes; its exit status is its error's exit code (docs/user-guide.md).
// A worker dies with the thread that forked it (PR_SET_PDEATHSIG, SIGKILL),
// so killing a parent never leaves an orphan writing into its folder.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace rampart::compare {

struct TaskOutcome {
  int exit_code = 0;    // 0 success; 2 invalid input; 3 failed solve; 1 other
  std::string message;  // the error's text when the task threw
  bool killed = false;  // the worker died by a signal (exit_code 1)
};

// One task running in a forked child; its error text comes back through
// `pipe`. For callers that schedule children themselves (the MPI sweep).
struct ChildTask {
  int pid = -1;
  int pipe = -1;
};
// Flushes stdio, forks, runs `task` in the child and exits it with the
// task's exit code. Throws OutputError when fork or pipe fails.
ChildTask start_child_task(const std::function<void()>& task);
// The outcome of a child that waitpid() reported with `status` (reads and
// closes its pipe).
TaskOutcome finish_child_task(const ChildTask& child, int status);

// Called in the parent as each task ends, in the order they end.
using TaskDone = std::function<void(std::size_t task, const TaskOutcome&)>;
// Asked in the parent just before a task would start; false leaves it
// unstarted (e.g. a time budget spent).
using TaskGate = std::function<bool(std::size_t task)>;
// The exit code of a task the gate kept from starting.
inline constexpr int kNotStarted = -1;

// The number of worker processes `jobs` asks for: itself when > 0,
// otherwise the number of cores (at least 1).
int worker_count(int jobs);

// Runs every task (that `may_start` lets start, when given); returns one
// outcome per task in order (kNotStarted for those it kept back; on_done
// is not called for them). jobs <= 0: the number of cores. A task that
// throws exits with exit_code_of(error) and its message is passed back
// through a pipe.
std::vector<TaskOutcome> run_in_processes(
    const std::vector<std::function<void()>>& tasks, int jobs,
    const TaskDone& on_done = nullptr, const TaskGate& may_start = nullptr);

}  // namespace rampart::compare
