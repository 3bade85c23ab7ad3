// The user layout: `users.hotspots` read from YAML, its checks, its dump, and the functions every
// layer uses to see the layout (the hotspot list, its supports, the farthest UAV-user distance).
#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

#include "internal.hpp"
#include "mfswarm/config/load.hpp"

namespace mfswarm {
namespace config_detail {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kShareSlack = 1e-9;  // |sum of shares - 1| that still counts as 1 [-]

// The keys of one hotspot, read through the field machinery (type, unit, range, messages).
const Field kCenter{"center", FieldType::real, "m",    "", {-kInf, kInf, true, true},
                    {},       nullptr,         nullptr};
const Field kSize{"size", FieldType::real, "m", "", {0.0, kInf, false, true}, {}, nullptr, nullptr};
const Field kShare{"share", FieldType::real, "-",    "", {0.0, 1.0, true, false},
                   {},      nullptr,         nullptr};
constexpr std::string_view kShapeNames[] = {"uniform", "gaussian"};
const Field kShape{
    "shape", FieldType::enumeration, "-", "", {0.0, 1.0, false, false}, kShapeNames, nullptr,
    nullptr};

std::string item_key(std::size_t k) { return "users.hotspots[" + std::to_string(k) + "]"; }

}  // namespace

std::vector<Hotspot> read_hotspots(const YAML::Node& node, const std::string& source,
                                   std::vector<Problem>& out,
                                   std::map<std::string, SourceLocation>& where) {
  std::vector<Hotspot> list;
  if (!node.IsSequence() || node.size() == 0) {
    out.push_back({"users.hotspots",
                   "expected a non-empty list of hotspots, each a map such as {center_x: 100, "
                   "shape: uniform, extent: 60, share: 0.5}",
                   location(source, node.Mark())});
    return list;
  }
  for (std::size_t k = 0; k < node.size(); ++k) {
    const YAML::Node& item = node[k];
    const std::string key = item_key(k);
    where[key] = location(source, item.Mark());
    if (!item.IsMap()) {
      out.push_back({key, "expected a map of center_x, center_y, shape, extent or std, share",
                     location(source, item.Mark())});
      continue;
    }
    Hotspot h;
    h.shape = HotspotShape::uniform;
    h.share = node.size() == 1 ? 1.0 : 0.0;
    bool has_share = node.size() == 1, has_size = false;
    std::string size_name;
    for (const auto& kv : item) {
      const std::string name = kv.first.IsScalar() ? kv.first.Scalar() : "";
      const std::string path = key + "." + name;
      const SourceLocation at =
          location(source, kv.second.IsNull() ? kv.first.Mark() : kv.second.Mark());
      const Field* f = name == "center_x" || name == "center_y" ? &kCenter
                       : name == "extent" || name == "std"      ? &kSize
                       : name == "share"                        ? &kShare
                       : name == "shape"                        ? &kShape
                                                                : nullptr;
      if (!f) {
        out.push_back({path,
                       "unknown hotspot key; allowed: center_x, center_y, shape, extent "
                       "(uniform: segment length or disc diameter), std (gaussian), share",
                       at});
        continue;
      }
      const Parsed p = parse_value(*f, yaml_value(kv.second));
      has_share = has_share || name == "share";  // given, even when its value is refused
      if (f == &kSize) {
        if (has_size)
          out.push_back({path, "give one of extent (uniform) and std (gaussian), not both", at});
        has_size = true, size_name = name;
      }
      if (!p.ok) {
        out.push_back({path, p.error, at});
        continue;
      }
      if (f->type == FieldType::real && !f->range.contains(p.value)) {
        out.push_back({path, range_message(*f, shortest(p.value)), at});
        continue;
      }
      where[path] = at;
      if (name == "center_x") h.center_x = p.value;
      if (name == "center_y") h.center_y = p.value;
      if (name == "shape") h.shape = static_cast<HotspotShape>(static_cast<int>(p.value));
      if (name == "share") h.share = p.value, has_share = true;
      if (f == &kSize) h.size = p.value;
    }
    const SourceLocation at = location(source, item.Mark());
    if (!has_share)
      out.push_back({key + ".share", "missing: with several hotspots each needs its share", at});
    if (!has_size)
      out.push_back({key, "missing its size: extent (uniform) or std (gaussian) [m]", at});
    else if ((size_name == "std") != (h.shape == HotspotShape::gaussian))
      out.push_back({key + "." + size_name,
                     h.shape == HotspotShape::gaussian
                         ? "a gaussian hotspot takes std [m], not extent"
                         : "a uniform hotspot takes extent [m] (segment length or disc diameter), "
                           "not std; or set shape: gaussian",
                     where.count(key + "." + size_name) ? where[key + "." + size_name] : at});
    else if (h.shape == HotspotShape::gaussian && !(h.size > 0.0))
      out.push_back(
          {key + ".std", "value 0 is out of range; allowed: > 0 [m]", where[key + ".std"]});
    list.push_back(h);
  }
  return list;
}

std::string dump_users_layout(const Users& u) {
  std::string out;
  if (!u.hotspots.empty()) {
    out += "  hotspots:                       # the user layout: one entry per hotspot\n";
    for (const Hotspot& h : u.hotspots) {
      const bool g = h.shape == HotspotShape::gaussian;
      out += "    - {center_x: " + format_value(kCenter, h.center_x) +
             ", center_y: " + format_value(kCenter, h.center_y) +
             ", shape: " + std::string(kShapeNames[g ? 1 : 0]) + (g ? ", std: " : ", extent: ") +
             format_value(kSize, h.size) + ", share: " + format_value(kShare, h.share) + "}\n";
    }
  }
  if (!u.map.file.empty()) {
    std::string line = "  map: '" + u.map.file + "'";
    line.resize(std::max<std::size_t>(line.size() + 1, 36), ' ');
    out += line + "# user-density map over the domain (CSV)\n";
  }
  return out;
}

}  // namespace config_detail

std::vector<Hotspot> user_hotspots(const Users& u) {
  if (!u.hotspots.empty()) return u.hotspots;
  if (!u.map.file.empty()) return {};
  return {Hotspot{u.center_x, u.center_y, HotspotShape::uniform, u.extent, 1.0}};
}

double hotspot_radius(const Hotspot& h) {
  return h.shape == HotspotShape::gaussian ? kGaussianCut * h.size : 0.5 * h.size;
}

FarthestLink farthest_link(const Scenario& s) {
  const Geometry& g = s.geometry;
  const bool plane = g.dims >= 2;
  FarthestLink best{0.0, "geometry.x_max"};
  auto take = [&](double d, bool x_max_side) {
    if (d > best.d2d) best = {d, x_max_side ? "geometry.x_max" : "geometry.x_min"};
  };
  if (!s.users.map.file.empty()) {  // the map covers the domain: its far corner
    take(plane ? std::hypot(g.x_max - g.x_min, g.y_max - g.y_min) : g.x_max - g.x_min, true);
    return best;
  }
  for (const Hotspot& h : user_hotspots(s.users)) {
    const double r = hotspot_radius(h);
    if (plane) {
      const double dx = std::max(std::abs(g.x_min - h.center_x), std::abs(g.x_max - h.center_x));
      const double dy = std::max(std::abs(g.y_min - h.center_y), std::abs(g.y_max - h.center_y));
      take(std::hypot(dx, dy) + r,
           std::abs(g.x_max - h.center_x) >= std::abs(g.x_min - h.center_x));
    } else {
      const double right = std::abs(g.x_max - (h.center_x - r));
      const double left = std::abs((h.center_x + r) - g.x_min);
      take(std::max(right, left), right >= left);
    }
  }
  return best;
}

namespace config_detail {

bool same_layout(const Users& a, const Users& b) {
  auto same = [](double x, double y) {
    return std::bit_cast<std::uint64_t>(x) == std::bit_cast<std::uint64_t>(y);
  };
  if (a.hotspots.size() != b.hotspots.size()) return false;
  for (std::size_t k = 0; k < a.hotspots.size(); ++k) {
    const Hotspot &p = a.hotspots[k], &q = b.hotspots[k];
    if (!same(p.center_x, q.center_x) || !same(p.center_y, q.center_y) || p.shape != q.shape ||
        !same(p.size, q.size) || !same(p.share, q.share))
      return false;
  }
  return a.map.file == b.map.file && a.map.rows == b.map.rows && a.map.cols == b.map.cols &&
         a.map.weight == b.map.weight;
}

}  // namespace config_detail
}  // namespace mfswarm
