// Checksums of everything mfswarm writes: every dataset chunked with HDF5's Fletcher-32 at every
// compression level, the parallel chunk writer's checksum equal to HDF5's own filter's, damaged
// bytes refused by the readers (an InputError naming the file and the dataset), string datasets
// checked by their `fletcher32` attribute, files without checksums still read, and the verifier
// that reads every dataset and attribute of a file.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "damage.hpp"
#include "io_fixtures.hpp"
#include "mfswarm/core/error.hpp"
#include "mfswarm/io/h5.hpp"
#include "mfswarm/io/policy_file.hpp"
#include "mfswarm/io/verify.hpp"
#include "support/test_support.hpp"

namespace mfswarm {
namespace {

using State = io::DatasetCheck::State;

// The stored bytes of chunk `c` of `name` (H5Dread_chunk) and its filter mask.
std::vector<unsigned char> raw_chunk(const std::string& path, const char* name, hsize_t c) {
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t d = H5Dopen2(f, name, H5P_DEFAULT);
  const hid_t space = H5Dget_space(d);
  hsize_t offset[4] = {0, 0, 0, 0}, size = 0;
  unsigned mask = 0;
  haddr_t addr = 0;
  EXPECT_GE(H5Dget_chunk_info(d, space, c, offset, &mask, &addr, &size), 0);
  EXPECT_EQ(mask, 0u) << name;  // every filter applied
  std::vector<unsigned char> bytes(size);
  std::uint32_t read_mask = 0;
  EXPECT_GE(H5Dread_chunk(d, H5P_DEFAULT, offset, &read_mask, bytes.data()), 0);
  H5Sclose(space);
  H5Dclose(d);
  H5Fclose(f);
  return bytes;
}

// The last four bytes of a stored chunk: HDF5's fletcher32 filter appends the sum little-endian.
std::uint32_t trailer(const std::vector<unsigned char>& chunk) {
  std::uint32_t v = 0;
  for (int b = 3; b >= 0; --b) v = v << 8 | chunk[chunk.size() - 4 + static_cast<std::size_t>(b)];
  return v;
}

TEST(Checksum, Fletcher32IsHdf5sOwnOnEvenAndOddLengths) {
  // Byte datasets written through HDF5's fletcher32 filter alone: the stored chunk is the data
  // followed by HDF5's sum, so h5::fletcher32 of the data must equal the trailer, for lengths
  // that end on a word, on half a word, and across the 360-word folding of the sums.
  test::TempDir dir;
  const std::string path = (dir / "bytes.h5").string();
  const std::vector<hsize_t> lengths{1, 2, 3, 719, 720, 721, 722, 100001};
  {
    const hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    for (hsize_t n : lengths) {
      std::vector<unsigned char> v(n);
      for (hsize_t i = 0; i < n; ++i) v[i] = static_cast<unsigned char>((i * 151 + 7) % 256);
      const hid_t space = H5Screate_simple(1, &n, nullptr), dcpl = H5Pcreate(H5P_DATASET_CREATE);
      H5Pset_chunk(dcpl, 1, &n);
      H5Pset_fletcher32(dcpl);
      const hid_t d = H5Dcreate2(f, test::cat({"b", std::to_string(n)}).c_str(), H5T_NATIVE_UCHAR,
                                 space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
      H5Dwrite(d, H5T_NATIVE_UCHAR, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
      H5Dclose(d);
      H5Pclose(dcpl);
      H5Sclose(space);
    }
    H5Fclose(f);
  }
  for (hsize_t n : lengths) {
    const std::string name = test::cat({"b", std::to_string(n)});
    const std::vector<unsigned char> stored = raw_chunk(path, name.c_str(), 0);
    ASSERT_EQ(stored.size(), n + 4) << name;
    EXPECT_EQ(h5::fletcher32(stored.data(), n), trailer(stored)) << name;
  }
  // The sum sees order, not only the bytes' values.
  const unsigned char ab[2] = {1, 2}, ba[2] = {2, 1};
  EXPECT_NE(h5::fletcher32(ab, 2), h5::fletcher32(ba, 2));
}

// Datasets of several shapes and types (one value, edge chunks on every axis, many chunks).
struct Fields {
  std::vector<double> one{0.25}, d2 = std::vector<double>(301 * 257), d4;
  std::vector<float> f3 = std::vector<float>(5 * 123 * 77);
  std::vector<std::int64_t> i1 = std::vector<std::int64_t>(40000);
  Fields() : d4(7 * 61 * 59 * 2) {
    for (std::size_t i = 0; i < d2.size(); ++i) d2[i] = std::exp(-1e-4 * static_cast<double>(i));
    for (std::size_t i = 0; i < d4.size(); ++i) d4[i] = static_cast<double>(i % 977) * 0.25;
    for (std::size_t i = 0; i < f3.size(); ++i) f3[i] = std::cos(0.01f * static_cast<float>(i));
    for (std::size_t i = 0; i < i1.size(); ++i) i1[i] = static_cast<std::int64_t>(i * i) - 7;
  }
  std::string write(const std::filesystem::path& path, int level, int threads) const {
    h5::set_compression_threads(threads);
    h5::File f = h5::File::create(path.string());
    f.write("one", {1}, one, {"1", "", level});
    f.write("d2", {301, 257}, d2, {"1", "", level});
    f.write("d4", {7, 61, 59, 2}, d4, {"1", "", level});
    f.write("f3", {5, 123, 77}, f3, {"1", "", level});
    f.write("i1", {40000}, i1, {"1", "", level});
    f.write("empty", {0}, std::vector<double>{}, {"1", "", level});
    f.write_strings("labels", {"x", "", "long label"}, {"none", "", level});
    f.close();
    h5::set_compression_threads(1);
    return path.string();
  }
};

TEST(Checksum, EveryDatasetIsChunkedWithAChecksumAtEveryLevelAndReadsBackBitForBit) {
  test::TempDir dir;
  const Fields in;
  for (int level : {0, 1, 4, 9})
    for (int threads : {1, 3}) {
      const std::string path = in.write(
          dir / test::cat({"l", std::to_string(level), "t", std::to_string(threads), ".h5"}), level,
          threads);
      const h5::File f = h5::File::open_read(path);
      for (const char* name : {"one", "d2", "d4", "f3", "i1"}) {
        EXPECT_EQ(f.open_dataset(name).checksum(), h5::Checksum::chunks) << name << " " << path;
        // Every stored chunk ends in the Fletcher-32 of the bytes before it.
        const std::vector<unsigned char> c = raw_chunk(path, name, 0);
        EXPECT_EQ(h5::fletcher32(c.data(), c.size() - 4), trailer(c)) << name << " " << path;
      }
      EXPECT_EQ(f.open_dataset("labels").checksum(), h5::Checksum::strings);
      EXPECT_EQ(f.open_dataset("empty").checksum(), h5::Checksum::none);  // no data, no chunk
      EXPECT_EQ(f.open_dataset("one").read_double(), in.one);
      EXPECT_EQ(f.open_dataset("d2").read_double(), in.d2);
      EXPECT_EQ(f.open_dataset("d4").read_double(), in.d4);
      EXPECT_EQ(f.open_dataset("f3").read_float(), in.f3);
      EXPECT_EQ(f.open_dataset("i1").read_int(), in.i1);
      EXPECT_EQ(f.open_dataset("labels").read_strings(),
                (std::vector<std::string>{"x", "", "long label"}));
    }
}

TEST(Checksum, DamagedBytesAreAnInputErrorNamingTheFileAndTheDataset) {
  // A bit flipped inside a chunk, uncompressed and compressed, written through HDF5's filters
  // (one thread) and by the parallel chunk writer (three): the read fails, saying so.
  test::TempDir dir;
  const Fields in;
  for (int level : {0, 4})
    for (int threads : {1, 3})
      for (hsize_t chunk : {0, 3}) {  // the first and the last (an edge chunk) of d2's four
        const std::string path =
            in.write(dir / test::cat({"l", std::to_string(level), "t", std::to_string(threads), "c",
                                      std::to_string(chunk), ".h5"}),
                     level, threads);
        ASSERT_TRUE(test::damage_dataset(path, "d2", chunk)) << path;
        const h5::File f = h5::File::open_read(path);
        EXPECT_EQ(f.open_dataset("d4").read_double(), in.d4);  // the others are intact
        try {
          f.open_dataset("d2").read_double();
          FAIL() << "damaged data were read: " << path;
        } catch (const InputError& e) {
          ASSERT_EQ(e.problems().size(), 1u);
          EXPECT_EQ(e.problems()[0].key, "/d2");
          EXPECT_EQ(e.problems()[0].where.file, path);
          EXPECT_TRUE(test::contains(e.problems()[0].message, "do not match their checksum"))
              << e.what();
          EXPECT_TRUE(test::contains(e.problems()[0].message, "--verify")) << e.what();
        }
      }
}

TEST(Checksum, DamagedStringsAreRefusedByTheirChecksumAttribute) {
  test::TempDir dir;
  const std::string path = (dir / "s.h5").string();
  {
    h5::File f = h5::File::create(path);
    f.write_strings("names", {"first-unique-label", "second"}, {"none", "", 0});
    f.close();
  }
  ASSERT_TRUE(test::damage_text(path, "first-unique-label"));
  const h5::File f = h5::File::open_read(path);
  try {
    f.open_dataset("names").read_strings();
    FAIL() << "damaged strings were read";
  } catch (const InputError& e) {
    EXPECT_EQ(e.problems()[0].key, "/names");
    EXPECT_TRUE(test::contains(e.what(), "do not match their checksum")) << e.what();
  }
}

// A policy file as mfswarm wrote it before checksums: HDF5's defaults (the earliest file
// format, contiguous datasets, no filters), made by HDF5's own h5repack from a current file, and
// without the strings' `fletcher32` attributes.
std::string without_checksums(const std::string& path, const std::string& old) {
  const auto r = test::run_program("/usr/bin/h5repack", {"-f", "NONE", "-l", "CONTI", path, old});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const hid_t f = H5Fopen(old.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  H5Ovisit2(
      f, H5_INDEX_NAME, H5_ITER_INC,
      [](hid_t root, const char* name, const H5O_info_t*, void*) -> herr_t {
        if (H5Aexists_by_name(root, name, "fletcher32", H5P_DEFAULT) > 0)
          H5Adelete_by_name(root, name, "fletcher32", H5P_DEFAULT);
        return 0;
      },
      nullptr, H5O_INFO_BASIC);
  H5Fclose(f);
  return old;
}

TEST(Checksum, FilesWithoutChecksumsReadAsBefore) {
  test::TempDir dir;
  const PolicyTable t = test::make_policy(2, 4, 6, 3);
  const std::string now = (dir / "now.h5").string();
  io::save_policy_file(now, t, {"geometry:\n  dims: 2\n", "test"}, 4);
  const std::string old = without_checksums(now, (dir / "old.h5").string());
  {
    const h5::File f = h5::File::open_read(old);
    EXPECT_EQ(f.open_dataset("velocity").checksum(), h5::Checksum::none);
  }
  const PolicyTable a = io::load_policy_file(now), b = io::load_policy_file(old);
  EXPECT_EQ(a.velocity, b.velocity);
  EXPECT_EQ(a.density, b.density);
  EXPECT_EQ(a.value, b.value);
  EXPECT_EQ(a.expected_rate, b.expected_rate);
  const io::FileCheck c = io::verify_file(old);
  EXPECT_TRUE(c.whole());
  EXPECT_EQ(c.count(State::whole), 0);  // nothing to check against
  EXPECT_EQ(c.count(State::unchecked), static_cast<int>(c.datasets.size()));
}

TEST(Checksum, VerifyReadsEveryDatasetAndNamesTheDamagedOnes) {
  test::TempDir dir;
  const PolicyTable t = test::make_policy(2, 40, 60, 30);
  const std::string path = (dir / "p.h5").string();
  io::save_policy_file(path, t, {"geometry:\n  dims: 2\n", "test"}, 0);
  const io::FileCheck whole = io::verify_file(path);
  EXPECT_TRUE(whole.whole());
  EXPECT_GE(whole.datasets.size(), 10u);
  EXPECT_EQ(whole.count(State::unchecked), 0);
  std::uint64_t bytes = 0;
  for (const io::DatasetCheck& d : whole.datasets) bytes += d.bytes;
  EXPECT_GT(bytes, 8u * t.velocity.size());  // the data were read, not only looked at
  // Two fields damaged, the second in a later chunk: both are named, the rest are whole.
  ASSERT_TRUE(test::damage_dataset(path, "value"));
  ASSERT_TRUE(test::damage_dataset(path, "grad_psi", 2));
  const io::FileCheck c = io::verify_file(path);
  EXPECT_FALSE(c.whole());
  std::vector<std::string> damaged;
  for (const io::DatasetCheck& d : c.datasets)
    if (d.state == State::damaged) damaged.push_back(d.path);
  EXPECT_EQ(damaged, (std::vector<std::string>{"/grad_psi", "/value"}));
  EXPECT_EQ(c.count(State::whole), static_cast<int>(c.datasets.size()) - 2);
}

}  // namespace
}  // namespace mfswarm
