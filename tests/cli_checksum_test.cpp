// Data that was read is data that was written, end to end: a policy whose velocity was damaged on
// disk is refused by `simulate` (exit 2, naming the file and the dataset, writing nothing) at
// every compression level and writer; `info --verify` finds damage in fields that no command
// reads, in a file and in a sweep's point files; files written before checksums still fly as
// before and are reported as unchecked.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "damage.hpp"
#include "mfswarm/io/h5.hpp"
#include "mfswarm/io/sweep_store.hpp"
#include "support/test_support.hpp"

namespace mfswarm {
namespace {

namespace fs = std::filesystem;
using test::cat;
using test::contains;
using test::quick;
using test::run_mfswarm;
using test::TempDir;

std::vector<std::string> fly_policy(const std::string& policy, const std::string& out) {
  return {"simulate", "--config",           quick(),   "--policy", policy,
          "--set",    "sim.replications=2", "--quiet", "-o",       out};
}

TEST(CliChecksum, ADamagedVelocityIsRefusedAtEveryCompressionLevel) {
  // Levels 0 (the checksum alone), 1 and 9, through HDF5's filters (one thread) and the parallel
  // chunk writer (two); one bit flipped in the first, or else the second, of the velocity's two
  // chunks.
  TempDir dir;
  const std::string run = (dir / "run.h5").string();
  for (const char* level : {"0", "1", "9"})
    for (const char* threads : {"1", "2"}) {
      const std::string solved = (dir / cat({"p", level, threads, ".h5"})).string();
      ASSERT_EQ(
          run_mfswarm({"solve", "--config", quick(), "--set", cat({"output.compression=", level}),
                       "--threads", threads, "--quiet", "-o", solved})
              .exit_code,
          0);
      ASSERT_EQ(run_mfswarm(fly_policy(solved, run)).exit_code, 0);  // whole, it flies
      fs::remove(run);
      for (hsize_t chunk : {0, 1}) {
        const std::string policy = (dir / "damaged.h5").string();
        fs::copy_file(solved, policy, fs::copy_options::overwrite_existing);
        ASSERT_TRUE(test::damage_dataset(policy, "velocity", chunk)) << solved << " " << chunk;
        const auto r = run_mfswarm(fly_policy(policy, run));
        EXPECT_EQ(r.exit_code, 2) << r.err;
        EXPECT_TRUE(contains(r.err, cat({policy, ": /velocity: "}))) << r.err;
        EXPECT_TRUE(contains(r.err, "do not match their checksum")) << r.err;
        EXPECT_FALSE(fs::exists(run)) << "a run was written from a damaged policy";
      }
    }
}

TEST(CliChecksum, ADamagedAttributeFailsItsMetadataChecksum) {
  // The HDF5 1.10 format checksums the attribute storage: a bit flipped in the policy's root
  // attribute a_m (the UAV's mass, which local control reads) is refused, not flown with. (Here
  // and not in the I/O tests because HDF5 1.10.8 leaks 424 bytes on the way, which the I/O tests'
  // sanitizer run would report: H5Aopen of an attribute whose storage fails its checksum.)
  TempDir dir;
  const std::string policy = (dir / "p.h5").string(), run = (dir / "run.h5").string();
  ASSERT_EQ(run_mfswarm({"solve", "--config", quick(), "--quiet", "-o", policy}).exit_code, 0);
  const double a_m = h5::File::open_read(policy).get_double("a_m");
  std::string bytes(sizeof a_m, '\0');
  std::memcpy(bytes.data(), &a_m, sizeof a_m);
  ASSERT_TRUE(test::damage_attribute(policy, "a_m", bytes));
  const auto r = run_mfswarm(fly_policy(policy, run));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, cat({policy, ": / attribute"}))) << r.err;
  EXPECT_TRUE(contains(r.err, "do not match their checksum")) << r.err;
  EXPECT_FALSE(fs::exists(run));
  const auto v = run_mfswarm({"info", "--verify", policy});
  EXPECT_EQ(v.exit_code, 2);
  EXPECT_TRUE(contains(v.err, "checksum")) << v.err;
}

TEST(CliChecksum, ThePolicyInsideARunFileIsCheckedToo) {
  TempDir dir;
  const std::string run = (dir / "run.h5").string(), out = (dir / "again.h5").string();
  ASSERT_EQ(
      run_mfswarm({"run", "--config", quick(), "--set", "sim.replications=2", "--quiet", "-o", run})
          .exit_code,
      0);
  ASSERT_TRUE(test::damage_dataset(run, "policy/velocity"));
  const auto r = run_mfswarm(fly_policy(run, out));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, cat({run, ": /policy/velocity: "}))) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(CliChecksum, VerifyFindsDamageInAFieldNoCommandReads) {
  // A nash file's per-replication rows: `info` reads only the per-size columns, so it still
  // prints the file; --verify reads everything and names the damaged dataset.
  TempDir dir;
  const std::string nash = (dir / "nash.h5").string();
  ASSERT_EQ(run_mfswarm({"nash", "--config", quick(), "--sizes", "4,16", "--replications", "4",
                         "--quiet", "-o", nash})
                .exit_code,
            0);
  const auto whole = run_mfswarm({"info", "--verify", nash});
  EXPECT_EQ(whole.exit_code, 0) << whole.err;
  EXPECT_TRUE(contains(whole.out, "whole (every checksum matched)")) << whole.out;
  ASSERT_TRUE(test::damage_dataset(nash, "rows"));
  EXPECT_EQ(run_mfswarm({"info", nash}).exit_code, 0);  // nothing it reads is damaged
  const auto r = run_mfswarm({"info", "--verify", nash});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.out, "1 damaged")) << r.out;
  EXPECT_TRUE(contains(r.err, cat({nash, ": /rows: damaged"}))) << r.err;
  EXPECT_TRUE(contains(r.err, "do not match their checksum")) << r.err;
}

TEST(CliChecksum, VerifyOfASweepIndexReadsItsPointFiles) {
  TempDir dir;
  const std::string out = (dir / "s.h5").string();
  ASSERT_EQ(run_mfswarm({"sweep", "--config", quick(), "--key", "mfg.gamma", "--values", "1,10",
                         "--set", "sim.replications=3", "--quiet", "-o", out})
                .exit_code,
            0);
  const auto whole = run_mfswarm({"info", "--verify", out});
  EXPECT_EQ(whole.exit_code, 0) << whole.err;
  EXPECT_EQ(std::count(whole.out.begin(), whole.out.end(), '\n'), 3) << whole.out;  // index + 2
  const std::string point = io::point_path(out, "001_default_mfg.gamma=10");
  ASSERT_TRUE(test::damage_dataset(point, "run/series/mean_speed/per_replication"));
  const auto r = run_mfswarm({"info", "--verify", out});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, cat({point, ": /run/series/mean_speed/per_replication: damaged"})))
      << r.err;
}

TEST(CliChecksum, APolicyWrittenWithoutChecksumsFliesAsBefore) {
  // The storage of mfswarm before checksums (HDF5's defaults: the earliest file format,
  // contiguous, unfiltered), made by HDF5's h5repack from a current policy: it flies to the same
  // run, bit for bit, and --verify says that it carries no checksums.
  TempDir dir;
  const std::string now = (dir / "now.h5").string(), old = (dir / "old.h5").string();
  ASSERT_EQ(run_mfswarm({"solve", "--config", quick(), "--quiet", "-o", now}).exit_code, 0);
  ASSERT_EQ(
      test::run_program("/usr/bin/h5repack", {"-f", "NONE", "-l", "CONTI", now, old}).exit_code, 0);
  const std::string a = (dir / "a.h5").string(), b = (dir / "b.h5").string();
  ASSERT_EQ(run_mfswarm(fly_policy(now, a)).exit_code, 0);
  ASSERT_EQ(run_mfswarm(fly_policy(old, b)).exit_code, 0);
  const h5::File fa = h5::File::open_read(a), fb = h5::File::open_read(b);
  for (const char* d : {"series/collision_fraction/per_replication", "series/mean_x/mean",
                        "series/energy_per_bit_swarm/mean", "collision_fraction_mf"})
    EXPECT_EQ(fa.open_dataset(d).read_double(), fb.open_dataset(d).read_double()) << d;
  const auto v = run_mfswarm({"info", "--verify", old});
  EXPECT_EQ(v.exit_code, 0) << v.err;
  EXPECT_TRUE(contains(v.out, "carry no checksum")) << v.out;
}

}  // namespace
}  // namespace mfswarm
