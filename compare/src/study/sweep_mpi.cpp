#include "rampart/compare/study/sweep_mpi.hpp"

#include <mpi.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <deque>
#include <stdexcept>
#include <thread>

#include "rampart/compare/core/worker_pool.hpp"

namespace rampart::compare {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr int kTagResult = 1;  // worker -> rank 0: {"index", outcome} or -1
constexpr int kTagAssign = 2;  // rank 0 -> worker: {"index"} or {"stop"}

void send_json(const json& j, int to, int tag) {
  const std::string text = j.dump();
  MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, to, tag,
           MPI_COMM_WORLD);
}

json receive_json(int from, int tag, int* source) {
  MPI_Status status;
  MPI_Probe(from, tag, MPI_COMM_WORLD, &status);
  int size = 0;
  MPI_Get_count(&status, MPI_CHAR, &size);
  std::string text(static_cast<std::size_t>(size), '\0');
  MPI_Recv(text.data(), size, MPI_CHAR, status.MPI_SOURCE, tag, MPI_COMM_WORLD,
           MPI_STATUS_IGNORE);
  if (source) *source = status.MPI_SOURCE;
  return json::parse(text);
}

// A case running in a forked child of this rank (rank 0 polls it).
struct Child {
  ChildTask task;
  std::size_t index = 0;
};

Child start_child(const StudyCase& c, const fs::path& out, std::size_t k,
                  const CaseRunner& run) {
  return {start_child_task([&] { run_study_case(c, out, run); }), k};
}

json outcome_json(const TaskOutcome& o) {
  return {
      {"exit_code", o.exit_code}, {"message", o.message}, {"killed", o.killed}};
}

json coordinate(const Study& study, const fs::path& out, bool retry_failed,
                int ranks, const CaseRunner& run) {
  prepare_output_dir(out);
  std::deque<std::size_t> queue;
  for (std::size_t k : pending_cases(study, out, retry_failed))
    queue.push_back(k);
  std::vector<int> handed(study.cases.size(), 0),
      attempts(study.cases.size(), 1);
  for (std::size_t k : queue) attempts[k] = next_attempt(out, study.cases[k]);
  std::size_t ran = 0, failed = 0, outstanding = 0;
  const std::size_t total = study.cases.size(), todo = queue.size();
  auto record = [&](std::size_t k, const TaskOutcome& o) {
    // Another live process owns the run's folder: neither run nor recorded.
    if (o.exit_code == static_cast<int>(ExitCode::kFolderOwned)) {
      std::fprintf(stderr, "rampart: sweep: run %s left alone: %s\n",
                   study.cases[k].hash.c_str(), o.message.c_str());
      return;
    }
    // A run whose process died is handed out once more.
    if (o.killed && handed[k] < 2) {
      std::fprintf(stderr,
                   "rampart: sweep: run %s died (%s); handing it out again\n",
                   study.cases[k].hash.c_str(), o.message.c_str());
      queue.push_front(k);
      return;
    }
    record_run(out, study.cases[k], o.exit_code, o.message, attempts[k]);
    ++ran;
    if (o.exit_code != 0) ++failed;
    std::fprintf(stderr, "rampart: sweep %zu/%zu runs done, %zu failed\n", ran,
                 todo, failed);
  };
  auto next = [&]() -> std::optional<std::size_t> {
    if (queue.empty()) return std::nullopt;
    const std::size_t k = queue.front();
    queue.pop_front();
    ++handed[k];
    return k;
  };
  int stopped = 0;
  std::optional<Child> own;
  while (stopped < ranks - 1 || own || !queue.empty() || outstanding > 0) {
    bool idle = true;
    // Rank 0's own run.
    if (!own) {
      if (const auto k = next())
        own = start_child(study.cases[*k], out, *k, run);
    }
    if (own) {
      int status = 0;
      if (waitpid(own->task.pid, &status, WNOHANG) == own->task.pid) {
        record(own->index, finish_child_task(own->task, status));
        own.reset();
        idle = false;
      }
    }
    // Workers' results and requests.
    int flag = 0;
    MPI_Status st;
    MPI_Iprobe(MPI_ANY_SOURCE, kTagResult, MPI_COMM_WORLD, &flag, &st);
    if (flag) {
      idle = false;
      int source = 0;
      const json msg = receive_json(st.MPI_SOURCE, kTagResult, &source);
      const long k = msg.value("index", -1L);
      if (k >= 0) {
        --outstanding;
        TaskOutcome o;
        o.exit_code = msg.value("exit_code", 1);
        o.message = msg.value("message", "");
        o.killed = msg.value("killed", false);
        record(static_cast<std::size_t>(k), o);
      }
      if (const auto n = next()) {
        send_json({{"index", *n}}, source, kTagAssign);
        ++outstanding;
      } else if (outstanding == 0 && !own) {
        send_json({{"stop", true}}, source, kTagAssign);
        ++stopped;
      } else {
        // Nothing to hand out yet, but a run may still come back to be
        // redone: ask again shortly.
        send_json({{"wait", true}}, source, kTagAssign);
      }
    }
    if (idle) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  json summary = {{"cases", total},
                  {"ran", ran},
                  {"done", ran - failed},
                  {"failed", failed},
                  {"ranks", ranks}};
  (void)collect_study(study, out);
  return summary;
}

json work(const Study& study, const fs::path& out, int rank,
          const CaseRunner& run) {
  json result = {{"index", -1}};
  std::size_t ran = 0;
  while (true) {
    send_json(result, 0, kTagResult);
    const json a = receive_json(0, kTagAssign, nullptr);
    if (a.value("stop", false)) break;
    if (a.value("wait", false)) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      result = {{"index", -1}};
      continue;
    }
    const std::size_t k = a.at("index").get<std::size_t>();
    const Child ch = start_child(study.cases[k], out, k, run);
    int status = 0;
    waitpid(ch.task.pid, &status, 0);
    result = outcome_json(finish_child_task(ch.task, status));
    result["index"] = k;
    ++ran;
  }
  return {{"rank", rank}, {"ran", ran}};
}

}  // namespace

json run_sweep_mpi(const Study& study, const fs::path& out, bool retry_failed,
                   const CaseRunner& run) {
  if (!run) throw std::invalid_argument("run_sweep_mpi: no case runner");
  // The PMPI_ names: the sequential MUMPS that Ipopt links exports stubs
  // named MPI_Init, MPI_Comm_rank and MPI_Finalize, which would otherwise
  // shadow OpenMPI's (the profiling names are OpenMPI's alone).
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (!initialised) PMPI_Init(nullptr, nullptr);
  int rank = 0, ranks = 1;
  PMPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  json result;
  try {
    result = rank == 0 ? coordinate(study, out, retry_failed, ranks, run)
                       : work(study, out, rank, run);
  } catch (...) {
    // One rank's error (e.g. an unwritable folder) ends the whole job
    // rather than leaving the others waiting for it.
    std::fflush(nullptr);
    MPI_Abort(MPI_COMM_WORLD, 1);
  }
  PMPI_Finalize();
  return result;
}

// Allowed before MPI_Init (MPI 3.0, 8.1.1); the text's first part names the
// library and its version, the rest its build.
std::string mpi_library_version() {
  char text[MPI_MAX_LIBRARY_VERSION_STRING];
  int length = 0;
  MPI_Get_library_version(text, &length);
  const std::string all(text, static_cast<std::size_t>(length));
  return all.substr(0, all.find_first_of(",\n"));
}

}  // namespace rampart::compare
