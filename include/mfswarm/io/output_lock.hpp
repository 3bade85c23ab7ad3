#pragma once
// An advisory lock on an output path, so that two mfswarm processes never write one output at
// once (two sweeps into one folder, a tune over a sweep's file): the second is refused at once.
//
// The lock is flock(2) on a sidecar file "<path>.lock", not on the output itself: outputs are
// replaced by rename (io/atomic.hpp), which gives the path a new inode, and a lock on the old one
// would no longer guard the path. The kernel drops a flock when its holder ends, however it ends
// (a crash, SIGKILL), so a lock file left behind by a killed process is free and never blocks a
// later run. The holder writes its pid, host and command into the file for the refusal message,
// and removes the file when it lets go: it unlinks it while still holding the lock, and a process
// that locked the old, unlinked inode sees that the path no longer names it and tries again.
#include <string>

namespace mfswarm::io {

class OutputLock {
 public:
  OutputLock() = default;  // holds nothing
  // Locks `path` for this process. Throws InputError on `flag` (exit 2) naming the file and the
  // process that holds it when another does. Where the file system offers no flock (some network
  // and FUSE file systems), or the lock file cannot be made, returns a lock that holds nothing
  // and leaves the reason in warning(): the command then runs unguarded, as before.
  OutputLock(const std::string& path, const std::string& flag, const std::string& command);
  ~OutputLock();
  OutputLock(OutputLock&& other) noexcept;
  OutputLock& operator=(OutputLock&& other) noexcept;
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

  bool held() const { return fd_ >= 0; }
  const std::string& warning() const { return warning_; }
  // Lets go now (removes the lock file); the destructor does the same.
  void release() noexcept;

 private:
  int fd_ = -1;
  std::string lock_path_;
  std::string warning_;
};

// The lock file of output `path`: "<path>.lock".
std::string lock_path(const std::string& path);

}  // namespace mfswarm::io
