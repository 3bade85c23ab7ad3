// `mfswarm tune` end to end on configs/quick.yaml with the gust coupling, and the
// equal-reliability (`match:`) sweep end to end.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>

#include "mfswarm/core/error.hpp"
#include "mfswarm/io/atomic.hpp"
#include "mfswarm/io/h5.hpp"
#include "mfswarm/io/run_file.hpp"
#include "study_match_block.hpp"
#include "support/test_support.hpp"

namespace mfswarm {
namespace {

using test::run_mfswarm;
using test::TempDir;

// quick.yaml with the gust coupling of configs/paper_gust.yaml.
std::string quick_gust_file(const TempDir& dir) {
  const auto path = dir / "quick_gust.yaml";
  test::write_file(path, test::read_file(test::source_dir() / "configs/quick.yaml") +
                             "wind:\n  model: ou\n  theta: 10\n  sigma_u: 1\n"
                             "costs:\n  congestion: gust\n");
  return path.string();
}

std::vector<double> doubles(const h5::Group& g, const std::string& name) {
  return g.open_dataset(name).read_double();
}

size_t files_in(const TempDir& dir) {
  size_t n = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir.path())) ++n;
  return n;
}

TEST(IntegrationTune, FindsTheGammaThatMeetsTheTargetAndVerifiesItBySimulation) {
  TempDir dir;
  const std::string cfg = quick_gust_file(dir);
  const auto out = (dir / "tuned.h5").string();
  const auto r = run_mfswarm({"tune", "--config", cfg, "--key", "mfg.gamma", "--range", "0.01:1000",
                              "--target", "time_avg_collision_fraction=0.24", "-o", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("verify: simulated"), std::string::npos) << r.out;
  const h5::File f = h5::File::open_read(out);
  EXPECT_EQ(io::read_kind(f), "tune");
  const double mf = f.get_double("mf_metric"), value = f.get_double("value");
  EXPECT_NEAR(mf, 0.24, 1e-3);  // the acceptance; the search's own tolerance is 1e-4
  EXPECT_NEAR(mf, 0.24, 1e-4);
  EXPECT_GT(value, 0.01);
  EXPECT_LT(value, 1000.0);
  // The stored run's MF prediction gives the same metric (quick.yaml counts every step).
  const RunResult run = io::read_run(f.open_group("run"));
  double sum = 0.0;
  for (double c : run.collision_fraction_mf) sum += c;
  EXPECT_NEAR(sum / run.collision_fraction_mf.size(), mf, 1e-12);
  // The simulated metric with its 95% CI contains the MF prediction (seeded: sim.seed of quick).
  const double sim = f.get_double("sim_metric"), ci = f.get_double("sim_metric_ci95");
  EXPECT_EQ(f.get_int("verified"), 1);
  EXPECT_LE(std::abs(sim - mf), ci);
  EXPECT_NEAR(sim, run.find_summary("time_avg_collision_fraction")->mean, 1e-12);
  // The history ends at the chosen value; its policy is the one stored.
  const std::vector<double> hv = doubles(f.open_group("history"), "value");
  const std::vector<double> hm = doubles(f.open_group("history"), "metric");
  ASSERT_GE(hv.size(), 3u);
  EXPECT_EQ(hv.back(), value);
  EXPECT_EQ(hm.back(), mf);
  EXPECT_EQ(hv[0], 0.01);  // bracketing starts at the range's ends
  EXPECT_EQ(hv[1], 1000.0);
  EXPECT_NE(f.get_string("config").find("gamma: " + f.get_string("value_text")), std::string::npos);
  EXPECT_TRUE(f.has_group("policy"));
  EXPECT_GT(f.get_double("energy_floor"), 0.0);  // the floor at the root; w_e > 0: no ceiling
  EXPECT_EQ(f.get_string("energy_floor_units"), "J/bit");
  EXPECT_FALSE(f.has_attribute("saving_ceiling"));
  // `simulate --policy tuned.h5` reads its policy.
  const auto again =
      run_mfswarm({"simulate", "--config", cfg, "--set", "mfg.gamma=" + f.get_string("value_text"),
                   "--policy", out, "-o", (dir / "again.h5").string(), "--quiet"});
  EXPECT_EQ(again.exit_code, 0) << again.err;
  const auto info = run_mfswarm({"info", out});
  EXPECT_EQ(info.exit_code, 0) << info.err;
  EXPECT_NE(info.out.find("tune:      mfg.gamma = " + f.get_string("value_text")),
            std::string::npos)
      << info.out;
  EXPECT_NE(info.out.find("floor:     energy per bit >= "), std::string::npos) << info.out;
}

TEST(IntegrationTune, SameInputsGiveTheSameSearchHistory) {
  TempDir dir;
  const std::string cfg = quick_gust_file(dir);
  std::vector<std::vector<double>> values, metrics, iterations;
  for (const char* threads : {"1", "2"}) {
    const auto out = (dir / (std::string("t") + threads + ".h5")).string();
    const auto r = run_mfswarm({"tune", "--config", cfg, "--key", "mfg.gamma", "--range",
                                "0.01:1000", "--target", "final_collision_fraction=0.23",
                                "--threads", threads, "-o", out, "--quiet"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const h5::File f = h5::File::open_read(out);
    const h5::Group h = f.open_group("history");
    values.push_back(doubles(h, "value"));
    metrics.push_back(doubles(h, "metric"));
    std::vector<double> it;
    for (std::int64_t n : h.open_dataset("iterations").read_int()) it.push_back(double(n));
    iterations.push_back(it);
  }
  EXPECT_EQ(values[0], values[1]);  // bit for bit
  EXPECT_EQ(metrics[0], metrics[1]);
  EXPECT_EQ(iterations[0], iterations[1]);
}

TEST(IntegrationTune, AnUnreachableTargetNamesTheClosestValueAndWritesNothing) {
  TempDir dir;
  const std::string cfg = quick_gust_file(dir);
  const size_t before = files_in(dir);
  const auto out = (dir / "tuned.h5").string();
  // Below the floor: over 10 s the time-averaged fraction of quick.yaml stays above 0.22.
  const auto r =
      run_mfswarm({"tune", "--config", cfg, "--key", "mfg.gamma", "--range", "0.01:1000",
                   "--target", "time_avg_collision_fraction=0.15", "-o", out, "--quiet"});
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_NE(r.err.find("is not reachable with mfg.gamma in [0.01, 1000]"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("the closest achievable: mfg.gamma = 1000"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("2 d_s / L"), std::string::npos) << r.err;
  EXPECT_EQ(files_in(dir), before);  // no output, no temporary
  // Above the ceiling: the closest is the low end.
  const auto up =
      run_mfswarm({"tune", "--config", cfg, "--key", "mfg.gamma", "--range", "0.1:10", "--target",
                   "time_avg_collision_fraction=0.3", "-o", out, "--quiet"});
  EXPECT_EQ(up.exit_code, 4) << up.err;
  EXPECT_NE(up.err.find("the closest achievable: mfg.gamma = 0.1 "), std::string::npos) << up.err;
  EXPECT_EQ(files_in(dir), before);
}

TEST(Tune, BadInputFailsBeforeAnySolve) {
  TempDir dir;
  const auto out = (dir / "t.h5").string();
  const auto q = (test::source_dir() / "configs/quick.yaml").string();
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const std::vector<Case> cases = {
      {{"--key", "mfg.gamma", "--range", "0:10", "--target", "time_below=5"}, "0 < lo < hi"},
      {{"--key", "mfg.gamma", "--range", "10", "--target", "time_below=5"}, "is not lo:hi"},
      {{"--key", "mfg.gamma", "--range", "1:10", "--target", "collisions=0.1"},
       "unknown metric 'collisions'"},
      {{"--key", "mfg.gamma", "--range", "1:10", "--target", "0.1"}, "is not metric=value"},
      {{"--key", "costs.congestion", "--range", "1:10", "--target", "time_below=1"},
       "costs.congestion"},
      {{"--key", "mfg.gama", "--range", "1:10", "--target", "time_below=1"}, "mfg.gama"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args = {"tune", "--config", q, "-o", out, "--quiet"};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const auto r = run_mfswarm(args);
    EXPECT_EQ(r.exit_code, 2) << c.message << ": " << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(out));
}

// The matched sweep end to end: each matched baseline's MF metric meets its MF point's.
TEST(IntegrationSweepMatch, TunesEachBaselineToItsPointsMeanFieldMetric) {
  TempDir dir;
  const auto cfg = dir / "m.yaml";
  test::write_file(
      cfg, test::read_file(quick_gust_file(dir)) + test::match_block("      range: 0.01:1000\n"));
  const auto out = (dir / "m.h5").string();
  const auto r = run_mfswarm(
      {"sweep", "--config", cfg.string(), "--set", "sim.replications=4", "-o", out, "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const h5::File f = h5::File::open_read(out);
  for (const char* gamma : {"1", "10"}) {
    // Each point is its own file in the sweep folder, linked from the index.
    const std::string mf_name =
        std::string("00") + (gamma[1] ? "1" : "0") + "_gust_mfg.gamma=" + gamma;
    const h5::Group mf = f.open_group("points/" + mf_name);
    const h5::Group b = f.open_group(std::string("points/00") + (gamma[1] ? "3" : "2") +
                                     "_gust_matched_mfg.gamma=" + gamma);
    EXPECT_EQ(b.get_string("matched_to"), mf_name);
    EXPECT_EQ(b.get_string("match_status"), "found");
    // The target is the MF point's own MF metric (quick.yaml counts every step).
    const RunResult run = io::read_run(mf.open_group("run"));
    double sum = 0.0;
    for (double c : run.collision_fraction_mf) sum += c;
    EXPECT_DOUBLE_EQ(b.get_double("match_target"), sum / run.collision_fraction_mf.size());
    EXPECT_NEAR(b.get_double("match_mf_metric"), b.get_double("match_target"), 1e-4);
    EXPECT_NE(b.get_string("overrides")
                  .find("mfg.gamma=" + b.open_group("tune").get_string("value_text")),
              std::string::npos);
    EXPECT_TRUE(b.has_dataset("tune/history/value"));
    // The energy-per-bit floor at both roots; the ceiling only against the (w_e = 0) baseline.
    EXPECT_EQ(mf.get_double("energy_floor"), b.get_double("energy_floor"));
    EXPECT_EQ(b.get_string("energy_floor_units"), "J/bit");
    EXPECT_EQ(b.get_string("rate_best_units"), "bit/s");
    EXPECT_FALSE(mf.has_attribute("saving_ceiling"));
    EXPECT_GT(b.get_double("saving_ceiling"), 0.0);
    EXPECT_LT(b.get_double("saving_ceiling"), 0.2);
    EXPECT_EQ(b.get_string("saving_ceiling_units"), "1");
  }
  // The figures script reports claim 4 from the matched baselines and draws the Pareto figure.
  if (std::system("/usr/bin/python3 -c 'import numpy, h5py, matplotlib' 2>/dev/null") != 0)
    GTEST_SKIP() << "Debian's python3-numpy, python3-h5py, python3-matplotlib are not installed";
  const std::string cmd = "/usr/bin/python3 " +
                          (test::source_dir() / "scripts/figures.py").string() + " " + out + " " +
                          (dir / "fig").string() + " > " + (dir / "log").string() + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << test::read_file(dir / "log");
  EXPECT_GT(test::read_file(dir / "fig" / "fig5_pareto.png").size(), 10000u);
  const std::string claims = test::read_file(dir / "fig" / "claims.txt");
  EXPECT_NE(claims.find("(matched baseline, tuned to the MF prediction)"), std::string::npos)
      << claims;
  EXPECT_NE(test::read_file(dir / "fig" / "summary.md").find("saving_matched"), std::string::npos);
  EXPECT_NE(test::read_file(dir / "fig" / "summary.md").find("ceiling_matched"), std::string::npos);
  EXPECT_NE(claims.find("(ceiling "), std::string::npos) << claims;
  EXPECT_NE(claims.find("ceilings: every saving <= its ceiling"), std::string::npos) << claims;
}

}  // namespace
}  // namespace mfswarm
