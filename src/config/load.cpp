// Loading: YAML text -> node tree -> fields (through the field table), then --set overrides, then
// validate(). Every problem is collected; one InputError carries them all.
#include "mfswarm/config/load.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "internal.hpp"

namespace mfswarm {
namespace {

using namespace config_detail;

std::string join_names(const std::vector<std::string_view>& names) {
  std::string out;
  for (std::string_view n : names) out += (out.empty() ? "" : ", ") + std::string(n);
  return out;
}

std::string section_keys(std::string_view section) {
  std::vector<std::string_view> names;
  for (const Field& f : scenario_fields())
    if (f.section() == section) names.push_back(f.name());
  return join_names(names);
}

// "unknown key; did you mean mfg.gamma?", or the keys of its section when nothing is close.
std::string unknown_key_message(std::string_view key) {
  const std::string best = closest_key(key);
  if (!best.empty()) return "unknown key; did you mean " + best + "?";
  const std::string_view section = key.substr(0, key.find('.'));
  const std::string keys = section_keys(section);
  if (keys.empty()) return "unknown key; the sections are " + join_names(scenario_sections());
  return "unknown key; the keys of section " + std::string(section) + " are " + keys;
}

// True when YAML text holds anything beyond blank lines, comments and document markers.
bool has_content(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const auto b = line.find_first_not_of(" \t\r");
    if (b == std::string::npos || line[b] == '#') continue;
    const std::string rest = line.substr(b, line.find_last_not_of(" \t\r") - b + 1);
    if (rest == "---" || rest == "...") continue;
    return true;
  }
  return false;
}

class Loader {
 public:
  explicit Loader(Scenario base, std::string source = {})
      : s_(std::move(base)), source_(std::move(source)) {}

  // The node tree of a whole file: a map of sections, each a map of keys.
  void read_tree(const YAML::Node& root) {
    if (root.IsNull()) return;  // an empty file: every default
    if (!root.IsMap()) {
      add("", "the top level must be a map of sections (" + join_names(scenario_sections()) + ")",
          location(source_, root.Mark()));
      return;
    }
    for (const auto& item : root) {
      const YAML::Node& key = item.first;
      const YAML::Node& value = item.second;
      const SourceLocation at = location(source_, key.Mark());
      if (!key.IsScalar()) {
        add("", "a section name must be a plain word", at);
        continue;
      }
      const std::string section = key.Scalar();
      if (!has_section(section)) {
        add(section, unknown_section_message(section), at);
        continue;
      }
      if (value.IsNull()) continue;  // "mfg:" with nothing under it
      if (!value.IsMap()) {
        add(section,
            "expected a map of keys under section " + section + ", got " +
                (value.IsSequence() ? "a sequence" : "'" + value.Scalar() + "'"),
            location(source_, value.Mark()));
        continue;
      }
      for (const auto& entry : value) read_entry(section, entry.first, entry.second);
    }
  }

  // One "key=value" override; the value is read as YAML scalar text.
  void read_override(const std::string& text) {
    const SourceLocation at{"--set", 0, 0};
    const std::size_t eq = text.find('=');
    if (eq == std::string::npos) {
      add("", "expected key=value, got '" + text + "'", at);
      return;
    }
    const std::string key = trim(text.substr(0, eq));
    const std::string value_text = text.substr(eq + 1);
    const Field* f = find_field(key);
    if (!f && key != "users.hotspots" && key != "users.map") {
      add(key, unknown_key_message(key), at);
      return;
    }
    YAML::Node value;
    try {
      value = YAML::Load(value_text);
    } catch (const YAML::Exception& e) {
      add(key, "cannot read '" + value_text + "' as a YAML value: " + e.msg, at);
      return;
    }
    if (read_layout(key, value, at)) return;
    assign(*f, yaml_value(value), at, " (in --set " + text + ")");
  }

  // Validation, then one InputError with every problem, or the scenario.
  Scenario finish() {
    // The shorthand keys describe the one-hotspot layout; with a list or a map they would be
    // ignored, so giving both is an error, unless the layout comes from --set over a config
    // file's shorthand (a later value replaces an earlier one, as for every key).
    const std::string layout_key = s_.users.hotspots.empty() ? "users.map" : "users.hotspots";
    const bool layout_by_set = where_.count(layout_key) && where_[layout_key].file == "--set";
    if (!s_.users.hotspots.empty() || !s_.users.map.file.empty())
      for (const char* k : {"users.center_x", "users.center_y", "users.extent"})
        if (where_.count(k) && !(layout_by_set && where_[k].file != "--set"))
          add(k,
              "describes the one-hotspot shorthand; this layout is given by " +
                  std::string(s_.users.hotspots.empty() ? "users.map" : "users.hotspots") +
                  ": remove this key",
              where_[k]);
    if (!s_.users.hotspots.empty() || !s_.users.map.file.empty()) {
      // Unused beside a layout: back to the defaults, which the dump leaves out.
      const Users d = paper_defaults().users;
      s_.users.center_x = d.center_x, s_.users.center_y = d.center_y, s_.users.extent = d.extent;
    }
    if (!s_.users.hotspots.empty() && !s_.users.map.file.empty())
      add("users.map", "give users.hotspots or users.map, not both", where_["users.map"]);
    const auto where = [this](const std::string& key) {
      const auto it = where_.find(key);
      return it == where_.end() ? SourceLocation{} : it->second;
    };
    for (Problem& p : validate(s_, where)) {
      if (bad_.count(p.key)) continue;  // its value was refused already; the default stands in
      if (p.where.file.empty()) p.where.file = source_;
      problems_.push_back(std::move(p));
    }
    if (!problems_.empty()) throw InputError(std::move(problems_));
    return s_;
  }

  std::vector<Problem>& problems() { return problems_; }

 private:
  static std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t");
    const auto e = s.find_last_not_of(" \t");
    return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
  }

  static bool has_section(std::string_view name) {
    for (std::string_view s : scenario_sections())
      if (s == name) return true;
    return false;
  }

  static std::string unknown_section_message(const std::string& name) {
    if (find_field(name)) {
      const Field& f = *find_field(name);
      return "keys are nested by section: write '" + std::string(f.section()) +
             ":' and under it '" + std::string(f.name()) + ":'";
    }
    const std::string best = closest_section(name);
    if (!best.empty()) return "unknown section; did you mean " + best + "?";
    return "unknown section; the sections are " + join_names(scenario_sections());
  }

  void read_entry(const std::string& section, const YAML::Node& key, const YAML::Node& value) {
    const SourceLocation key_at = location(source_, key.Mark());
    if (!key.IsScalar()) {
      add(section, "a key must be a plain word", key_at);
      return;
    }
    const std::string path = section + "." + key.Scalar();
    if (read_layout(path, value, key_at)) return;
    const Field* f = find_field(path);
    if (!f) {
      add(path, unknown_key_message(path), key_at);
      return;
    }
    // A null value has no position of its own (yaml-cpp marks the next token): use the key's.
    const SourceLocation at = value.IsNull() ? key_at : location(source_, value.Mark());
    assign(*f, yaml_value(value), at, "");
  }

  // users.hotspots (a list) and users.map (a file name) are not rows of the field table.
  bool read_layout(const std::string& key, const YAML::Node& value, const SourceLocation& at) {
    if (key == "users.hotspots") {
      const std::size_t before = problems_.size();
      std::vector<Hotspot> list = read_hotspots(value, at.file, problems_, where_);
      if (problems_.size() == before) s_.users.hotspots = std::move(list);
      where_[key] = at;
      return true;
    }
    if (key == "users.map") {
      if (!value.IsScalar()) {
        add(key, "expected the name of a CSV file of user densities", at);
        return true;
      }
      const std::size_t before = problems_.size();
      UserMap m = read_user_map(value.Scalar(), at.file, at, problems_);
      if (problems_.size() == before) s_.users.map = std::move(m);
      where_[key] = at;
      return true;
    }
    return false;
  }

  void assign(const Field& f, const YamlValue& v, const SourceLocation& at,
              const std::string& suffix) {
    const std::string key(f.key);
    const Parsed p = parse_value(f, v);
    if (!p.ok) {
      add(key, p.error + suffix, at);
      bad_.insert(key);
      return;
    }
    f.set(s_, p.value);
    where_[key] = at;
    bad_.erase(key);  // a later, good value replaces a refused one
  }

  void add(const std::string& key, std::string message, SourceLocation at) {
    problems_.push_back({key, std::move(message), std::move(at)});
  }

  Scenario s_;
  std::string source_;
  std::map<std::string, SourceLocation> where_;  // the last source of each key given
  std::set<std::string> bad_;                    // keys whose value was refused
  std::vector<Problem> problems_;
};

}  // namespace

Scenario load_scenario_string(const std::string& yaml, const std::string& source,
                              const std::vector<std::string>& overrides) {
  Loader loader(paper_defaults(), source);
  if (!prescan(yaml, source, loader.problems())) throw InputError(std::move(loader.problems()));
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {  // the pre-scan read the same text; kept for safety
    throw InputError("", "YAML syntax error: " + e.msg, location(source, e.mark));
  }
  loader.read_tree(root);
  for (const std::string& o : overrides) loader.read_override(o);
  return loader.finish();
}

std::string read_config_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int err = errno;
    throw FileError("",
                    "cannot open config file '" + path + "': " + std::strerror(err) +
                        "; give an existing YAML file to --config",
                    SourceLocation{path, 0, 0}, err);
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (!has_content(text.str()))
    throw InputError("",
                     "config file '" + path +
                         "' is empty (only blank lines or comments); a truncated or unsaved file "
                         "is not taken for the defaults: leave out --config to run the paper's "
                         "defaults, or give the keys to set",
                     SourceLocation{path, 0, 0});
  return text.str();
}

Scenario load_scenario_file(const std::string& path, const std::vector<std::string>& overrides) {
  return load_scenario_string(read_config_text(path), path, overrides);
}

Scenario apply_overrides(Scenario base, const std::vector<std::string>& overrides) {
  Loader loader(std::move(base));
  for (const std::string& o : overrides) loader.read_override(o);
  return loader.finish();
}

}  // namespace mfswarm
