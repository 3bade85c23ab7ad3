// run.h5: exact round trip of a RunResult, and a layout that h5py reads without the C++ code.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "io_fixtures.hpp"
#include "mfswarm/core/error.hpp"
#include "mfswarm/io/policy_file.hpp"
#include "mfswarm/io/run_file.hpp"
#include "support/test_support.hpp"

namespace mfswarm {
namespace {

// Equal element by element, NaN matching NaN.
void expect_same(const std::vector<double>& a, const std::vector<double>& b, const char* what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::isnan(a[i]))
      EXPECT_TRUE(std::isnan(b[i])) << what << "[" << i << "]";
    else
      EXPECT_EQ(a[i], b[i]) << what << "[" << i << "]";
}

void expect_run_eq(const RunResult& a, const RunResult& b, bool per_replication) {
  EXPECT_EQ(a.time.origin, b.time.origin);
  EXPECT_EQ(a.time.step, b.time.step);
  EXPECT_EQ(a.time.size, b.time.size);
  EXPECT_EQ(a.replications, b.replications);
  EXPECT_EQ(a.num_uavs, b.num_uavs);
  EXPECT_EQ(a.dims, b.dims);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.seconds, b.seconds);
  ASSERT_EQ(a.series.size(), b.series.size());
  for (std::size_t k = 0; k < a.series.size(); ++k) {
    const Series &s = a.series[k], &t = b.series[k];
    EXPECT_EQ(s.name, t.name);
    EXPECT_EQ(s.units, t.units);
    EXPECT_EQ(s.description, t.description);
    expect_same(s.mean, t.mean, "mean");
    expect_same(s.ci95, t.ci95, "ci95");
    if (per_replication)
      expect_same(s.per_replication, t.per_replication, "per_replication");
    else
      EXPECT_TRUE(t.per_replication.empty());
  }
  ASSERT_EQ(a.summaries.size(), b.summaries.size());
  for (std::size_t k = 0; k < a.summaries.size(); ++k) {
    const Summary &s = a.summaries[k], &t = b.summaries[k];
    EXPECT_EQ(s.name, t.name);
    EXPECT_EQ(s.units, t.units);
    EXPECT_EQ(s.description, t.description);
    expect_same(s.per_replication, t.per_replication, "summary");
    EXPECT_EQ(s.mean, t.mean);
    EXPECT_EQ(s.ci95, t.ci95);
    EXPECT_EQ(s.defined, t.defined);
  }
  ASSERT_EQ(a.counters.size(), b.counters.size());
  for (std::size_t k = 0; k < a.counters.size(); ++k) {
    EXPECT_EQ(a.counters[k].name, b.counters[k].name);
    EXPECT_EQ(a.counters[k].description, b.counters[k].description);
    EXPECT_EQ(a.counters[k].per_replication, b.counters[k].per_replication);
  }
  expect_same(a.collision_fraction_mf, b.collision_fraction_mf, "collision_fraction_mf");
  expect_same(a.snapshot_times, b.snapshot_times, "snapshot_times");
  EXPECT_EQ(a.snapshots, b.snapshots);
  ASSERT_EQ(a.profile.phases().size(), b.profile.phases().size());
  for (std::size_t i = 0; i < a.profile.phases().size(); ++i) {
    EXPECT_EQ(a.profile.phases()[i].name, b.profile.phases()[i].name);
    EXPECT_EQ(a.profile.phases()[i].seconds, b.profile.phases()[i].seconds);
    EXPECT_EQ(a.profile.phases()[i].calls, b.profile.phases()[i].calls);
  }
}

TEST(RunFile, RoundTripsEveryField) {
  test::TempDir dir;
  const std::string path = (dir / "run.h5").string();
  const RunResult r = test::make_run();
  io::save_run_file(path, r, {"sim:\n  seed: 1\n", "mfswarm simulate"}, nullptr, {0, true});
  expect_run_eq(r, io::load_run_file(path), true);
  const h5::File f = h5::File::open_read(path);
  EXPECT_EQ(f.get_string("kind"), "run");
  EXPECT_EQ(f.get_string("config"), "sim:\n  seed: 1\n");
  EXPECT_EQ(f.get_int("seed"), 4000000000);
  // The MF prediction carries the factor that turns it into E[(1/N^2) sum_i sum_{j != i}].
  EXPECT_EQ(f.open_dataset("collision_fraction_mf").get_double("finite_n_factor"), 0.75);  // N = 4
}

TEST(RunFile, PlaneRunWithoutPerReplicationSeriesAndWithCompression) {
  test::TempDir dir;
  const std::string path = (dir / "run.h5").string();
  RunResult r = test::make_run(4, 9, 5, 2);
  r.collision_fraction_mf.clear();
  io::save_run_file(path, r, {}, nullptr, {5, false});
  const RunResult back = io::load_run_file(path);
  expect_run_eq(r, back, false);
  EXPECT_FALSE(h5::File::open_read(path).has("collision_fraction_mf"));
  EXPECT_EQ(h5::File::open_read(path).open_dataset("snapshots/positions").shape(),
            (std::vector<hsize_t>{4, 2, 5, 2}));
}

TEST(RunFile, InconsistentSizesAreRefusedOnWriteAndLeaveNoFile) {
  test::TempDir dir;
  const std::string path = (dir / "run.h5").string();
  RunResult r = test::make_run();
  r.series[1].mean.pop_back();
  EXPECT_THROW(io::save_run_file(path, r, {}, nullptr, {}), h5::WriteError);
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(RunFile, APolicyFileIsNotARunFile) {
  test::TempDir dir;
  const std::string path = (dir / "p.h5").string();
  h5::File f = h5::File::create(path);
  f.set_string("software", "mfswarm");
  f.set_string("kind", "policy");
  f.close();
  try {
    io::load_run_file(path);
    FAIL() << "a policy file loaded as a run";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not a run file"), std::string::npos) << e.what();
  }
}

// The layout as a Python user sees it: names, shapes, units, dimension scales, summary attributes.
TEST(RunFile, ReadableWithH5py) {
  if (std::system("/usr/bin/python3 -c 'import h5py' > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "no /usr/bin/python3 with h5py";
  test::TempDir dir;
  const std::string path = (dir / "run.h5").string();
  const PolicyTable policy = test::make_policy(1);
  io::save_run_file(path, test::make_run(), {"a: 1\n", ""}, &policy, {4, true});
  const std::string script = R"PY(
import sys, h5py, numpy as np
f = h5py.File(sys.argv[1], "r")
assert f.attrs["software"] == "mfswarm" and f.attrs["kind"] == "run", dict(f.attrs)
assert f.attrs["replications"] == 3 and f.attrs["num_uavs"] == 4 and f.attrs["seed"] == 4000000000
s = f["series/collision_fraction"]
assert s["mean"].shape == (6,) and s["ci95"].shape == (6,) and s["per_replication"].shape == (3, 6)
assert s["per_replication"].dims[0][0].name == "/replication"
assert s["per_replication"].dims[1][0].name == "/time"
assert np.allclose(s["mean"][:], 0.1 * np.arange(6))
assert np.isnan(s["per_replication"][0, 1])
m = f["summaries/time_to_collision_free"]
assert m.attrs["units"] == "s" and m.attrs["defined"] == 2 and m.attrs["mean"] == 2.0
assert f["counters/clamped"][2] == 2**35
assert f["snapshots/positions"].dtype == np.float32 and f["snapshots/positions"].shape == (3, 2, 4, 1)
assert f["policy/velocity"].dims[0][0].name == "/policy/time"
assert f["policy"].attrs["status"] == "not_converged"
assert list(f["profile/phase"].asstr()[:]) == ["control", "collisions"]
missing = []
f.visititems(lambda n, o: missing.append(n) if isinstance(o, h5py.Dataset) and "units" not in o.attrs else None)
assert not missing, missing
print("ok")
)PY";
  test::write_file(dir / "check.py", script);
  const std::string cmd = "/usr/bin/python3 " + (dir / "check.py").string() + " " + path + " > " +
                          (dir / "out.txt").string() + " 2>&1";
  const int rc = std::system(cmd.c_str());
  EXPECT_EQ(rc, 0) << test::read_file(dir / "out.txt");
  EXPECT_EQ(test::read_file(dir / "out.txt"), "ok\n");
}

// Every group opens in xarray with named dimensions and units (scripts/check_xarray.py): a line
// run with its policy and a policy file, the same on the plane (vector fields, 2-D snapshots).
TEST(RunFile, EveryGroupOpensInXarray) {
  ASSERT_EQ(std::system("/usr/bin/python3 -c 'import xarray, h5netcdf' > /dev/null 2>&1"), 0)
      << "Debian's python3-xarray and python3-h5netcdf are missing; run scripts/setup.sh";
  test::TempDir dir;
  std::string cmd = "/usr/bin/python3 " + (test::source_dir() / "scripts/check_xarray.py").string();
  for (const int dims : {1, 2}) {
    const std::string path = (dir / ("run" + std::to_string(dims) + ".h5")).string();
    const PolicyTable policy = test::make_policy(dims);
    io::save_run_file(path, test::make_run(3, 6, 4, dims), {"a: 1\n", ""}, &policy, {4, true});
    const std::string policy_path = (dir / ("policy" + std::to_string(dims) + ".h5")).string();
    io::save_policy_file(policy_path, policy, {});
    cmd += " " + path + " " + policy_path;
  }
  cmd += " > " + (dir / "out.txt").string() + " 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << test::read_file(dir / "out.txt");
}

}  // namespace
}  // namespace mfswarm
