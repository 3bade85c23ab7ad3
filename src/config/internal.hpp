#pragma once
// Pieces shared by the config layer's sources: typed reading of one YAML value through the field
// table, the range message, key suggestions and YAML positions.
#include <yaml-cpp/yaml.h>

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "mfswarm/config/fields.hpp"
#include "mfswarm/core/error.hpp"

namespace mfswarm::config_detail {

// A YAML value as the loader sees it: its kind, its text and whether it was quoted.
struct YamlValue {
  enum class Kind { null, scalar, map, sequence } kind = Kind::null;
  std::string text;     // scalar text, as written
  bool quoted = false;  // a quoted (or block) scalar is a string, never a number or a boolean
};
YamlValue yaml_value(const YAML::Node& node);

// The value of `v` for field `f` (as Field::get gives it), or an error message naming the value
// and what is allowed. Integers outside the field's range are refused here, so that Field::set is
// never handed a value its member cannot hold.
struct Parsed {
  bool ok = false;
  double value = 0.0;
  std::string error;
};
Parsed parse_value(const Field& f, const YamlValue& v);

// "value 0.7 is out of range; allowed: (0, 0.5]" plus " [unit]" unless dimensionless.
std::string range_message(const Field& f, const std::string& value);

// Levenshtein edit distance.
std::size_t edit_distance(std::string_view a, std::string_view b);

// The known key closest to `key` (section.name), or empty when none is close.
std::string closest_key(std::string_view key);
std::string closest_section(std::string_view section);

// Reads the YAML event stream once, before the node tree is built, and adds a Problem for every
// duplicate key (at any depth) and for a second document. yaml-cpp keeps duplicate keys silently,
// so they are found here, from the parser's own key events. Returns false, with the problem
// added, when the text is not valid YAML.
bool prescan(const std::string& yaml, const std::string& source, std::vector<Problem>& out);

// The user layout (users.cpp, user_map.cpp).
// `users.hotspots`: a list of maps; problems are added to `out`, the location of each item and
// item key to `where` (keys "users.hotspots[k]" and "users.hotspots[k].share").
std::vector<Hotspot> read_hotspots(const YAML::Node& node, const std::string& source,
                                   std::vector<Problem>& out,
                                   std::map<std::string, SourceLocation>& where);
// `users.map`: the CSV file `name`, relative to the folder of `source` (a config file) unless
// absolute or given on the command line. Problems name the file and its line.
UserMap read_user_map(const std::string& name, const std::string& source,
                      const SourceLocation& key_at, std::vector<Problem>& out);
// The dump's lines for hotspots and map (nothing for the one-hotspot shorthand).
std::string dump_users_layout(const Users& u);
// Hotspots and map equal bit for bit.
bool same_layout(const Users& a, const Users& b);

// yaml-cpp marks are 0-based; SourceLocation is 1-based.
inline SourceLocation location(const std::string& file, const YAML::Mark& m) {
  if (m.is_null()) return {file, 0, 0};
  return {file, m.line + 1, m.column + 1};
}

}  // namespace mfswarm::config_detail
