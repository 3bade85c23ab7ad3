#pragma once
// Errors raised where input comes in: YAML configs, CLI flags, HDF5 files.
// The solver and the simulator do not throw these; they report numerical faults as counters and
// statuses in their results, and the CLI decides what to do with them (STYLE.md, habit 5).
#include <stdexcept>
#include <string>
#include <vector>

namespace mfswarm {

// Where a value came from. line and column are 1-based; 0 means unknown (e.g. a --set override
// carries file "--set" and no line).
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
  std::string str() const;  // "file:line:column", or "file" when the line is unknown
};

// One problem with one input value: the key path (e.g. "mfg.gamma"), what is wrong, and where.
struct Problem {
  std::string key;
  std::string message;  // names the value and what is allowed
  SourceLocation where;
  std::string str() const;  // "file:line:column: key: message"
};

// All problems found in one input, reported together. The CLI prints them and exits with code 2.
class InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<Problem> problems);
  InputError(std::string key, std::string message, SourceLocation where = {});
  const std::vector<Problem>& problems() const { return problems_; }

 private:
  std::vector<Problem> problems_;
};

// An input file, or an output's folder, that cannot be opened: an InputError (the same message
// and exit code) that also says which system error it was, for callers that tell a file's
// trouble from a bad value (the Python module raises OSError for it).
class FileError : public InputError {
 public:
  FileError(std::string key, std::string message, SourceLocation where, int error_number)
      : InputError(std::move(key), std::move(message), std::move(where)),
        error_number_(error_number) {}
  // errno (ENOENT, EACCES, EISDIR, ...); 0 when no system error applies (not an HDF5 file).
  int error_number() const { return error_number_; }

 private:
  int error_number_ = 0;
};

}  // namespace mfswarm
