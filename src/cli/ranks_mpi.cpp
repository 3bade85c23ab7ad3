// The ranks of an MPI job (ranks.hpp), with OpenMPI or any MPI-3 library. Every MPI call is made
// under one mutex, so MPI_THREAD_SERIALIZED is enough. Waits poll a request and sleep in between
// (MPI's blocking calls spin), so that a rank that waits leaves its core to the ranks that work.
#define OMPI_SKIP_MPICXX 1  // the C API only (the C++ bindings are deprecated)
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <mutex>
#include <thread>

#include "cli/ranks.hpp"

namespace mfswarm::cli::ranks {
namespace {

bool g_active = false;  // MPI_Init was called (started under a launcher)
int g_rank = 0, g_size = 1, g_local = 1;
std::mutex g_mpi;  // serialises every MPI call

enum Tag : int { kRequest = 101, kReply = 102, kRows = 103 };
enum Request : int { kWantPoint = 0, kStopAll = 1, kFinished = 2 };

// Started by a launcher: OpenMPI's mpirun, or a PMI/PMIx one such as Slurm's srun.
bool under_launcher() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(v) != nullptr) return true;
  return false;
}

void pause() { std::this_thread::sleep_for(std::chrono::milliseconds(1)); }

// Completes a non-blocking operation without spinning on the core.
void wait(MPI_Request& request) {
  for (;;) {
    int done = 0;
    {
      std::lock_guard<std::mutex> lock(g_mpi);
      MPI_Test(&request, &done, MPI_STATUS_IGNORE);
    }
    if (done) return;
    pause();
  }
}

void barrier() {
  MPI_Request r;
  {
    std::lock_guard<std::mutex> lock(g_mpi);
    MPI_Ibarrier(MPI_COMM_WORLD, &r);
  }
  wait(r);
}

// Point-to-point transfers of a block of `n` values, in pieces an int count can describe.
constexpr std::size_t kPiece = std::size_t{1} << 26;

template <class T>
void transfer(bool send, T* data, std::size_t n, MPI_Datatype type, int peer) {
  for (std::size_t at = 0; at < n; at += kPiece) {
    const int len = static_cast<int>(std::min(kPiece, n - at));
    MPI_Request r;
    {
      std::lock_guard<std::mutex> lock(g_mpi);
      if (send)
        MPI_Isend(data + at, len, type, peer, kRows, MPI_COMM_WORLD, &r);
      else
        MPI_Irecv(data + at, len, type, peer, kRows, MPI_COMM_WORLD, &r);
    }
    wait(r);
  }
}

}  // namespace

Session::Session(int& argc, char**& argv) {
  if (!under_launcher()) return;
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_SERIALIZED, &provided);
  if (provided < MPI_THREAD_SERIALIZED) {
    std::cerr << "error: the MPI library provides thread level " << provided
              << ", below MPI_THREAD_SERIALIZED; mfswarm needs it (rebuild MPI with thread "
                 "support)\n";
    MPI_Abort(MPI_COMM_WORLD, 1);
  }
  g_active = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &g_rank);
  MPI_Comm_size(MPI_COMM_WORLD, &g_size);
  MPI_Comm local;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, g_rank, MPI_INFO_NULL, &local);
  MPI_Comm_size(local, &g_local);
  MPI_Comm_free(&local);
}

Session::~Session() {
  if (g_active) MPI_Finalize();
}

int rank() { return g_rank; }
int size() { return g_size; }
int local_size() { return g_local; }
bool built_with_mpi() { return true; }

void agree_on_setup(const std::function<void()>& setup,
                    const std::function<int(std::exception_ptr, std::string&)>& describe) {
  std::exception_ptr own;
  std::string text;
  int code = 0;
  try {
    setup();
  } catch (...) {
    own = std::current_exception();
    code = describe(own, text);
  }
  if (g_size == 1) {
    if (own) std::rethrow_exception(own);
    return;
  }  // several ranks: each throws the same RankFailure, and only rank 0 prints it
  int mine = own ? g_rank : g_size, lowest = g_size;
  MPI_Request r;
  {
    std::lock_guard<std::mutex> lock(g_mpi);
    MPI_Iallreduce(&mine, &lowest, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD, &r);
  }
  wait(r);
  if (lowest == g_size) return;
  // The lowest failing rank's exit code and message, to every rank.
  int head[2] = {code, static_cast<int>(text.size())};
  {
    std::lock_guard<std::mutex> lock(g_mpi);
    MPI_Ibcast(head, 2, MPI_INT, lowest, MPI_COMM_WORLD, &r);
  }
  wait(r);
  text.resize(static_cast<std::size_t>(head[1]));
  {
    std::lock_guard<std::mutex> lock(g_mpi);
    MPI_Ibcast(text.data(), head[1], MPI_CHAR, lowest, MPI_COMM_WORLD, &r);
  }
  wait(r);
  throw RankFailure(head[0], text);
}

int max_over_ranks(int code) {
  if (g_size == 1) return code;
  int out = code;
  MPI_Request r;
  {
    std::lock_guard<std::mutex> lock(g_mpi);
    MPI_Iallreduce(&code, &out, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD, &r);
  }
  wait(r);
  return out;
}

struct PointQueue::Impl {
  std::mutex mutex;  // the queue (rank 0) and `stopped`
  std::vector<int> pending;
  std::size_t next = 0;
  bool stopped = false;
  std::thread service;  // rank 0 of several: answers the other ranks

  int take() {
    std::lock_guard<std::mutex> lock(mutex);
    if (stopped || next >= pending.size()) return -1;
    return pending[next++];
  }

  // Rank 0: answers requests until every other rank has said it is finished.
  void serve() {
    int finished = 0;
    while (finished < g_size - 1) {
      int flag = 0, what = 0;
      MPI_Status st;
      {
        std::lock_guard<std::mutex> lock(g_mpi);
        MPI_Iprobe(MPI_ANY_SOURCE, kRequest, MPI_COMM_WORLD, &flag, &st);
        if (flag) MPI_Recv(&what, 1, MPI_INT, st.MPI_SOURCE, kRequest, MPI_COMM_WORLD, &st);
      }
      if (!flag) {
        pause();
        continue;
      }
      if (what == kWantPoint) {
        int index = take();
        std::lock_guard<std::mutex> lock(g_mpi);
        MPI_Send(&index, 1, MPI_INT, st.MPI_SOURCE, kReply, MPI_COMM_WORLD);
      } else if (what == kStopAll) {
        std::lock_guard<std::mutex> lock(mutex);
        stopped = true;
      } else {
        ++finished;
      }
    }
  }

  void tell_root(int what) {
    std::lock_guard<std::mutex> lock(g_mpi);
    MPI_Send(&what, 1, MPI_INT, 0, kRequest, MPI_COMM_WORLD);
  }
};

PointQueue::PointQueue(std::vector<int> pending) : impl_(std::make_unique<Impl>()) {
  if (g_rank == 0) impl_->pending = std::move(pending);
  if (g_rank == 0 && g_size > 1) impl_->service = std::thread([this] { impl_->serve(); });
}

PointQueue::~PointQueue() {
  if (impl_->service.joinable()) impl_->service.join();
}

int PointQueue::next() {
  if (g_rank == 0) return impl_->take();
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    if (impl_->stopped) return -1;
  }
  // One request and its reply under the MPI lock, so that each thread gets its own answer.
  std::lock_guard<std::mutex> lock(g_mpi);
  int what = kWantPoint, index = -1;
  MPI_Send(&what, 1, MPI_INT, 0, kRequest, MPI_COMM_WORLD);
  MPI_Request r;
  MPI_Irecv(&index, 1, MPI_INT, 0, kReply, MPI_COMM_WORLD, &r);
  for (int done = 0; !done;) {  // rank 0 answers within a millisecond or so
    MPI_Test(&r, &done, MPI_STATUS_IGNORE);
    if (!done) pause();
  }
  return index;
}

void PointQueue::stop() {
  bool first = false;
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    first = !impl_->stopped;
    impl_->stopped = true;
  }
  if (first && g_rank != 0) impl_->tell_root(kStopAll);
}

void PointQueue::finish() {
  if (g_size == 1) return;
  if (g_rank == 0) {
    if (impl_->service.joinable()) impl_->service.join();
  } else {
    impl_->tell_root(kFinished);
  }
  barrier();
}

// Rank r's block of `total` replications: the first total % size ranks get one more.
void block_of(int total, int r, int& first, int& count) {
  const int base = total / g_size, extra = total % g_size;
  count = base + (r < extra ? 1 : 0);
  first = r * base + std::min(r, extra);
}

void replication_block(int total, int& first, int& count) { block_of(total, g_rank, first, count); }

void gather_replications(RunResult& run, int first, int count) {
  if (g_size == 1) return;
  const std::size_t nt = static_cast<std::size_t>(run.time.size);
  const std::size_t snap = run.replications > 0 ? run.snapshots.size() / run.replications : 0;
  auto rows = [&](bool send, int peer, int f, int c) {
    for (Series& s : run.series)
      transfer(send, s.per_replication.data() + f * nt, c * nt, MPI_DOUBLE, peer);
    for (Counter& k : run.counters)
      transfer(send, k.per_replication.data() + f, static_cast<std::size_t>(c), MPI_INT64_T, peer);
    transfer(send, run.snapshots.data() + f * snap, c * snap, MPI_FLOAT, peer);
  };
  if (g_rank != 0) {
    rows(true, 0, first, count);
    return;
  }
  for (int peer = 1; peer < g_size; ++peer) {
    int f = 0, c = 0;
    block_of(run.replications, peer, f, c);
    rows(false, peer, f, c);
  }
}

void gather_rows(std::vector<double>& rows, int total, int width, int first, int count) {
  if (g_size == 1) return;
  const std::size_t w = static_cast<std::size_t>(width);
  if (g_rank != 0) {
    transfer(true, rows.data() + first * w, count * w, MPI_DOUBLE, 0);
    return;
  }
  for (int peer = 1; peer < g_size; ++peer) {
    int f = 0, c = 0;
    block_of(total, peer, f, c);
    transfer(false, rows.data() + f * w, c * w, MPI_DOUBLE, peer);
  }
}

}  // namespace mfswarm::cli::ranks
