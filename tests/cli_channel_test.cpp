// `mfswarm channel`: the printed table and CSV parse and match the channel library; bad flags
// exit with code 2.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "mfswarm/channel/channel.hpp"
#include "support/test_support.hpp"

namespace mfswarm {
namespace {

std::vector<double> split_numbers(const std::string& line, char sep) {
  std::vector<double> v;
  std::stringstream ss(line);
  std::string cell;
  if (sep == ' ') {
    while (ss >> cell) v.push_back(std::stod(cell));
  } else {
    while (std::getline(ss, cell, sep)) v.push_back(std::stod(cell));
  }
  return v;
}

// The library's figures of the paper's defaults at (h, d2d): d3D, PL_LOS, PL_NLOS, P_LOS,
// R_LOS, R_NLOS (g = 1, no shadowing), E[R].
std::vector<double> library_row(double h, double d2d,
                                ChannelScenario model = ChannelScenario::umi_av) {
  Scenario s = paper_defaults();
  s.channel.scenario = model;
  s.geometry.altitude = h;
  const ChannelParams c = ChannelParams::from(s);
  const LinkBudget b = link_budget(c, d2d);
  return {b.d3d,
          b.pl_los_db,
          b.pl_nlos_db,
          b.p_los,
          link_rate(c, b.pl_los_db, 1.0),
          link_rate(c, b.pl_nlos_db, 1.0),
          expected_rate(c, d2d)};
}

}  // namespace

// Text table: rows of d2D, d3D, PL_LOS, PL_NLOS, P_LOS and three rates in Mbit/s, printed with
// 3, 3, 4, 4, 6 and 6 decimals; each value must match the library within half its last digit.
TEST(CliChannel, TableMatchesLibrary) {
  const auto r = test::run_mfswarm({"channel", "--height", "300", "--d2d", "0,50,300"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::stringstream ss(r.out);
  std::string line;
  bool header = false;
  std::vector<std::vector<double>> rows;
  while (std::getline(ss, line)) {
    if (line.find("UMi-AV, h = 300 m") == 0) continue;
    if (line.find("d2D[m]") != std::string::npos) {
      header = true;
      EXPECT_NE(line.find("PL_LOS[dB]"), std::string::npos);
      EXPECT_NE(line.find("E[R][Mbit/s]"), std::string::npos);
      continue;
    }
    if (header && !line.empty()) rows.push_back(split_numbers(line, ' '));
  }
  ASSERT_TRUE(header) << r.out;
  ASSERT_EQ(rows.size(), 3u) << r.out;
  const double d2d[] = {0.0, 50.0, 300.0};
  const double half_digit[] = {5e-4, 5e-4, 5e-5, 5e-5, 5e-7, 5e-7, 5e-7, 5e-7};
  for (int i = 0; i < 3; ++i) {
    ASSERT_EQ(rows[i].size(), 8u);
    const std::vector<double> lib = library_row(300.0, d2d[i]);
    EXPECT_NEAR(rows[i][0], d2d[i], half_digit[0]);
    for (int k = 0; k < 7; ++k) {
      const double want = k >= 4 ? lib[k] / 1e6 : lib[k];  // rates printed in Mbit/s
      EXPECT_NEAR(rows[i][k + 1], want, half_digit[k + 1]) << "row " << i << " column " << k + 1;
    }
  }
}

// CSV: the scenario's YAML name, then numbers with 17 significant digits in bit/s, so every value
// matches the library to round-off. Rows run over scenarios, then heights, then distances.
void expect_csv_matches_library(const std::vector<std::string>& args,
                                const std::vector<std::string>& scenarios,
                                const std::vector<double>& heights, int distances, double step) {
  const auto r = test::run_mfswarm(args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::stringstream ss(r.out);
  std::string line;
  ASSERT_TRUE(std::getline(ss, line));
  EXPECT_EQ(line,
            "scenario,h_m,d2d_m,d3d_m,pl_los_db,pl_nlos_db,p_los,rate_los_bps,rate_nlos_bps,"
            "expected_rate_bps");
  const int per_scenario = static_cast<int>(heights.size()) * distances;
  int n = 0;
  while (std::getline(ss, line)) {
    const std::size_t comma = line.find(',');
    ASSERT_NE(comma, std::string::npos) << line;
    const int model = n / per_scenario;
    ASSERT_LT(model, static_cast<int>(scenarios.size())) << line;
    EXPECT_EQ(line.substr(0, comma), scenarios[model]);
    const std::vector<double> v = split_numbers(line.substr(comma + 1), ',');
    ASSERT_EQ(v.size(), 9u) << line;
    EXPECT_EQ(v[0], heights[(n % per_scenario) / distances]);
    EXPECT_EQ(v[1], step * (n % distances));
    const std::vector<double> lib = library_row(v[0], v[1], static_cast<ChannelScenario>(model));
    for (int k = 0; k < 7; ++k) EXPECT_NEAR(v[k + 2], lib[k], 1e-15 * std::abs(lib[k])) << line;
    ++n;
  }
  EXPECT_EQ(n, static_cast<int>(scenarios.size()) * per_scenario);
}

TEST(CliChannel, CsvMatchesLibrary) {
  expect_csv_matches_library({"channel", "--height", "100,300", "--d2d", "0:300:150", "--csv"},
                             {"umi_av"}, {100, 300}, 3, 150.0);
}

// Every model at once (`all`, in umi_av, uma_av, rma_av order), with the same columns.
TEST(CliChannel, CsvOfEveryScenario) {
  expect_csv_matches_library(
      {"channel", "--scenario", "all", "--height", "30,100.5", "--d2d", "0:4000:1000", "--csv"},
      {"umi_av", "uma_av", "rma_av"}, {30, 100.5}, 5, 1000.0);
}

// The text header names the selected models, each table its model and height.
TEST(CliChannel, TextNamesTheModels) {
  const auto one = test::run_mfswarm({"channel", "--scenario", "rma_av", "--height", "15"});
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_EQ(one.out.find("# 3GPP TR 36.777 Annex B RMa-AV: fc = 2 GHz"), 0u) << one.out;
  EXPECT_NE(one.out.find("\nRMa-AV, h = 15 m (shadowing std"), std::string::npos) << one.out;
  EXPECT_EQ(one.out.find("UMi-AV"), std::string::npos) << one.out;
  const auto two =
      test::run_mfswarm({"channel", "--scenario", "uma_av,umi_av", "--height", "50", "--d2d", "0"});
  ASSERT_EQ(two.exit_code, 0) << two.err;
  EXPECT_EQ(two.out.find("# 3GPP TR 36.777 Annex B UMa-AV, UMi-AV:"), 0u) << two.out;
  EXPECT_LT(two.out.find("\nUMa-AV, h = 50 m"), two.out.find("\nUMi-AV, h = 50 m")) << two.out;
  const auto config = test::run_mfswarm({"channel", "--set", "channel.scenario=uma_av"});
  ASSERT_EQ(config.exit_code, 0) << config.err;
  EXPECT_NE(config.out.find("\nUMa-AV, h = 300 m"), std::string::npos) << config.out;
}

// --set reaches the channel: 3GPP shadowing at h = 300 m has a 2 dB LOS std instead of the
// paper's 8 dB. The rate B log2(1 + g a0 10^(-L/10)) is convex in the loss L [dB] (a softplus),
// so the narrower shadowing gives the lower mean rate (Jensen).
TEST(CliChannel, SetOverridesTheShadowingModel) {
  const auto paper = test::run_mfswarm({"channel", "--height", "300", "--d2d", "100", "--csv"});
  const auto tgpp = test::run_mfswarm(
      {"channel", "--height", "300", "--d2d", "100", "--csv", "--set", "channel.shadowing=3gpp"});
  ASSERT_EQ(paper.exit_code, 0) << paper.err;
  ASSERT_EQ(tgpp.exit_code, 0) << tgpp.err;
  const auto last = [](const std::string& out) {
    const std::string row = out.substr(out.find('\n') + 1);  // scenario,h_m,...
    return split_numbers(row.substr(row.find(',') + 1), ',').back();
  };
  EXPECT_LT(last(tgpp.out), last(paper.out));
}

TEST(CliChannel, BadInputExitsWithCodeTwo) {
  struct Case {
    std::vector<std::string> args;
    std::string message;  // a part of stderr
  };
  const Case cases[] = {
      {{"channel", "--height", "500"}, "--height"},
      {{"channel", "--height", "22.5"}, "22.5 m < h <= 300 m"},
      {{"channel", "--scenario", "uma_av", "--height", "20"}, "--height"},
      {{"channel", "--scenario", "uma_av", "--height", "22.5"}, "UMa-AV model's range 22.5 m < h"},
      {{"channel", "--scenario", "rma_av", "--height", "10"}, "RMa-AV model's range 10 m < h"},
      {{"channel", "--scenario", "rma_av", "--height", "300.5"}, "--height"},
      {{"channel", "--scenario", "all", "--height", "15"}, "UMi-AV model's range 22.5 m < h"},
      {{"channel", "--scenario", "uma_av", "--d2d", "4001"}, "UMa-AV model's range 0 <= d2D"},
      {{"channel", "--scenario", "rma_av", "--d2d", "10001"}, "0 <= d2D <= 10000 m"},
      {{"channel", "--scenario", "umi"}, "'umi' is not a channel scenario"},
      {{"channel", "--scenario", "uma_av,"}, "--scenario"},
      {{"channel", "--height", "100,abc"}, "'abc' is not a number"},
      {{"channel", "--d2d", "5000"}, "0 <= d2D <= 4000 m"},
      {{"channel", "--d2d", "-1"}, "--d2d"},
      {{"channel", "--d2d", "0:300:-5"}, "step > 0"},
      {{"channel", "--d2d", "0:300"}, "start:stop:step"},
      {{"channel", "--no-such-flag"}, "no-such-flag"},
  };
  for (const Case& c : cases) {
    const auto r = test::run_mfswarm(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args.back() << "\n" << r.out << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args.back() << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << c.args.back() << ": " << r.out;
  }
}

TEST(CliChannel, HelpHasAnExample) {
  const auto r = test::run_mfswarm({"channel", "--help"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("mfswarm channel --height 300 --d2d 0:300:50"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--csv"), std::string::npos);
}

}  // namespace mfswarm
