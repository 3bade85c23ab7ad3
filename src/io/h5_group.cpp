// Files and groups of the HDF5 wrapper.
#include <atomic>
#include <cerrno>
#include <filesystem>
#include <string>

#include "mfswarm/core/error.hpp"
#include "mfswarm/io/h5.hpp"

namespace mfswarm::h5 {
namespace {

// Switches HDF5's automatic error printing off; failures come back as exceptions instead.
void quiet() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }
// The in-memory driver's growth step [bytes].
constexpr std::size_t kImageIncrement = 1 << 20;

herr_t collect_link(hid_t, const char* name, const H5L_info_t*, void* data) {
  static_cast<std::vector<std::string>*>(data)->emplace_back(name);
  return 0;
}

// The type of object at `name` below `g` (H5I_GROUP, H5I_DATASET, ...), or H5I_BADID. An object
// of a file being read whose header fails its checksum is damage, not a missing object.
H5I_type_t object_type(const Group& g, const std::string& name) {
  Id obj(H5Oopen(g.id(), name.c_str(), H5P_DEFAULT), H5Oclose);
  if (!obj.valid() && g.reading() && checksum_failed())
    g.fail(g.path() == "/" ? "/" + name : g.path() + "/" + name, "cannot be opened");
  H5Eclear2(H5E_DEFAULT);
  return obj.valid() ? H5Iget_type(obj.get()) : H5I_BADID;
}

FileError open_problem(const std::string& path, const std::string& what, int error_number) {
  return FileError("", "'" + path + "' " + what, SourceLocation{}, error_number);
}

}  // namespace

Group Group::create_group(const std::string& name) const {
  Id lcpl(H5Pcreate(H5P_LINK_CREATE), H5Pclose);
  H5Pset_create_intermediate_group(lcpl.get(), 1);
  Id g(H5Gcreate2(id(), name.c_str(), lcpl.get(), H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
  if (!g.valid()) fail(child_path(name), "cannot create the group");
  return Group(std::move(g), file_, child_path(name), reading_);
}

Group Group::open_group(const std::string& name) const {
  if (!has_group(name))
    fail(child_path(name), "group is missing; the file is not a complete mfswarm file");
  Id g(H5Gopen2(id(), name.c_str(), H5P_DEFAULT), H5Gclose);
  if (!g.valid()) fail(child_path(name), "cannot open the group");
  return Group(std::move(g), file_, child_path(name), reading_);
}

bool Group::has(const std::string& name) const {
  // H5Lexists needs every intermediate link to exist, so walk the path one link at a time.
  std::string prefix;
  std::size_t start = 0;
  while (start <= name.size()) {
    const std::size_t end = name.find('/', start);
    const std::string part = name.substr(start, end == std::string::npos ? end : end - start);
    if (!part.empty()) {
      prefix += (prefix.empty() ? "" : "/") + part;
      const htri_t exists = H5Lexists(id(), prefix.c_str(), H5P_DEFAULT);
      if (exists < 0 && reading_ && checksum_failed())
        fail(child_path(prefix), "cannot be looked up");
      H5Eclear2(H5E_DEFAULT);
      if (exists <= 0) return false;
    }
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return !prefix.empty();
}

bool Group::has_group(const std::string& name) const {
  return has(name) && object_type(*this, name) == H5I_GROUP;
}

bool Group::has_dataset(const std::string& name) const {
  return has(name) && object_type(*this, name) == H5I_DATASET;
}

std::vector<std::string> Group::children() const {
  std::vector<std::string> names;
  hsize_t index = 0;
  if (H5Literate(id(), H5_INDEX_NAME, H5_ITER_INC, &index, collect_link, &names) < 0)
    fail("cannot list the group");
  return names;
}

void Group::remove(const std::string& name) const {
  if (H5Ldelete(id(), name.c_str(), H5P_DEFAULT) < 0) fail(child_path(name), "cannot remove");
}

void Group::link_external(const std::string& name, const std::string& target_file,
                          const std::string& target_object) const {
  Id lcpl(H5Pcreate(H5P_LINK_CREATE), H5Pclose);
  H5Pset_create_intermediate_group(lcpl.get(), 1);
  if (H5Lcreate_external(target_file.c_str(), target_object.c_str(), id(), name.c_str(), lcpl.get(),
                         H5P_DEFAULT) < 0)
    fail(child_path(name), "cannot create the external link to '" + target_file + "'");
}

Dataset Group::open_dataset(const std::string& name) const {
  if (!has_dataset(name))
    fail(child_path(name), "dataset is missing; the file is not a complete mfswarm file");
  Id d(H5Dopen2(id(), name.c_str(), H5P_DEFAULT), H5Dclose);
  if (!d.valid()) fail(child_path(name), "cannot open the dataset");
  return Dataset(std::move(d), file_, child_path(name), reading_);
}

// --- files -------------------------------------------------------------------------------------
File File::create(const std::string& path) {
  quiet();
  // The POSIX driver, named: a failed write-back is then discarded through its descriptor.
  Id fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  H5Pset_fapl_sec2(fapl.get());
  // The file format of HDF5 1.10 (readable by any client built on HDF5 1.10 or later): its
  // object headers, link and attribute storage and chunk indexes carry checksums of their own, so
  // that damaged attributes and structure fail to read as damaged data do, and a dataset of one
  // chunk needs no index (a sweep point is about half the size it has in HDF5's default, earliest
  // format). Only the global heap, which holds variable-length strings, has no checksum in any
  // version.
  H5Pset_libver_bounds(fapl.get(), H5F_LIBVER_V110, H5F_LIBVER_V110);
  Id f(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()), H5Fclose);
  if (!f.valid())
    throw WriteError("cannot write '" + path + "': " + describe_write_failure("cannot create it"));
  discarded_reason(f.get());  // forgets an earlier file of this name
  return File(std::move(f), path, "/", false);
}

File File::create_in_memory(const std::string& name) {
  quiet();
  // Each in-memory file needs a name of its own while it is open (HDF5 keeps a list of open files).
  static std::atomic<unsigned long> counter{0};
  const std::string unique = name + " (in memory " + std::to_string(++counter) + ")";
  Id fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  H5Pset_fapl_core(fapl.get(), kImageIncrement, 0);
  Id f(H5Fcreate(unique.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()), H5Fclose);
  if (!f.valid())
    throw WriteError("cannot create '" + name + "' in memory: " + last_hdf5_message());
  return File(std::move(f), name, "/", false);
}

std::string File::image() const {
  flush();
  const ssize_t size = H5Fget_file_image(id(), nullptr, 0);
  if (size < 0) fail("cannot take the file's image");
  std::string bytes(static_cast<std::size_t>(size), '\0');
  if (H5Fget_file_image(id(), bytes.data(), bytes.size()) != size)
    fail("cannot take the file's image");
  return bytes;
}

namespace {
Id open_existing(const std::string& path, unsigned flags) {
  quiet();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    throw open_problem(path, "does not exist; check the path", ENOENT);
  if (std::filesystem::is_directory(path, ec))
    throw open_problem(path, "is a folder; give an mfswarm HDF5 file", EISDIR);
  const htri_t is_hdf5 = H5Fis_hdf5(path.c_str());
  H5Eclear2(H5E_DEFAULT);
  if (is_hdf5 <= 0)
    throw open_problem(path,
                       "is not an HDF5 file; give a file written by mfswarm (solve, simulate, "
                       "run or sweep)",
                       0);
  Id fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  H5Pset_fapl_sec2(fapl.get());
  Id f(H5Fopen(path.c_str(), flags, fapl.get()), H5Fclose);
  if (!f.valid()) {
    const std::string hdf5 = last_hdf5_message();
    throw open_problem(
        path,
        "cannot be opened as HDF5; it is truncated or corrupt (HDF5: " + hdf5 + "); write it again",
        0);
  }
  return f;
}
}  // namespace

File File::open_read(const std::string& path) {
  return File(open_existing(path, H5F_ACC_RDONLY), path, "/", true);
}

File File::open_write(const std::string& path) {
  Id f = open_existing(path, H5F_ACC_RDWR);
  discarded_reason(f.get());  // forgets an earlier file of this name
  return File(std::move(f), path, "/", false);
}

void File::flush() const {
  if (H5Fflush(id(), H5F_SCOPE_GLOBAL) < 0) fail("cannot flush the file to disk");
}

void File::close() {
  if (!id_.valid()) return;
  if (!reading_) {
    // A dataset whose write-back failed when it closed left the file incomplete.
    const std::string reason = discarded_reason(id());
    if (!reason.empty()) {
      id_.reset();
      throw WriteError("cannot write '" + file_ + "': " + reason);
    }
    flush();
  }
  if (!id_.reset()) fail("cannot close the file");
}

}  // namespace mfswarm::h5
