#pragma once
// Shared helpers of the test executables: temporary folders, running the mfswarm binary, paths.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

namespace mfswarm::test {

// The source tree (configs/), the tests' reference data (tests/data/) and the built executable.
std::filesystem::path source_dir();
std::filesystem::path data_dir();
std::string mfswarm_binary();

// A fresh, empty folder removed when the object dies.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

struct CommandResult {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

// Runs mfswarm with `args` (no shell), stdin closed, and captures both streams.
CommandResult run_mfswarm(const std::vector<std::string>& args);
// The same for any program (an absolute path), e.g. mpirun.
CommandResult run_program(const std::string& program, const std::vector<std::string>& args);

// Concatenation by append (GCC 12 warns falsely, -Wrestrict, on "literal" + std::string).
inline std::string cat(std::initializer_list<std::string_view> parts) {
  std::string s;
  for (std::string_view p : parts) s.append(p);
  return s;
}

// Writes `text` to `path`.
void write_file(const std::filesystem::path& path, const std::string& text);

// True when `text` holds `part`.
inline bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// The largest |v_i|, and the largest |a_i - b_i| over a's entries (b at least as long).
inline double max_abs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}
inline double max_abs_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

// configs/quick.yaml, the small scenario most CLI tests run.
inline std::string quick() { return (source_dir() / "configs" / "quick.yaml").string(); }
std::string read_file(const std::filesystem::path& path);

}  // namespace mfswarm::test
