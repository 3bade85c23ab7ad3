// Loading YAML: values override the defaults, and each class of error is reported with its exact
// message and 1-based position, all problems of one input together.
#include <gtest/gtest.h>

#include <cerrno>
#include <cmath>
#include <string>
#include <vector>

#include "config_problems.hpp"
#include "mfswarm/config/fields.hpp"
#include "mfswarm/config/load.hpp"
#include "support/test_support.hpp"

namespace mfswarm {
namespace {

using test::only;
using test::problems_of;

TEST(ConfigLoad, KeysOverrideDefaultsAndTheRestStays) {
  const Scenario s = load_scenario_string(
      "mfg:\n  gamma: 0.1\nchannel:\n  shadowing: 3gpp\n  hermite_nodes: 12\nsim:\n  seed: "
      "4294967295\n  control: local\noutput:\n  per_replication: false\n",
      "t.yaml");
  EXPECT_EQ(s.mfg.gamma, 0.1);
  EXPECT_EQ(s.channel.shadowing, ShadowingModel::tgpp);
  EXPECT_EQ(s.channel.hermite_nodes, 12);
  EXPECT_EQ(s.sim.seed, 4294967295u);
  EXPECT_EQ(s.sim.control, ControlMode::local);
  EXPECT_FALSE(s.output.per_replication);
  Scenario expected = paper_defaults();
  expected.mfg.gamma = 0.1;
  expected.channel.shadowing = ShadowingModel::tgpp;
  expected.channel.hermite_nodes = 12;
  expected.sim.seed = 4294967295u;
  expected.sim.control = ControlMode::local;
  expected.output.per_replication = false;
  EXPECT_TRUE(differing_keys(s, expected).empty());
}

TEST(ConfigLoad, EmptyTextAndEmptySectionsGiveTheDefaults) {
  EXPECT_TRUE(differing_keys(load_scenario_string("", "t.yaml"), paper_defaults()).empty());
  EXPECT_TRUE(
      differing_keys(load_scenario_string("# only a comment\nmfg:\n", "t.yaml"), paper_defaults())
          .empty());
}

TEST(ConfigLoad, NumbersInEveryYamlSpelling) {
  const Scenario s =
      load_scenario_string("mfg:\n  gamma: +1.5e1\n  beta: .25\ngeometry:\n  x_min: -0\n", "t");
  EXPECT_EQ(s.mfg.gamma, 15.0);
  EXPECT_EQ(s.mfg.beta, 0.25);
  EXPECT_TRUE(std::signbit(s.geometry.x_min));  // -0 is kept as written
}

TEST(ConfigLoad, UnknownKeySuggestsTheClosest) {
  EXPECT_EQ(only(problems_of("mfg:\n  gama: 1\n")),
            "t.yaml:2:3: mfg.gama: unknown key; did you mean mfg.gamma?");
  // The right name in the wrong section.
  EXPECT_EQ(only(problems_of("geometry:\n  gamma: 1\n")),
            "t.yaml:2:3: geometry.gamma: unknown key; did you mean mfg.gamma?");
  EXPECT_EQ(only(problems_of("mgf:\n  gamma: 1\n")),
            "t.yaml:1:1: mgf: unknown section; did you mean mfg?");
  EXPECT_EQ(only(problems_of("time:\n  zzzzzz: 1\n")),
            "t.yaml:2:3: time.zzzzzz: unknown key; the keys of section time are horizon");
  EXPECT_EQ(
      only(problems_of("mfg.gamma: 1\n")),
      "t.yaml:1:1: mfg.gamma: keys are nested by section: write 'mfg:' and under it 'gamma:'");
}

TEST(ConfigLoad, DuplicateKeyNamesBothLines) {
  EXPECT_EQ(only(problems_of("mfg:\n  gamma: 1\n  beta: 0.5\n  gamma: 2\n")),
            "t.yaml:4:3: mfg.gamma: duplicate key (first at line 2, column 3; again at line 4, "
            "column 3)");
  // A repeated section, and a duplicate inside a flow map.
  EXPECT_EQ(
      only(problems_of("mfg:\n  gamma: 1\nsim:\n  seed: 2\nmfg:\n  beta: 0.5\n")),
      "t.yaml:5:1: mfg: duplicate key (first at line 1, column 1; again at line 5, column 1)");
  EXPECT_EQ(only(problems_of("sim: {seed: 1, seed: 2}\n")),
            "t.yaml:1:16: sim.seed: duplicate key (first at line 1, column 7; again at line 1, "
            "column 16)");
}

TEST(ConfigLoad, WrongTypes) {
  EXPECT_EQ(only(problems_of("mfg:\n  gamma: abc\n")),
            "t.yaml:2:10: mfg.gamma: expected a number [1/m^2], got 'abc'");
  EXPECT_EQ(only(problems_of("mfg:\n  gamma: \"10\"\n")),
            "t.yaml:2:10: mfg.gamma: expected a number [1/m^2], got the quoted string '10'");
  EXPECT_EQ(only(problems_of("mfg:\n  gamma: !!str 10\n")),
            "t.yaml:2:10: mfg.gamma: expected a number [1/m^2], got the quoted string '10'");
  EXPECT_EQ(only(problems_of("geometry:\n  num_uavs: 2.5\n")),
            "t.yaml:2:13: geometry.num_uavs: expected an integer, got '2.5'");
  EXPECT_EQ(only(problems_of("geometry:\n  num_uavs: 1e2\n")),
            "t.yaml:2:13: geometry.num_uavs: expected an integer, got '1e2'");
  EXPECT_EQ(only(problems_of("mfg:\n  gamma: {a: 1}\n")),
            "t.yaml:2:10: mfg.gamma: expected a number [1/m^2], got a map");
  EXPECT_EQ(only(problems_of("mfg:\n  gamma: [1, 2]\n")),
            "t.yaml:2:10: mfg.gamma: expected a number [1/m^2], got a sequence");
  EXPECT_EQ(only(problems_of("mfg:\n  gamma:\n")),
            "t.yaml:2:3: mfg.gamma: expected a number [1/m^2], got nothing (null)");
  EXPECT_EQ(only(problems_of("output:\n  per_replication: yes\n")),
            "t.yaml:2:20: output.per_replication: expected true or false, got 'yes'");
  EXPECT_EQ(only(problems_of("sim:\n  control: tabel\n")),
            "t.yaml:2:12: sim.control: expected one of table, local, none, cucker_smale; got "
            "'tabel'; did you mean table?");
  EXPECT_EQ(only(problems_of("channel:\n  shadowing: tgpp\n")),
            "t.yaml:2:14: channel.shadowing: expected one of paper, 3gpp; got 'tgpp'; did you "
            "mean 3gpp?");
  EXPECT_EQ(only(problems_of("mfg: 3\n")),
            "t.yaml:1:6: mfg: expected a map of keys under section mfg, got '3'");
  EXPECT_EQ(only(problems_of("- 1\n- 2\n")),
            "t.yaml:1:1: the top level must be a map of sections (geometry, users, initial, wind, "
            "channel, costs, airframe, time, mfg, sim, output)");
}

TEST(ConfigLoad, NonFiniteAndOutOfRange) {
  EXPECT_EQ(only(problems_of("mfg:\n  gamma: .inf\n")),
            "t.yaml:2:10: mfg.gamma: value .inf is not a finite number");
  EXPECT_EQ(only(problems_of("mfg:\n  gamma: .nan\n")),
            "t.yaml:2:10: mfg.gamma: value .nan is not a finite number");
  EXPECT_EQ(only(problems_of("mfg:\n  gamma: 1e999\n")),
            "t.yaml:2:10: mfg.gamma: value 1e999 is not a finite number");
  EXPECT_EQ(only(problems_of("mfg:\n  beta: 0.7\n")),
            "t.yaml:2:9: mfg.beta: value 0.7 is out of range; allowed: (0, 0.5]");
  EXPECT_EQ(only(problems_of("mfg:\n  beta: 0\n")),
            "t.yaml:2:9: mfg.beta: value 0 is out of range; allowed: (0, 0.5]");
  EXPECT_EQ(only(problems_of("geometry:\n  safety_distance: -1\n")),
            "t.yaml:2:20: geometry.safety_distance: value -1 is out of range; allowed: > 0 [m]");
  EXPECT_EQ(only(problems_of("geometry:\n  num_uavs: 1\n")),
            "t.yaml:2:13: geometry.num_uavs: value 1 is out of range; allowed: 2..10000000");
  EXPECT_EQ(only(problems_of("sim:\n  seed: -1\n")),
            "t.yaml:2:9: sim.seed: value -1 is out of range; allowed: 0..4294967295");
  EXPECT_EQ(only(problems_of("sim:\n  replications: 99999999999999999999999\n")),
            "t.yaml:2:17: sim.replications: value 99999999999999999999999 is out of range; "
            "allowed: 1..1000000");
  EXPECT_EQ(only(problems_of("mfg:\n  anderson_window: 0\n")),
            "t.yaml:2:20: mfg.anderson_window: value 0 is out of range; allowed: 1..1000");
  EXPECT_EQ(only(problems_of("sim:\n  collision_every: 0\n")),
            "t.yaml:2:20: sim.collision_every: value 0 is out of range; allowed: 1..2147483647 "
            "[steps]");
}

TEST(ConfigLoad, InconsistentCombinations) {
  EXPECT_EQ(only(problems_of("geometry:\n  x_min: 300\n  x_max: 0\n")),
            "t.yaml:3:10: geometry.x_max: value 0 must be > geometry.x_min = 300 [m]");
  EXPECT_EQ(only(problems_of("users:\n  center_x: 280\n")),
            "t.yaml:2:13: users.center_x: the user area spans x in [250, 310] m (users.center_x "
            "-/+ users.extent / 2); it must lie inside the domain [0, 300] m");
  EXPECT_EQ(only(problems_of("initial:\n  mean_x: 301\n")),
            "t.yaml:2:11: initial.mean_x: value 301 must lie inside the domain [0, 300] [m]");
  EXPECT_EQ(only(problems_of("geometry:\n  altitude: 20\n")),
            "t.yaml:2:13: geometry.altitude: value 20 is outside the 3GPP UMi-AV model's range "
            "22.5 < h <= 300 [m]");
  EXPECT_EQ(only(problems_of("geometry:\n  x_min: -4000\n")),
            "t.yaml:2:10: geometry.x_min: the largest horizontal UAV-user distance over the domain "
            "and the user area is 4180 m; the 3GPP UMi-AV model holds for d2D <= 4000 m");
  EXPECT_EQ(only(problems_of("channel:\n  scenario: uma_av\ngeometry:\n  altitude: 22.5\n")),
            "t.yaml:4:13: geometry.altitude: value 22.5 is outside the 3GPP UMa-AV model's range "
            "22.5 < h <= 300 [m]");
  EXPECT_EQ(only(problems_of("channel:\n  scenario: uma_av\ngeometry:\n  x_max: 4200\n")),
            "t.yaml:4:10: geometry.x_max: the largest horizontal UAV-user distance over the domain "
            "and the user area is 4080 m; the 3GPP UMa-AV model holds for d2D <= 4000 m");
  EXPECT_EQ(only(problems_of("channel:\n  scenario: rma_av\ngeometry:\n  altitude: 10\n")),
            "t.yaml:4:13: geometry.altitude: value 10 is outside the 3GPP RMa-AV model's range "
            "10 < h <= 300 [m]");
  EXPECT_EQ(only(problems_of("channel:\n  scenario: rma_av\ngeometry:\n  altitude: 300.5\n")),
            "t.yaml:4:13: geometry.altitude: value 300.5 is outside the 3GPP RMa-AV model's range "
            "10 < h <= 300 [m]");
  EXPECT_EQ(only(problems_of("channel:\n  scenario: rma_av\ngeometry:\n  x_min: -10000\n")),
            "t.yaml:4:10: geometry.x_min: the largest horizontal UAV-user distance over the domain "
            "and the user area is 10180 m; the 3GPP RMa-AV model holds for d2D <= 10000 m");
  // RMa-AV holds where UMi-AV does not: h = 15 m, a 9.8 km domain.
  EXPECT_NO_THROW(load_scenario_string(
      "channel:\n  scenario: rma_av\ngeometry:\n  altitude: 15\n  x_max: 9800\nmfg:\n  dx: 5\n",
      "t.yaml"));
  EXPECT_EQ(only(problems_of("mfg:\n  dx: 0.7\n")),
            "t.yaml:2:7: mfg.dx: value 0.7 divides the domain length 300 m in x into 428.5714286 "
            "cells; it must give a whole number of cells [m]");
  EXPECT_EQ(
      only(problems_of("mfg:\n  dx: 50\n")),
      "t.yaml:2:7: mfg.dx: value 50 gives 6 cells over the domain length 300 m in x; at least "
      "10 are needed [m]");
  EXPECT_EQ(
      only(problems_of("mfg:\n  dx: 0.0001\n")),
      "t.yaml:2:7: mfg.dx: value 0.0001 gives 3000000 cells; at most 1000000 are allowed [m]");
  EXPECT_EQ(only(problems_of("mfg:\n  dt: 50\n")),
            "t.yaml:2:7: mfg.dt: value 50 is longer than time.horizon = 40 [s]");
  EXPECT_EQ(only(problems_of("sim:\n  dt: 0.03\n")),
            "t.yaml:2:7: sim.dt: value 0.03 gives time.horizon / dt = 1333.333333 steps; it must "
            "be a whole number of steps [s]");
  // Located at the key that was given, even when it is not the problem's first key.
  EXPECT_EQ(only(problems_of("costs:\n  w_e: 0\n  w_f: 0\n")),
            "t.yaml:3:8: costs.w_f: costs.w_e and costs.w_f are both 0: no cost term fixes the "
            "control (the denominator of Proposition 1 vanishes)");
  EXPECT_EQ(only(problems_of("time:\n  horizon: 10\nusers:\n  height: 400\n")),
            "t.yaml:4:11: users.height: value 400 must be below geometry.altitude = 300 [m]");
  // The plane: inconsistent y extents, a user disc that leaves the domain in y, a table stride
  // that does not divide the steps.
  EXPECT_EQ(only(problems_of("geometry:\n  dims: 2\n  y_min: 300\n  y_max: 0\n")),
            "t.yaml:4:10: geometry.y_max: value 0 must be > geometry.y_min = 300 [m]");
  EXPECT_EQ(only(problems_of("geometry:\n  dims: 2\nusers:\n  center_y: 20\n")),
            "t.yaml:4:13: users.center_y: the user area spans y in [-10, 50] m (users.center_y "
            "-/+ users.extent / 2); it must lie inside the domain [0, 300] m");
  EXPECT_EQ(only(problems_of("mfg:\n  table_every: 7\n")),
            "t.yaml:2:16: mfg.table_every: value 7 does not divide the 800 solver steps "
            "(time.horizon / mfg.dt); the table's levels must include T");
  // Grid continuation whose coarsest grid (0.5 m x 2^6 = 32 m) leaves too few cells.
  EXPECT_EQ(only(problems_of("mfg:\n  coarse_grids: 6\n")),
            "t.yaml:2:17: mfg.coarse_grids: value 6 makes the coarsest grid's cells 32 m, which "
            "leaves 9 cells over a side of 300 m; at least 10 are needed: lower "
            "mfg.coarse_grids");
  // Single-precision storage of the control is the plane's Anderson iteration's.
  EXPECT_EQ(only(problems_of("mfg:\n  velocity_storage: single\n")),
            "t.yaml:2:21: mfg.velocity_storage: value single applies to the plane's Anderson "
            "iteration, which mixes the control at coarse levels; this is the line: use double "
            "or auto");
}

TEST(ConfigLoad, CuckerSmaleStrengthsStepAndSizeAreChecked) {
  // A negative strength is refused whatever the control; the step and size only for cucker_smale
  // (dt K_a gamma^beta = 0.05 * 30 * 1^0.5 = 1.5 > 1 in the last case).
  const std::pair<const char*, const char*> cases[] = {
      {"sim:\n  cs_alignment: -1\n",
       "t.yaml:2:17: sim.cs_alignment: value -1 is out of range; allowed: >= 0 [m^(2 beta)/s]"},
      {"sim:\n  cs_repulsion: -0.5\n",
       "t.yaml:2:17: sim.cs_repulsion: value -0.5 is out of range; allowed: >= 0 "
       "[m^(2 theta)/s^2]"},
      {"sim:\n  cs_repulsion_exponent: 1\n",
       "t.yaml:2:26: sim.cs_repulsion_exponent: value 1 is out of range; allowed: > 1"},
      {"sim:\n  control: cucker_smale\n  cs_alignment: -1\n",
       "t.yaml:3:17: sim.cs_alignment: value -1 is out of range; allowed: >= 0 [m^(2 beta)/s]"},
      {"mfg:\n  gamma: 1\nsim:\n  control: cucker_smale\n  cs_alignment: 30\n",
       "t.yaml:5:17: sim.cs_alignment: value 30 gives sim.dt * K_a * mfg.gamma^mfg.beta = 1.5; "
       "the explicit alignment step needs at most 1: lower sim.cs_alignment or sim.dt"},
  };
  for (const auto& [yaml, message] : cases) EXPECT_EQ(only(problems_of(yaml)), message);
  EXPECT_NO_THROW(load_scenario_string("sim:\n  cs_alignment: 30\n", "t.yaml"));  // table
  // Above 10000 UAVs: exact sums are refused, the mesh (auto's choice) takes the line without
  // repulsion only.
  EXPECT_NO_THROW(load_scenario_string(
      "geometry:\n  num_uavs: 10001\nsim:\n  control: cucker_smale\n", "t.yaml"));
  const std::vector<Problem> exact = problems_of(
      "geometry:\n  num_uavs: 10001\nsim:\n  control: cucker_smale\n  cs_method: exact\n");
  ASSERT_EQ(exact.size(), 1u);
  EXPECT_EQ(exact[0].key, "geometry.num_uavs");
  EXPECT_NE(exact[0].message.find("set sim.cs_method: mesh"), std::string::npos);
  const std::vector<Problem> plane =
      problems_of("geometry:\n  dims: 2\n  num_uavs: 10001\nsim:\n  control: cucker_smale\n");
  ASSERT_EQ(plane.size(), 1u);
  EXPECT_EQ(plane[0].key, "sim.cs_method");
  EXPECT_NE(plane[0].message.find("on the line only"), std::string::npos);
  const std::vector<Problem> repulsion =
      problems_of("sim:\n  control: cucker_smale\n  cs_method: mesh\n  cs_repulsion: 0.1\n");
  ASSERT_EQ(repulsion.size(), 1u);
  EXPECT_EQ(repulsion[0].key, "sim.cs_method");
  EXPECT_NE(repulsion[0].message.find("set sim.cs_repulsion: 0"), std::string::npos);
}

TEST(ConfigLoad, LongUnknownKeysAndSectionsAreRefusedWithoutASuggestion) {
  // A found input: a sweep's override keys mutated into long junk; every point asked for the
  // closest of 79 keys by full edit distance and the fuzzer's 10 s ran out. Keys whose length
  // differs by more than the suggestion's reach are no longer compared.
  const std::string junk(20000, 'q');
  for (const std::string& bad : {"mfg." + junk, junk + "." + junk}) {
    try {
      (void)apply_overrides(paper_defaults(), {bad + "=1"});
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      ASSERT_EQ(e.problems().size(), 1u);
      EXPECT_NE(e.problems()[0].message.find("unknown"), std::string::npos);
      EXPECT_EQ(e.problems()[0].message.find("did you mean"), std::string::npos);
    }
  }
  // A long misspelling still gets its suggestion (a fifth of its length in edits).
  EXPECT_NE(only(problems_of("channel:\n  bandwidth_per_uav_hzz: 1\n")).find("did you mean"),
            std::string::npos);
}

TEST(ConfigLoad, SyntaxErrorHasItsPosition) {
  EXPECT_EQ(only(problems_of("mfg:\n  gamma: [1, 2\nsim:\n  seed: 1\n")),
            "t.yaml:3:4: YAML syntax error: end of sequence flow not found");
  EXPECT_EQ(only(problems_of("mfg:\n  gamma: 1\n---\nsim:\n  seed: 1\n")),
            "t.yaml:3:1: a config holds one YAML document; a second one starts here");
}

TEST(ConfigLoad, AllProblemsAreReportedTogether) {
  const std::vector<Problem> p =
      problems_of("mfg:\n  gama: 1\n  beta: 0.9\nsim:\n  replications: many\n");
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[0].key, "mfg.gama");
  EXPECT_EQ(p[0].where.line, 2);
  EXPECT_EQ(p[1].key, "sim.replications");
  EXPECT_EQ(p[1].where.line, 5);
  EXPECT_EQ(p[2].key, "mfg.beta");
  EXPECT_EQ(p[2].where.line, 3);
  EXPECT_EQ(p[2].where.column, 9);
}

TEST(ConfigLoad, RefusedValueIsNotValidatedAgain) {
  // num_uavs: 2.5 is refused as a type error; the default stands in, and no range or
  // combination problem is added on top.
  EXPECT_EQ(problems_of("geometry:\n  num_uavs: 2.5\n  x_max: abc\n").size(), 2u);
}

TEST(ConfigLoad, MissingFileIsReportedClearly) {
  try {
    load_scenario_file("/nonexistent/dir/x.yaml");
    FAIL() << "loaded a missing file";
  } catch (const InputError& e) {
    ASSERT_EQ(e.problems().size(), 1u);
    EXPECT_EQ(e.problems()[0].str(),
              "/nonexistent/dir/x.yaml: cannot open config file '/nonexistent/dir/x.yaml': No such "
              "file or directory; give an existing YAML file to --config");
  }
}

// A file that cannot be opened is a FileError, an InputError that carries errno.
TEST(ConfigLoad, UnopenableFileIsAFileErrorWithItsErrno) {
  test::TempDir dir;
  try {
    read_config_text((dir / "none.yaml").string());
    ADD_FAILURE() << "read a missing file";
  } catch (const FileError& e) {
    EXPECT_EQ(e.error_number(), ENOENT);
    EXPECT_EQ(e.problems().front().where.file, (dir / "none.yaml").string());
  }
}

// Found by fuzz_config_yaml: a stray ',' where a document or a top-level node starts made the
// pre-scan loop for ever (yaml-cpp reports an empty document there on every call without moving
// on). Now it is a syntax error at the comma.
TEST(ConfigLoad, StrayCommaIsASyntaxErrorNotAHang) {
  for (const std::string text :
       {" ,y_max: 300.0            # [m]", ",", "# c\n,", "---\n,", "- 1\n,", "a: 1\n---\n,"}) {
    const std::vector<Problem> p = problems_of(text);
    ASSERT_FALSE(p.empty()) << text;
    EXPECT_NE(p.back().str().find("unexpected ','"), std::string::npos) << p.back().str();
    EXPECT_GT(p.back().where.line, 0) << text;
  }
}

TEST(ConfigLoad, EmptyFileIsRefusedButEmptyTextLoads) {
  test::TempDir dir;
  for (const std::string text : {"", "\n  \n", "# a comment\n#another\n", "---\n# x\n...\n"}) {
    test::write_file(dir / "e.yaml", text);
    try {
      load_scenario_file((dir / "e.yaml").string());
      FAIL() << "loaded an empty file: '" << text << "'";
    } catch (const InputError& e) {
      ASSERT_EQ(e.problems().size(), 1u);
      EXPECT_NE(e.problems()[0].message.find("leave out --config to run the paper's defaults"),
                std::string::npos)
          << e.problems()[0].message;
    }
  }
  // One key, or one section, is content.
  test::write_file(dir / "k.yaml", "# c\nmfg:\n");
  EXPECT_NO_THROW(load_scenario_file((dir / "k.yaml").string()));
}

TEST(ConfigLoad, FileAndOverridesTogether) {
  test::TempDir dir;
  test::write_file(dir / "s.yaml", "mfg:\n  gamma: 1\n");
  const Scenario s = load_scenario_file((dir / "s.yaml").string(), {"sim.replications=3"});
  EXPECT_EQ(s.mfg.gamma, 1.0);
  EXPECT_EQ(s.sim.replications, 3);
}

}  // namespace
}  // namespace mfswarm
