// Every kind of output file opens in xarray (engine h5netcdf) group by group, with named
// dimensions and units: scripts/check_xarray.py over a line policy and run, a plane policy and
// run, a sweep index and its points (a grid, and one key with --keep-policies) and a tune file.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "support/test_support.hpp"

namespace mfswarm {
namespace {

using test::run_mfswarm;
using test::TempDir;

std::string config(const char* name) { return (test::source_dir() / "configs" / name).string(); }

void expect_runs(const std::vector<std::string>& args) {
  const auto r = run_mfswarm(args);
  ASSERT_EQ(r.exit_code, 0) << args.front() << ": " << r.err;
}

// The .h5 files of a sweep's points folder, in name order.
std::vector<std::string> point_files(const std::filesystem::path& folder) {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(folder))
    if (e.path().extension() == ".h5") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

TEST(CliXarray, EveryGroupOfEveryOutputOpensWithNamedDimensionsAndUnits) {
  ASSERT_EQ(std::system("/usr/bin/python3 -c 'import xarray, h5netcdf' > /dev/null 2>&1"), 0)
      << "Debian's python3-xarray and python3-h5netcdf are missing; run scripts/setup.sh";
  TempDir dir;
  const std::string quick = config("quick.yaml");
  std::vector<std::string> files;
  auto out = [&](const char* name) {
    files.push_back((dir / name).string());
    return files.back();
  };

  // The line: a run with snapshots, and its policy.
  const std::string line_policy = out("line_policy.h5");
  expect_runs({"run", "--config", quick, "--set", "sim.replications=2", "--set",
               "sim.snapshot_every=20", "-o", out("line_run.h5"), "--keep-policy", line_policy});
  // The plane on coarse cells over a short horizon.
  const std::string plane_policy = out("plane_policy.h5");
  expect_runs({"run", "--config", config("paper_plane.yaml"), "--set", "mfg.dx=10", "--set",
               "time.horizon=4", "--set", "mfg.table_every=1", "--set", "sim.replications=2",
               "--set", "sim.snapshot_every=10", "-o", out("plane_run.h5"), "--keep-policy",
               plane_policy});
  // Sweeps: the density overview and, with --keep-policies, the full tables.
  for (const bool keep : {false, true}) {
    const std::string name = keep ? "kept" : "overview";
    const std::string index = out(keep ? "kept.h5" : "overview.h5");
    std::vector<std::string> args{
        "sweep", "--config",           quick, "--key", "mfg.gamma", "--values", "1,10",
        "--set", "sim.replications=2", "-o",  index,   "--quiet"};
    if (keep) args.push_back("--keep-policies");
    if (!keep)  // a grid: its index holds the axes (grid/)
      args.insert(args.end(), {"--key", "channel.scenario", "--values", "umi_av,uma_av"});
    expect_runs(args);
    for (const std::string& p : point_files(dir / (name + ".points"))) files.push_back(p);
  }
  // A tune file: a short search on the line with the gust coupling, where gamma matters.
  const auto gust = dir / "quick_gust.yaml";
  test::write_file(gust, test::read_file(quick) +
                             "wind:\n  model: ou\n  theta: 10\n  sigma_u: 1\n"
                             "costs:\n  congestion: gust\n");
  expect_runs({"tune", "--config", gust.string(), "--set", "sim.replications=2", "--key",
               "mfg.gamma", "--range", "0.01:1000", "--target", "time_avg_collision_fraction=0.24",
               "-o", out("tuned.h5")});
  ASSERT_EQ(files.size(), 13u);  // 4 line and plane, 2 indices and 6 points, 1 tune

  std::string cmd = "/usr/bin/python3 " + (test::source_dir() / "scripts/check_xarray.py").string();
  for (const std::string& f : files) cmd += " " + f;
  cmd += " > " + (dir / "log").string() + " 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << test::read_file(dir / "log");
}

}  // namespace
}  // namespace mfswarm
