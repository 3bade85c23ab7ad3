// Handles, error context and scalar attributes of the HDF5 wrapper.
#include <sys/mman.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>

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

namespace {
herr_t find_checksum_entry(unsigned, const H5E_error2_t* entry, void* found) {
  if (entry->desc != nullptr && std::strstr(entry->desc, "checksum") != nullptr)
    *static_cast<bool*>(found) = true;
  return 0;
}
}  // namespace

bool checksum_failed() {
  bool found = false;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_DOWNWARD, find_checksum_entry, &found);
  return found;
}

std::string damaged_note() {
  return "the stored bytes do not match their checksum: the file was damaged after mfswarm wrote "
         "it (on disk or in a copy); write it again (`mfswarm info --verify FILE` lists every "
         "damaged dataset)";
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

namespace {
// Why the writes of a file were discarded, by file name, until File::close reports it.
std::mutex discarded_mutex;
std::map<std::string, std::string>& discarded() {
  static std::map<std::string, std::string> reasons;
  return reasons;
}

std::string file_name(hid_t file) {
  const ssize_t n = H5Fget_name(file, nullptr, 0);
  if (n <= 0) return "";
  std::string name(static_cast<std::size_t>(n) + 1, '\0');
  H5Fget_name(file, name.data(), name.size());
  name.resize(static_cast<std::size_t>(n));
  return name;
}
}  // namespace

std::string discarded_reason(hid_t file) {
  const std::string name = file_name(file);
  const std::lock_guard<std::mutex> lock(discarded_mutex);
  const auto it = discarded().find(name);
  if (it == discarded().end()) return "";
  std::string reason = it->second;
  discarded().erase(it);
  return reason;
}

bool discard_writes(hid_t object, const std::string& reason) noexcept {
  const hid_t file = H5Iget_file_id(object);
  if (file < 0) {
    H5Eclear2(H5E_DEFAULT);
    return false;
  }
  try {
    const std::string name = file_name(file);
    const std::lock_guard<std::mutex> lock(discarded_mutex);
    discarded().emplace(name, reason);
  } catch (...) {  // out of memory: the close below still cannot fail
  }
  bool done = false;
  const hid_t fapl = H5Fget_access_plist(file);
  void* handle = nullptr;
  if (fapl >= 0 && H5Pget_driver(fapl) == H5FD_SEC2 &&
      H5Fget_vfd_handle(file, fapl, &handle) >= 0 && handle != nullptr) {
    const int fd = *static_cast<int*>(handle);
    const int sink = memfd_create("mfswarm-discarded", MFD_CLOEXEC);
    if (sink >= 0) {
      done = dup2(sink, fd) == fd;
      close(sink);
    }
  }
  if (fapl >= 0) H5Pclose(fapl);
  H5Fclose(file);  // the reference H5Iget_file_id added; the file stays open
  H5Eclear2(H5E_DEFAULT);
  return done;
}

bool Id::reset() noexcept {
  bool ok = true;
  if (id_ >= 0 && close_ != nullptr) {
    // A pending write-back that fails in H5Dclose or H5Fclose leaves HDF5 in a state it cannot
    // leave cleanly, so flush first and, on failure, let nothing more reach the disk.
    bool flushed = true;
    unsigned intent = 0;
    if (close_ == &H5Dclose)
      flushed = H5Dflush(id_) >= 0;
    else if (close_ == &H5Fclose && H5Fget_intent(id_, &intent) >= 0 && (intent & H5F_ACC_RDWR))
      flushed = H5Fflush(id_, H5F_SCOPE_LOCAL) >= 0;
    if (!flushed) {
      try {
        discard_writes(id_, describe_write_failure("a write-back failed"));
      } catch (...) {
        discard_writes(id_, "a write-back failed");
      }
    }
    ok = flushed && close_(id_) >= 0;
    if (!flushed) {
      close_(id_);
      H5Eclear2(H5E_DEFAULT);
    }
  }
  id_ = H5I_INVALID_HID;
  return ok;
}

std::string describe_write_failure(const std::string& what) {
  const std::string hdf5 = last_hdf5_message();
  if (hdf5.empty()) return what;
  // The system's reason when HDF5 names one ("errno = 28" is a full disk), else HDF5's text.
  const std::size_t at = hdf5.find("errno = ");
  const int err = at == std::string::npos ? 0 : std::atoi(hdf5.c_str() + at + 8);
  if (err == ENOSPC || err == EDQUOT)
    return what + ": the disk is full (" + std::strerror(err) + ")";
  if (err > 0) return what + ": " + std::strerror(err);
  return what + " (HDF5: " + hdf5 + ")";
}

void Node::fail(const std::string& object, const std::string& what) const {
  if (!reading_)
    throw WriteError("cannot write '" + file_ + "': " + object + ": " +
                     describe_write_failure(what));
  // A checksum that does not match (HDF5's Fletcher-32 of a chunk, or of its metadata) is damage.
  const std::string text = checksum_failed() ? what + ": " + damaged_note() : what;
  const std::string hdf5 = last_hdf5_message();
  throw InputError(object, hdf5.empty() ? text : text + " (HDF5: " + hdf5 + ")",
                   SourceLocation{file_, 0, 0});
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
  const htri_t exists = H5Aexists(id(), name.c_str());
  if (exists < 0 && reading_) fail(path_ + " attribute '" + name + "'", "cannot be looked up");
  H5Eclear2(H5E_DEFAULT);
  return exists > 0;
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
