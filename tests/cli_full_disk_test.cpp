// Every writing command (solve, run, simulate, tune, sweep) on a full disk: exit 1, one error
// naming the output and the full disk, no crash, no temporary left; a sweep keeps its finished
// points and resumes once space returns. Needs a small tmpfs, so it mounts one where it may (root,
// mount(2) permitted) and skips otherwise.
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "mfswarm/io/h5.hpp"
#include "support/test_support.hpp"

namespace mfswarm {
namespace {

using test::quick;
namespace fs = std::filesystem;
using test::run_mfswarm;

// A 16 MiB tmpfs at a fresh folder, unmounted when the object dies.
class SmallDisk {
 public:
  SmallDisk() {
    if (geteuid() != 0) {
      why_ = "mounting a tmpfs needs root";
      return;
    }
    if (mount("tmpfs", dir_.path().c_str(), "tmpfs", 0, "size=16m") != 0) {
      why_ = "mount(2) of a tmpfs is not permitted here";
      return;
    }
    mounted_ = true;
  }
  ~SmallDisk() {
    if (mounted_) umount2(dir_.path().c_str(), MNT_DETACH);
  }
  SmallDisk(const SmallDisk&) = delete;
  SmallDisk& operator=(const SmallDisk&) = delete;
  bool mounted() const { return mounted_; }
  const std::string& why() const { return why_; }
  std::string operator/(const std::string& name) const { return (dir_ / name).string(); }
  // Fills the disk with `fill` until `free_kib` remain (write(2) stops at a full disk).
  void fill(std::size_t free_kib) const {
    std::ofstream out(dir_ / "fill", std::ios::binary | std::ios::app);
    const std::string block(1024, '\0');
    while (fs::space(dir_.path()).available > free_kib * 1024 && out.write(block.data(), 1024))
      out.flush();
  }
  void unfill() const { fs::remove(dir_ / "fill"); }
  std::vector<std::string> temporaries() const {
    std::vector<std::string> found;
    for (const auto& e : fs::recursive_directory_iterator(dir_.path()))
      if (e.path().filename().string().find(".tmp.") != std::string::npos)
        found.push_back(e.path().string());
    return found;
  }

 private:
  test::TempDir dir_;
  bool mounted_ = false;
  std::string why_;
};

// Every dataset below `a` equals its namesake below `b`, NaN for NaN; timings (attributes, the
// `profile` groups and `seconds` datasets) aside.
void expect_same_datasets(const h5::Group& a, const h5::Group& b) {
  for (const std::string& name : a.children()) {
    if (name == "profile" || name == "seconds") continue;
    SCOPED_TRACE(a.path() + "/" + name);
    ASSERT_TRUE(b.has(name));
    if (a.has_group(name)) {
      expect_same_datasets(a.open_group(name), b.open_group(name));
    } else if (a.has_dataset(name)) {
      const h5::Dataset x = a.open_dataset(name), y = b.open_dataset(name);
      if (x.kind() == h5::Kind::string)
        EXPECT_EQ(x.read_strings(), y.read_strings());
      else {
        const std::vector<double> u = x.read_double(), v = y.read_double();
        ASSERT_EQ(u.size(), v.size());
        for (std::size_t i = 0; i < u.size(); ++i)
          if (!(std::isnan(u[i]) && std::isnan(v[i]))) {
            EXPECT_EQ(u[i], v[i]) << "at " << i;
          }
      }
    }
  }
}

void expect_full_disk_failure(const test::CommandResult& r, const std::string& output,
                              const SmallDisk& disk) {
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("the disk is full"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(output), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("HDF5"), std::string::npos) << r.err;
  EXPECT_TRUE(disk.temporaries().empty()) << disk.temporaries().front();
}

TEST(CliFullDisk, EveryWritingCommandFailsCleanlyAndASweepResumes) {
  const SmallDisk disk;
  if (!disk.mounted()) GTEST_SKIP() << disk.why();
  disk.fill(60);
  for (const std::vector<std::string>& cmd : std::vector<std::vector<std::string>>{
           {"solve", "--config", quick(), "-o", disk / "p.h5"},
           {"run", "--config", quick(), "--set", "sim.replications=2", "-o", disk / "r.h5"},
           {"simulate", "--config", quick(), "--set", "sim.control=none", "--set",
            "sim.replications=2", "-o", disk / "s.h5"},
           {"tune", "--config", quick(), "--set", "costs.congestion=gust", "--set",
            "sim.replications=2", "--key", "mfg.gamma", "--range", "0.01:1000", "--target",
            "time_avg_collision_fraction=0.251", "-o", disk / "t.h5"},
           // 4000 replications: rows of 96 kB, more than the disk has left.
           {"nash", "--config", quick(), "--sizes", "4", "--replications", "4000", "-o",
            disk / "n.h5"}}) {
    SCOPED_TRACE(cmd[0]);
    expect_full_disk_failure(run_mfswarm(cmd), cmd.back(), disk);
    EXPECT_FALSE(fs::exists(cmd.back()));
  }
  // A sweep stops at the full disk, keeps what it finished, and resumes to the same data.
  const std::string study = (test::source_dir() / "configs/study_quick.yaml").string();
  const std::string out = disk / "sw.h5";
  disk.unfill();
  disk.fill(700);  // room for a few of its points
  const auto full = run_mfswarm({"sweep", "--config", study, "-o", out});
  EXPECT_EQ(full.exit_code, 1) << full.err;
  EXPECT_NE(full.err.find("the disk is full"), std::string::npos) << full.err;
  EXPECT_TRUE(disk.temporaries().empty());
  EXPECT_TRUE(fs::exists(out));  // the index lists the points finished before the disk filled
  disk.unfill();
  const auto resumed = run_mfswarm({"sweep", "--config", study, "-o", out});
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  test::TempDir fresh;
  const std::string ref = (fresh / "sw.h5").string();
  ASSERT_EQ(run_mfswarm({"sweep", "--config", study, "-o", ref}).exit_code, 0);
  for (const auto& e : fs::directory_iterator(fs::path(ref).parent_path() / "sw.points")) {
    const std::string mine = disk / ("sw.points/" + e.path().filename().string());
    ASSERT_TRUE(fs::exists(mine)) << mine;
    expect_same_datasets(h5::File::open_read(e.path().string()), h5::File::open_read(mine));
  }
}

}  // namespace
}  // namespace mfswarm
