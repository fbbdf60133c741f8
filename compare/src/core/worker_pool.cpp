#include "rampart/compare/core/worker_pool.hpp"

#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <exception>
#include <map>
#include <thread>

#include "rampart/compare/core/output.hpp"

namespace rampart::compare {
namespace {

struct Running {
  std::size_t task = 0;
  ChildTask child;
};

}  // namespace

ChildTask start_child_task(const std::function<void()>& task) {
  int fds[2];
  if (pipe(fds) != 0) throw OutputError("worker pool: pipe() failed");
  std::fflush(nullptr);  // no buffered output duplicated into the child
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) throw OutputError("worker pool: fork() failed");
  if (pid == 0) {
    // A worker dies with its parent (SIGKILL when the forking thread ends),
    // so a killed sweep or comparison leaves no orphan writing into a
    // folder a resumed run would clear. A parent that died before prctl()
    // took effect is seen in getppid().
    if (prctl(PR_SET_PDEATHSIG, SIGKILL) != 0 || getppid() != parent)
      _exit(static_cast<int>(ExitCode::kFailure));
    close(fds[0]);
    int code = 0;
    try {
      task();
    } catch (const std::exception& e) {
      code = static_cast<int>(exit_code_of(e));
      const std::string m = std::string(e.what()).substr(0, 4000);
      (void)!write(fds[1], m.data(), m.size());
    }
    close(fds[1]);
    std::fflush(nullptr);
    _exit(code);
  }
  close(fds[1]);
  return {pid, fds[0]};
}

TaskOutcome finish_child_task(const ChildTask& child, int status) {
  TaskOutcome o;
  char buf[4096];
  for (ssize_t n; (n = read(child.pipe, buf, sizeof buf)) > 0;)
    o.message.append(buf, static_cast<std::size_t>(n));
  close(child.pipe);
  if (WIFEXITED(status)) {
    o.exit_code = WEXITSTATUS(status);
  } else {
    o.exit_code = 1;
    o.killed = true;
    if (o.message.empty())
      o.message = "worker killed by signal " +
                  std::to_string(WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  }
  return o;
}

int worker_count(int jobs) {
  if (jobs > 0) return jobs;
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

std::vector<TaskOutcome> run_in_processes(
    const std::vector<std::function<void()>>& tasks, int jobs,
    const TaskDone& on_done, const TaskGate& may_start) {
  jobs = worker_count(jobs);
  std::vector<TaskOutcome> out(tasks.size());
  std::map<pid_t, Running> running;
  std::size_t next = 0;
  while (next < tasks.size() || !running.empty()) {
    while (next < tasks.size() && static_cast<int>(running.size()) < jobs) {
      if (may_start && !may_start(next)) {
        out[next] = {kNotStarted, "not started", false};
        ++next;
        continue;
      }
      const ChildTask child = start_child_task(tasks[next]);
      running[child.pid] = {next, child};
      ++next;
    }
    if (running.empty()) break;
    int status = 0;
    const pid_t done = waitpid(-1, &status, 0);
    if (done < 0) break;
    auto it = running.find(done);
    if (it == running.end()) continue;
    const std::size_t task = it->second.task;
    out[task] = finish_child_task(it->second.child, status);
    running.erase(it);
    if (on_done) on_done(task, out[task]);
  }
  return out;
}

}  // namespace rampart::compare
