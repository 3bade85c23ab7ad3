// Datasets and dimension scales of the HDF5 wrapper.
#include <hdf5_hl.h>
#include <zlib.h>

#include <algorithm>
#include <atomic>
#include <cstring>
#include <new>

#include "mfswarm/core/thread_team.hpp"
#include "mfswarm/io/h5.hpp"

namespace mfswarm::h5 {
namespace {

// Chunks of at most this many values (256 KiB of doubles); the leading (slowest) dimensions are
// halved first so that a chunk holds whole rows.
constexpr hsize_t kChunkValues = 32768;

// The checksum of a string dataset's text: Fletcher-32 of every string's UTF-8 bytes, each
// followed by a NUL (so that ["ab", ""] and ["a", "b"] differ).
std::int64_t text_checksum(const std::vector<std::string>& values) {
  std::string all;
  for (const std::string& v : values) {
    all += v;
    all += '\0';
  }
  return fletcher32(all.data(), all.size());
}

std::atomic<int> writer_threads{1};

// The chunks of a dataset written by H5Dwrite_chunk, compressed on `threads` threads: each chunk
// is gathered from the row-major array (zeros beyond the dataset's extent, as HDF5 pads an edge
// chunk), shuffled byte by byte, deflated and followed by its Fletcher-32 checksum exactly as
// HDF5's shuffle, deflate and fletcher32 filters do (a raw chunk write bypasses the filters), in
// batches, and the batch is written in chunk order. The writer is here, not in HDF5, because
// HDF5's filter pipeline runs on the calling thread only; at dx = 1 m the table's gzip was most
// of the time a solve spends writing.
class ChunkWriter {
 public:
  ChunkWriter(const std::vector<hsize_t>& shape, const std::vector<hsize_t>& chunk, size_t elem,
              const void* data, int level)
      : shape_(shape),
        chunk_(chunk),
        elem_(elem),
        data_(static_cast<const unsigned char*>(data)),
        level_(level) {
    grid_.resize(shape.size());
    for (size_t d = 0; d < shape.size(); ++d) {
      grid_[d] = (shape[d] + chunk[d] - 1) / chunk[d];
      chunks_ *= grid_[d];
      values_ *= chunk[d];
    }
  }
  size_t chunks() const { return chunks_; }

  // Writes every chunk to dataset d; false when HDF5 refuses one.
  bool write(hid_t d, int threads) {
    const size_t batch = static_cast<size_t>(threads) * 8;
    std::vector<Slot> slots(std::min(batch, chunks_));
    ThreadTeam team(threads);
    for (size_t first = 0; first < chunks_; first += batch) {
      const size_t count = std::min(batch, chunks_ - first);
      team.each([&](int t) {
        for (size_t c = t; c < count; c += static_cast<size_t>(threads)) {
          try {  // nothing may leave a team's member: a failed chunk fails the write
            compress(first + c, slots[c]);
          } catch (const std::bad_alloc&) {
            slots[c].no_memory = true;
          }
        }
      });
      for (size_t c = 0; c < count; ++c) {
        if (slots[c].no_memory) throw std::bad_alloc();  // the command's memory message
        if (!slots[c].ok) return false;
        const std::vector<hsize_t> offset = origin(first + c);
        if (H5Dwrite_chunk(d, H5P_DEFAULT, 0, offset.data(), slots[c].size,
                           slots[c].packed.data()) < 0)
          return false;
      }
    }
    return true;
  }

 private:
  struct Slot {
    std::vector<unsigned char> raw, shuffled, packed;
    size_t size = 0;
    bool ok = false, no_memory = false;
  };

  std::vector<hsize_t> origin(size_t c) const {  // the chunk's first index on every axis
    std::vector<hsize_t> o(shape_.size());
    for (size_t d = shape_.size(); d-- > 0;) {
      o[d] = (c % grid_[d]) * chunk_[d];
      c /= grid_[d];
    }
    return o;
  }

  void compress(size_t c, Slot& s) const {
    s.ok = s.no_memory = false;
    const size_t bytes = values_ * elem_, rank = shape_.size();
    s.raw.assign(bytes, 0);
    const std::vector<hsize_t> o = origin(c);
    // Runs along the last axis, for every index of the leading axes inside the chunk.
    std::vector<hsize_t> at(rank, 0);  // index within the chunk
    const hsize_t run = std::min(chunk_[rank - 1], shape_[rank - 1] - o[rank - 1]);
    for (;;) {
      bool inside = true;
      size_t src = 0, dst = 0;
      for (size_t d = 0; d < rank; ++d) {
        inside = inside && o[d] + at[d] < shape_[d];
        src = src * shape_[d] + o[d] + at[d];
        dst = dst * chunk_[d] + at[d];
      }
      if (inside) std::memcpy(s.raw.data() + dst * elem_, data_ + src * elem_, run * elem_);
      size_t d = rank - 1;  // the next run: advance the leading axes like an odometer
      while (d-- > 0) {
        if (++at[d] < chunk_[d]) break;
        at[d] = 0;
      }
      if (d == static_cast<size_t>(-1)) break;
    }
    // HDF5's shuffle: byte j of every element, then byte j + 1.
    s.shuffled.resize(bytes);
    for (size_t j = 0; j < elem_; ++j)
      for (size_t i = 0; i < values_; ++i) s.shuffled[j * values_ + i] = s.raw[i * elem_ + j];
    uLongf packed = compressBound(static_cast<uLong>(bytes));
    s.packed.resize(packed);
    s.ok = ::compress2(s.packed.data(), &packed, s.shuffled.data(), static_cast<uLong>(bytes),
                       level_) == Z_OK;
    // HDF5's fletcher32 filter: the checksum of the stored bytes, appended little-endian.
    const std::uint32_t sum = fletcher32(s.packed.data(), packed);
    s.packed.resize(packed + 4);
    for (int b = 0; b < 4; ++b) s.packed[packed + b] = static_cast<unsigned char>(sum >> (8 * b));
    s.size = packed + 4;
  }

  std::vector<hsize_t> shape_, chunk_, grid_;
  size_t elem_;
  const unsigned char* data_;
  int level_;
  size_t chunks_ = 1, values_ = 1;
};

}  // namespace

std::vector<hsize_t> chunk_shape(const std::vector<hsize_t>& shape) {
  std::vector<hsize_t> chunk = shape;
  auto product = [&] {
    hsize_t p = 1;
    for (hsize_t c : chunk) p *= c;
    return p;
  };
  for (std::size_t i = 0; i < chunk.size() && product() > kChunkValues; ++i)
    while (chunk[i] > 1 && product() > kChunkValues) chunk[i] = (chunk[i] + 1) / 2;
  return chunk;
}

std::uint32_t fletcher32(const void* data, std::size_t bytes) {
  const auto* p = static_cast<const unsigned char*>(data);
  std::uint32_t sum1 = 0, sum2 = 0;
  // Big-endian 16-bit words, folded every 360 words (the most that cannot overflow).
  for (std::size_t words = bytes / 2; words > 0;) {
    const std::size_t run = std::min<std::size_t>(words, 360);
    words -= run;
    for (std::size_t i = 0; i < run; ++i, p += 2) {
      sum1 += static_cast<std::uint32_t>(p[0]) << 8 | p[1];
      sum2 += sum1;
    }
    sum1 = (sum1 & 0xffff) + (sum1 >> 16);
    sum2 = (sum2 & 0xffff) + (sum2 >> 16);
  }
  if (bytes % 2 != 0) {  // an odd last byte is the high half of a word
    sum1 += static_cast<std::uint32_t>(*p) << 8;
    sum2 += sum1;
    sum1 = (sum1 & 0xffff) + (sum1 >> 16);
    sum2 = (sum2 & 0xffff) + (sum2 >> 16);
  }
  sum1 = (sum1 & 0xffff) + (sum1 >> 16);
  sum2 = (sum2 & 0xffff) + (sum2 >> 16);
  return sum2 << 16 | sum1;
}

void set_compression_threads(int threads) { writer_threads.store(std::max(1, threads)); }
int compression_threads() { return writer_threads.load(); }

Dataset Group::write_typed(const std::string& name, const std::vector<hsize_t>& shape,
                           hid_t file_type, const void* data, const DatasetOptions& options,
                           hid_t mem_type) const {
  const std::string where = child_path(name);
  if (shape.empty() || shape.size() > 5) fail(where, "datasets have 1 to 5 dimensions");
  hsize_t size = 1;
  for (hsize_t n : shape) size *= n;
  Id space(H5Screate_simple(static_cast<int>(shape.size()), shape.data(), nullptr), H5Sclose);
  if (!space.valid()) fail(where, "cannot make the dataspace");
  Id dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  // Every dataset with data is chunked and carries HDF5's Fletcher-32 checksum per chunk, after
  // shuffle and deflate when compressed; variable-length strings cannot be filtered (HDF5 refuses)
  // and get a checksum attribute instead (write_strings). An empty dataset has no chunk.
  const bool filtered = size > 0 && H5Tis_variable_str(file_type) <= 0;
  const bool compressed = filtered && options.compression > 0;
  const std::vector<hsize_t> chunk = filtered ? chunk_shape(shape) : std::vector<hsize_t>{};
  const int level = std::min(options.compression, 9);
  if (filtered) H5Pset_chunk(dcpl.get(), static_cast<int>(chunk.size()), chunk.data());
  if (compressed) {
    H5Pset_shuffle(dcpl.get());
    H5Pset_deflate(dcpl.get(), static_cast<unsigned>(level));
  }
  if (filtered) H5Pset_fletcher32(dcpl.get());
  Id lcpl(H5Pcreate(H5P_LINK_CREATE), H5Pclose);
  H5Pset_create_intermediate_group(lcpl.get(), 1);
  Id d(H5Dcreate2(id(), name.c_str(), file_type, space.get(), lcpl.get(), dcpl.get(), H5P_DEFAULT),
       H5Dclose);
  if (!d.valid()) fail(where, "cannot create the dataset");
  // Chunks compressed in parallel where the memory's bytes are the file's (the types are equal
  // on little-endian machines) and there is more than one chunk.
  const int threads = writer_threads.load();
  bool written = false;
  if (compressed && threads > 1 && H5Tequal(file_type, mem_type) > 0) {
    ChunkWriter w(shape, chunk, H5Tget_size(file_type), data, level);
    if (w.chunks() > 1) {
      if (!w.write(d.get(), threads)) fail(where, "cannot write the dataset");
      written = true;
    }
  }
  if (!written && size > 0 && H5Dwrite(d.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    fail(where, "cannot write the dataset");
  Dataset out(std::move(d), file_, where, reading_);
  out.set_string("units", options.units);
  if (!options.description.empty()) out.set_string("description", options.description);
  return out;
}

Dataset Group::write(const std::string& name, const std::vector<hsize_t>& shape, const double* data,
                     const DatasetOptions& options) const {
  return write_typed(name, shape, H5T_IEEE_F64LE, data, options, H5T_NATIVE_DOUBLE);
}

Dataset Group::write(const std::string& name, const std::vector<hsize_t>& shape, const float* data,
                     const DatasetOptions& options) const {
  return write_typed(name, shape, H5T_IEEE_F32LE, data, options, H5T_NATIVE_FLOAT);
}

Dataset Group::write(const std::string& name, const std::vector<hsize_t>& shape,
                     const std::int64_t* data, const DatasetOptions& options) const {
  return write_typed(name, shape, H5T_STD_I64LE, data, options, H5T_NATIVE_INT64);
}

template <class T>
Dataset Group::write_vector(const std::string& name, const std::vector<hsize_t>& shape,
                            const std::vector<T>& data, const DatasetOptions& options) const {
  std::size_t size = 1;
  for (hsize_t n : shape) size *= static_cast<std::size_t>(n);
  if (data.size() != size)
    fail(child_path(name), "holds " + std::to_string(data.size()) + " values but its shape needs " +
                               std::to_string(size));
  return write(name, shape, data.data(), options);
}

Dataset Group::write(const std::string& name, const std::vector<hsize_t>& shape,
                     const std::vector<double>& data, const DatasetOptions& options) const {
  return write_vector(name, shape, data, options);
}

Dataset Group::write(const std::string& name, const std::vector<hsize_t>& shape,
                     const std::vector<float>& data, const DatasetOptions& options) const {
  return write_vector(name, shape, data, options);
}

Dataset Group::write(const std::string& name, const std::vector<hsize_t>& shape,
                     const std::vector<std::int64_t>& data, const DatasetOptions& options) const {
  return write_vector(name, shape, data, options);
}

Dataset Group::write_strings(const std::string& name, const std::vector<std::string>& values,
                             const DatasetOptions& options) const {
  Id type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.get(), H5T_VARIABLE);
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  std::vector<const char*> text;
  text.reserve(values.size());
  for (const std::string& v : values) text.push_back(v.c_str());
  DatasetOptions plain = options;
  plain.compression = 0;  // variable-length data live in the global heap; gzip would not help
  Dataset d = write_typed(name, {values.size()}, type.get(), text.data(), plain, type.get());
  d.set_int("fletcher32", text_checksum(values));
  return d;
}

// --- reading -----------------------------------------------------------------------------------
std::vector<hsize_t> Dataset::shape() const {
  Id space(H5Dget_space(id()), H5Sclose);
  const int rank = space.valid() ? H5Sget_simple_extent_ndims(space.get()) : -1;
  if (rank < 0) fail("cannot read the shape");
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  return dims;
}

std::size_t Dataset::size() const {
  std::size_t n = 1;
  for (hsize_t d : shape()) n *= static_cast<std::size_t>(d);
  return n;
}

Kind Dataset::kind() const {
  Id type(H5Dget_type(id()), H5Tclose);
  if (!type.valid()) fail("cannot read the type");
  return kind_of(type.get());
}

namespace {
// Why a read of `what` ("data", "strings") failed: damage when a checksum says so (Node::fail
// adds how), else a truncated or corrupt file.
std::string cannot_read(const std::string& what) {
  return checksum_failed() ? "cannot read the " + what
                           : "cannot read the " + what + "; the file is truncated or corrupt";
}

template <class T>
std::vector<T> read_numbers(const Dataset& d, hid_t mem_type, bool allow_float) {
  const Kind k = d.kind();
  if (k != Kind::integer && !(allow_float && k == Kind::floating))
    d.fail(allow_float ? "should hold numbers" : "should hold integers");
  std::vector<T> out(d.size());
  if (!out.empty() && H5Dread(d.id(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0)
    d.fail(cannot_read("data"));
  return out;
}
}  // namespace

std::vector<double> Dataset::read_double() const {
  return read_numbers<double>(*this, H5T_NATIVE_DOUBLE, true);
}

std::vector<float> Dataset::read_float() const {
  return read_numbers<float>(*this, H5T_NATIVE_FLOAT, true);
}

std::vector<std::int64_t> Dataset::read_int() const {
  return read_numbers<std::int64_t>(*this, H5T_NATIVE_INT64, false);
}

std::vector<std::string> Dataset::read_strings() const {
  if (kind() != Kind::string) fail("should hold strings");
  Id type(H5Dget_type(id()), H5Tclose);
  const std::size_t n = size();
  std::vector<std::string> out;
  out.reserve(n);
  if (n == 0) return out;
  if (H5Tis_variable_str(type.get()) > 0) {
    Id mem(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(mem.get(), H5T_VARIABLE);
    H5Tset_cset(mem.get(), H5Tget_cset(type.get()));
    std::vector<char*> text(n, nullptr);
    if (H5Dread(id(), mem.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, text.data()) < 0)
      fail(cannot_read("strings"));
    for (char* t : text) out.emplace_back(t == nullptr ? "" : t);
    Id space(H5Dget_space(id()), H5Sclose);
    H5Dvlen_reclaim(mem.get(), space.get(), H5P_DEFAULT, text.data());
    if (has_attribute("fletcher32") && get_int("fletcher32") != text_checksum(out))
      fail("cannot read the strings: " + damaged_note());
    return out;
  }
  const std::size_t width = H5Tget_size(type.get());
  std::vector<char> buffer(n * width);
  if (H5Dread(id(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer.data()) < 0)
    fail(cannot_read("strings"));
  for (std::size_t i = 0; i < n; ++i) {
    std::string s(buffer.data() + i * width, width);
    while (!s.empty() && (s.back() == '\0' || s.back() == ' ')) s.pop_back();
    out.push_back(std::move(s));
  }
  return out;
}

Checksum Dataset::checksum() const {
  Id dcpl(H5Dget_create_plist(id()), H5Pclose);
  if (!dcpl.valid()) fail("cannot read the storage properties");
  unsigned flags = 0;
  std::size_t n = 0;
  if (H5Pget_filter_by_id2(dcpl.get(), H5Z_FILTER_FLETCHER32, &flags, &n, nullptr, 0, nullptr,
                           nullptr) >= 0)
    return Checksum::chunks;
  H5Eclear2(H5E_DEFAULT);
  return has_attribute("fletcher32") ? Checksum::strings : Checksum::none;
}

// --- dimension scales --------------------------------------------------------------------------
void Dataset::make_scale(const std::string& name) const {
  if (H5DSset_scale(id(), name.c_str()) < 0) fail("cannot make it a dimension scale");
}

void Dataset::attach_scale(const Dataset& scale, unsigned dim) const {
  if (H5DSattach_scale(id(), scale.id(), dim) < 0)
    fail("cannot attach the dimension scale " + scale.path() + " to dimension " +
         std::to_string(dim));
}

}  // namespace mfswarm::h5
