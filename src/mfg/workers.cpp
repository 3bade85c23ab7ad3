#include "mfswarm/mfg/workers.hpp"

namespace mfswarm {

void Workers::range(int count, const std::function<void(int, int, int)>& f) {
  const int n = size();
  each([&](int t) {
    const int begin = static_cast<int>(static_cast<long>(count) * t / n);
    const int end = static_cast<int>(static_cast<long>(count) * (t + 1) / n);
    if (begin < end) f(begin, end, t);
  });
}

}  // namespace mfswarm
