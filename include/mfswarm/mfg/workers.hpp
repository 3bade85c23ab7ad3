#pragma once
// The solver's team of threads for its loops over lines and over independent tasks. Every chunk
// of work writes only its own outputs, so results are bit-identical for any thread count and
// whichever member runs a chunk; sums run over fixed blocks (BlockSums). With one thread
// everything runs inline on the caller.
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <functional>
#include <vector>

#include "mfswarm/core/thread_team.hpp"

namespace mfswarm {

class Workers : public ThreadTeam {
 public:
  using ThreadTeam::ThreadTeam;
  // Splits [0, count) into size() contiguous chunks and calls f(begin, end, t) for chunk t.
  void range(int count, const std::function<void(int, int, int)>& f);
  // Splits [0, count) into pieces of `piece` that the members take in turn as they finish, for
  // loops whose cost varies along the range (the FPK's lines skip the swarm's empty part, so the
  // rows of one half of the domain can hold all the work). f(begin, end, t) runs on member t
  // (one thread, or a range of one piece, runs it in one call); the bits do not depend on which
  // member runs a piece, as long as each index writes only its own outputs.
  void pieces(int count, int piece, const std::function<void(int, int, int)>& f);

 private:
  std::atomic<int> next_{0};  // the next piece of pieces()
};

// w->range(count, f) when there is a team, else f(0, count, 0) inline. f is passed on through a
// one-reference wrapper, so a lambda with many captures costs no allocation per call.
template <class F>
void run_range(Workers* w, int count, F&& f) {
  if (w)
    w->range(count, [&f](int begin, int end, int t) { f(begin, end, t); });
  else
    f(0, count, 0);
}

// The team for elementwise loops over the grid's cells: w in the plane; none on the line, whose
// few hundred cells would not repay a hand-over (run_range then runs inline).
inline Workers* cell_team(Workers* w, int dims) { return dims == 2 ? w : nullptr; }

// w->pieces(count, piece, f) when there is a team, else f(0, count, 0) inline; as run_range.
template <class F>
void run_pieces(Workers* w, int count, int piece, F&& f) {
  if (w)
    w->pieces(count, piece, [&f](int begin, int end, int t) { f(begin, end, t); });
  else
    f(0, count, 0);
}

// Sums over [0, count) whose bits do not depend on the thread count: the indices are cut into
// fixed blocks of kBlock, spread over the team; f(i0, i1, part) adds the terms of block [i0, i1)
// to part[0 .. K), and the blocks' sums are added in block order. The partial sums' buffer is
// kept between calls, so a loop over time levels does not allocate.
class BlockSums {
 public:
  static constexpr size_t kBlock = 4096;  // indices per block [-]

  template <int K, class F>
  void run(Workers* w, size_t count, double (&total)[K], F&& f) {
    const int blocks = static_cast<int>((count + kBlock - 1) / kBlock);
    partial_.assign(static_cast<size_t>(blocks) * K, 0.0);
    run_range(w, blocks, [&](int b0, int b1, int) {
      for (int b = b0; b < b1; ++b)
        f(b * kBlock, std::min(count, (b + 1) * kBlock), partial_.data() + b * K);
    });
    for (int b = 0; b < blocks; ++b)
      for (int k = 0; k < K; ++k) total[k] += partial_[static_cast<size_t>(b) * K + k];
  }

 private:
  std::vector<double> partial_;
};

}  // namespace mfswarm
