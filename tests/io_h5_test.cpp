// The HDF5 wrapper: attributes, datasets of 1 to 5 dimensions, strings, dimension scales,
// compression (HDF5's filters and the parallel chunk writer, byte for byte), and errors that name
// the file and the object.
#include <gtest/gtest.h>
#include <hdf5_hl.h>

#include <cmath>
#include <limits>

#include "mfswarm/core/error.hpp"
#include "mfswarm/io/h5.hpp"
#include "support/test_support.hpp"

namespace mfswarm {
namespace {

TEST(H5Wrapper, AttributesRoundTrip) {
  test::TempDir dir;
  const std::string path = (dir / "a.h5").string();
  {
    h5::File f = h5::File::create(path);
    f.set_string("text", "line one\nline two: ünïcode");
    f.set_double("x", -0.1);
    f.set_int("n", std::int64_t{1} << 40);
    f.set_double("x", 2.5);  // replaces
    f.close();
  }
  const h5::File f = h5::File::open_read(path);
  EXPECT_EQ(f.get_string("text"), "line one\nline two: ünïcode");
  EXPECT_EQ(f.get_double("x"), 2.5);
  EXPECT_EQ(f.get_int("n"), std::int64_t{1} << 40);
  EXPECT_EQ(f.get_double("n"), std::ldexp(1.0, 40));  // integers read as doubles too
  EXPECT_EQ(f.attribute_names(), (std::vector<std::string>{"n", "text", "x"}));
  EXPECT_EQ(f.attribute_kind("text"), h5::Kind::string);
  EXPECT_THROW(f.get_int("x"), InputError);        // a float is not an integer
  EXPECT_THROW(f.get_string("x"), InputError);     // nor a string
  EXPECT_THROW(f.get_double("none"), InputError);  // missing
}

TEST(H5Wrapper, FixedLengthStringsAreReadToo) {
  test::TempDir dir;
  const std::string path = (dir / "fixed.h5").string();
  {
    h5::File f = h5::File::create(path);
    // A fixed-length, NUL-padded string attribute and dataset, as other tools write them.
    h5::Id type(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(type.get(), 8);
    h5::Id space(H5Screate(H5S_SCALAR), H5Sclose);
    h5::Id attr(H5Acreate2(f.id(), "fixed", type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
                H5Aclose);
    const char text[8] = {'a', 'b', 'c', '\0', '\0', '\0', '\0', '\0'};
    ASSERT_GE(H5Awrite(attr.get(), type.get(), text), 0);
    const hsize_t n = 2;
    h5::Id space2(H5Screate_simple(1, &n, nullptr), H5Sclose);
    h5::Id ds(H5Dcreate2(f.id(), "names", type.get(), space2.get(), H5P_DEFAULT, H5P_DEFAULT,
                         H5P_DEFAULT),
              H5Dclose);
    const char two[16] = "first\0\0\0second";
    ASSERT_GE(H5Dwrite(ds.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, two), 0);
  }
  const h5::File f = h5::File::open_read(path);
  EXPECT_EQ(f.get_string("fixed"), "abc");
  EXPECT_EQ(f.open_dataset("names").read_strings(), (std::vector<std::string>{"first", "second"}));
}

TEST(H5Wrapper, DatasetsOfOneToFourDimensionsRoundTrip) {
  test::TempDir dir;
  const std::string path = (dir / "d.h5").string();
  std::vector<double> d4(2 * 3 * 4 * 5);
  for (std::size_t i = 0; i < d4.size(); ++i) d4[i] = std::sin(0.1 * static_cast<double>(i));
  d4[7] = std::numeric_limits<double>::quiet_NaN();
  const std::vector<float> f2{1.5f, -2.25f, 3.0f, 4.0f, 5.0f, 6.0f};
  const std::vector<std::int64_t> i1{-3, 0, std::numeric_limits<std::int64_t>::max()};
  {
    h5::File f = h5::File::create(path);
    f.write("a/b/four", {2, 3, 4, 5}, d4, {"m", "a 4-D field", 0});
    f.write("two", {2, 3}, f2, {"s", "", 6});
    f.write("one", {3}, i1, {"1", "counts", 9});
    f.write("empty", {0}, std::vector<double>{}, {"1", "", 4});
    f.write_strings("labels", {"x", "", "long label"}, {"none", "", 0});
    f.close();
  }
  const h5::File f = h5::File::open_read(path);
  const h5::Dataset four = f.open_dataset("a/b/four");
  EXPECT_EQ(four.shape(), (std::vector<hsize_t>{2, 3, 4, 5}));
  const std::vector<double> back = four.read_double();
  ASSERT_EQ(back.size(), d4.size());
  for (std::size_t i = 0; i < d4.size(); ++i)
    if (i == 7)
      EXPECT_TRUE(std::isnan(back[i]));
    else
      EXPECT_EQ(back[i], d4[i]);
  EXPECT_EQ(four.get_string("units"), "m");
  EXPECT_EQ(four.get_string("description"), "a 4-D field");
  EXPECT_EQ(f.open_dataset("two").read_float(), f2);
  EXPECT_FALSE(f.open_dataset("two").has_attribute("description"));
  EXPECT_EQ(f.open_dataset("one").read_int(), i1);
  EXPECT_EQ(f.open_dataset("empty").size(), 0u);
  EXPECT_EQ(f.open_dataset("labels").read_strings(),
            (std::vector<std::string>{"x", "", "long label"}));
  EXPECT_TRUE(f.has_group("a/b"));
  EXPECT_TRUE(f.has_dataset("a/b/four"));
  EXPECT_FALSE(f.has_dataset("a/b"));
  EXPECT_FALSE(f.has("a/c/four"));
  EXPECT_EQ(f.children(), (std::vector<std::string>{"a", "empty", "labels", "one", "two"}));
  EXPECT_THROW(f.open_dataset("labels").read_double(), InputError);  // strings are not numbers
  EXPECT_THROW(f.open_dataset("two").read_int(), InputError);        // floats are not integers
}

TEST(H5Wrapper, CompressionShrinksASmoothFieldAndChunksIt) {
  test::TempDir dir;
  std::vector<double> smooth(200 * 300);
  for (std::size_t i = 0; i < smooth.size(); ++i) smooth[i] = static_cast<double>(i % 300);
  auto write = [&](const std::string& name, int level) {
    h5::File f = h5::File::create((dir / name).string());
    f.write("field", {200, 300}, smooth, {"1", "", level});
    f.close();
    return std::filesystem::file_size(dir / name);
  };
  const auto plain = write("plain.h5", 0), packed = write("packed.h5", 4);
  EXPECT_LT(packed * 10, plain);  // 300 repeated rows of 0..299 compress more than tenfold
  const h5::File f = h5::File::open_read((dir / "packed.h5").string());
  EXPECT_EQ(f.open_dataset("field").read_double(), smooth);
}

// The stored (filtered) bytes of every chunk of dataset `name`, in chunk order.
std::vector<std::vector<unsigned char>> raw_chunks(const std::string& path, const char* name) {
  const h5::File f = h5::File::open_read(path);
  const h5::Dataset d = f.open_dataset(name);
  const hid_t space = H5Dget_space(d.id());
  hsize_t count = 0;
  EXPECT_GE(H5Dget_num_chunks(d.id(), space, &count), 0);
  std::vector<std::vector<unsigned char>> chunks;
  for (hsize_t c = 0; c < count; ++c) {
    hsize_t offset[4] = {0, 0, 0, 0};
    unsigned mask = 0;
    haddr_t addr = 0;
    hsize_t size = 0;
    EXPECT_GE(H5Dget_chunk_info(d.id(), space, c, offset, &mask, &addr, &size), 0);
    EXPECT_EQ(mask, 0u);  // every filter applied
    std::vector<unsigned char> bytes(size);
    std::uint32_t read_mask = 0;
    EXPECT_GE(H5Dread_chunk(d.id(), H5P_DEFAULT, offset, &read_mask, bytes.data()), 0);
    chunks.push_back(std::move(bytes));
  }
  H5Sclose(space);
  return chunks;
}

TEST(H5Wrapper, ChunksCompressedOnManyThreadsAreHdf5sOwnBytes) {
  // Shapes with several chunks and edge chunks on every axis, in the three element types; written
  // once through HDF5's filters (one thread) and once by the parallel chunk writer.
  test::TempDir dir;
  std::vector<double> d1(100003), d2(301 * 257), d4(7 * 61 * 59 * 2);
  for (std::size_t i = 0; i < d1.size(); ++i) d1[i] = std::sin(1e-3 * static_cast<double>(i));
  for (std::size_t i = 0; i < d2.size(); ++i) d2[i] = std::exp(-1e-4 * static_cast<double>(i));
  for (std::size_t i = 0; i < d4.size(); ++i) d4[i] = static_cast<double>(i % 977) * 0.25;
  std::vector<float> f3(5 * 123 * 77);
  for (std::size_t i = 0; i < f3.size(); ++i) f3[i] = std::cos(0.01f * static_cast<float>(i));
  std::vector<std::int64_t> i1(40000);
  for (std::size_t i = 0; i < i1.size(); ++i) i1[i] = static_cast<std::int64_t>(i * i) - 7;
  auto write = [&](const std::string& name, int threads) {
    h5::set_compression_threads(threads);
    const std::string path = (dir / name).string();
    h5::File f = h5::File::create(path);
    f.write("d1", {100003}, d1, {"1", "", 4});
    f.write("d2", {301, 257}, d2, {"1", "", 4});
    f.write("d4", {7, 61, 59, 2}, d4, {"1", "", 4});
    f.write("f3", {5, 123, 77}, f3, {"1", "", 4});
    f.write("i1", {40000}, i1, {"1", "", 9});
    f.close();
    h5::set_compression_threads(1);
    return path;
  };
  const std::string serial = write("serial.h5", 1), parallel = write("parallel.h5", 3);
  for (const char* name : {"d1", "d2", "d4", "f3", "i1"}) {
    const auto a = raw_chunks(serial, name), b = raw_chunks(parallel, name);
    EXPECT_GT(a.size(), 1u) << name;  // the parallel path ran
    EXPECT_EQ(a, b) << name;
  }
  const h5::File f = h5::File::open_read(parallel);
  EXPECT_EQ(f.open_dataset("d1").read_double(), d1);
  EXPECT_EQ(f.open_dataset("d2").read_double(), d2);
  EXPECT_EQ(f.open_dataset("d4").read_double(), d4);
  EXPECT_EQ(f.open_dataset("f3").read_float(), f3);
  EXPECT_EQ(f.open_dataset("i1").read_int(), i1);
}

TEST(H5Wrapper, DimensionScalesAreAttached) {
  test::TempDir dir;
  const std::string path = (dir / "s.h5").string();
  {
    h5::File f = h5::File::create(path);
    const h5::Dataset t = f.write("time", {3}, std::vector<double>{0, 1, 2}, {"s", "", 0});
    t.make_scale("time");
    const h5::Dataset x = f.write("x", {2}, std::vector<double>{0.5, 1.5}, {"m", "", 0});
    x.make_scale("x");
    const h5::Dataset v = f.write("v", {3, 2}, std::vector<double>(6, 1.0), {"m/s", "", 0});
    v.attach_scale(t, 0);
    v.attach_scale(x, 1);
    f.close();
  }
  const h5::File f = h5::File::open_read(path);
  const h5::Dataset v = f.open_dataset("v"), t = f.open_dataset("time"), x = f.open_dataset("x");
  EXPECT_GT(H5DSis_scale(t.id()), 0);
  EXPECT_GT(H5DSis_attached(v.id(), t.id(), 0), 0);
  EXPECT_GT(H5DSis_attached(v.id(), x.id(), 1), 0);
  EXPECT_EQ(H5DSis_attached(v.id(), x.id(), 0), 0);
}

TEST(H5Wrapper, WriteErrorsNameTheFileAndTheObject) {
  test::TempDir dir;
  const std::string path = (dir / "w.h5").string();
  h5::File f = h5::File::create(path);
  f.write("v", {2}, std::vector<double>{1, 2}, {"1", "", 0});
  try {
    f.write("v", {2}, std::vector<double>{1, 2}, {"1", "", 0});  // the name is taken
    FAIL() << "a second dataset of the same name was accepted";
  } catch (const h5::WriteError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find("/v"), std::string::npos) << what;
    EXPECT_NE(what.find("HDF5:"), std::string::npos) << what;  // HDF5's own message follows
  }
  // A vector whose size does not match the shape is refused before HDF5 reads past it.
  EXPECT_THROW(f.write("w", {3}, std::vector<double>{1, 2}, {"1", "", 0}), h5::WriteError);
  EXPECT_THROW(f.write("x", {1, 1, 1, 1, 1, 1}, std::vector<double>{1}, {"1", "", 0}),
               h5::WriteError);  // at most 5 dimensions
  EXPECT_NO_THROW(f.write("y", {1, 2, 1, 1, 2}, std::vector<double>{1, 2, 3, 4}, {"1", "", 0}));
  EXPECT_THROW(h5::File::create((dir / "no/such/folder/x.h5").string()), h5::WriteError);
}

TEST(H5Wrapper, ReadErrorsAreInputErrorsWithTheFileName) {
  test::TempDir dir;
  const std::string path = (dir / "r.h5").string();
  h5::File::create(path).close();
  const h5::File f = h5::File::open_read(path);
  try {
    f.open_dataset("velocity");
    FAIL() << "a missing dataset was opened";
  } catch (const InputError& e) {
    ASSERT_EQ(e.problems().size(), 1u);
    EXPECT_EQ(e.problems()[0].where.file, path);
    EXPECT_EQ(e.problems()[0].key, "/velocity");
    EXPECT_NE(e.problems()[0].message.find("missing"), std::string::npos);
  }
  EXPECT_THROW(f.open_group("solver"), InputError);
  EXPECT_THROW(h5::File::open_read((dir / "absent.h5").string()), InputError);
  test::write_file(dir / "text.h5", "not an HDF5 file at all\n");
  try {
    h5::File::open_read((dir / "text.h5").string());
    FAIL() << "a text file was opened as HDF5";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is not an HDF5 file"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("text.h5"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mfswarm
