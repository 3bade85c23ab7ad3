#!/usr/bin/python3
"""Writes docs/cli.md, the reference of every subcommand and flag, from the binary's own help.

    scripts/cli_reference.py BINARY > docs/cli.md
    scripts/cli_reference.py BINARY --check docs/cli.md    # exit 1 when the page is stale

The page is `mfswarm --help` and `mfswarm CMD --help` of every subcommand (CLI11's text, which
the options' definitions in src/cli/*_command.cpp produce), with the exit codes in front; the
test Docs.CliReferenceIsCurrent runs the --check form.
"""

import pathlib
import re
import subprocess
import sys

HEADER = """# Command-line reference

For: everyone typing an mfswarm command. Every subcommand with every flag, its type, default and
an example, exactly as `mfswarm CMD --help` prints it, and the exit codes. The workflows are in
[guide.md](guide.md), the config keys that `--config` and `--set` take in [configs.md](configs.md).

This page is generated: `python3 scripts/cli_reference.py build/mfswarm > docs/cli.md`. The test
command fails when it is stale (`Docs.CliReferenceIsCurrent`), so edit the options in
`src/cli/*_command.cpp` and regenerate it.

## Exit codes

| code | meaning |
| --- | --- |
| 0 | ok |
| 1 | runtime failure, such as I/O, a full disk or too little memory |
| 2 | bad config, flag or input file, or an estimated peak memory above what the process may use; nothing is written |
| 3 | the solver diverged; nothing is written |
| 4 | `tune`: the target cannot be met in the range (the closest achievable value is printed); nothing is written |
| 130 | interrupted (Ctrl-C, SIGTERM); finished work is kept |

## Common to every subcommand

Every subcommand that reads a scenario takes `--config FILE` (the paper's defaults without it),
repeated `--set key=value`, `--seed`, `--threads`, `-o` and `--quiet`, and validates the whole
scenario before it does any work; all problems are reported together, with exit code 2.
"""


def help_text(binary, *args):
    r = subprocess.run([binary, *args, "--help"], capture_output=True, text=True, timeout=30)
    if r.returncode != 0:
        sys.exit(f"{binary} {' '.join(args)} --help exited with {r.returncode}: {r.stderr}")
    return r.stdout.rstrip() + "\n"


def subcommands(main_help):
    """The names listed under CLI11's 'SUBCOMMANDS:' heading, in order."""
    names, inside = [], False
    for line in main_help.splitlines():
        if re.match(r"^(SUBCOMMANDS|Subcommands):", line):
            inside = True
            continue
        if inside:
            m = re.match(r"^  (\S+)\s", line)
            if m:
                names.append(m.group(1))
            elif line.strip() and not line.startswith(" "):
                inside = False
    return names


def page(binary):
    main_help = help_text(binary)
    parts = [HEADER, "\n## mfswarm\n\n```text\n", main_help, "```\n"]
    for name in subcommands(main_help):
        parts += [f"\n## mfswarm {name}\n\n```text\n", help_text(binary, name), "```\n"]
    return "".join(parts)


def main():
    args = sys.argv[1:]
    if len(args) not in (1, 3) or (len(args) == 3 and args[1] != "--check"):
        sys.exit(__doc__)
    text = page(args[0])
    if len(args) == 1:
        sys.stdout.write(text)
        return 0
    current = pathlib.Path(args[2]).read_text(encoding="utf-8")
    if current != text:
        import difflib
        sys.stdout.writelines(difflib.unified_diff(current.splitlines(True), text.splitlines(True),
                                                   args[2], "generated"))
        print(f"{args[2]} is stale: run `python3 scripts/cli_reference.py {args[0]} > {args[2]}`",
              file=sys.stderr)
        return 1
    print(f"{args[2]} is current")
    return 0


if __name__ == "__main__":
    sys.exit(main())
