"""The exceptions of mfswarm, raised with the messages of the CLI.

The CLI exits with code 2 for ConfigError, FileError and MemoryLimitError, 3 for SolverDiverged
and 4 for TargetUnreachable; the module raises these instead. Nothing is written when one is
raised.
"""
from typing import NamedTuple


class Problem(NamedTuple):
    """One problem with one input: the key (e.g. "mfg.gamma"), what is wrong, and where.

    `line` and `column` are 1-based, 0 when unknown (an override carries file "--set"). For a
    config given as a dict, `file` is "<dict>" and the line is that of the YAML text the dict was
    turned into (mfswarm.config_yaml(d) shows it).
    """
    key: str
    message: str
    file: str
    line: int
    column: int
    text: str  # "file:line:column: key: message", as the CLI prints it after "error: "

    def __str__(self):
        return self.text


class ConfigError(ValueError):
    """Bad input: every problem of it at once, as `mfswarm` prints them before exiting with 2.

    `key`, `file`, `line`, `column` and `message` are those of the first problem; `problems`
    lists all of them. str(error) is the CLI's text, one problem per line.
    """

    def __init__(self, problems):
        self.problems = [Problem(*p) for p in problems]
        first = self.problems[0] if self.problems else Problem("", "", "", 0, 0, "")
        self.key, self.message = first.key, first.message
        self.file, self.line, self.column = first.file, first.line, first.column
        super().__init__("\n".join(p.text for p in self.problems))

    def __str__(self):
        return "\n".join(p.text for p in self.problems)


class FileError(ConfigError, OSError):
    """An input file (or an output's folder) that cannot be opened: a ConfigError and an OSError,
    with `errno` (None when no system error applies, e.g. a file that is not HDF5) and
    `filename`."""

    def __init__(self, problems, errno=0):
        ConfigError.__init__(self, problems)
        self.errno = errno or None
        self.strerror = self.message
        self.filename = self.file or None

    def __str__(self):
        return ConfigError.__str__(self)


class MemoryLimitError(MemoryError):
    """The work would not fit in the memory this process may use; refused before any work. The
    message names the estimate, the limit and the keys that would make it fit (mfg.dx,
    time.horizon, ...)."""

    def __init__(self, problems):
        self.problems = [Problem(*p) for p in problems]
        self.key = "memory"
        super().__init__("\n".join(p.text for p in self.problems))


class SolverDiverged(RuntimeError):
    """The mean-field solver diverged (a NaN or inf); nothing is returned."""


class TargetUnreachable(RuntimeError):
    """tune(): the target cannot be met in the range; the message names the closest value."""
