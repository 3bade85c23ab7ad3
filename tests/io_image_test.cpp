// File images (io/atomic.hpp file_image) and the policy layout as data (policy_file.hpp
// policy_layout): an image holds the same bytes a reader of the written file sees, and the layout
// names every dataset of a written policy with its dimensions and attributes.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "io_fixtures.hpp"
#include "mfswarm/io/atomic.hpp"
#include "mfswarm/io/layout.hpp"
#include "mfswarm/io/policy_file.hpp"
#include "mfswarm/io/run_file.hpp"
#include "support/test_support.hpp"

namespace mfswarm {
namespace {

void write_bytes(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

TEST(FileImage, PolicyAndRunImagesReadBackAsTheirFilesDo) {
  test::TempDir dir;
  for (int dims : {1, 2}) {
    const PolicyTable t = test::make_policy(dims);
    const std::string image = io::file_image("policy", [&](h5::File& f) {
      io::write_policy_file(f, t, {"", "test"}, 0, storage_for(t));
    });
    ASSERT_GT(image.size(), 1000u);
    const auto path = dir / ("p" + std::to_string(dims) + ".h5");
    write_bytes(path, image);
    const PolicyTable back = io::load_policy_file(path.string());
    const PolicyTable stored = as_stored(t, storage_for(t));
    EXPECT_EQ(back.velocity, stored.velocity) << dims;
    EXPECT_EQ(back.density, stored.density) << dims;
    EXPECT_EQ(back.collision_fraction, t.collision_fraction) << dims;
  }
  const RunResult run = test::make_run();
  const std::string image = io::file_image("run", [&](h5::File& f) {
    io::write_run_file(f, run, {"mfg:\n  gamma: 1\n", "test"}, nullptr, {});
  });
  write_bytes(dir / "r.h5", image);
  const RunResult back = io::load_run_file((dir / "r.h5").string());
  ASSERT_EQ(back.series.size(), run.series.size());
  EXPECT_EQ(back.series[0].mean, run.series[0].mean);
  EXPECT_EQ(back.summaries[0].ci95, run.summaries[0].ci95);
  EXPECT_EQ(back.seed, run.seed);
}

TEST(FileImage, TwoImagesOfOneNameAtOnceAreIndependent) {
  h5::File a = h5::File::create_in_memory("same");
  h5::File b = h5::File::create_in_memory("same");
  a.set_int("which", 1);
  b.set_int("which", 2);
  EXPECT_NE(a.image(), b.image());
}

// Every array of the layout is a dataset of the written file with the layout's dimensions (its
// dimension scales), units and description; every attribute is the group's.
TEST(PolicyLayout, NamesEveryDatasetOfTheWrittenFile) {
  test::TempDir dir;
  for (int dims : {1, 2}) {
    const PolicyTable t = test::make_policy(dims);
    const auto path = (dir / ("p" + std::to_string(dims) + ".h5")).string();
    io::save_policy_file(path, t, {"", "test"});
    const io::PolicyLayout layout = io::policy_layout(t, storage_for(t).time_stride);
    const h5::File f = h5::File::open_read(path);
    for (const io::Attribute& a : layout.attributes) EXPECT_TRUE(f.has_attribute(a.name)) << a.name;
    EXPECT_EQ(f.get_string("config"), t.config_yaml);
    for (const io::PolicyAxis& a : layout.axes) {
      const h5::Dataset d = f.open_dataset(a.name);
      EXPECT_EQ(d.shape(), std::vector<hsize_t>{static_cast<hsize_t>(a.axis.size)}) << a.name;
      EXPECT_EQ(d.get_string("units"), a.units) << a.name;
    }
    ASSERT_EQ(layout.arrays.size(), 8u);
    for (const io::PolicyArray& a : layout.arrays) {
      const h5::Dataset d = f.open_dataset(a.name);
      std::size_t count = 1;
      ASSERT_EQ(d.shape().size(), a.dims.size()) << a.name;
      for (std::size_t k = 0; k < a.dims.size(); ++k) {
        const h5::Dataset axis = f.open_dataset(a.dims[k]);
        EXPECT_EQ(d.shape()[k], axis.shape()[0]) << a.name << " " << a.dims[k];
        count *= d.shape()[k];
      }
      EXPECT_EQ(a.values->size(), count) << a.name;  // every level is stored (stride 1)
      EXPECT_EQ(d.get_string("units"), a.units) << a.name;
      EXPECT_EQ(d.get_string("description"), a.description) << a.name;
    }
  }
}

}  // namespace
}  // namespace mfswarm
