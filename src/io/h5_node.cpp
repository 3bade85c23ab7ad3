// Handles, error context and scalar attributes of the HDF5 wrapper.
#include <cstdlib>
#include <cstring>

#include "mfswarm/core/error.hpp"
#include "mfswarm/io/h5.hpp"

namespace mfswarm::h5 {
namespace {

herr_t collect_entry(unsigned, const H5E_error2_t* entry, void* data) {
  auto* entries = static_cast<std::vector<std::string>*>(data);
  if (entry->desc != nullptr && entry->desc[0] != '\0') entries->emplace_back(entry->desc);
  return 0;
}

herr_t collect_name(hid_t, const char* name, const H5A_info_t*, void* data) {
  static_cast<std::vector<std::string>*>(data)->emplace_back(name);
  return 0;
}

const char* kind_name(Kind k) {
  switch (k) {
    case Kind::floating:
      return "a floating-point number";
    case Kind::integer:
      return "an integer";
    case Kind::string:
      return "a string";
    case Kind::other:
      return "of an unsupported type";
  }
  return "";
}

}  // namespace

Kind kind_of(hid_t type) {
  switch (H5Tget_class(type)) {
    case H5T_FLOAT:
      return Kind::floating;
    case H5T_INTEGER:
      return Kind::integer;
    case H5T_STRING:
      return Kind::string;
    default:
      return Kind::other;
  }
}

std::string last_hdf5_message() {
  std::vector<std::string> entries;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_DOWNWARD, collect_entry, &entries);
  H5Eclear2(H5E_DEFAULT);
  if (entries.empty()) return "";
  if (entries.size() == 1 || entries.front() == entries.back()) return entries.front();
  return entries.front() + ": " + entries.back();
}

Id& Id::operator=(Id&& other) noexcept {
  if (this != &other) {
    reset();
    id_ = other.id_;
    close_ = other.close_;
    other.id_ = H5I_INVALID_HID;
  }
  return *this;
}

bool Id::reset() {
  bool ok = true;
  if (id_ >= 0 && close_ != nullptr) ok = close_(id_) >= 0;
  id_ = H5I_INVALID_HID;
  return ok;
}

void Node::fail(const std::string& object, const std::string& what) const {
  const std::string hdf5 = last_hdf5_message();
  const std::string detail = hdf5.empty() ? what : what + " (HDF5: " + hdf5 + ")";
  if (reading_) throw InputError(object, detail, SourceLocation{file_, 0, 0});
  throw WriteError("cannot write '" + file_ + "': " + object + ": " + detail);
}

std::string Node::child_path(const std::string& name) const {
  return path_ == "/" ? "/" + name : path_ + "/" + name;
}

// --- writing attributes: each replaces any attribute of the same name -------------------------
namespace {
void write_attribute(const Node& node, const std::string& name, hid_t file_type, hid_t mem_type,
                     const void* value) {
  const std::string where = node.path() + " attribute '" + name + "'";
  if (H5Aexists(node.id(), name.c_str()) > 0 && H5Adelete(node.id(), name.c_str()) < 0)
    node.fail(where, "cannot replace the attribute");
  Id space(H5Screate(H5S_SCALAR), H5Sclose);
  Id attr(H5Acreate2(node.id(), name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT),
          H5Aclose);
  if (!attr.valid()) node.fail(where, "cannot create the attribute");
  if (H5Awrite(attr.get(), mem_type, value) < 0) node.fail(where, "cannot write the attribute");
}

Id string_type(std::size_t size) {
  Id t(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(t.get(), size == 0 ? H5T_VARIABLE : size);
  H5Tset_cset(t.get(), H5T_CSET_UTF8);
  return t;
}
}  // namespace

void Node::set_string(const std::string& name, const std::string& value) const {
  const Id t = string_type(0);
  const char* text = value.c_str();
  write_attribute(*this, name, t.get(), t.get(), &text);
}

void Node::set_double(const std::string& name, double value) const {
  write_attribute(*this, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value);
}

void Node::set_int(const std::string& name, std::int64_t value) const {
  write_attribute(*this, name, H5T_STD_I64LE, H5T_NATIVE_INT64, &value);
}

// --- reading attributes ------------------------------------------------------------------------
bool Node::has_attribute(const std::string& name) const {
  return H5Aexists(id(), name.c_str()) > 0;
}

std::vector<std::string> Node::attribute_names() const {
  std::vector<std::string> names;
  hsize_t index = 0;
  if (H5Aiterate2(id(), H5_INDEX_NAME, H5_ITER_INC, &index, collect_name, &names) < 0)
    fail("cannot list the attributes");
  return names;
}

namespace {
// Opens attribute `name` of `node` and checks it is one value of kind `want`.
Id open_attribute(const Node& node, const std::string& name, Kind want, Id& type) {
  const std::string where = node.path() + " attribute '" + name + "'";
  if (H5Aexists(node.id(), name.c_str()) <= 0)
    node.fail(where, "is missing; the file was not written by a compatible mfswarm");
  Id attr(H5Aopen(node.id(), name.c_str(), H5P_DEFAULT), H5Aclose);
  if (!attr.valid()) node.fail(where, "cannot be opened");
  type = Id(H5Aget_type(attr.get()), H5Tclose);
  const Kind got = kind_of(type.get());
  const bool numeric = want != Kind::string && (got == Kind::floating || got == Kind::integer);
  if (got != want && !numeric)
    node.fail(where, std::string("should be ") + kind_name(want) + " but is " + kind_name(got));
  Id space(H5Aget_space(attr.get()), H5Sclose);
  if (H5Sget_simple_extent_npoints(space.get()) != 1)
    node.fail(where, "should hold exactly one value");
  return attr;
}
}  // namespace

Kind Node::attribute_kind(const std::string& name) const {
  Id attr(H5Aopen(id(), name.c_str(), H5P_DEFAULT), H5Aclose);
  if (!attr.valid()) fail(path_ + " attribute '" + name + "'", "cannot be opened");
  Id type(H5Aget_type(attr.get()), H5Tclose);
  return kind_of(type.get());
}

std::string Node::get_string(const std::string& name) const {
  Id type;
  const Id attr = open_attribute(*this, name, Kind::string, type);
  const std::string where = path_ + " attribute '" + name + "'";
  if (H5Tis_variable_str(type.get()) > 0) {
    const Id mem = string_type(0);
    H5Tset_cset(mem.get(), H5Tget_cset(type.get()));  // no conversion between character sets
    char* text = nullptr;
    if (H5Aread(attr.get(), mem.get(), &text) < 0) fail(where, "cannot be read");
    std::string out = text == nullptr ? "" : text;
    H5free_memory(text);
    return out;
  }
  const std::size_t size = H5Tget_size(type.get());
  std::string out(size, '\0');
  if (size > 0 && H5Aread(attr.get(), type.get(), out.data()) < 0) fail(where, "cannot be read");
  while (!out.empty() && (out.back() == '\0' || out.back() == ' ')) out.pop_back();
  return out;
}

double Node::get_double(const std::string& name) const {
  Id type;
  const Id attr = open_attribute(*this, name, Kind::floating, type);
  double value = 0.0;
  if (H5Aread(attr.get(), H5T_NATIVE_DOUBLE, &value) < 0)
    fail(path_ + " attribute '" + name + "'", "cannot be read");
  return value;
}

std::int64_t Node::get_int(const std::string& name) const {
  Id type;
  const Id attr = open_attribute(*this, name, Kind::integer, type);
  if (kind_of(type.get()) != Kind::integer)
    fail(path_ + " attribute '" + name + "'",
         "should be an integer but is a floating-point number");
  std::int64_t value = 0;
  if (H5Aread(attr.get(), H5T_NATIVE_INT64, &value) < 0)
    fail(path_ + " attribute '" + name + "'", "cannot be read");
  return value;
}

}  // namespace mfswarm::h5
