// The vectorised log, log1p, exp and sincospi: every vector extension the CPU has gives the SSE2
// kernels' bits (so the simulator's data do not depend on the machine's vector unit), on lengths
// that leave tails of every size, and each is within 2 ulp of libm (the right function is wired).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <utility>
#include <vector>

#include "../src/sim/philox_block.hpp"
#include "../src/sim/vector_math.hpp"
#include "mfswarm/core/rng.hpp"

namespace mfswarm::detail {
namespace {

// |a - b| in units of b's last place.
double ulps(double a, double b) {
  if (a == b) return 0.0;
  return std::abs(a - b) / (std::nextafter(std::abs(b), INFINITY) - std::abs(b));
}

std::vector<double> inputs(double lo, double hi, bool log_scale, int n, unsigned seed) {
  std::mt19937_64 gen(seed);
  std::uniform_real_distribution<double> u(log_scale ? std::log(lo) : lo,
                                           log_scale ? std::log(hi) : hi);
  std::vector<double> v(n);
  for (double& x : v) x = log_scale ? std::exp(u(gen)) : u(gen);
  return v;
}

using Unary = void (*)(const double*, double*, int, VecIsa);

void check_unary(Unary f, double (*ref)(double), const std::vector<double>& in) {
  const int n = static_cast<int>(in.size());
  std::vector<double> base(n), got(n);
  f(in.data(), base.data(), n, VecIsa::sse2);
  for (int i = 0; i < n; ++i) ASSERT_LE(ulps(base[i], ref(in[i])), 2.0) << "x = " << in[i];
  for (VecIsa isa : {VecIsa::avx, VecIsa::avx512}) {
    if (!vec_isa_supported(isa)) continue;
    for (int len : {n, n - 1, n - 2, n - 3, n - 5, n - 7, 1}) {
      std::fill(got.begin(), got.end(), 0.0);
      f(in.data(), got.data(), len, isa);
      ASSERT_EQ(std::memcmp(got.data(), base.data(), sizeof(double) * len), 0)
          << "isa " << static_cast<int>(isa) << " len " << len;
    }
  }
}

TEST(SimVectorMath, EveryExtensionGivesTheSse2Bits) {
  const int n = 4099;
  check_unary(
      vec_log, [](double x) { return std::log(x); }, inputs(1e-300, 1e300, true, n, 1));
  check_unary(
      vec_log, [](double x) { return std::log(x); }, inputs(0x1.0p-33, 1.0, false, n, 2));
  check_unary(
      vec_log1p, [](double x) { return std::log1p(x); }, inputs(1e-30, 1e30, true, n, 3));
  check_unary(
      vec_log1p, [](double x) { return std::log1p(x); }, inputs(-0.999, 1.0, false, n, 4));
  check_unary(
      vec_exp, [](double x) { return std::exp(x); }, inputs(-700, 700, false, n, 5));
  check_unary(
      vec_exp, [](double x) { return std::exp(x); }, inputs(-40, 5, false, n, 6));
  const std::vector<double> a = inputs(-1.0, 1.0, false, n, 7);
  std::vector<double> s0(n), c0(n), s(n), c(n);
  vec_sincospi(a.data(), s0.data(), c0.data(), n, VecIsa::sse2);
  for (int i = 0; i < n; ++i) {
    ASSERT_NEAR(s0[i], std::sin(M_PI * a[i]), 4e-16);
    ASSERT_NEAR(c0[i], std::cos(M_PI * a[i]), 4e-16);
  }
  for (VecIsa isa : {VecIsa::avx, VecIsa::avx512}) {
    if (!vec_isa_supported(isa)) continue;
    for (int len : {n, n - 1, n - 2, n - 3, 1}) {
      vec_sincospi(a.data(), s.data(), c.data(), len, isa);
      ASSERT_EQ(std::memcmp(s.data(), s0.data(), sizeof(double) * len), 0);
      ASSERT_EQ(std::memcmp(c.data(), c0.data(), sizeof(double) * len), 0);
    }
  }
  std::printf("widest vector extension here: %d (0 sse2, 1 avx, 2 avx512)\n",
              static_cast<int>(best_vec_isa()));
}

TEST(SimVectorMath, PhiloxBlocksEqualRngBits) {
  // Blocks of every length up to 40 (AVX2 passes and scalar tails), counters that wrap past
  // 2^32, two keys: the words of Rng::bits(a, k, purpose), wide and forced scalar.
  for (const auto& [seed, rep] :
       {std::pair<std::uint32_t, std::uint32_t>{1, 0}, {0xFFFFFFFFu, 77}}) {
    const Rng rng(seed, rep);
    for (std::uint32_t first : {0u, 12345u, 0xFFFFFFF0u}) {
      for (int count = 0; count <= 40; ++count) {
        for (bool wide : {true, false}) {
          PhiloxBlock b;
          b.k0 = rng.key()[0];
          b.k1 = rng.key()[1];
          b.first = first;
          b.c1 = 321;
          b.c2 = static_cast<std::uint32_t>(Purpose::los);
          std::vector<std::uint32_t> w(4 * 40 + 4, 0);
          philox_block(b, count, w.data(), w.data() + 40, w.data() + 80, w.data() + 120, wide);
          for (int q = 0; q < count; ++q) {
            const auto want = rng.bits(first + static_cast<std::uint32_t>(q), 321, Purpose::los);
            for (int j = 0; j < 4; ++j) ASSERT_EQ(w[40 * j + q], want[j]) << count << " " << q;
          }
        }
      }
    }
  }
}

}  // namespace
}  // namespace mfswarm::detail
