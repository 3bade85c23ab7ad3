// policy.h5: exact round trips, and every kind of bad file refused with a clear message.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <random>

#include "io_fixtures.hpp"
#include "mfswarm/core/error.hpp"
#include "mfswarm/io/policy_file.hpp"
#include "mfswarm/io/run_file.hpp"
#include "mfswarm/policy/storage.hpp"
#include "support/test_support.hpp"

namespace mfswarm {
namespace {

void expect_axis_eq(const UniformAxis& a, const UniformAxis& b) {
  EXPECT_EQ(a.origin, b.origin);
  EXPECT_EQ(a.step, b.step);
  EXPECT_EQ(a.size, b.size);
}

void expect_policy_eq(const PolicyTable& a, const PolicyTable& b) {
  EXPECT_EQ(a.dims, b.dims);
  expect_axis_eq(a.time, b.time);
  expect_axis_eq(a.space[0], b.space[0]);
  if (a.dims == 2) expect_axis_eq(a.space[1], b.space[1]);
  EXPECT_EQ(a.velocity, b.velocity);
  EXPECT_EQ(a.grad_psi, b.grad_psi);
  EXPECT_EQ(a.flock_q, b.flock_q);
  EXPECT_EQ(a.flock_s, b.flock_s);
  EXPECT_EQ(a.density, b.density);
  EXPECT_EQ(a.value, b.value);
  EXPECT_EQ(a.expected_rate, b.expected_rate);
  EXPECT_EQ(a.collision_fraction, b.collision_fraction);
  EXPECT_EQ(a.a_m, b.a_m);
  EXPECT_EQ(a.w_e, b.w_e);
  EXPECT_EQ(a.rate_unit, b.rate_unit);
  EXPECT_EQ(a.config_yaml, b.config_yaml);
  EXPECT_EQ(a.report.status, b.report.status);
  EXPECT_EQ(a.report.iterations, b.report.iterations);
  EXPECT_EQ(a.report.residual_density, b.report.residual_density);
  EXPECT_EQ(a.report.residual_velocity, b.report.residual_velocity);
  EXPECT_EQ(a.report.initial_guess, b.report.initial_guess);
  EXPECT_EQ(a.report.seconds, b.report.seconds);
  ASSERT_EQ(a.report.profile.phases().size(), b.report.profile.phases().size());
  for (std::size_t i = 0; i < a.report.profile.phases().size(); ++i) {
    EXPECT_EQ(a.report.profile.phases()[i].name, b.report.profile.phases()[i].name);
    EXPECT_EQ(a.report.profile.phases()[i].seconds, b.report.profile.phases()[i].seconds);
    EXPECT_EQ(a.report.profile.phases()[i].calls, b.report.profile.phases()[i].calls);
  }
}

// The message of the InputError that loading `path` throws ("" when it loads).
std::string load_error(const std::string& path) {
  try {
    io::load_policy_file(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

class PolicyFile : public ::testing::Test {
 protected:
  // Writes a valid policy file, then lets `change` damage it in place.
  std::string damaged(const std::function<void(const h5::File&)>& change) {
    const std::string path = (dir_ / "policy.h5").string();
    io::save_policy_file(path, test::make_policy(1), {"", "mfswarm solve"});
    h5::File f = h5::File::open_write(path);
    change(f);
    f.close();
    return path;
  }
  test::TempDir dir_;
};

TEST_F(PolicyFile, LineTableRoundTripsExactly) {
  const PolicyTable t = test::make_policy(1);
  const std::string path = (dir_ / "p.h5").string();
  io::save_policy_file(path, t, {"ignored: the table has its own config", "mfswarm solve"});
  expect_policy_eq(t, io::load_policy_file(path));
  const h5::File f = h5::File::open_read(path);
  EXPECT_EQ(f.get_string("kind"), "policy");
  EXPECT_EQ(f.get_string("software"), "mfswarm");
  EXPECT_EQ(f.get_string("config"), t.config_yaml);
  EXPECT_EQ(f.get_string("command"), "mfswarm solve");
  EXPECT_EQ(f.get_string("created").size(), 20u);  // 2026-01-01T00:00:00Z
  EXPECT_EQ(f.open_dataset("velocity").shape(), (std::vector<hsize_t>{5, 7}));
}

TEST_F(PolicyFile, PlaneTableRoundTripsExactlyWithCompression) {
  const PolicyTable t = test::make_policy(2, 4, 6, 5);
  const std::string path = (dir_ / "p2.h5").string();
  io::save_policy_file(path, t, {}, 6, PolicyStorage{false, 1});  // double, every level
  expect_policy_eq(t, io::load_policy_file(path));
  const h5::File f = h5::File::open_read(path);
  EXPECT_EQ(f.open_dataset("velocity").shape(), (std::vector<hsize_t>{4, 6, 5, 2}));
  EXPECT_EQ(f.open_dataset("density").shape(), (std::vector<hsize_t>{4, 6, 5}));
  EXPECT_EQ(f.open_dataset("expected_rate").shape(), (std::vector<hsize_t>{6, 5}));
  EXPECT_EQ(f.open_dataset("density").get_string("units"), "1/m^2");
}

TEST_F(PolicyFile, PlaneTableIsStoredInSinglePrecisionAndReadsBackAsStored) {
  // The default storage of a (small) plane table: float32, every level. What the file gives back
  // equals as_stored() to the bit, and differs from the doubles by float rounding only.
  const PolicyTable t = test::make_policy(2, 9, 6, 5);
  const PolicyStorage st = storage_for(t);
  EXPECT_TRUE(st.single_precision);
  EXPECT_EQ(st.time_stride, 1);
  const std::string path = (dir_ / "p2.h5").string();
  io::save_policy_file(path, t, {}, 4);
  const PolicyTable back = io::load_policy_file(path);
  expect_policy_eq(as_stored(t, st), back);
  double worst = 0.0;
  for (std::size_t i = 0; i < t.velocity.size(); ++i)
    worst = std::max(worst, std::abs(back.velocity[i] - t.velocity[i]) / std::abs(t.velocity[i]));
  EXPECT_GT(worst, 0.0);
  EXPECT_LE(worst, 0x1.0p-24);                     // round to nearest float: half an ulp
  EXPECT_EQ(back.expected_rate, t.expected_rate);  // small fields stay double
  const h5::File f = h5::File::open_read(path);
  for (const char* name : {"velocity", "grad_psi", "flock_q", "flock_s", "density", "value"}) {
    h5::Id type(H5Dget_type(f.open_dataset(name).id()), H5Tclose);
    EXPECT_EQ(H5Tget_size(type.get()), 4u) << name;
  }
  // The line stays exact: double, every level.
  EXPECT_FALSE(storage_for(test::make_policy(1)).single_precision);
}

TEST_F(PolicyFile, TimeSubsampledTableKeepsEveryKthLevel) {
  const PolicyTable t = test::make_policy(2, 9, 6, 5);
  const std::string path = (dir_ / "p2.h5").string();
  io::save_policy_file(path, t, {}, 0, PolicyStorage{true, 4});
  const PolicyTable back = io::load_policy_file(path);
  EXPECT_EQ(back.time.size, 3);
  EXPECT_EQ(back.time.step, 4 * t.time.step);
  EXPECT_EQ(back.time.back(), t.time.back());
  expect_policy_eq(as_stored(t, PolicyStorage{true, 4}), back);
  // Level 2 of the file is level 8 of the table.
  const std::size_t level = static_cast<std::size_t>(t.cells()) * 2;
  EXPECT_EQ(back.velocity[2 * level + 3],
            static_cast<double>(static_cast<float>(t.velocity[8 * level + 3])));
  const h5::File f = h5::File::open_read(path);
  EXPECT_EQ(f.get_int("time_stride"), 4);
  EXPECT_EQ(f.get_double("solver_time_step"), t.time.step);
  // A stride that does not divide the 8 steps is refused before anything is written.
  EXPECT_THROW(io::save_policy_file((dir_ / "bad.h5").string(), t, {}, 0, PolicyStorage{true, 3}),
               h5::WriteError);
  EXPECT_FALSE(std::filesystem::exists(dir_ / "bad.h5"));
}

TEST(PolicyStorageRule, PaperPlaneFitsTheBudgetWithTheFinestStride) {
  // The paper plane: 300 m x 300 m, T = 40 s at dt = 0.05 s (801 levels). Axes suffice for the
  // size rule. dx = 2 m: every 4th level (0.2 s); dx = 1 m: every 16th (0.8 s); both within
  // 190 MB of fields, and the next finer divisor of 800 would not fit.
  for (auto [dx, stride] : {std::pair{2.0, 4}, std::pair{1.0, 16}}) {
    PolicyTable t;
    t.dims = 2;
    t.time = UniformAxis::nodes(0.0, 40.0, 801);
    const int n = static_cast<int>(300 / dx);
    t.space = {UniformAxis::cells(0, 300, n), UniformAxis::cells(0, 300, n)};
    const PolicyStorage s = storage_for(t);
    EXPECT_TRUE(s.single_precision);
    EXPECT_EQ(s.time_stride, stride) << dx;
    EXPECT_LE(stored_field_bytes(t, s), kPolicyFieldBudget);
    int finer = stride - 1;
    while (800 % finer != 0) --finer;
    EXPECT_GT(stored_field_bytes(t, {true, finer}), kPolicyFieldBudget) << dx;
  }
}

TEST_F(PolicyFile, EveryDatasetHasUnits) {
  const std::string path = (dir_ / "p.h5").string();
  io::save_policy_file(path, test::make_policy(2), {});
  const h5::File f = h5::File::open_read(path);
  int datasets = 0;
  std::function<void(const h5::Group&)> visit = [&](const h5::Group& g) {
    for (const std::string& name : g.children()) {
      if (g.has_group(name)) {
        visit(g.open_group(name));
        continue;
      }
      ++datasets;
      EXPECT_TRUE(g.open_dataset(name).has_attribute("units")) << g.path() << "/" << name;
    }
  };
  visit(f);
  EXPECT_GE(datasets, 15);
}

TEST_F(PolicyFile, PolicyEmbeddedInARunFileLoads) {
  const PolicyTable t = test::make_policy(1);
  const std::string path = (dir_ / "run.h5").string();
  io::save_run_file(path, test::make_run(), {"run config", ""}, &t, {});
  expect_policy_eq(t, io::load_policy_file(path));
  io::save_run_file(path, test::make_run(), {"run config", ""}, nullptr, {});
  EXPECT_NE(load_error(path).find("without a policy"), std::string::npos);
}

TEST_F(PolicyFile, FlightFieldsReadOnlyWhatAFlightFlies) {
  const PolicyTable t = test::make_policy(2, 4, 6, 5);
  const std::string path = (dir_ / "p.h5").string();
  io::save_policy_file(path, t, {"", "mfswarm solve"}, 4);
  const PolicyTable whole = io::load_policy_file(path);  // as stored (single precision here)
  const PolicyTable f = io::load_policy_file(path, PolicyFields::flight);
  EXPECT_EQ(f.fields, PolicyFields::flight);
  EXPECT_EQ(f.velocity, whole.velocity);
  EXPECT_EQ(f.expected_rate, whole.expected_rate);
  EXPECT_EQ(f.collision_fraction, whole.collision_fraction);
  for (const auto* field : {&f.grad_psi, &f.flock_q, &f.flock_s, &f.density, &f.value})
    EXPECT_TRUE(field->empty());
  EXPECT_TRUE(check(f).empty());
  EXPECT_LT(resident_bytes(f), 0.5 * resident_bytes(whole));
  PolicyTable partial = f;  // a whole table with those fields empty is invalid
  partial.fields = PolicyFields::all;
  EXPECT_FALSE(check(partial).empty());
  // A file without grad_psi still flies; the whole load names the dataset.
  const std::string damaged_path = damaged([](const h5::File& g) { g.remove("grad_psi"); });
  EXPECT_NO_THROW(io::load_policy_file(damaged_path, PolicyFields::flight));
  EXPECT_NE(load_error(damaged_path).find("grad_psi"), std::string::npos);
}

TEST_F(PolicyFile, RandomBytesAreNotAnHdf5File) {
  const std::string path = (dir_ / "noise.h5").string();
  std::mt19937 gen(5);
  std::string bytes(4096, '\0');
  for (char& c : bytes) c = static_cast<char>(gen() & 0xff);
  test::write_file(path, bytes);
  const std::string msg = load_error(path);
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_NE(msg.find("not an HDF5 file"), std::string::npos) << msg;
}

TEST_F(PolicyFile, SignatureFollowedByNoiseIsRefused) {
  const std::string good = (dir_ / "good.h5").string(), path = (dir_ / "bad.h5").string();
  io::save_policy_file(good, test::make_policy(1), {});
  std::string bytes = test::read_file(good);
  std::mt19937 gen(9);
  for (std::size_t i = 8; i < bytes.size(); ++i) bytes[i] = static_cast<char>(gen() & 0xff);
  test::write_file(path, bytes);
  const std::string msg = load_error(path);
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_NE(msg.find("corrupt"), std::string::npos) << msg;
}

TEST_F(PolicyFile, TruncatedFileIsRefused) {
  const std::string path = (dir_ / "cut.h5").string();
  io::save_policy_file(path, test::make_policy(1), {});
  std::filesystem::resize_file(path, std::filesystem::file_size(path) / 2);
  const std::string msg = load_error(path);
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_NE(msg.find("truncated"), std::string::npos) << msg;
}

TEST_F(PolicyFile, MissingDatasetIsNamed) {
  const std::string path = damaged([](const h5::File& f) { f.remove("density"); });
  const std::string msg = load_error(path);
  EXPECT_NE(msg.find("/density"), std::string::npos) << msg;
  EXPECT_NE(msg.find("missing"), std::string::npos) << msg;
}

TEST_F(PolicyFile, WrongShapeIsNamedWithBothShapes) {
  const std::string path = damaged([](const h5::File& f) {
    f.remove("value");
    f.write("value", {5, 8}, std::vector<double>(40, 1.0), {"cost*s", "", 0});
  });
  const std::string msg = load_error(path);
  EXPECT_NE(msg.find("/value"), std::string::npos) << msg;
  EXPECT_NE(msg.find("(5, 8)"), std::string::npos) << msg;
  EXPECT_NE(msg.find("(5, 7)"), std::string::npos) << msg;
}

TEST_F(PolicyFile, NonFiniteValueIsRefused) {
  const std::string path = damaged([](const h5::File& f) {
    std::vector<double> v = f.open_dataset("grad_psi").read_double();
    v[3] = std::numeric_limits<double>::infinity();
    f.remove("grad_psi");
    f.write("grad_psi", {5, 7}, v, {"cost/m", "", 0});
  });
  const std::string msg = load_error(path);
  EXPECT_NE(msg.find("grad_psi holds a non-finite value"), std::string::npos) << msg;
}

TEST_F(PolicyFile, NonUniformAxisAndBadStatusAreRefused) {
  std::string path = damaged([](const h5::File& f) {
    std::vector<double> x = f.open_dataset("x").read_double();
    x[2] += 1.0;
    f.remove("x");
    f.write("x", {x.size()}, x, {"m", "", 0});
  });
  EXPECT_NE(load_error(path).find("not uniform"), std::string::npos) << load_error(path);
  path = damaged([](const h5::File& f) { f.set_string("status", "maybe"); });
  EXPECT_NE(load_error(path).find("'maybe'"), std::string::npos) << load_error(path);
}

TEST_F(PolicyFile, HdfFileOfAnotherProgramIsRefused) {
  const std::string path = (dir_ / "other.h5").string();
  h5::File f = h5::File::create(path);
  f.write("velocity", {2}, std::vector<double>{1, 2}, {"m/s", "", 0});
  f.close();
  EXPECT_NE(load_error(path).find("not an mfswarm output file"), std::string::npos);
}

}  // namespace
}  // namespace mfswarm
