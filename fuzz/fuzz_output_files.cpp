// Fuzz target: mutated mfswarm HDF5 files given to `mfswarm simulate --policy FILE`,
// `mfswarm info` and `mfswarm info --verify`, read by the policy reader, the run reader and the
// verifier. A bad file must end in InputError (the verifier: in a report of what is damaged),
// never in another exception, a crash, a leak or an out-of-bounds read.
//
// The mutations are structural: the input picks one of four valid files (a line policy, a plane
// policy, a run, a run with its policy; tests/io_fixtures.hpp) and a list of edits made through
// the HDF5 API: delete a dataset, group or attribute, replace an attribute by one of another type
// or value, replace a dataset by one of another rank, shape and type, or overwrite values with
// NaN, inf, negative, huge or arbitrary numbers; and flip bits inside the stored chunks of a
// dataset, as a failing disk would, which the chunks' checksums must catch. Why not flip the
// file's bytes anywhere: Debian's HDF5 1.10.8 itself loops or crashes on corrupt metadata (e.g. in
// its global heap, H5HG_read) before mfswarm sees anything, and leaks a block when an object
// header fails its checksum, which no check in mfswarm can prevent; the other edits keep every
// file valid HDF5, so what is tested is mfswarm's readers.
#include <hdf5.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "io_fixtures.hpp"
#include "mfswarm/core/error.hpp"
#include "mfswarm/io/policy_file.hpp"
#include "mfswarm/io/run_file.hpp"
#include "mfswarm/io/verify.hpp"

namespace {

using namespace mfswarm;

// The fuzzer's bytes, consumed front to back; zeros once they run out.
struct Bytes {
  const std::uint8_t* p;
  std::size_t n;
  bool empty() const { return n == 0; }
  std::uint8_t u8() {
    if (n == 0) return 0;
    --n;
    return *p++;
  }
  double f64() {
    static const double special[] = {std::numeric_limits<double>::quiet_NaN(),
                                     std::numeric_limits<double>::infinity(),
                                     -std::numeric_limits<double>::infinity(),
                                     0.0,
                                     -1.0,
                                     1e308,
                                     -1e308,
                                     std::numeric_limits<double>::denorm_min(),
                                     2.0,
                                     1e9};
    const std::uint8_t k = u8();
    if (k < 200) return special[k % 10];
    double v = 0.0;
    std::uint8_t raw[8];
    for (std::uint8_t& b : raw) b = u8();
    std::memcpy(&v, raw, sizeof v);
    return v;
  }
};

herr_t collect_link(hid_t, const char* name, const H5L_info_t*, void* data) {
  static_cast<std::vector<std::string>*>(data)->push_back(name);
  return 0;
}

herr_t collect_attribute(hid_t, const char* name, const H5A_info_t*, void* data) {
  static_cast<std::vector<std::string>*>(data)->push_back(name);
  return 0;
}

// Every object path below the root ("/" first), in name order (the 1.10 format's native order
// is the order of creation).
std::vector<std::string> object_paths(hid_t file) {
  std::vector<std::string> paths{"/"};
  H5Lvisit(file, H5_INDEX_NAME, H5_ITER_INC, collect_link, &paths);
  return paths;
}

hid_t make_type(std::uint8_t kind) {
  switch (kind % 4) {
    case 0:
      return H5Tcopy(H5T_NATIVE_DOUBLE);
    case 1:
      return H5Tcopy(H5T_NATIVE_FLOAT);
    case 2:
      return H5Tcopy(H5T_NATIVE_INT64);
    default: {
      const hid_t t = H5Tcopy(H5T_C_S1);
      H5Tset_size(t, H5T_VARIABLE);
      return t;
    }
  }
}

// Writes `count` values of `type` drawn from the bytes (strings: short, from the bytes too).
void write_values(hid_t obj, bool attribute, hid_t type, std::size_t count, Bytes& in) {
  if (H5Tget_class(type) == H5T_STRING) {
    std::vector<std::string> text(count);
    std::vector<const char*> ptrs(count);
    for (std::size_t i = 0; i < count; ++i) {
      const int len = in.u8() % 12;
      for (int c = 0; c < len; ++c) text[i].push_back(static_cast<char>(' ' + in.u8() % 95));
      ptrs[i] = text[i].c_str();
    }
    if (attribute)
      H5Awrite(obj, type, ptrs.data());
    else
      H5Dwrite(obj, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, ptrs.data());
    return;
  }
  std::vector<double> v(count);
  for (double& x : v) x = in.f64();
  // Converted by HDF5 to the stored type (out-of-range values saturate or become the fill).
  const hid_t dxpl = H5Pcreate(H5P_DATASET_XFER);
  if (attribute)
    H5Awrite(obj, H5T_NATIVE_DOUBLE, v.data());
  else
    H5Dwrite(obj, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, dxpl, v.data());
  H5Pclose(dxpl);
}

hid_t make_space(Bytes& in, std::size_t& count) {
  const int rank = in.u8() % 4;  // 0: scalar
  hsize_t dims[3] = {1, 1, 1};
  count = 1;
  for (int r = 0; r < rank; ++r) {
    dims[r] = in.u8() % 17;
    count *= dims[r];
  }
  return rank == 0 ? H5Screate(H5S_SCALAR) : H5Screate_simple(rank, dims, nullptr);
}

// A byte of the file to flip once it is closed: inside a chunk's stored bytes.
struct Flip {
  haddr_t at;
  std::uint8_t mask;
};

void edit(hid_t file, Bytes& in, std::vector<Flip>& flips) {
  const std::vector<std::string> paths = object_paths(file);
  const std::string path = paths[in.u8() % paths.size()];
  const std::uint8_t op = in.u8() % 6;
  const hid_t obj = H5Oopen(file, path.c_str(), H5P_DEFAULT);
  if (obj < 0) return;
  const H5I_type_t kind = H5Iget_type(obj);
  std::vector<std::string> attributes;
  H5Aiterate2(obj, H5_INDEX_NAME, H5_ITER_NATIVE, nullptr, collect_attribute, &attributes);
  const std::string attribute =
      attributes.empty() ? std::string("extra") : attributes[in.u8() % attributes.size()];
  if (op == 0 && path != "/") {  // delete the object
    H5Oclose(obj);
    H5Ldelete(file, path.c_str(), H5P_DEFAULT);
    return;
  }
  if (op <= 2) {  // delete, or replace, an attribute
    if (H5Aexists(obj, attribute.c_str()) > 0) H5Adelete(obj, attribute.c_str());
    if (op == 2) {
      std::size_t count = 0;
      const hid_t space = make_space(in, count);
      const hid_t type = make_type(in.u8());
      const hid_t a = H5Acreate2(obj, attribute.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
      if (a >= 0) {
        write_values(a, true, type, count, in);
        H5Aclose(a);
      }
      H5Tclose(type);
      H5Sclose(space);
    }
    H5Oclose(obj);
    return;
  }
  if (kind != H5I_DATASET) {
    H5Oclose(obj);
    return;
  }
  if (op == 5) {  // damage one of its chunks' stored bytes (after the file is closed)
    const hid_t space = H5Dget_space(obj);
    hsize_t chunks = 0, offset[8] = {}, size = 0;
    unsigned mask = 0;
    haddr_t addr = 0;
    if (H5Dget_num_chunks(obj, space, &chunks) >= 0 && chunks > 0 &&
        H5Dget_chunk_info(obj, space, in.u8() % chunks, offset, &mask, &addr, &size) >= 0 &&
        size > 0) {
      const hsize_t at = (static_cast<hsize_t>(in.u8()) << 8 | in.u8()) % size;
      flips.push_back({addr + at, static_cast<std::uint8_t>(1u << (in.u8() % 8))});
    }
    H5Eclear2(H5E_DEFAULT);
    H5Sclose(space);
    H5Oclose(obj);
    return;
  }
  if (op == 3) {  // replace the dataset by another rank, shape and type
    H5Oclose(obj);
    H5Ldelete(file, path.c_str(), H5P_DEFAULT);
    std::size_t count = 0;
    const hid_t space = make_space(in, count);
    const hid_t type = make_type(in.u8());
    const hid_t d =
        H5Dcreate2(file, path.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    if (d >= 0) {
      write_values(d, false, type, count, in);
      H5Dclose(d);
    }
    H5Tclose(type);
    H5Sclose(space);
    return;
  }
  // op 4: overwrite a few values of a numeric dataset in place.
  const hid_t type = H5Dget_type(obj);
  const hid_t space = H5Dget_space(obj);
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  const H5T_class_t cls = H5Tget_class(type);
  if (n > 0 && n <= (1 << 20) && (cls == H5T_FLOAT || cls == H5T_INTEGER)) {
    std::vector<double> v(static_cast<std::size_t>(n));
    if (H5Dread(obj, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) >= 0) {
      const int edits = 1 + in.u8() % 4;
      for (int e = 0; e < edits; ++e) {
        const std::size_t i = (static_cast<std::size_t>(in.u8()) << 8 | in.u8()) % v.size();
        v[i] = in.f64();
      }
      H5Dwrite(obj, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
    }
  }
  H5Sclose(space);
  H5Tclose(type);
  H5Oclose(obj);
}

std::string scratch_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("mfswarm-fuzz-" + std::to_string(getpid()) + "-" + name + ".h5"))
      .string();
}

// The four valid files, written once (the atomic writer syncs to disk, too slow per input).
std::vector<std::string> base_files() {
  const PolicyTable line = test::make_policy(1, 3, 4);
  const RunResult run = test::make_run(2, 3, 2);
  std::vector<std::string> paths;
  for (const char* name : {"line", "plane", "run", "run_policy"})
    paths.push_back(scratch_path(name));
  io::save_policy_file(paths[0], line, {"geometry:\n  dims: 1\n", "fuzz"}, 0);
  io::save_policy_file(paths[1], test::make_policy(2, 2, 3, 2), {"geometry:\n  dims: 2\n", "fuzz"},
                       0);
  io::save_run_file(paths[2], run, {"sim:\n  seed: 1\n", "fuzz"}, nullptr, {0, true});
  io::save_run_file(paths[3], run, {"sim:\n  seed: 1\n", "fuzz"}, &line, {0, false});
  return paths;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = scratch_path("input");
  static const std::vector<std::string> bases = base_files();
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  Bytes in{data, size};
  std::filesystem::copy_file(bases[in.u8() % bases.size()], path,
                             std::filesystem::copy_options::overwrite_existing);
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  if (file < 0) return 0;
  // A chunk flip ends the edits: a later edit could free the chunk's space and HDF5 reuse it for
  // metadata, and a flip there is the damaged metadata that Debian's HDF5 1.10.8 mishandles (it
  // leaks a block on a failed checksum; see the header).
  std::vector<Flip> flips;
  for (int k = 0; k < 8 && !in.empty() && flips.empty(); ++k) edit(file, in, flips);
  H5Fclose(file);
  if (!flips.empty()) {
    std::fstream raw(path, std::ios::in | std::ios::out | std::ios::binary);
    for (const Flip& f : flips) {
      char byte = 0;
      raw.seekg(static_cast<std::streamoff>(f.at));
      raw.read(&byte, 1);
      byte = static_cast<char>(byte ^ f.mask);
      raw.seekp(static_cast<std::streamoff>(f.at));
      raw.write(&byte, 1);
    }
  }
  try {
    const PolicyTable t = io::load_policy_file(path);
    (void)check(t);
  } catch (const InputError&) {
  }
  try {
    (void)io::load_run_file(path);
  } catch (const InputError&) {
  }
  try {
    (void)io::verify_file(path);
  } catch (const InputError&) {
  }
  return 0;
}
