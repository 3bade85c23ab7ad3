// mfswarm under `mpirun -n 2 --oversubscribe`: a sweep's points and a run's replications spread
// over the ranks give the same data as one process; a killed rank loses no finished point and the
// next run resumes; Ctrl-C leaves nothing half-written; bad input stops every rank with exit 2
// before any work. Skipped when mfswarm was built without MPI.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <thread>

#include "cli_sweep_support.hpp"

namespace mfswarm {
namespace {

using namespace test;  // the sweep helpers of cli_sweep_support.hpp

const std::string kMpiexec = MFSWARM_MPIEXEC;

#define SKIP_WITHOUT_MPI() \
  if (kMpiexec.empty()) GTEST_SKIP() << "mfswarm was built without MPI (libopenmpi-dev)"

// mpirun's flags for CI: two ranks on however many cores, as root too.
std::vector<std::string> mpirun_args(const std::vector<std::string>& mfswarm_args) {
  std::vector<std::string> a{"-n", "2", "--oversubscribe", "--allow-run-as-root",
                             test::mfswarm_binary()};
  a.insert(a.end(), mfswarm_args.begin(), mfswarm_args.end());
  return a;
}

test::CommandResult mpirun(const std::vector<std::string>& mfswarm_args) {
  return test::run_program(kMpiexec, mpirun_args(mfswarm_args));
}

std::vector<std::uint64_t> run_numbers(const std::string& path) {
  std::vector<std::uint64_t> bits;
  test::append_run_numbers(io::load_run_file(path), bits);
  return bits;
}

// Starts mpirun with `mfswarm_args` in a child process (its own process group, stdout and stderr
// to `log`); returns its pid.
pid_t start_mpirun(const std::vector<std::string>& mfswarm_args, const std::string& log) {
  std::vector<std::string> all{kMpiexec};
  for (const std::string& a : mpirun_args(mfswarm_args)) all.push_back(a);
  const pid_t pid = fork();
  if (pid == 0) {
    setpgid(0, 0);
    FILE* out = std::fopen(log.c_str(), "w");
    dup2(fileno(out), 1);
    dup2(fileno(out), 2);
    std::vector<char*> argv;
    for (std::string& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

// Starts `mpirun -n 2 mfswarm sweep` of `cfg` into `out` with 40 replications per point (slow
// enough to interrupt), and waits until its first point is complete (or 30 s pass).
pid_t start_sweep_and_wait_for_a_point(const std::string& cfg, const std::string& out,
                                       const std::string& log) {
  const pid_t pid = start_mpirun(
      {"sweep", "--config", cfg, "-o", out, "--threads", "1", "--set", "sim.replications=40"}, log);
  for (int i = 0; i < 1200 && points_in(out).empty(); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  return pid;
}

// The pid of the process with OMPI_COMM_WORLD_RANK=`rank` among the children of `parent`, or -1.
pid_t rank_pid(pid_t parent, int rank) {
  const std::string want = "OMPI_COMM_WORLD_RANK=" + std::to_string(rank);
  for (const auto& e : std::filesystem::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream stat(e.path() / "stat");
    std::string pid, comm, state;
    long ppid = 0;
    if (!(stat >> pid >> comm >> state >> ppid) || ppid != parent) continue;
    std::ifstream env(e.path() / "environ", std::ios::binary);
    std::string var;
    while (std::getline(env, var, '\0'))
      if (var == want) return static_cast<pid_t>(std::stol(name));
  }
  return -1;
}

// Waits up to `seconds` for the child to exit; returns its wait status, or -1 (then kills it).
int wait_for(pid_t pid, double seconds) {
  int status = 0;
  for (int i = 0; i < seconds * 20; ++i) {
    if (waitpid(pid, &status, WNOHANG) == pid) return status;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  kill(-pid, SIGKILL);
  waitpid(pid, &status, 0);
  return -1;
}

TEST(IntegrationMpi, SweepOverTwoRanksEqualsOneProcess) {
  SKIP_WITHOUT_MPI();
  TempDir dir;
  const std::string cfg = write_sweep_config(dir);
  const auto serial = (dir / "serial.h5").string(), ranks = (dir / "ranks.h5").string();
  // 40 replications make a point last long enough that a rank starting late still finds one.
  const std::string reps = "sim.replications=40";
  ASSERT_EQ(
      run_mfswarm({"sweep", "--config", cfg, "-o", serial, "--quiet", "--set", reps}).exit_code, 0);
  const auto r = mpirun({"sweep", "--config", cfg, "-o", ranks, "--threads", "1", "--set", reps});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Both ranks took points (dynamic scheduling), and the data are those of one process.
  EXPECT_NE(r.err.find("rank 0: ["), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("rank 1: ["), std::string::npos) << r.err;
  ASSERT_EQ(points_in(ranks).size(), 4u);
  EXPECT_EQ(sweep_numbers(ranks), sweep_numbers(serial));
  const auto info = run_mfswarm({"info", ranks});
  EXPECT_NE(info.out.find("4 points (4 complete)"), std::string::npos) << info.out;
}

// A matched point (match:) tunes itself to its reference point's MF metric, which it computes
// itself: wherever the ranks run it, its data and matching record are those of one process.
TEST(IntegrationMpi, MatchedSweepOverTwoRanksEqualsOneProcess) {
  SKIP_WITHOUT_MPI();
  TempDir dir;
  const auto cfg = dir / "m.yaml";
  write_file(cfg, quick_gust_yaml() +
                      "sweep:\n  key: mfg.gamma\n  values: [1, 10]\n  variants:\n"
                      "    - name: gust\n    - name: gust_matched\n"
                      "      set: {costs.w_e: 0}\n      match: gust\n      range: 0.01:1000\n");
  const auto serial = (dir / "serial.h5").string(), ranks = (dir / "ranks.h5").string();
  const std::vector<std::string> set{"--set", "sim.replications=4", "--quiet"};
  auto args = [&](const std::string& out) {
    std::vector<std::string> a{"sweep", "--config", cfg.string(), "-o", out, "--threads", "1"};
    a.insert(a.end(), set.begin(), set.end());
    return a;
  };
  ASSERT_EQ(run_mfswarm(args(serial)).exit_code, 0);
  const auto r = mpirun(args(ranks));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_EQ(points_in(ranks).size(), 4u);
  EXPECT_EQ(sweep_numbers(ranks), sweep_numbers(serial));
  for (const char* name : {"002_gust_matched_mfg.gamma=1", "003_gust_matched_mfg.gamma=10"}) {
    const h5::File a = h5::File::open_read(serial), b = h5::File::open_read(ranks);
    const h5::Group pa = a.open_group(std::string("points/") + name);
    const h5::Group pb = b.open_group(std::string("points/") + name);
    EXPECT_EQ(pb.get_string("matched_to"), pa.get_string("matched_to"));
    EXPECT_EQ(pb.get_double("tuned_value"), pa.get_double("tuned_value"));
    EXPECT_EQ(pb.get_double("match_target"), pa.get_double("match_target"));
    EXPECT_TRUE(pb.has_dataset("tune/history/value"));
  }
}

// `tune` under MPI: every rank searches, the verifying run's replications are shared, and rank 0
// writes the file of one process.
TEST(IntegrationMpi, TuneOverTwoRanksWritesTheFileOfOneProcess) {
  SKIP_WITHOUT_MPI();
  TempDir dir;
  const auto cfg = dir / "g.yaml";
  write_file(cfg, quick_gust_yaml());
  const auto serial = (dir / "serial.h5").string(), ranks = (dir / "ranks.h5").string();
  auto args = [&](const std::string& out) {
    return std::vector<std::string>{"tune",
                                    "--config",
                                    cfg.string(),
                                    "--key",
                                    "mfg.gamma",
                                    "--range",
                                    "0.01:1000",
                                    "--target",
                                    "time_avg_collision_fraction=0.24",
                                    "--set",
                                    "sim.replications=4",
                                    "-o",
                                    out,
                                    "--quiet"};
  };
  ASSERT_EQ(run_mfswarm(args(serial)).exit_code, 0);
  const auto r = mpirun(args(ranks));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const h5::File a = h5::File::open_read(serial), b = h5::File::open_read(ranks);
  EXPECT_EQ(b.get_double("value"), a.get_double("value"));
  EXPECT_EQ(b.get_double("sim_metric"), a.get_double("sim_metric"));
  std::vector<std::uint64_t> bits_a, bits_b;
  append_run_numbers(io::read_run(a.open_group("run")), bits_a);
  append_run_numbers(io::read_run(b.open_group("run")), bits_b);
  EXPECT_EQ(bits_b, bits_a);
}

TEST(IntegrationMpi, RunAndSimulateSpreadTheReplicationsWithTheSameData) {
  SKIP_WITHOUT_MPI();
  TempDir dir;
  // 5 replications: blocks of 3 and 2; snapshots travel too.
  const std::vector<std::string> args{
      "--config", quick(), "--set", "sim.replications=5", "--set", "sim.snapshot_every=50",
      "--quiet"};
  auto with = [&](std::vector<std::string> head, const std::string& out) {
    head.insert(head.end(), args.begin(), args.end());
    head.insert(head.end(), {"-o", out});
    return head;
  };
  const auto one = (dir / "one.h5").string(), two = (dir / "two.h5").string();
  ASSERT_EQ(run_mfswarm(with({"run"}, one)).exit_code, 0);
  const auto r = mpirun(with({"run", "--threads", "2"}, two));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(run_numbers(two), run_numbers(one));

  const auto drift1 = (dir / "d1.h5").string(), drift2 = (dir / "d2.h5").string();
  std::vector<std::string> sim{"simulate", "--set", "sim.control=none"};
  ASSERT_EQ(run_mfswarm(with(sim, drift1)).exit_code, 0);
  ASSERT_EQ(mpirun(with(sim, drift2)).exit_code, 0);
  EXPECT_EQ(run_numbers(drift2), run_numbers(drift1));
}

TEST(IntegrationMpi, BadConfigStopsEveryRankWithExitTwoBeforeAnyWork) {
  SKIP_WITHOUT_MPI();
  TempDir dir;
  const auto cfg = dir / "bad.yaml";
  test::write_file(cfg, "sim:\n  replications: 2\nmfg:\n  gama: 1\n");
  const auto out = (dir / "s.h5").string();
  const auto r = mpirun(
      {"sweep", "--config", cfg.string(), "--key", "mfg.gamma", "--values", "1,10", "-o", out});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  const std::string message = "bad.yaml:4:3: mfg.gama: unknown key";
  const std::size_t first = r.err.find(message);
  ASSERT_NE(first, std::string::npos) << r.err;
  EXPECT_EQ(r.err.find(message, first + 1), std::string::npos) << "printed twice: " << r.err;
  EXPECT_EQ(r.err.find("sweep: "), std::string::npos) << "work started: " << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_FALSE(std::filesystem::exists(io::points_folder(out)));
  // The same for run: a bad --set.
  const auto run = mpirun({"run", "--config", quick(), "--set", "mfg.gamma=-1", "-o", out});
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_NE(run.err.find("mfg.gamma"), std::string::npos) << run.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

// Rank 1 is killed (SIGKILL) once a point is finished: mpirun stops the job, every finished point
// stays complete and readable, and the next run (serial here) resumes to the same data.
TEST(IntegrationMpi, AKilledRankLosesNoFinishedPointAndTheNextRunResumes) {
  SKIP_WITHOUT_MPI();
  TempDir dir;
  const std::string cfg = write_sweep_config(dir);
  const auto cut = (dir / "cut.h5").string();

  const pid_t pid = start_sweep_and_wait_for_a_point(cfg, cut, (dir / "log").string());
  ASSERT_FALSE(points_in(cut).empty()) << test::read_file(dir / "log");
  const pid_t victim = rank_pid(pid, 1);
  if (victim > 0) kill(victim, SIGKILL);  // -1: the job had already finished
  const int status = wait_for(pid, 60);
  ASSERT_NE(status, -1) << "mpirun did not end: " << test::read_file(dir / "log");
  const auto kept = points_in(cut);
  ASSERT_GE(kept.size(), 1u);
  for (const std::string& name : kept)  // every kept point is whole
    EXPECT_EQ(h5::File::open_read(io::point_path(cut, name)).get_int("complete"), 1) << name;

  const auto resumed =
      run_mfswarm({"sweep", "--config", cfg, "-o", cut, "--set", "sim.replications=40", "--quiet"});
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  ASSERT_EQ(points_in(cut).size(), 4u);
  const auto ref = (dir / "ref.h5").string();
  ASSERT_EQ(
      run_mfswarm({"sweep", "--config", cfg, "-o", ref, "--set", "sim.replications=40", "--quiet"})
          .exit_code,
      0);
  EXPECT_EQ(sweep_numbers(cut), sweep_numbers(ref));
  EXPECT_EQ(test::files_in_points_folder(cut).size(), 4u);  // no temporary left behind
}

// Ctrl-C to mpirun: it sends SIGTERM to every rank, which stop, write the index and exit 130;
// nothing is half-written and the next run resumes.
TEST(IntegrationMpi, CtrlCToMpirunLeavesNothingHalfWritten) {
  SKIP_WITHOUT_MPI();
  TempDir dir;
  const std::string cfg = write_sweep_config(dir);
  const auto out = (dir / "s.h5").string();
  const pid_t pid = start_sweep_and_wait_for_a_point(cfg, out, (dir / "log").string());
  kill(pid, SIGINT);
  const int status = wait_for(pid, 60);
  ASSERT_NE(status, -1) << test::read_file(dir / "log");
  const std::string log = test::read_file(dir / "log");
  // OpenMPI's mpirun itself exits 1 after Ctrl-C; the ranks' own status is 130 (or 0 when the
  // sweep had just finished).
  EXPECT_TRUE(WIFEXITED(status)) << log;
  // Rank 0 stopped through its interrupt path (which also rewrote the index) unless it was done.
  EXPECT_TRUE(log.find("sweep: interrupted;") != std::string::npos || points_in(out).size() == 4)
      << log;
  for (const std::string& name : points_in(out))
    EXPECT_EQ(h5::File::open_read(io::point_path(out, name)).get_int("complete"), 1) << name;
  const auto resumed =
      run_mfswarm({"sweep", "--config", cfg, "-o", out, "--set", "sim.replications=40", "--quiet"});
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(points_in(out).size(), 4u);
  EXPECT_EQ(test::files_in_points_folder(out).size(), 4u);
}

// A grid's cells spread over the ranks: the points and the index's grid are those of one process.
TEST(IntegrationMpi, GridSweepOverTwoRanksEqualsOneProcess) {
  SKIP_WITHOUT_MPI();
  TempDir dir;
  const std::vector<std::string> args{"sweep",
                                      "--config",
                                      quick(),
                                      "--key",
                                      "mfg.gamma",
                                      "--values",
                                      "1,10",
                                      "--key",
                                      "channel.scenario",
                                      "--values",
                                      "umi_av,uma_av",
                                      "--set",
                                      "sim.replications=2",
                                      "--threads",
                                      "1"};
  const auto serial = (dir / "serial.h5").string(), ranks = (dir / "ranks.h5").string();
  auto one = args, two = args;
  one.insert(one.end(), {"-o", serial, "--quiet"});
  two.insert(two.end(), {"-o", ranks});
  ASSERT_EQ(run_mfswarm(one).exit_code, 0);
  const auto r = mpirun(two);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("rank 1: ["), std::string::npos) << r.err;
  ASSERT_EQ(points_in(ranks).size(), 4u);
  EXPECT_EQ(points_in(ranks), points_in(serial));
  EXPECT_EQ(sweep_numbers(ranks), sweep_numbers(serial));
  const h5::File a = h5::File::open_read(serial), b = h5::File::open_read(ranks);
  EXPECT_EQ(a.open_dataset("grid/point_index").read_int(),
            b.open_dataset("grid/point_index").read_int());
}

}  // namespace
TEST(IntegrationMpi, NashOverTwoRanksEqualsOneProcess) {
  SKIP_WITHOUT_MPI();
  TempDir dir;
  const auto serial = (dir / "serial.h5").string(), ranks = (dir / "ranks.h5").string();
  const std::vector<std::string> args = {"nash", "--config",       test::quick(), "--sizes",
                                         "3,7",  "--replications", "9",           "--quiet"};
  auto with_out = [&](const std::string& out) {
    std::vector<std::string> a = args;
    a.insert(a.end(), {"-o", out, "--threads", "1"});
    return a;
  };
  ASSERT_EQ(run_mfswarm(with_out(serial)).exit_code, 0);
  const auto r = mpirun(with_out(ranks));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const h5::File a = h5::File::open_read(serial), b = h5::File::open_read(ranks);
  for (const char* d : {"rows", "gain", "gain_ci95", "gap_mf", "cost_conform"})
    EXPECT_EQ(a.open_dataset(d).read_double(), b.open_dataset(d).read_double()) << d;
}

// Ctrl-C to mpirun during nash: every rank stops inside the large size, the ranks agree on the
// sizes all of them finished, and rank 0 writes those, gathered, as one process computes them.
TEST(IntegrationMpi, CtrlCDuringNashKeepsTheSizesEveryRankFinished) {
  SKIP_WITHOUT_MPI();
  TempDir dir;
  const auto out = (dir / "cut.h5").string(), serial = (dir / "serial.h5").string();
  const std::vector<std::string> args = {"nash", "--config",  test::quick(), "--replications",
                                         "4",    "--threads", "1",           "--quiet"};
  std::vector<std::string> cut = args, two = args;
  cut.insert(cut.end(), {"--sizes", "3,7,1000000", "-o", out});
  two.insert(two.end(), {"--sizes", "3,7", "-o", serial});
  const pid_t pid = start_mpirun(cut, (dir / "log").string());
  std::this_thread::sleep_for(std::chrono::seconds(6));
  kill(pid, SIGINT);
  const int status = wait_for(pid, 30);
  const std::string log = test::read_file(dir / "log");
  ASSERT_NE(status, -1) << "mpirun did not end: " << log;
  EXPECT_TRUE(test::contains(log, "nash: interrupted; the 2 of 3 sizes done")) << log;
  ASSERT_EQ(run_mfswarm(two).exit_code, 0);
  const h5::File a = h5::File::open_read(serial), b = h5::File::open_read(out);
  EXPECT_EQ(b.get_int("complete"), 0);
  EXPECT_EQ(b.open_dataset("size").read_int(), (std::vector<std::int64_t>{3, 7}));
  for (const char* d : {"rows", "gain", "gain_ci95", "gap_mf"})
    EXPECT_EQ(a.open_dataset(d).read_double(), b.open_dataset(d).read_double()) << d;
}

}  // namespace mfswarm
