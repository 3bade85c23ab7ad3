#pragma once
// A thin RAII wrapper over the HDF5 C API (1.10, with the HL library for dimension scales).
//
// Every object knows the file it lives in and its path inside it, so any failure names both,
// together with HDF5's own message. HDF5's automatic error printing is switched off.
// Failures in a file opened for reading are bad input and throw InputError (key = object path,
// where.file = file name); failures while writing are runtime failures and throw h5::WriteError.
// Handles close themselves; objects are move-only.
#include <hdf5.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace mfswarm::h5 {

// A failure while creating or writing a file (full disk, name clash, bad shape).
class WriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// True when HDF5's error stack holds a checksum mismatch (a chunk's Fletcher-32, or the checksum
// of an object header, heap or index); leaves the stack as it is.
bool checksum_failed();
// What a reader says of data that do not match their checksum (the file is damaged; write it
// again; `mfswarm info --verify` lists every damaged dataset).
std::string damaged_note();

// HDF5's message for the failure that just happened (the error stack, outermost and innermost
// entries), or "" when the stack is empty. Clears the stack.
std::string last_hdf5_message();

// `what` followed by why the write that just failed did so: the system's reason when HDF5 names
// one ("the disk is full (No space left on device)"), else HDF5's message. Clears the stack.
std::string describe_write_failure(const std::string& what);

// Makes every later write of the file that `object` belongs to (a file, group or dataset id)
// succeed without reaching the disk: the file's descriptor is pointed at an anonymous in-memory
// file. For a file being abandoned after a write failure (a full disk): HDF5 1.10 cannot close a
// file whose write-back fails (H5Fclose fails, keeps the id, and the library crashes when it
// closes it again at exit), so its remaining write-back must succeed. `reason` is kept for
// discarded_reason(), so that File::close still fails. Returns false when the file's driver
// offers no descriptor. Never throws.
bool discard_writes(hid_t object, const std::string& reason) noexcept;
// Why the writes of `file` were discarded ("" when they were not); forgets it.
std::string discarded_reason(hid_t file);

// Owns one hid_t and closes it with the matching H5?close. Closing never throws: a dataset or a
// file opened for writing is flushed first, and when that fails (the disk is full) the file's
// writes are discarded (discard_writes) so that the close itself cannot fail halfway.
class Id {
 public:
  using Closer = herr_t (*)(hid_t);
  Id() = default;
  Id(hid_t id, Closer close) : id_(id), close_(close) {}
  ~Id() { reset(); }
  Id(Id&& other) noexcept : id_(other.id_), close_(other.close_) { other.id_ = H5I_INVALID_HID; }
  Id& operator=(Id&& other) noexcept;
  Id(const Id&) = delete;
  Id& operator=(const Id&) = delete;
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  // Closes now; returns false when HDF5 reports a failure (e.g. a write-back on a full disk, in
  // which case nothing more of the file reaches the disk).
  bool reset() noexcept;

 private:
  hid_t id_ = H5I_INVALID_HID;
  Closer close_ = nullptr;
};

// What a dataset or attribute holds, by HDF5 type class.
enum class Kind { floating, integer, string, other };
Kind kind_of(hid_t type);  // by H5Tget_class

// Attributes, and the error context shared by files, groups and datasets.
class Node {
 public:
  hid_t id() const { return id_.get(); }
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }  // "/" for the root
  bool reading() const { return reading_; }          // opened read-only: failures are input errors

  // Scalar attributes; a string is stored as variable-length UTF-8. Replaces an existing one.
  void set_string(const std::string& name, const std::string& value) const;
  void set_double(const std::string& name, double value) const;
  void set_int(const std::string& name, std::int64_t value) const;

  bool has_attribute(const std::string& name) const;
  std::vector<std::string> attribute_names() const;  // in name order
  Kind attribute_kind(const std::string& name) const;
  // Readers accept variable-length and fixed strings, and any integer or float type (converted);
  // a missing attribute or one of another kind is an error naming it.
  std::string get_string(const std::string& name) const;
  double get_double(const std::string& name) const;
  std::int64_t get_int(const std::string& name) const;

  // Throws InputError (reading) or WriteError, naming the file, `object` (a path) and `what`,
  // followed by HDF5's message when there is one.
  [[noreturn]] void fail(const std::string& object, const std::string& what) const;
  [[noreturn]] void fail(const std::string& what) const { fail(path_, what); }

 protected:
  Node(Id id, std::string file, std::string path, bool reading)
      : id_(std::move(id)), file_(std::move(file)), path_(std::move(path)), reading_(reading) {}
  std::string child_path(const std::string& name) const;

  Id id_;
  std::string file_;
  std::string path_;
  bool reading_ = false;
};

// Threads that compress the chunks of a dataset while it is written, and that convert the fields
// of a table before (default 1; the commands set their --threads). The file's bytes do not depend
// on it: every chunk is shuffled and deflated as HDF5's own filters do, and the chunks are
// written in their order.
void set_compression_threads(int threads);
int compression_threads();  // the threads set above

// HDF5's Fletcher-32 checksum of `bytes` bytes (H5checksum.c: big-endian 16-bit words, an odd
// last byte as the high half of a word), as its fletcher32 filter computes it over a chunk's
// stored bytes and appends little-endian.
std::uint32_t fletcher32(const void* data, std::size_t bytes);

// The chunk shape of a dataset of `shape`: at most 32 768 values, the leading (slowest)
// dimensions halved first so that a chunk holds whole rows.
std::vector<hsize_t> chunk_shape(const std::vector<hsize_t>& shape);

// Shape, type and storage of a new dataset. Every numeric dataset with data is chunked (at most
// 32 768 values a chunk) and each chunk carries HDF5's Fletcher-32 checksum, so that a read of
// damaged bytes fails instead of returning them; a string dataset carries the checksum of its
// text in the attribute `fletcher32` (HDF5 cannot filter variable-length data).
struct DatasetOptions {
  std::string units;        // `units` attribute, written on every dataset ("1": dimensionless)
  std::string description;  // `description` attribute; skipped when empty
  int compression = 0;      // gzip level 0..9 (0: no shuffle or deflate, the checksum only)
};

// How a dataset's data are checked when read.
enum class Checksum {
  none,     // written without one (by mfswarm before checksums), or empty
  chunks,   // HDF5's fletcher32 filter on every chunk
  strings,  // the `fletcher32` attribute of a string dataset's text
};

class Dataset : public Node {
 public:
  std::vector<hsize_t> shape() const;
  Kind kind() const;
  std::size_t size() const;  // product of the shape

  // Whole-dataset reads, converting from any float (or integer) storage type. Data that do not
  // match their checksum are an InputError that says the file is damaged.
  std::vector<double> read_double() const;
  std::vector<float> read_float() const;
  std::vector<std::int64_t> read_int() const;
  std::vector<std::string> read_strings() const;
  Checksum checksum() const;

  // Dimension scales (H5DS): this dataset becomes a scale named `name`, or gets `scale` attached
  // to its dimension `dim`.
  void make_scale(const std::string& name) const;
  void attach_scale(const Dataset& scale, unsigned dim) const;

 private:
  friend class Group;
  using Node::Node;
};

class Group : public Node {
 public:
  Group create_group(const std::string& name) const;  // intermediate groups are created too
  Group open_group(const std::string& name) const;
  bool has(const std::string& name) const;  // a link of that name (or path) exists
  bool has_group(const std::string& name) const;
  bool has_dataset(const std::string& name) const;
  std::vector<std::string> children() const;  // link names, in name order
  void remove(const std::string& name) const;
  // An external link `name` -> object `target_object` of the file `target_file` (a path relative
  // to this file's folder, or absolute). The target need not exist yet.
  void link_external(const std::string& name, const std::string& target_file,
                     const std::string& target_object) const;

  // Datasets of shape `shape` (row-major data, product(shape) values).
  Dataset write(const std::string& name, const std::vector<hsize_t>& shape, const double* data,
                const DatasetOptions& options) const;
  Dataset write(const std::string& name, const std::vector<hsize_t>& shape, const float* data,
                const DatasetOptions& options) const;
  Dataset write(const std::string& name, const std::vector<hsize_t>& shape,
                const std::int64_t* data, const DatasetOptions& options) const;
  // The same from a vector, which must hold exactly product(shape) values (else WriteError).
  Dataset write(const std::string& name, const std::vector<hsize_t>& shape,
                const std::vector<double>& data, const DatasetOptions& options) const;
  Dataset write(const std::string& name, const std::vector<hsize_t>& shape,
                const std::vector<float>& data, const DatasetOptions& options) const;
  Dataset write(const std::string& name, const std::vector<hsize_t>& shape,
                const std::vector<std::int64_t>& data, const DatasetOptions& options) const;
  // 1-D dataset of variable-length UTF-8 strings.
  Dataset write_strings(const std::string& name, const std::vector<std::string>& values,
                        const DatasetOptions& options) const;
  Dataset open_dataset(const std::string& name) const;

 protected:
  friend class File;
  using Node::Node;

 private:
  template <class T>
  Dataset write_vector(const std::string& name, const std::vector<hsize_t>& shape,
                       const std::vector<T>& data, const DatasetOptions& options) const;
  Dataset write_typed(const std::string& name, const std::vector<hsize_t>& shape, hid_t file_type,
                      const void* data, const DatasetOptions& options, hid_t mem_type) const;
};

class File : public Group {
 public:
  // Creates (truncating) a file for writing. Throws WriteError.
  static File create(const std::string& path);
  // Opens an existing file read-only; a missing file, a file that is not HDF5, a truncated or
  // corrupt one throw InputError with what to do.
  static File open_read(const std::string& path);
  // Opens an existing file for reading and writing (appending groups). Open failures throw
  // InputError; later failures WriteError.
  static File open_write(const std::string& path);
  // Creates a file that lives in memory only (HDF5's core driver, no backing store), named `name`
  // in messages; image() gives its bytes. Throws WriteError.
  static File create_in_memory(const std::string& name);

  // The bytes of the whole file as it stands (flushed first): what a reader of the same file
  // written to disk would see. Throws WriteError.
  std::string image() const;

  // Writes everything to disk; throws WriteError on failure (e.g. the disk is full).
  void flush() const;
  // Flushes and closes; throws WriteError on failure (the file is then closed without writing
  // more). The destructor closes silently and never throws.
  void close();

 private:
  using Group::Group;
};

}  // namespace mfswarm::h5
