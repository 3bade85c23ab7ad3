// Suggestions for misspelt keys: the known key or section within a few edits.
#include <algorithm>
#include <vector>

#include "internal.hpp"

namespace mfswarm::config_detail {

std::size_t edit_distance(std::string_view a, std::string_view b) {
  // One row of the Wagner–Fischer table: row[j] = distance(a[0..i), b[0..j)).
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

namespace {
// Close enough to suggest: two edits, or a fifth of the text for long names.
std::size_t threshold(std::string_view s) { return std::max<std::size_t>(2, s.size() / 5); }

// The distance can be no smaller than the difference of the lengths: a candidate that far apart
// is not computed, so that a long junk key costs O(1) per candidate, not O(its length).
bool within_reach(std::string_view a, std::string_view b, std::size_t limit) {
  const std::size_t d = a.size() > b.size() ? a.size() - b.size() : b.size() - a.size();
  return d < limit;
}
}  // namespace

std::string closest_key(std::string_view key) {
  const std::size_t dot = key.find('.');
  const std::string_view name = dot == std::string_view::npos ? key : key.substr(dot + 1);
  std::string best;
  std::size_t best_d = threshold(key) + 1;
  for (const Field& f : scenario_fields()) {
    // The right name in another section counts as one edit.
    if (f.name() != name && !within_reach(key, f.key, best_d)) continue;
    const std::size_t d = f.name() == name ? 1 : edit_distance(key, f.key);
    if (d < best_d) best_d = d, best = f.key;
  }
  return best;
}

std::string closest_section(std::string_view section) {
  std::string best;
  std::size_t best_d = threshold(section) + 1;
  for (std::string_view s : scenario_sections()) {
    if (!within_reach(section, s, best_d)) continue;
    const std::size_t d = edit_distance(section, s);
    if (d < best_d) best_d = d, best = s;
  }
  return best;
}

}  // namespace mfswarm::config_detail
