// `users.map`: a user-density grid from a CSV file, checked value by value and normalised.
// The format: one row per line, values separated by commas; blank lines and lines starting with
// '#' are skipped. Every value is a finite number >= 0, and at least one is > 0.
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "internal.hpp"

namespace mfswarm::config_detail {
namespace {

constexpr std::uintmax_t kMaxBytes = 256u << 20;  // a larger map is refused before reading [B]

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  const auto e = s.find_last_not_of(" \t\r");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

}  // namespace

UserMap read_user_map(const std::string& name, const std::string& source,
                      const SourceLocation& key_at, std::vector<Problem>& out) {
  namespace fs = std::filesystem;
  UserMap m;
  fs::path path(name);
  if (path.is_relative() && !source.empty() && source != "--set")
    path = fs::path(source).parent_path() / path;
  m.file = path.lexically_normal().string();
  const std::size_t before = out.size();
  auto fail = [&](std::string message, int line, int column) {
    out.push_back({"users.map", std::move(message),
                   line > 0 ? SourceLocation{m.file, line, column} : key_at});
  };
  if (name.empty()) {
    fail("expected the name of a CSV file of user densities", 0, 0);
    return m;
  }
  std::error_code ec;
  const bool regular = fs::is_regular_file(path, ec);
  std::ifstream in;
  if (regular) in.open(path, std::ios::binary);
  if (!regular || !in) {
    fail("cannot open the user map '" + m.file + "'" +
             (fs::exists(path, ec) ? (regular ? "" : ": not a regular file") : ": no such file") +
             "; give a CSV file (relative to the config file's folder)",
         0, 0);
    return m;
  }
  if (fs::file_size(path, ec) > kMaxBytes) {
    fail("the user map '" + m.file + "' is larger than 256 MB; give a coarser map", 0, 0);
    return m;
  }
  std::string text;
  int line_no = 0;
  double sum = 0.0;
  std::vector<double> values;
  while (std::getline(in, text)) {
    ++line_no;
    const std::string row = trim(text);
    if (row.empty() || row[0] == '#') continue;
    const std::size_t indent = text.find_first_not_of(" \t\r");  // columns count from the line
    int cols = 0;
    std::size_t pos = 0;
    while (pos <= row.size()) {
      const std::size_t comma = std::min(row.find(',', pos), row.size());
      const std::string raw = row.substr(pos, comma - pos);
      const std::string cell = trim(raw);
      const int column =
          static_cast<int>(indent + pos + std::min(raw.find_first_not_of(" \t"), raw.size())) + 1;
      double v = 0.0;
      const auto r = std::from_chars(cell.data(), cell.data() + cell.size(), v);
      if (cell.empty() || r.ptr != cell.data() + cell.size() || r.ec != std::errc())
        fail("'" + cell + "' is not a number; every cell is a user density >= 0", line_no, column);
      else if (!std::isfinite(v) || v < 0.0)
        fail("value " + cell + " is not a finite density >= 0", line_no, column);
      else
        sum += v;
      values.push_back(v);
      ++cols;
      pos = comma + 1;
    }
    if (m.rows == 0) m.cols = cols;
    if (cols != m.cols) {
      fail("this row has " + std::to_string(cols) + " values, the first row " +
               std::to_string(m.cols) + "; every row of the map has the same number of cells",
           line_no, 1);
      return m;
    }
    ++m.rows;
    if (values.size() > 10'000'000) {
      fail("the map has more than 1e7 cells; give a coarser map", line_no, 1);
      return m;
    }
  }
  if (out.size() > before) return m;
  if (m.rows == 0) {
    fail("the user map '" + m.file + "' holds no values", 0, 0);
    return m;
  }
  if (!(sum > 0.0)) {
    fail("every density in the user map '" + m.file + "' is 0; at least one cell needs users", 0,
         0);
    return m;
  }
  m.weight.resize(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) m.weight[i] = values[i] / sum;
  return m;
}

}  // namespace mfswarm::config_detail
