// Root attributes of every mfswarm output file.
#include "mfswarm/io/provenance.hpp"

#include <ctime>

#include "mfswarm/core/error.hpp"
#include "mfswarm/core/version.hpp"

namespace mfswarm::io {

std::string utc_now_iso8601() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

void write_provenance(const h5::Group& root, const std::string& kind, const Provenance& p) {
  root.set_string("software", kSoftware);
  root.set_string("version", kVersion);
  root.set_string("created", utc_now_iso8601());
  root.set_string("kind", kind);
  if (!p.config_yaml.empty()) root.set_string("config", p.config_yaml);
  if (!p.command.empty()) root.set_string("command", p.command);
  if (!p.warnings.empty()) root.set_string("warnings", p.warnings);
}

std::string read_kind(const h5::File& file) {
  const SourceLocation where{file.file(), 0, 0};
  if (!file.has_attribute("software") || file.attribute_kind("software") != h5::Kind::string ||
      file.get_string("software") != kSoftware)
    throw InputError("/",
                     "is an HDF5 file but not an mfswarm output file (no root attribute "
                     "software = \"mfswarm\"); give a file written by mfswarm",
                     where);
  if (!file.has_attribute("kind"))
    throw InputError("/", "has no root attribute 'kind'; the file is incomplete, write it again",
                     where);
  return file.get_string("kind");
}

}  // namespace mfswarm::io
