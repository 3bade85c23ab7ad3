// Writing a dataset the size of one plane table field (201 levels of 150 x 150 x 2 float32, the
// velocity of configs/paper_plane.yaml at 2 m), compressed (level 4) through HDF5's filters on one
// thread and through the parallel chunk writer on two, and uncompressed (level 0: the checksum
// alone). Arguments: compression threads, gzip level.
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "mfswarm/io/h5.hpp"

namespace mfswarm {
namespace {

void BM_CompressedField(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  const int level = static_cast<int>(state.range(1));
  std::vector<float> v(static_cast<size_t>(201) * 150 * 150 * 2);
  for (size_t i = 0; i < v.size(); ++i)
    v[i] = 1e-3f * std::sin(1e-4f * static_cast<float>(i)) + 1e-7f * static_cast<float>(i % 13);
  const std::string path =
      (std::filesystem::temp_directory_path() / "mfswarm_bench_io_write.h5").string();
  h5::set_compression_threads(threads);
  for (auto _ : state) {
    h5::File f = h5::File::create(path);
    f.write("velocity", {201, 150, 150, 2}, v, {"m/s", "", level});
    f.close();
  }
  h5::set_compression_threads(1);
  std::filesystem::remove(path);
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(v.size() * sizeof(float)));
}
BENCHMARK(BM_CompressedField)
    ->Args({1, 4})
    ->Args({2, 4})
    ->Args({1, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace mfswarm

BENCHMARK_MAIN();
