// The solver's team: pieces() hands out every index once, and BlockSums' sums have the same bits
// for any number of threads.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "mfswarm/mfg/workers.hpp"

namespace mfswarm {
namespace {

TEST(Workers, PiecesCoverEveryIndexOnceWhateverTheTeam) {
  for (int threads : {1, 2, 3}) {
    Workers w(threads);
    for (int count : {0, 1, 7, 8, 9, 150, 1001}) {
      std::vector<int> seen(static_cast<size_t>(count), 0);
      std::vector<int> member(static_cast<size_t>(count), -1);
      w.pieces(count, 4, [&](int begin, int end, int t) {
        if (threads > 1) {  // one thread runs the range in one call
          EXPECT_LE(end - begin, 4);
        }
        for (int i = begin; i < end; ++i) {
          ++seen[static_cast<size_t>(i)];
          member[static_cast<size_t>(i)] = t;
        }
      });
      for (int i = 0; i < count; ++i) {
        EXPECT_EQ(seen[static_cast<size_t>(i)], 1) << "threads " << threads << ", index " << i;
        EXPECT_GE(member[static_cast<size_t>(i)], 0);
        EXPECT_LT(member[static_cast<size_t>(i)], threads);
      }
    }
  }
}

TEST(Workers, BlockSumsHaveTheSameBitsForAnyTeamAndMatchTheBlockedReference) {
  // Terms of very different sizes, so that another order of the additions would change the bits.
  const size_t n = 3 * BlockSums::kBlock + 1234;
  std::vector<double> x(n);
  for (size_t i = 0; i < n; ++i)
    x[i] = std::sin(0.37 * static_cast<double>(i)) * std::pow(10.0, static_cast<double>(i % 17));
  // The reference: each block summed in index order, the blocks' sums added in block order.
  double ref[2] = {0.0, 0.0};
  for (size_t b0 = 0; b0 < n; b0 += BlockSums::kBlock) {
    double part[2] = {0.0, 0.0};
    for (size_t i = b0; i < std::min(n, b0 + BlockSums::kBlock); ++i) {
      part[0] += x[i];
      part[1] += x[i] * x[i];
    }
    ref[0] += part[0];
    ref[1] += part[1];
  }
  for (int threads : {1, 2, 3}) {
    Workers w(threads);
    BlockSums sums;
    for (int repeat = 0; repeat < 2; ++repeat) {  // the kept buffer starts from zero every call
      double total[2] = {0.0, 0.0};
      sums.run(&w, n, total, [&](size_t i0, size_t i1, double* part) {
        for (size_t i = i0; i < i1; ++i) {
          part[0] += x[i];
          part[1] += x[i] * x[i];
        }
      });
      EXPECT_EQ(total[0], ref[0]) << threads << " threads";
      EXPECT_EQ(total[1], ref[1]) << threads << " threads";
    }
  }
  // Without a team the blocks run inline, with the same bits.
  BlockSums inline_sums;
  double total[2] = {0.0, 0.0};
  inline_sums.run(nullptr, n, total, [&](size_t i0, size_t i1, double* part) {
    for (size_t i = i0; i < i1; ++i) {
      part[0] += x[i];
      part[1] += x[i] * x[i];
    }
  });
  EXPECT_EQ(total[0], ref[0]);
  EXPECT_EQ(total[1], ref[1]);
}

}  // namespace
}  // namespace mfswarm
