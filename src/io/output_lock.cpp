// The advisory lock on an output path (output_lock.hpp): flock(2) on "<path>.lock".
#include "mfswarm/io/output_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>

#include "mfswarm/core/error.hpp"

namespace mfswarm::io {
namespace {

std::string host_name() {
  char buf[256] = {};
  return gethostname(buf, sizeof buf - 1) == 0 ? std::string(buf) : std::string("?");
}

// "pid=..\nhost=..\ncommand=..\nsince=..\n": who holds the lock, for the refusal message.
std::string holder_text(const std::string& command) {
  char since[32] = "?";
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  if (gmtime_r(&now, &utc) != nullptr)
    std::strftime(since, sizeof since, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return "pid=" + std::to_string(getpid()) + "\nhost=" + host_name() + "\ncommand=" + command +
         "\nsince=" + since + "\n";
}

// The value of `key` in a holder text, or "".
std::string field(const std::string& text, const std::string& key) {
  const std::string prefix = key + "=";
  for (std::size_t begin = 0; begin < text.size();) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    if (text.compare(begin, prefix.size(), prefix) == 0)
      return text.substr(begin + prefix.size(), end - begin - prefix.size());
    begin = end + 1;
  }
  return "";
}

std::string read_text(int fd) {
  char buf[4096];
  const ssize_t n = pread(fd, buf, sizeof buf, 0);
  return n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : std::string();
}

// The refusal: who holds `path` (from its lock file's text), and what to do.
InputError refusal(const std::string& path, const std::string& flag, const std::string& text) {
  const std::string pid = field(text, "pid"), host = field(text, "host");
  if (pid == std::to_string(getpid()) && host == host_name())
    return InputError(flag,
                      "'" + path +
                          "' is already an output of this command; give each output its "
                          "own file",
                      SourceLocation{});
  std::string who = pid.empty() ? "another mfswarm process" : "mfswarm process " + pid;
  if (!host.empty()) who += " on " + host;
  const std::string command = field(text, "command"), since = field(text, "since");
  if (!command.empty())
    who += " (`" + command + "`" + (since.empty() ? "" : ", since " + since) + ")";
  return InputError(flag,
                    "'" + path + "' is being written by " + who +
                        "; wait until it ends, or give another output file (lock file '" +
                        lock_path(path) + "')",
                    SourceLocation{});
}

bool same_file(int fd, const std::string& path) {
  struct stat a {
  }, b{};
  return fstat(fd, &a) == 0 && stat(path.c_str(), &b) == 0 && a.st_dev == b.st_dev &&
         a.st_ino == b.st_ino;
}

}  // namespace

std::string lock_path(const std::string& path) { return path + ".lock"; }

OutputLock::OutputLock(const std::string& path, const std::string& flag, const std::string& command)
    : lock_path_(lock_path(path)) {
  const std::string unguarded =
      "; two commands writing '" + path + "' at the same time are not kept apart";
  // A few rounds: each fails only when the holder we found removed its file as it let go.
  for (int round = 0; round < 64; ++round) {
    const int fd = open(lock_path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) {
      const int err = errno;
      // A full disk is reported by the write that follows; other reasons are worth a word.
      if (err != ENOSPC && err != EDQUOT)
        warning_ =
            "cannot create the lock file '" + lock_path_ + "': " + std::strerror(err) + unguarded;
      return;
    }
    if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int err = errno;
      const std::string text = err == EWOULDBLOCK ? read_text(fd) : "";
      close(fd);
      if (err == EWOULDBLOCK) throw refusal(path, flag, text);
      warning_ = "cannot lock '" + lock_path_ + "' (" + std::strerror(err) + ")" + unguarded;
      return;
    }
    if (same_file(fd, lock_path_)) {
      fd_ = fd;
      const std::string text = holder_text(command);
      // Best effort: the text only improves a refusal's message.
      const bool written = ftruncate(fd_, 0) == 0 && pwrite(fd_, text.data(), text.size(), 0) ==
                                                         static_cast<ssize_t>(text.size());
      (void)written;
      return;
    }
    close(fd);  // its holder removed it after we opened it: lock the path's new file
  }
  warning_ = "cannot lock '" + lock_path_ + "': it keeps being replaced" + unguarded;
}

OutputLock::~OutputLock() { release(); }

OutputLock::OutputLock(OutputLock&& other) noexcept
    : fd_(other.fd_), lock_path_(std::move(other.lock_path_)), warning_(std::move(other.warning_)) {
  other.fd_ = -1;
}

OutputLock& OutputLock::operator=(OutputLock&& other) noexcept {
  if (this != &other) {
    release();
    fd_ = other.fd_;
    lock_path_ = std::move(other.lock_path_);
    warning_ = std::move(other.warning_);
    other.fd_ = -1;
  }
  return *this;
}

void OutputLock::release() noexcept {
  if (fd_ < 0) return;
  // Removed while still held, and only when the path still names our file.
  if (same_file(fd_, lock_path_)) unlink(lock_path_.c_str());
  close(fd_);
  fd_ = -1;
}

}  // namespace mfswarm::io
