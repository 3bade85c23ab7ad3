#pragma once
// Damaging an HDF5 file on disk as a failing disk or a bad copy would: bytes flipped inside the
// stored data of one dataset, found through HDF5's own map of where its chunks lie.
#include <hdf5.h>

#include <cstdint>
#include <fstream>
#include <iterator>
#include <string>

namespace mfswarm::test {

// Where the stored bytes of chunk `chunk` of dataset `name` start and how many there are (the
// whole data of a contiguous dataset); size 0 when it has none.
struct StoredBytes {
  haddr_t address = 0;
  hsize_t size = 0;
};
inline StoredBytes stored_bytes(const std::string& path, const std::string& name,
                                hsize_t chunk = 0) {
  StoredBytes out;
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t d = H5Dopen2(f, name.c_str(), H5P_DEFAULT);
  const hid_t dcpl = H5Dget_create_plist(d);
  if (H5Pget_layout(dcpl) == H5D_CHUNKED) {
    const hid_t space = H5Dget_space(d);
    unsigned mask = 0;
    hsize_t offset[8] = {};
    H5Dget_chunk_info(d, space, chunk, offset, &mask, &out.address, &out.size);
    H5Sclose(space);
  } else {
    out.address = H5Dget_offset(d);
    out.size = H5Dget_storage_size(d);
  }
  H5Pclose(dcpl);
  H5Dclose(d);
  H5Fclose(f);
  return out;
}

// Flips one bit of the byte at `at` bytes into the stored data of chunk `chunk` of dataset
// `name` (at < 0: the middle). Returns false when the dataset stores nothing there.
inline bool damage_dataset(const std::string& path, const std::string& name, hsize_t chunk = 0,
                           long long at = -1) {
  const StoredBytes b = stored_bytes(path, name, chunk);
  if (b.size == 0 || b.address == HADDR_UNDEF) return false;
  const hsize_t where = b.address + (at < 0 ? b.size / 2 : static_cast<hsize_t>(at));
  std::fstream file(path, std::ios::in | std::ios::out | std::ios::binary);
  file.seekg(static_cast<std::streamoff>(where));
  char byte = 0;
  file.read(&byte, 1);
  byte = static_cast<char>(byte ^ 0x10);
  file.seekp(static_cast<std::streamoff>(where));
  file.write(&byte, 1);
  return static_cast<bool>(file);
}

// Flips one bit of the value of attribute `name`, whose stored bytes are `value`: the first
// occurrence of `value` within 128 bytes after the attribute's name (its message in an object
// header or in the dense attribute storage). Returns false when the file does not hold it.
inline bool damage_attribute(const std::string& path, const std::string& name,
                             const std::string& value) {
  std::fstream file(path, std::ios::in | std::ios::out | std::ios::binary);
  const std::string all((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  const std::size_t at = all.find(name + '\0');
  if (at == std::string::npos) return false;
  const std::size_t v = all.substr(at, 128).find(value);
  if (v == std::string::npos) return false;
  file.clear();
  file.seekp(static_cast<std::streamoff>(at + v));
  const char byte = static_cast<char>(all[at + v] ^ 0x01);
  file.write(&byte, 1);
  return static_cast<bool>(file);
}

// Flips one bit of the first occurrence of `text` in the file (e.g. a string dataset's text in
// the global heap). Returns false when the file does not hold it.
inline bool damage_text(const std::string& path, const std::string& text) {
  std::fstream file(path, std::ios::in | std::ios::out | std::ios::binary);
  const std::string all((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  const std::size_t at = all.find(text);
  if (at == std::string::npos) return false;
  file.clear();
  file.seekp(static_cast<std::streamoff>(at));
  const char byte = static_cast<char>(all[at] ^ 0x01);
  file.write(&byte, 1);
  return static_cast<bool>(file);
}

}  // namespace mfswarm::test
