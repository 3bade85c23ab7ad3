#pragma once
// Helpers of the sweep tests (serial and MPI): a small sweep config, the points of a sweep output
// and its numbers bit for bit, a sweep started in a child process or killed and resumed.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "mfswarm/io/run_file.hpp"
#include "mfswarm/io/sweep_store.hpp"
#include "support/test_support.hpp"

namespace mfswarm::test {

// quick.yaml's text with the gust coupling of configs/paper_gust.yaml, where gamma matters.
inline std::string quick_gust_yaml() {
  return read_file(quick()) +
         "wind:\n  model: ou\n  theta: 10\n  sigma_u: 1\n"
         "costs:\n  congestion: gust\n";
}

// A 2-gamma x 2-variant sweep on quick.yaml with few replications, as a sweep: block.
inline std::string write_sweep_config(const TempDir& dir) {
  const std::string text = read_file(quick()) +
                           "\nsweep:\n"
                           "  key: mfg.gamma\n"
                           "  values: [1, 10]\n"
                           "  variants:\n"
                           "    - name: mf\n"
                           "    - name: baseline\n"
                           "      set: {costs.w_e: 0}\n";
  const auto path = dir / "sweep.yaml";
  write_file(path, text);
  return path.string();
}

// Names of the point files in the points folder of the sweep output `index`, in name order
// (temporaries excluded).
inline std::vector<std::string> points_in(const std::string& index) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(io::points_folder(index), ec))
    if (e.path().extension() == ".h5") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

// Every file in the points folder, temporaries included.
inline std::vector<std::string> files_in_points_folder(const std::string& index) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(io::points_folder(index), ec))
    names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// The bit patterns of all numbers of a run (series, summaries, counters, snapshots), for comparing
// runs bit for bit (NaN, e.g. a never collision-free time, compares equal to itself).
inline void append_run_numbers(const RunResult& r, std::vector<std::uint64_t>& bits) {
  std::vector<double> all;
  for (const Series& s : r.series) {
    all.insert(all.end(), s.mean.begin(), s.mean.end());
    all.insert(all.end(), s.ci95.begin(), s.ci95.end());
    all.insert(all.end(), s.per_replication.begin(), s.per_replication.end());
  }
  for (const Summary& s : r.summaries) {
    all.push_back(s.mean);
    all.push_back(s.ci95);
    all.insert(all.end(), s.per_replication.begin(), s.per_replication.end());
  }
  for (const Counter& c : r.counters)
    for (std::int64_t n : c.per_replication) all.push_back(static_cast<double>(n));
  for (float v : r.snapshots) all.push_back(v);
  all.insert(all.end(), r.collision_fraction_mf.begin(), r.collision_fraction_mf.end());
  const std::size_t at = bits.size();
  bits.resize(at + all.size());
  std::memcpy(bits.data() + at, all.data(), all.size() * sizeof(double));
}

// The run numbers of point `name` of the sweep output `index`.
inline std::vector<std::uint64_t> point_run_numbers(const std::string& index,
                                                    const std::string& name) {
  const h5::File f = h5::File::open_read(io::point_path(index, name));
  std::vector<std::uint64_t> bits;
  append_run_numbers(io::read_run(f.open_group("run")), bits);
  return bits;
}

// The numbers of every complete point of a sweep output, point by point in name order.
inline std::vector<std::uint64_t> sweep_numbers(const std::string& index) {
  std::vector<std::uint64_t> bits;
  for (const std::string& name : points_in(index)) {
    const h5::File f = h5::File::open_read(io::point_path(index, name));
    append_run_numbers(io::read_run(f.open_group("run")), bits);
    const h5::Group p = f.open_group("policy");
    for (const char* d : {"density", "collision_fraction"}) {
      const std::vector<double> v = p.open_dataset(d).read_double();
      const std::size_t at = bits.size();
      bits.resize(at + v.size());
      std::memcpy(bits.data() + at, v.data(), v.size() * sizeof(double));
    }
  }
  return bits;
}

// Starts `mfswarm sweep --config cfg -o out --quiet --jobs 1` in a child process and waits until
// its first point is complete (or 30 s pass); returns the child's pid.
inline pid_t start_sweep_and_wait_for_a_point(const std::string& cfg, const std::string& out) {
  const pid_t pid = fork();
  if (pid == 0) {
    const std::string bin = mfswarm_binary();
    execl(bin.c_str(), bin.c_str(), "sweep", "--config", cfg.c_str(), "-o", out.c_str(), "--quiet",
          "--jobs", "1", static_cast<char*>(nullptr));
    _exit(127);
  }
  for (int i = 0; pid > 0 && i < 600 && points_in(out).empty(); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  return pid;
}

// Sweeps `cfg` into `full` in one go, and into `cut` killed (SIGKILL, the harshest interruption)
// after its first point and then resumed by the same command, for the test to compare the two.
inline void sweep_whole_and_killed(const std::string& cfg, const std::string& full,
                                   const std::string& cut) {
  ASSERT_EQ(run_mfswarm({"sweep", "--config", cfg, "-o", full, "--quiet", "--jobs", "1"}).exit_code,
            0);
  const pid_t pid = start_sweep_and_wait_for_a_point(cfg, cut);
  ASSERT_GT(pid, 0);
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_GE(points_in(cut).size(), 1u);
  const auto resumed = run_mfswarm({"sweep", "--config", cfg, "-o", cut, "--jobs", "1"});
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("already complete"), std::string::npos) << resumed.err;
}

}  // namespace mfswarm::test
