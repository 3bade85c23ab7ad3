// One rank: mfswarm built without MPI (ranks.hpp).
#include <atomic>
#include <mutex>

#include "cli/ranks.hpp"

namespace mfswarm::cli::ranks {

Session::Session(int&, char**&) {}
Session::~Session() = default;
int rank() { return 0; }
int size() { return 1; }
int local_size() { return 1; }
bool built_with_mpi() { return false; }

void agree_on_setup(const std::function<void()>& setup,
                    const std::function<int(std::exception_ptr, std::string&)>&) {
  setup();
}

int max_over_ranks(int code) { return code; }

struct PointQueue::Impl {
  std::mutex mutex;
  std::vector<int> pending;
  std::size_t next = 0;
  bool stopped = false;
};

PointQueue::PointQueue(std::vector<int> pending) : impl_(std::make_unique<Impl>()) {
  impl_->pending = std::move(pending);
}
PointQueue::~PointQueue() = default;

int PointQueue::next() {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  if (impl_->stopped || impl_->next >= impl_->pending.size()) return -1;
  return impl_->pending[impl_->next++];
}

void PointQueue::stop() {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->stopped = true;
}

void PointQueue::finish() {}

void replication_block(int total, int& first, int& count) {
  first = 0;
  count = total;
}

void gather_replications(RunResult&, int, int) {}

void gather_rows(std::vector<double>&, int, int, int, int) {}

}  // namespace mfswarm::cli::ranks
