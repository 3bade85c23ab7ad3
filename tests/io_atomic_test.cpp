// Atomic writes: no temporary is left behind, and a failed write keeps the previous file.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <stdexcept>
#include <utility>

#include "io_fixtures.hpp"
#include "mfswarm/core/error.hpp"
#include "mfswarm/io/atomic.hpp"
#include "mfswarm/io/policy_file.hpp"
#include "support/test_support.hpp"

namespace mfswarm {
namespace {
namespace fs = std::filesystem;

std::vector<std::string> folder_listing(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

void write_marker(h5::File& f, double value) {
  f.write("marker", {1}, std::vector<double>{value}, {"1", "", 0});
}

double read_marker(const std::string& path) {
  return h5::File::open_read(path).open_dataset("marker").read_double().at(0);
}

TEST(AtomicWrite, LeavesOnlyTheFinalFile) {
  test::TempDir dir;
  const std::string path = (dir / "out.h5").string();
  io::write_file_atomically(path, [](h5::File& f) { write_marker(f, 1.0); });
  io::write_file_atomically(path, [](h5::File& f) { write_marker(f, 2.0); });
  EXPECT_EQ(read_marker(path), 2.0);
  EXPECT_EQ(folder_listing(dir.path()), std::vector<std::string>{"out.h5"});
  EXPECT_EQ(io::temporary_path(path).rfind(path + ".tmp.", 0), 0u);
}

TEST(AtomicWrite, AFailingWriterKeepsThePreviousFile) {
  test::TempDir dir;
  const std::string path = (dir / "out.h5").string();
  io::write_file_atomically(path, [](h5::File& f) { write_marker(f, 1.0); });
  // The writer fails half way, once by its own exception and once inside HDF5 (name clash).
  EXPECT_THROW(io::write_file_atomically(path,
                                         [](h5::File& f) {
                                           write_marker(f, 2.0);
                                           throw std::runtime_error("disk full");
                                         }),
               std::runtime_error);
  EXPECT_THROW(io::write_file_atomically(path,
                                         [](h5::File& f) {
                                           write_marker(f, 3.0);
                                           write_marker(f, 3.0);
                                         }),
               h5::WriteError);
  EXPECT_EQ(read_marker(path), 1.0);
  EXPECT_EQ(folder_listing(dir.path()), std::vector<std::string>{"out.h5"});
}

// A full disk, as HDF5 meets it: a file-size limit (RLIMIT_FSIZE) makes write(2) fail with EFBIG
// past 64 KiB. The limit is set in a child process so that the test process is not affected.
TEST(AtomicWrite, AFullDiskIsAWriteErrorAndKeepsThePreviousFile) {
  test::TempDir dir;
  const std::string path = (dir / "policy.h5").string();
  io::save_policy_file(path, test::make_policy(1), {});
  const std::string before = test::read_file(path);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    signal(SIGXFSZ, SIG_IGN);  // fail the write instead of killing the process
    const rlimit limit{64 * 1024, 64 * 1024};
    setrlimit(RLIMIT_FSIZE, &limit);
    try {
      io::save_policy_file(path, test::make_policy(1, 101, 400), {});  // about 2 MB
    } catch (const h5::WriteError&) {
      _exit(0);
    } catch (...) {
      _exit(2);
    }
    _exit(1);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "1: the write succeeded, 2: another exception";
  EXPECT_EQ(test::read_file(path), before);
  EXPECT_EQ(folder_listing(dir.path()), std::vector<std::string>{"policy.h5"});
}

TEST(AtomicWrite, AFailureWithoutAPreviousFileLeavesNothing) {
  test::TempDir dir;
  EXPECT_THROW(io::write_file_atomically((dir / "new.h5").string(),
                                         [](h5::File&) { throw std::runtime_error("no"); }),
               std::runtime_error);
  EXPECT_TRUE(folder_listing(dir.path()).empty());
}

TEST(AtomicWrite, UnwritableFolderThrowsAndLeavesNothing) {
  test::TempDir dir;
  EXPECT_THROW(io::write_file_atomically((dir / "missing" / "x.h5").string(),
                                         [](h5::File& f) { write_marker(f, 1.0); }),
               h5::WriteError);
}

// check_writable refuses, before any work, an output whose folder is missing, or that is a
// folder, each a FileError with its errno; a writable path passes. Opening a missing file for
// reading is a FileError too.
TEST(CheckWritable, RefusesWhatCannotBeWrittenWithItsErrno) {
  test::TempDir dir;
  EXPECT_NO_THROW(io::check_writable((dir / "out.h5").string(), "-o"));
  const std::pair<std::string, int> cases[] = {{(dir / "none" / "out.h5").string(), ENOENT},
                                               {dir.path().string(), EISDIR}};
  for (const auto& [path, err] : cases) {
    try {
      io::check_writable(path, "-o");
      ADD_FAILURE() << path;
    } catch (const FileError& e) {
      EXPECT_EQ(e.error_number(), err) << path;
      EXPECT_EQ(e.problems().front().key, "-o");
    }
  }
  try {
    (void)h5::File::open_read((dir / "missing.h5").string());
    ADD_FAILURE() << "opened a missing file";
  } catch (const FileError& e) {
    EXPECT_EQ(e.error_number(), ENOENT);
  }
}

}  // namespace
}  // namespace mfswarm
