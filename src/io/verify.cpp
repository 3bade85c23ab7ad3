// Reading every dataset and attribute of a file as stored (verify.hpp).
#include "mfswarm/io/verify.hpp"

#include <algorithm>
#include <exception>

#include "mfswarm/core/error.hpp"
#include "mfswarm/io/h5.hpp"

namespace mfswarm::io {
namespace {

using State = DatasetCheck::State;

struct Link {
  std::string name;
  H5L_type_t type;
};

herr_t collect_link(hid_t, const char* name, const H5L_info_t* info, void* data) {
  static_cast<std::vector<Link>*>(data)->push_back({name, info->type});
  return 0;
}

// HDF5's reason for the failure that just happened, with the damage named when a checksum says so.
std::string reason(const std::string& what) {
  const bool checksum = h5::checksum_failed();
  const std::string hdf5 = h5::last_hdf5_message();
  std::string out = what;
  if (checksum) out += ": the stored bytes do not match their checksum";
  if (!hdf5.empty()) out += " (HDF5: " + hdf5 + ")";
  return out;
}

// The message of an InputError of the wrapper, without its file and object (given apart).
std::string message_of(const InputError& e) {
  return e.problems().empty() ? e.what() : e.problems()[0].message;
}

class Walker {
 public:
  explicit Walker(FileCheck& out) : out_(out) {}

  // Every attribute of the object `id` at `path`, read with its own type.
  void attributes(hid_t id, const std::string& path) {
    H5O_info_t info;
    if (H5Oget_info2(id, &info, H5O_INFO_NUM_ATTRS) < 0) {
      out_.problems.push_back(path + ": " + reason("its attributes cannot be counted"));
      return;
    }
    for (hsize_t i = 0; i < info.num_attrs; ++i) {
      h5::Id a(H5Aopen_by_idx(id, ".", H5_INDEX_NAME, H5_ITER_INC, i, H5P_DEFAULT, H5P_DEFAULT),
               H5Aclose);
      if (!a.valid()) {
        out_.problems.push_back(path + " attribute " + std::to_string(i) + ": " +
                                reason("cannot be opened"));
        continue;
      }
      const std::string name = attribute_name(a.get());
      h5::Id type(H5Aget_type(a.get()), H5Tclose), space(H5Aget_space(a.get()), H5Sclose);
      const hssize_t n = space.valid() ? H5Sget_simple_extent_npoints(space.get()) : -1;
      const std::size_t size = type.valid() ? H5Tget_size(type.get()) : 0;
      if (n < 0 || size == 0) {
        out_.problems.push_back(path + " attribute '" + name + "': " + reason("cannot be read"));
        continue;
      }
      std::vector<unsigned char> buf(static_cast<std::size_t>(n) * size + 1);
      if (H5Aread(a.get(), type.get(), buf.data()) < 0) {
        out_.problems.push_back(path + " attribute '" + name + "': " + reason("cannot be read"));
        continue;
      }
      if (H5Tdetect_class(type.get(), H5T_VLEN) > 0 || H5Tis_variable_str(type.get()) > 0)
        H5Dvlen_reclaim(type.get(), space.get(), H5P_DEFAULT, buf.data());
    }
  }

  void group(const h5::Group& g) {
    attributes(g.id(), g.path());
    std::vector<Link> links;
    hsize_t index = 0;
    if (H5Literate(g.id(), H5_INDEX_NAME, H5_ITER_INC, &index, collect_link, &links) < 0)
      out_.problems.push_back(g.path() + ": " + reason("its links cannot be listed"));
    for (const Link& link : links) {
      if (link.type != H5L_TYPE_HARD) continue;  // a sweep's points are files of their own
      const std::string path = g.path() == "/" ? "/" + link.name : g.path() + "/" + link.name;
      h5::Id obj(H5Oopen(g.id(), link.name.c_str(), H5P_DEFAULT), H5Oclose);
      if (!obj.valid()) {
        out_.problems.push_back(path + ": " + reason("cannot be opened"));
        continue;
      }
      const H5I_type_t kind = H5Iget_type(obj.get());
      obj.reset();
      try {
        if (kind == H5I_GROUP)
          group(g.open_group(link.name));
        else if (kind == H5I_DATASET)
          dataset(g.open_dataset(link.name));
      } catch (const InputError& e) {
        out_.problems.push_back(path + ": " + message_of(e));
      }
    }
  }

 private:
  static std::string attribute_name(hid_t a) {
    const ssize_t n = H5Aget_name(a, 0, nullptr);
    if (n <= 0) return "?";
    std::string name(static_cast<std::size_t>(n) + 1, '\0');
    H5Aget_name(a, name.size(), name.data());
    name.resize(static_cast<std::size_t>(n));
    return name;
  }

  void dataset(const h5::Dataset& d) {
    attributes(d.id(), d.path());
    DatasetCheck c;
    c.path = d.path();
    try {
      const h5::Checksum sum = d.checksum();
      const std::vector<hsize_t> shape = d.shape();
      hsize_t values = 1;
      for (hsize_t n : shape) values *= n;
      if (values == 0) {
        c.state = State::empty;
      } else if (d.kind() == h5::Kind::string) {
        for (const std::string& s : d.read_strings()) c.bytes += s.size() + 1;  // checks the sum
        c.state = sum == h5::Checksum::strings ? State::whole : State::unchecked;
      } else if (tiles(d, shape, c)) {  // else c.state is damaged
        c.state = sum == h5::Checksum::chunks ? State::whole : State::unchecked;
      }
    } catch (const InputError& e) {
      c.state = State::damaged;
      c.problem = message_of(e);
    }
    out_.datasets.push_back(std::move(c));
  }

  // Reads `d` one chunk at a time (one chunk-shaped tile of a contiguous dataset), as stored, so
  // that HDF5 checks every chunk's checksum; false with c.state = damaged at the first failure.
  bool tiles(const h5::Dataset& d, const std::vector<hsize_t>& shape, DatasetCheck& c) {
    const int rank = static_cast<int>(shape.size());
    std::vector<hsize_t> tile = h5::chunk_shape(shape);
    h5::Id dcpl(H5Dget_create_plist(d.id()), H5Pclose);
    if (dcpl.valid() && H5Pget_layout(dcpl.get()) == H5D_CHUNKED)
      H5Pget_chunk(dcpl.get(), rank, tile.data());
    h5::Id type(H5Dget_type(d.id()), H5Tclose), space(H5Dget_space(d.id()), H5Sclose);
    const std::size_t elem = H5Tget_size(type.get());
    hsize_t tile_values = 1;
    for (hsize_t t : tile) tile_values *= t;
    std::vector<unsigned char> buf(static_cast<std::size_t>(tile_values) * elem);
    std::vector<hsize_t> at(static_cast<std::size_t>(rank), 0), count(at.size());
    for (;;) {
      for (int k = 0; k < rank; ++k) count[k] = std::min(tile[k], shape[k] - at[k]);
      h5::Id mem(H5Screate_simple(rank, count.data(), nullptr), H5Sclose);
      if (H5Sselect_hyperslab(space.get(), H5S_SELECT_SET, at.data(), nullptr, count.data(),
                              nullptr) < 0 ||
          H5Dread(d.id(), type.get(), mem.get(), space.get(), H5P_DEFAULT, buf.data()) < 0) {
        std::string where;
        for (int k = 0; k < rank; ++k) {
          if (k > 0) where += ", ";
          where += std::to_string(at[k]);
        }
        c.state = State::damaged;
        c.problem = reason("the chunk at (" + where + ") cannot be read");
        return false;
      }
      hsize_t n = 1;
      for (hsize_t k : count) n *= k;
      c.bytes += n * elem;
      int k = rank - 1;  // the next tile: an odometer over the tile grid, last axis fastest
      for (; k >= 0; --k) {
        at[k] += tile[k];
        if (at[k] < shape[k]) break;
        at[k] = 0;
      }
      if (k < 0) return true;
    }
  }

  FileCheck& out_;
};

}  // namespace

int FileCheck::count(DatasetCheck::State s) const {
  return static_cast<int>(std::count_if(datasets.begin(), datasets.end(),
                                        [s](const DatasetCheck& d) { return d.state == s; }));
}

FileCheck verify_file(const std::string& path) {
  const h5::File f = h5::File::open_read(path);
  FileCheck out;
  out.file = path;
  Walker(out).group(f);
  return out;
}

}  // namespace mfswarm::io
