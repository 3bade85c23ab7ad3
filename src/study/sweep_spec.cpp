#include "mfswarm/study/sweep_spec.hpp"

#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <sstream>

#include "mfswarm/config/load.hpp"
#include "mfswarm/study/value_list.hpp"

namespace mfswarm::study {
namespace {

SourceLocation at(const std::string& source, const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  if (m.line < 0) return {source, 0, 0};
  return {source, m.line + 1, m.column + 1};
}

bool valid_name(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) return false;
  return true;
}

// "0.1" for a scalar node, with a problem recorded when it is not a scalar.
std::vector<std::string> scalar_list(const YAML::Node& n, const std::string& key,
                                     const std::string& source, std::vector<Problem>& bad) {
  std::vector<std::string> out;
  if (!n.IsSequence() || n.size() == 0) {
    bad.push_back({key, "expected a non-empty list of values, e.g. [0.1, 1, 10]", at(source, n)});
    return out;
  }
  for (const YAML::Node& v : n) {
    if (!v.IsScalar())
      bad.push_back({key, "every value must be a scalar", at(source, v)});
    else
      out.push_back(v.Scalar());
  }
  return out;
}

// The matching keys of a variant: range lo:hi with 0 < lo < hi, a known metric, a positive
// tolerance, and no values of its own (its points are the matched variant's).
void check_match(const SweepVariant& v, const std::string& where, const SourceLocation& loc,
                 std::vector<Problem>& bad) {
  if (v.match.empty()) {
    if (!v.range.empty() || !v.metric.empty() || !v.tolerance.empty())
      bad.push_back({where, "range, metric and tolerance go with match: NAME", loc});
    return;
  }
  if (!v.values.empty())
    bad.push_back({where + ".values",
                   "a variant with match takes the matched variant's points; drop values", loc});
  try {
    const size_t colon = v.range.find(':');
    if (colon == std::string::npos) throw InputError(where + ".range", "");
    const double lo = parse_number(where + ".range", v.range.substr(0, colon));
    const double hi = parse_number(where + ".range", v.range.substr(colon + 1));
    if (!(lo > 0.0 && lo < hi)) throw InputError(where + ".range", "");
  } catch (const InputError&) {
    bad.push_back({where + ".range",
                   "'" + v.range + "': required with match: lo:hi with 0 < lo < hi, e.g. 0.01:1000",
                   loc});
  }
  if (!v.metric.empty()) try {
      (void)parse_metric(where + ".metric", v.metric);
    } catch (const InputError& e) {
      for (const Problem& p : e.problems()) bad.push_back({p.key, p.message, loc});
    }
  if (!v.tolerance.empty()) try {
      if (!(parse_number(where + ".tolerance", v.tolerance) > 0.0))
        throw InputError(where + ".tolerance", "");
    } catch (const InputError&) {
      bad.push_back({where + ".tolerance", "'" + v.tolerance + "': must be a number > 0", loc});
    }
}

}  // namespace

std::string SweepSpec::yaml() const {
  std::ostringstream o;
  o << "key: " << key << "\nvalues: [";
  for (size_t i = 0; i < values.size(); ++i) o << (i ? ", " : "") << values[i];
  o << "]\nvariants:\n";
  for (const SweepVariant& v : variants) {
    o << "  - name: " << v.name << "\n";
    if (!v.overrides.empty()) {
      o << "    set: {";
      for (size_t i = 0; i < v.overrides.size(); ++i) {
        const std::string& s = v.overrides[i];
        const size_t eq = s.find('=');
        o << (i ? ", " : "") << s.substr(0, eq) << ": " << s.substr(eq + 1);
      }
      o << "}\n";
    }
    if (!v.key.empty()) o << "    key: " << v.key << "\n";
    if (!v.values.empty()) {
      o << "    values: [";
      for (size_t i = 0; i < v.values.size(); ++i) o << (i ? ", " : "") << v.values[i];
      o << "]\n";
    }
    if (!v.match.empty())
      o << "    match: " << v.match << "\n    range: " << v.range
        << "\n    metric: " << (v.metric.empty() ? "time_avg_collision_fraction" : v.metric)
        << "\n    tolerance: " << (v.tolerance.empty() ? "1e-4" : v.tolerance) << "\n";
  }
  return o.str();
}

void split_sweep_block(const std::string& text, std::string& scenario_yaml, std::string& block) {
  std::istringstream in(text);
  std::ostringstream keep, taken;
  std::string line;
  bool inside = false;
  while (std::getline(in, line)) {
    const bool top_level = !line.empty() && line[0] != ' ' && line[0] != '\t' && line[0] != '#';
    if (top_level) inside = line.rfind("sweep:", 0) == 0;
    if (inside) {
      taken << line << '\n';
      keep << '\n';  // keep the line count for the scenario loader's positions
    } else {
      keep << line << '\n';
      taken << '\n';
    }
  }
  scenario_yaml = keep.str();
  const std::string t = taken.str();
  block = t.find_first_not_of("\n") == std::string::npos ? std::string() : t;
}

SweepSpec parse_sweep_block(const std::string& text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError("sweep", e.msg, {source, e.mark.line + 1, e.mark.column + 1});
  }
  // `sweep:#note` (no space before '#') is one plain scalar, not a key: refuse every non-map.
  if (!root.IsMap())
    throw InputError("sweep",
                     "expected `sweep:` followed by a map with key, values, variants (a comment "
                     "after `sweep:` needs a space before '#')",
                     at(source, root));
  const YAML::Node sw = root["sweep"];
  std::vector<Problem> bad;
  SweepSpec spec;
  if (!sw.IsMap())
    throw InputError("sweep", "expected a map with key, values, variants", at(source, sw));
  for (const auto& kv : sw) {
    const std::string k = kv.first.Scalar();
    if (k != "key" && k != "values" && k != "variants")
      bad.push_back(
          {"sweep." + k, "unknown key; allowed: key, values, variants", at(source, kv.first)});
  }
  if (!sw["key"] || !sw["key"].IsScalar())
    bad.push_back(
        {"sweep.key", "required: the config key to sweep, e.g. mfg.gamma", at(source, sw)});
  else
    spec.key = sw["key"].Scalar();
  if (sw["values"]) spec.values = scalar_list(sw["values"], "sweep.values", source, bad);
  if (const YAML::Node vs = sw["variants"]) {
    if (!vs.IsSequence())
      bad.push_back({"sweep.variants", "expected a list of variants", at(source, vs)});
    // Only a sequence is iterated: a map's items are pairs, whose node view is invalid.
    for (const YAML::Node& v : vs.IsSequence() ? vs : YAML::Node(YAML::NodeType::Sequence)) {
      SweepVariant var;
      const std::string where = "sweep.variants[" + std::to_string(spec.variants.size()) + "]";
      if (!v.IsMap() || !v["name"] || !valid_name(v["name"].Scalar())) {
        bad.push_back({where + ".name", "every variant needs a name of letters, digits, _ or -",
                       at(source, v)});
        continue;
      }
      var.name = v["name"].Scalar();
      for (const auto& kv : v) {
        const std::string k = kv.first.Scalar();
        if (k == "name") continue;
        if (k == "set") {
          if (!kv.second.IsMap()) {
            bad.push_back({where + ".set", "expected a map of key: value", at(source, kv.second)});
            continue;
          }
          for (const auto& o : kv.second) {
            if (!o.second.IsScalar())
              bad.push_back({where + ".set." + o.first.Scalar(), "expected a scalar value",
                             at(source, o.second)});
            else
              var.overrides.push_back(o.first.Scalar() + "=" + o.second.Scalar());
          }
        } else if (k == "values") {
          var.values = scalar_list(kv.second, where + ".values", source, bad);
        } else if (k == "key" && kv.second.IsScalar()) {
          var.key = kv.second.Scalar();
        } else if ((k == "match" || k == "range" || k == "metric" || k == "tolerance") &&
                   kv.second.IsScalar()) {
          (k == "match"    ? var.match
           : k == "range"  ? var.range
           : k == "metric" ? var.metric
                           : var.tolerance) = kv.second.Scalar();
        } else {
          bad.push_back({where + "." + k,
                         "unknown key; allowed: name, set, values, key, match, range, metric, "
                         "tolerance",
                         at(source, kv.first)});
        }
      }
      check_match(var, where, at(source, v), bad);
      spec.variants.push_back(std::move(var));
    }
  }
  if (spec.variants.empty()) spec.variants.push_back({"default", {}, {}, {}});
  for (const SweepVariant& v : spec.variants) {
    if (v.match.empty()) continue;
    const SweepVariant* ref = nullptr;
    for (const SweepVariant& w : spec.variants)
      if (w.name == v.match) ref = &w;
    if (ref == nullptr || !ref->match.empty() || ref == &v)
      bad.push_back({"sweep.variants." + v.name + ".match",
                     "'" + v.match + "' is not the name of another variant without match",
                     at(source, sw)});
  }
  for (const SweepVariant& v : spec.variants)
    if (v.match.empty() && v.values.empty() && spec.values.empty())
      bad.push_back({"sweep.values", "variant '" + v.name + "' has no values: give sweep.values",
                     at(source, sw)});
  if (!bad.empty()) throw InputError(bad);
  return spec;
}

SweepVariant parse_variant_flag(const std::string& text) {
  SweepVariant v;
  const size_t colon = text.find(':');
  v.name = text.substr(0, colon);
  if (!valid_name(v.name))
    throw InputError("--variant", "'" + text +
                                      "': a variant is NAME or NAME:key=value,key=value "
                                      "with NAME of letters, digits, _ or -");
  if (colon == std::string::npos) return v;
  std::stringstream ss(text.substr(colon + 1));
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (item.find('=') == std::string::npos)
      throw InputError("--variant", "'" + item + "' in '" + text + "' is not key=value");
    v.overrides.push_back(item);
  }
  return v;
}

std::vector<SweepPoint> expand(const SweepSpec& spec, const Scenario& base) {
  std::vector<SweepPoint> points;
  std::vector<Problem> bad;
  auto variant_named = [&](const std::string& name) -> const SweepVariant& {
    for (const SweepVariant& v : spec.variants)
      if (v.name == name) return v;
    throw InputError("sweep.variants", "no variant named '" + name + "'");
  };
  auto values_of = [&](const SweepVariant& v) -> const std::vector<std::string>& {
    const SweepVariant& own = v.match.empty() ? v : variant_named(v.match);
    return own.values.empty() ? spec.values : own.values;
  };
  for (const SweepVariant& var : spec.variants) {
    for (const std::string& value : values_of(var)) {
      SweepPoint p;
      char idx[16];
      std::snprintf(idx, sizeof idx, "%03zu", points.size());
      const SweepVariant& own = var.match.empty() ? var : variant_named(var.match);
      p.key = own.key.empty() ? spec.key : own.key;
      p.name = std::string(idx) + "_" + var.name + "_" + p.key + "=" + value;
      p.variant = var.name;
      p.value = value;
      p.overrides = var.overrides;
      if (var.match.empty()) {
        p.overrides.push_back(p.key + "=" + value);
      } else {
        SweepPoint::Match m;
        m.reference = var.match + "_" + p.key + "=" + value;  // completed with its index below
        try {
          std::vector<std::string> ref = own.overrides;
          ref.push_back(p.key + "=" + value);
          m.reference_scenario = apply_overrides(base, ref);
        } catch (const InputError&) {
          continue;  // reported at the matched variant's own point
        }
        TuneRequest& r = m.request;
        r.key = var.key.empty() ? spec.key : var.key;
        const size_t colon = var.range.find(':');
        r.lo = parse_number("range", var.range.substr(0, colon));
        r.hi = parse_number("range", var.range.substr(colon + 1));
        if (!var.metric.empty()) r.metric.metric = parse_metric("metric", var.metric);
        if (!var.tolerance.empty()) r.tolerance = parse_number("tolerance", var.tolerance);
        p.match = std::move(m);
      }
      try {
        p.scenario = apply_overrides(base, p.overrides);
        if (p.match) check_tune_request(p.scenario, p.match->request);
      } catch (const InputError& e) {
        for (Problem q : e.problems()) {
          q.message += " (sweep point " + p.name + ")";
          bad.push_back(q);
        }
        continue;
      }
      const Costs& c = p.scenario.costs;
      p.baseline = c.w_e == 0.0;
      switch (c.congestion) {
        case Congestion::none:
          p.model = p.scenario.mfg.scheme == FpkScheme::upwind ? "upwind" : "literal";
          break;
        case Congestion::gust:
          p.model = "gust";
          break;
        case Congestion::collision:
          p.model = "collision";
          break;
      }
      points.push_back(std::move(p));
    }
  }
  if (!bad.empty()) throw InputError(bad);
  // A matched point names the point it matches, index included.
  for (SweepPoint& p : points)
    if (p.match)
      for (const SweepPoint& q : points)
        if (!q.match && q.name.size() > 4 && q.name.substr(4) == p.match->reference)
          p.match->reference = q.name;
  return points;
}

}  // namespace mfswarm::study
