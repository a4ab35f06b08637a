// A failure on any rank of an MPI run ends every rank (issue 27, Deliver 4).
// A rank that fails alone (an exception the others do not share) would
// leave them waiting in a collective for ever; a failure all ranks share
// (a Newton that did not converge: the assembly's checks are collective)
// would print its message once per rank. So, on a failure: rank 0 reports
// at once and ends the run; another rank first gives rank 0 a second to do
// so (rank 0, failing too, then ends it with its one message), and only
// then reports its own and ends the run. The exit code is the failure's
// (1 bad input, 2 numerical), through MPI_Abort. A scene that still has
// collective work to do on its way out (the failed run's log) guards it
// with a watchdog: if the other ranks never join it (they did not fail),
// the watchdog reports and ends this rank, and mpirun the others.
#pragma once
#include <mpi.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <thread>

namespace tunica::fem {

/// Called before a failure is reported (run_tool's hook): on a rank other
/// than 0 of a run on several, waits a second.
inline void before_failure_report() {
  int size = 1, rank = 0;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (size > 1 && rank != 0) std::this_thread::sleep_for(std::chrono::seconds(1));
}

/// After a tool's run: a failure on a run of several ranks ends them all
/// with its code; otherwise returns.
inline void end_every_rank_on_failure(int code) {
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  if (code != 0 && size > 1) MPI_Abort(MPI_COMM_WORLD, code);
}

/// For its lifetime, on a run of several ranks: unless destroyed within
/// `seconds` (the collective work it guards done, so the other ranks failed
/// too), prints "<prefix> (rank k alone ...): <message>" and ends this rank
/// with `code`.
class FailureWatchdog {
 public:
  FailureWatchdog(const std::string& prefix, const std::string& message, int code, double seconds = 5)
      : done_(std::make_shared<std::atomic<bool>>(false)) {
    int size = 1, rank = 0;
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    if (size == 1) return;
    std::thread([=, done = done_] {
      std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
      if (*done) return;
      std::fprintf(stderr, "%s (rank %d alone; the others did not fail): %s\n", prefix.c_str(), rank, message.c_str());
      std::fflush(stderr);
      std::_Exit(code);
    }).detach();
  }
  ~FailureWatchdog() { *done_ = true; }
  FailureWatchdog(const FailureWatchdog&) = delete;
  FailureWatchdog& operator=(const FailureWatchdog&) = delete;

 private:
  std::shared_ptr<std::atomic<bool>> done_;
};

}  // namespace tunica::fem
