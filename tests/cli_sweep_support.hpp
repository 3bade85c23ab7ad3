#pragma once
// Helpers of the sweep tests (serial and MPI): a small sweep config, the points of a sweep output
// and its numbers bit for bit.
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "mfswarm/io/run_file.hpp"
#include "mfswarm/io/sweep_store.hpp"
#include "support/test_support.hpp"

namespace mfswarm::test {

inline std::string quick() { return (source_dir() / "configs/quick.yaml").string(); }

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

}  // namespace mfswarm::test
