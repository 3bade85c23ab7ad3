#pragma once
// The solver's team of threads for its loops over lines and over independent tasks. Work is split
// into the same contiguous chunks whatever runs them, and every chunk writes only its own
// outputs, so results are bit-identical for any thread count. Sums over chunks are left to the
// caller, in a fixed order. With one thread everything runs inline on the caller.
#include <functional>

#include "mfswarm/core/thread_team.hpp"

namespace mfswarm {

class Workers : public ThreadTeam {
 public:
  using ThreadTeam::ThreadTeam;
  // Splits [0, count) into size() contiguous chunks and calls f(begin, end, t) for chunk t.
  void range(int count, const std::function<void(int, int, int)>& f);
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

}  // namespace mfswarm
