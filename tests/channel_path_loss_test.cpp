// Channel: path losses, LOS probability and shadowing stds against the reference vectors of
// tests/data/ (all three models) and UMi-AV against cases derived by hand from 3GPP TR 36.777
// Table B-2 (UMa-AV and RMa-AV: channel_models_test.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "mfswarm/channel/channel.hpp"
#include "support/test_support.hpp"

namespace mfswarm {
// Outside the anonymous namespace: gcc flags a fixture (and its parameter) there once the
// file is part of a unity build (-Wsubobject-linkage).
struct VectorFile {
  const char* file;
  ChannelScenario scenario;
  int rows;
  double rel;        // relative tolerance of every column [-]
  double half_db;    // half a printed digit of d3D, the losses and P_LOS (0: rel only)
  double half_rate;  // of the rates [bit/s]
};

class ChannelReference : public ::testing::TestWithParam<VectorFile> {};

namespace {

// The paper's link: fc = 2 GHz, Pu = 23 dBm, N0 = -173 dBm/Hz, B = 200 kHz, user on the ground.
ChannelParams paper_link(double h, ChannelScenario m = ChannelScenario::umi_av) {
  ChannelParams c = ChannelParams::from(paper_defaults());
  c.scenario = m;
  c.altitude = h;
  return c;
}

// |got - want| within `rel` relative, or within half a unit of the file's last printed digit.
void expect_close(double got, double want, double rel, double half_ulp, const std::string& what) {
  const double tol = std::max(rel * std::abs(want), half_ulp);
  EXPECT_NEAR(got, want, tol) << what;
}

// One reference file of tests/data/ and how exactly it was printed.

// A CSV with '#' comments and a header line naming the columns; rows as maps from the names.
std::vector<std::map<std::string, double>> read_vectors(const std::filesystem::path& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << "missing " << path.string();
  std::vector<std::string> names;
  std::vector<std::map<std::string, double>> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::stringstream ss(line);
    std::string cell;
    if (names.empty()) {
      while (std::getline(ss, cell, ',')) names.push_back(cell);
      continue;
    }
    std::map<std::string, double> row;
    for (std::size_t k = 0; std::getline(ss, cell, ','); ++k)
      if (k < names.size()) row[names[k]] = std::stod(cell);
    EXPECT_EQ(row.size(), names.size()) << line;
    rows.push_back(row);
  }
  return rows;
}

}  // namespace

// UMi-AV (supplied with mfswarm's specification) prints d3D, path losses and P_LOS with 6 decimals
// and rates with 3: each column must match to relative 1e-9, or to the rounding of its printed
// digits where that is coarser (5e-7 on the 6-decimal columns; 5e-4 bit/s is below 1e-9 of every
// rate). UMa-AV and RMa-AV (scripts/channel_reference.py) print 12 significant digits: relative
// 1e-11 on every column, including the `3gpp` shadowing stds.
TEST_P(ChannelReference, MatchesVectors) {
  const VectorFile& f = GetParam();
  const auto rows = read_vectors(test::data_dir() / f.file);
  ASSERT_EQ(static_cast<int>(rows.size()), f.rows);
  for (const auto& v : rows) {
    ChannelParams c = paper_link(v.at("h_m"), f.scenario);
    const LinkBudget b = link_budget(c, v.at("d2d_m"));
    const std::string at = "h=" + std::to_string(v.at("h_m")) + " d2d=" + std::to_string(b.d2d);
    expect_close(b.d3d, v.at("d3d_m"), f.rel, f.half_db, "d3d " + at);
    expect_close(b.pl_los_db, v.at("pl_los_db"), f.rel, f.half_db, "pl_los " + at);
    expect_close(b.pl_nlos_db, v.at("pl_nlos_db"), f.rel, f.half_db, "pl_nlos " + at);
    expect_close(b.p_los, v.at("p_los"), f.rel, f.half_db, "p_los " + at);
    expect_close(link_rate(c, b.pl_los_db, 1.0), v.at("rate_los_bps"), f.rel, f.half_rate,
                 "rate_los " + at);
    expect_close(link_rate(c, b.pl_nlos_db, 1.0), v.at("rate_nlos_bps"), f.rel, f.half_rate,
                 "rate_nlos " + at);
    if (v.count("sigma_los_db")) {
      c.shadowing = ShadowingModel::tgpp;
      const LinkBudget t = link_budget(c, b.d2d);
      expect_close(t.sigma_los_db, v.at("sigma_los_db"), f.rel, 0.0, "sigma_los " + at);
      expect_close(t.sigma_nlos_db, v.at("sigma_nlos_db"), f.rel, 0.0, "sigma_nlos " + at);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Models, ChannelReference,
    ::testing::Values(
        VectorFile{"channel_umi_av_vectors.csv", ChannelScenario::umi_av, 12, 1e-9, 5e-7, 5e-4},
        VectorFile{"channel_uma_av_vectors.csv", ChannelScenario::uma_av, 78, 1e-11, 0.0, 0.0},
        VectorFile{"channel_rma_av_vectors.csv", ChannelScenario::rma_av, 104, 1e-11, 0.0, 0.0}),
    [](const auto& info) {
      return std::string(channel_validity(info.param.scenario).name).substr(0, 3);
    });

// h = 30 m: 294.05 log10(30) - 432.94 = -0.61 < 18, so d1 = 18 m binds, and
// p1 = 233.98 log10(30) - 0.95 = 344.6668 m. At d2D = 36 m: P_LOS = 1/2 + e^(-36/p1)/2.
TEST(ChannelLos, DistanceD1BindsAtLowAltitude) {
  const ChannelParams c = paper_link(30.0);
  EXPECT_EQ(link_budget(c, 17.999).p_los, 1.0);
  EXPECT_EQ(link_budget(c, 18.0).p_los, 1.0);
  EXPECT_NEAR(link_budget(c, 36.0).p_los, 0.950410507371040519, 1e-14);
}

// h = 100 m: d1 = 294.05 * 2 - 432.94 = 155.16 m. P_LOS is 1 up to d1 and continuous there:
// d1/d2D + e^(-d2D/p1)(1 - d1/d2D) -> 1 as d2D -> d1.
TEST(ChannelLos, ProbabilityIsContinuousAtD1AndStaysInUnitInterval) {
  const ChannelParams c = paper_link(100.0);
  const double d1 = 155.16;
  EXPECT_EQ(link_budget(c, d1 * (1 - 1e-12)).p_los, 1.0);
  EXPECT_NEAR(link_budget(c, d1 * (1 + 1e-9)).p_los, 1.0, 1e-9);
  EXPECT_LT(link_budget(c, d1 * 1.01).p_los, 1.0);
  for (double h : {22.6, 50.0, 100.0, 200.0, 300.0}) {
    const ChannelParams ch = paper_link(h);
    double prev = 1.0;
    for (double d = 0.0; d <= 4000.0; d += 5.0) {
      const double p = link_budget(ch, d).p_los;
      EXPECT_GE(p, 0.0);
      EXPECT_LE(p, 1.0);
      EXPECT_LE(p, prev + 1e-15) << "h=" << h << " d2d=" << d;  // non-increasing in d2D
      prev = p;
    }
  }
}

TEST(ChannelPathLoss, IncreasesWithDistanceAndNlosIsNeverBelowLos) {
  for (double h : {22.6, 50.0, 100.0, 200.0, 300.0}) {
    const ChannelParams c = paper_link(h);
    LinkBudget prev = link_budget(c, 0.0);
    for (double d = 1.0; d <= 4000.0; d += 7.0) {
      const LinkBudget b = link_budget(c, d);
      EXPECT_GT(b.d3d, prev.d3d);
      EXPECT_GT(b.pl_los_db, prev.pl_los_db) << "h=" << h << " d2d=" << d;
      EXPECT_GT(b.pl_nlos_db, prev.pl_nlos_db) << "h=" << h << " d2d=" << d;
      EXPECT_GE(b.pl_nlos_db, b.pl_los_db);
      prev = b;
    }
  }
}

// User at 290 m under a UAV at 300 m, d2D = 0: d3D = 10 m. Free space 20 log10(40 pi 10 2 / 3)
// = 58.46237 dB beats 30.9 + (22.25 - 0.5 log10 300) + 20 log10 2 = 57.93204 dB, so the bound
// binds.
TEST(ChannelPathLoss, FreeSpaceBoundBindsAtShortRange) {
  ChannelParams c = paper_link(300.0);
  c.user_height = 290.0;
  const LinkBudget b = link_budget(c, 0.0);
  EXPECT_NEAR(b.d3d, 10.0, 1e-12);
  EXPECT_NEAR(b.pl_los_db, 58.4623720993283, 1e-11);
}

// d3D = 0.5 m: the NLOS formula 32.4 + (43.2 - 7.6 log10 300) log10 0.5 + 20 log10 2 = 31.08333 dB
// falls below PL_LOS (the free-space 32.44177 dB), so PL_NLOS = PL_LOS.
TEST(ChannelPathLoss, NlosMaxBindsWhenItsFormulaFallsBelowLos) {
  ChannelParams c = paper_link(300.0);
  c.user_height = 299.5;
  const LinkBudget b = link_budget(c, 0.0);
  EXPECT_NEAR(b.pl_los_db, 32.4417721860487, 1e-11);
  EXPECT_EQ(b.pl_nlos_db, b.pl_los_db);
}

// `paper`: one sigma for both states. `3gpp`: LOS max(5 e^(-0.01 h), 2) dB, NLOS 8 dB;
// h = 50 m gives 5 e^(-0.5) = 3.0326533 dB; h = 100 m gives 5/e = 1.84 < 2, so 2 dB.
TEST(ChannelShadowing, PaperAndTgppStds) {
  ChannelParams c = paper_link(50.0);
  c.shadow_sigma_db = 6.5;
  EXPECT_EQ(link_budget(c, 10.0).sigma_los_db, 6.5);
  EXPECT_EQ(link_budget(c, 10.0).sigma_nlos_db, 6.5);
  c.shadowing = ShadowingModel::tgpp;
  EXPECT_NEAR(link_budget(c, 10.0).sigma_los_db, 3.03265329856316712, 1e-14);
  EXPECT_EQ(link_budget(c, 10.0).sigma_nlos_db, 8.0);
  c.altitude = 100.0;
  EXPECT_EQ(link_budget(c, 10.0).sigma_los_db, 2.0);
  c.altitude = 300.0;
  EXPECT_EQ(link_budget(c, 10.0).sigma_los_db, 2.0);
}

}  // namespace mfswarm
