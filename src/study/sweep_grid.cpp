#include "mfswarm/study/sweep_grid.hpp"

#include <algorithm>

#include "mfswarm/config/fields.hpp"
#include "mfswarm/core/error.hpp"
#include "mfswarm/study/value_list.hpp"

namespace mfswarm::study {
namespace {

// The values as numbers, sorted with their text; empty when one is not a number.
void sort_numeric(io::SweepGridAxis& a) {
  std::vector<std::pair<double, std::string>> pairs;
  try {
    for (const std::string& v : a.values) pairs.emplace_back(parse_number(a.key, v), v);
  } catch (const InputError&) {
    return;
  }
  std::stable_sort(pairs.begin(), pairs.end(),
                   [](const auto& x, const auto& y) { return x.first < y.first; });
  a.values.clear();
  for (const auto& [number, text] : pairs) {
    a.numbers.push_back(number);
    a.values.push_back(text);
  }
}

size_t position(const std::vector<std::string>& list, const std::string& item) {
  return static_cast<size_t>(std::find(list.begin(), list.end(), item) - list.begin());
}

}  // namespace

io::SweepGrid sweep_grid(const SweepSpec& spec, const std::vector<SweepPoint>& points) {
  const std::vector<std::string> keys = spec.keys();
  auto on_grid = [&](const SweepPoint& p) {
    if (p.coordinates.size() != keys.size()) return false;
    for (size_t d = 0; d < keys.size(); ++d)
      if (p.coordinates[d].first != keys[d]) return false;
    return true;
  };
  io::SweepGrid g;
  for (const SweepVariant& v : spec.variants) g.variants.push_back(v.name);
  for (size_t d = 0; d < keys.size(); ++d) {
    io::SweepGridAxis a;
    a.key = keys[d];
    for (const SweepPoint& p : points)
      if (on_grid(p) && position(a.values, p.coordinates[d].second) == a.values.size())
        a.values.push_back(p.coordinates[d].second);
    if (a.values.empty()) return {};
    sort_numeric(a);
    const Field* f = find_field(a.key);
    a.units = a.numbers.empty()                ? "none"
              : f == nullptr || f->unit == "-" ? "1"
                                               : std::string(f->unit);
    g.axes.push_back(std::move(a));
  }
  size_t cells = g.variants.size();
  for (const io::SweepGridAxis& a : g.axes) cells *= a.values.size();
  g.point_index.assign(cells, -1);
  for (size_t i = 0; i < points.size(); ++i) {
    const SweepPoint& p = points[i];
    if (!on_grid(p)) continue;
    size_t cell = position(g.variants, p.variant);
    for (size_t d = 0; d < g.axes.size(); ++d)
      cell = cell * g.axes[d].values.size() + position(g.axes[d].values, p.coordinates[d].second);
    g.point_index[cell] = static_cast<std::int64_t>(i);
  }
  return g;
}

}  // namespace mfswarm::study
