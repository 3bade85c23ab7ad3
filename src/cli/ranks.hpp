#pragma once
// The processes of an MPI job (`mpirun -n K mfswarm ...`, Slurm's `srun`), behind one small
// interface so that nothing else in mfswarm sees MPI. Built without MPI, or started without a
// launcher, there is one rank and every call is trivial (ranks_serial.cpp); with MPI,
// ranks_mpi.cpp implements it.
//
// What the ranks share: every rank loads and validates the same input (agree_on_setup makes them
// agree before any work); a sweep's points are handed out one at a time by rank 0 as ranks ask
// (PointQueue); a simulation's replications are split into contiguous blocks, and rank 0 gathers
// the rows, computes the statistics and writes the file (gather_replications). The data do not
// depend on the number of ranks.
#include <exception>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "mfswarm/sim/run_result.hpp"

namespace mfswarm::cli::ranks {

// Starts MPI when mfswarm runs under a launcher (mpirun, srun) and was built with it. Call once,
// first thing in main(); a Session ends MPI when it goes out of scope.
class Session {
 public:
  Session(int& argc, char**& argv);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
};

int rank();        // 0 without MPI
int size();        // 1 without MPI
int local_size();  // ranks on this machine (they share its cores); 1 without MPI
bool built_with_mpi();

// A failure that some rank had while setting up: every rank exits with `code`, and main() prints
// `text` once, on rank 0.
struct RankFailure : std::exception {
  int code;
  std::string text;
  RankFailure(int c, std::string t) : code(c), text(std::move(t)) {}
  const char* what() const noexcept override { return text.c_str(); }
};

// Runs `setup` (loading, validation, output checks) on every rank; collective. When it throws on
// any rank of several, every rank throws a RankFailure with the lowest failing rank's message and
// exit code, so all exit alike before any work (one rank: its own exception propagates).
// `describe(e, text)` turns an exception into the printed message and its exit code.
void agree_on_setup(const std::function<void()>& setup,
                    const std::function<int(std::exception_ptr, std::string&)>& describe);

// Collective: the largest `code` over the ranks (e.g. 130 when any rank was interrupted).
int max_over_ranks(int code);

// Dynamic scheduling of a sweep's points over the threads of every rank. Rank 0 holds the queue
// (its list is the one used) and answers the other ranks' requests from a service thread; its own
// threads take points from it directly. Collective to construct and to finish().
class PointQueue {
 public:
  explicit PointQueue(std::vector<int> pending);
  ~PointQueue();
  PointQueue(const PointQueue&) = delete;
  PointQueue& operator=(const PointQueue&) = delete;

  // The next point for the calling thread, or -1 when none is left or stop() was called (here,
  // or on rank 0 for everyone). Thread-safe.
  int next();
  // No more points for this rank's threads; on rank 0, for every rank.
  void stop();
  // Collective, after this rank's threads are done: waits (without spinning) until every rank is.
  void finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The contiguous block [first, first + count) of `total` replications that this rank flies.
void replication_block(int total, int& first, int& count);

// Collective: rank 0 receives every rank's block of per-replication rows (series, counters,
// snapshots) into `run`, which on each rank holds its own block (rows of other blocks untouched).
// Other ranks' `run` are unchanged.
void gather_replications(RunResult& run, int first, int count);

// Collective: rank 0 receives every rank's block of `total` rows of `width` values (row r at
// r width) into `rows`; other ranks' rows are unchanged.
void gather_rows(std::vector<double>& rows, int total, int width, int first, int count);

}  // namespace mfswarm::cli::ranks
