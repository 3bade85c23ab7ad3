#include "mfswarm/mfg/workers.hpp"

namespace mfswarm {

void Workers::range(int count, const std::function<void(int, int, int)>& f) {
  // The job captures one reference, which std::function holds without allocating.
  const struct {
    long count;
    int n;
    const std::function<void(int, int, int)>* f;
  } job{count, size(), &f};
  each([&job](int t) {
    const int begin = static_cast<int>(job.count * t / job.n);
    const int end = static_cast<int>(job.count * (t + 1) / job.n);
    if (begin < end) (*job.f)(begin, end, t);
  });
}

}  // namespace mfswarm
