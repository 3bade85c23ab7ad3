#!/usr/bin/python3
"""Checks README.md and docs/*.md: their links resolve and their examples run.

    scripts/check_docs.py --links [FILE.md ...]
    scripts/check_docs.py --examples --binary build/ci/mfswarm [--module build/ci/python] [FILE.md ...]

The rules (docs/guide.md, "How the docs are checked"):
- Every fenced code block names its language. `sh`, `bash`, `shell` and `python` blocks, and
  indented code blocks, are examples.
- An example runs unless the line before it (blank lines aside) is `<!-- not run: REASON -->`.
  The examples of one page run in order, in one temporary folder, so a later one can use what an
  earlier one wrote. The folder holds links to the repository's configs/, docs/, scripts/ and
  tests/, and build/mfswarm is the binary under test, which is also `mfswarm` on PATH. Shell
  runs under `bash -euo pipefail`, Python under /usr/bin/python3. An example fails on a non-zero
  exit or after 180 s (a hang; a loaded machine may take several times its CPU time).
- With --module DIR the examples run with DIR on PYTHONPATH, so that `import mfswarm` finds the
  Python module (docs/python.md); without it, a Python example that imports mfswarm is not run
  (the module is not built).
- Every relative link and image ([text](path#anchor)) names an existing file, and an anchor names
  a heading of that page (GitHub's rule: lower case, punctuation dropped, spaces to hyphens,
  -1, -2 for repeats). External links are checked for syntax only: there is no network.
- README.md stays within 200 lines.

Exit 0 when all is well, 1 otherwise; every problem is printed as FILE:LINE: message.
"""

import argparse
import os
import pathlib
import re
import resource
import subprocess
import sys
import tempfile
import time
import unicodedata
import urllib.parse

ROOT = pathlib.Path(__file__).resolve().parent.parent
SHELL = {"sh", "bash", "shell"}
PYTHON = {"python", "py", "python3"}
NOT_RUN = re.compile(r"^<!--\s*not run:\s*(\S.*?)\s*-->$")
FENCE = re.compile(r"^( {0,3})(`{3,}|~{3,})\s*([^`\s]*)")
README_MAX_LINES = 200
EXAMPLE_TIMEOUT = 180  # [s] a hang, not a slow machine: all of them take about 20 s of CPU


class Block:
    def __init__(self, path, line, lang, text, not_run):
        self.path, self.line, self.lang, self.text, self.not_run = path, line, lang, text, not_run

    @property
    def kind(self):
        if self.lang in SHELL or self.lang == "indented":
            return "shell"
        if self.lang in PYTHON:
            return "python"
        return None

    def where(self):
        return f"{self.path.relative_to(ROOT)}:{self.line}"


def parse(path):
    """Splits a page into its code blocks and its prose lines (code blocks blanked out)."""
    lines = path.read_text(encoding="utf-8").splitlines()
    blocks, prose, problems = [], [], []
    i = 0
    previous = ""  # the last non-blank prose line

    def marker():
        m = NOT_RUN.match(previous.strip())
        return m.group(1) if m else None

    in_list = False
    while i < len(lines):
        line = lines[i]
        m = FENCE.match(line)
        if m:
            fence, lang = m.group(2), m.group(3).lower()
            start = i
            body = []
            i += 1
            while i < len(lines) and not re.match(r"^ {0,3}" + re.escape(fence[0]) + "{" +
                                                  str(len(fence)) + r",}\s*$", lines[i]):
                body.append(lines[i])
                i += 1
            if i == len(lines):
                problems.append(f"{path.relative_to(ROOT)}:{start + 1}: unclosed code block")
            if not lang:
                problems.append(f"{path.relative_to(ROOT)}:{start + 1}: a code block without a "
                                "language (name it: sh, python, yaml, text, ...)")
            indent = len(m.group(1))
            body = [b[indent:] if b[:indent].isspace() else b for b in body]
            blocks.append(Block(path, start + 1, lang, "\n".join(body) + "\n", marker()))
            prose.extend([""] * (i - start + 1))
            previous = ""
            i += 1
            continue
        # An indented code block: lines indented by 4+ spaces after a blank line, outside a list.
        if (line.startswith("    ") and line.strip() and (i == 0 or not lines[i - 1].strip())
                and not in_list):
            start = i
            body = []
            while i < len(lines) and (lines[i].startswith("    ") or not lines[i].strip()):
                body.append(lines[i][4:])
                i += 1
            while body and not body[-1].strip():
                body.pop()
            blocks.append(Block(path, start + 1, "indented", "\n".join(body) + "\n", marker()))
            prose.extend([""] * (i - start))
            previous = ""
            continue
        if line.strip():
            if re.match(r"^\s*([-*+]|\d+[.)])\s", line):
                in_list = True
            elif not line.startswith(" "):
                in_list = False
            previous = line
        prose.append(line)
        i += 1
    return blocks, prose, problems


# --- links --------------------------------------------------------------------------------

def slug(heading):
    """GitHub's anchor of a heading's text."""
    text = re.sub(r"!?\[([^\]]*)\]\([^)]*\)", r"\1", heading)  # links and images: their text
    text = re.sub(r"<[^>]+>", "", text).strip().lower()
    kept = []
    for ch in text:
        cat = unicodedata.category(ch)
        if ch in " -" or cat[0] in "LMN" or cat == "Pc":
            kept.append(ch)
    return "".join(kept).replace(" ", "-")


def anchors(path, cache={}):
    if path not in cache:
        _, prose, _ = parse(path)
        seen, result = {}, set()
        for line in prose:
            m = re.match(r"^ {0,3}#{1,6}\s+(.*?)(\s+#+)?\s*$", line)
            if m:
                base = slug(m.group(1))
                n = seen.get(base, 0)
                seen[base] = n + 1
                result.add(base if n == 0 else f"{base}-{n}")
            for a in re.findall(r"<a\s+(?:name|id)=\"([^\"]+)\"", line):
                result.add(a)
        cache[path] = result
    return cache[path]


LINK = re.compile(r"!?\[(?:[^\[\]]|\[[^\]]*\])*\]\(\s*<?([^)\s>]*)>?(?:\s+\"[^\"]*\")?\s*\)")
REFDEF = re.compile(r"^ {0,3}\[[^\]]+\]:\s*<?(\S+?)>?(?:\s+.*)?$")


def check_links(pages):
    problems, count = [], 0
    for page in pages:
        blocks, prose, parse_problems = parse(page)
        problems += parse_problems
        for n, line in enumerate(prose, 1):
            text = re.sub(r"(`+).*?\1", "", line)  # no links inside code spans
            targets = LINK.findall(text)
            m = REFDEF.match(text)
            if m:
                targets.append(m.group(1))
            for target in targets:
                count += 1
                where = f"{page.relative_to(ROOT)}:{n}"
                problem = check_target(page, target)
                if problem:
                    problems.append(f"{where}: link '{target}': {problem}")
    return problems, count


def check_target(page, target):
    if not target:
        return "empty link"
    parsed = urllib.parse.urlsplit(target)
    if parsed.scheme in ("http", "https"):
        if not parsed.netloc or " " in target or "." not in parsed.netloc:
            return "not a well-formed URL"
        return None
    if parsed.scheme == "mailto":
        return None if "@" in parsed.path else "not a well-formed address"
    if parsed.scheme:
        return f"unknown scheme '{parsed.scheme}'"
    path_part, _, anchor = target.partition("#")
    dest = page if not path_part else (page.parent / urllib.parse.unquote(path_part)).resolve()
    try:
        dest.relative_to(ROOT)
    except ValueError:
        return "points outside the repository"
    if not dest.exists():
        return "no such file"
    if anchor:
        if dest.suffix != ".md":
            if re.fullmatch(r"L\d+(-L\d+)?", anchor):
                return None
            return "an anchor into a file that is not Markdown"
        if anchor not in anchors(dest):
            return f"no heading '#{anchor}' in {dest.relative_to(ROOT)}"
    return None


# --- examples -----------------------------------------------------------------------------

IMPORTS_MODULE = re.compile(r"^\s*(import mfswarm|from mfswarm\b)", re.MULTILINE)


def prepare(folder, binary, module=None):
    for name in ("configs", "docs", "scripts", "tests"):
        (folder / name).symlink_to(ROOT / name)
    (folder / "build").mkdir()
    (folder / "build" / "mfswarm").symlink_to(binary)
    bindir = folder / ".bin"
    bindir.mkdir()
    (bindir / "mfswarm").symlink_to(binary)
    env = dict(os.environ)
    env["PATH"] = f"{bindir}:{env.get('PATH', '/usr/bin:/bin')}"
    env["MPLBACKEND"] = "Agg"
    env["MPLCONFIGDIR"] = str(folder / ".matplotlib")  # a writable cache without HOME
    if module:
        env["PYTHONPATH"] = str(module)
    return env


def child_cpu():
    """User + system CPU seconds of the finished child processes so far."""
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def run_examples(pages, binary, keep, module=None):
    problems, ran, skipped = [], 0, 0
    started = time.monotonic()
    base = pathlib.Path(tempfile.mkdtemp(prefix="mfswarm-docs-"))
    for page in pages:
        blocks, _, parse_problems = parse(page)
        problems += parse_problems
        examples = [b for b in blocks if b.kind]
        if not examples:
            continue
        folder = base / page.stem
        folder.mkdir()
        env = prepare(folder, binary, module)
        for b in examples:
            if b.not_run is None and b.kind == "python" and not module and \
                    IMPORTS_MODULE.search(b.text):
                b.not_run = "the Python module is not built (give --module)"
            if b.not_run is not None:
                print(f"not run  {b.where()}: {b.not_run}")
                skipped += 1
                continue
            t0 = time.monotonic()
            cpu0 = child_cpu()
            if b.kind == "shell":
                cmd = ["bash", "-euo", "pipefail", "-c", b.text]
            else:
                cmd = ["/usr/bin/python3", "-c", b.text]
            try:
                r = subprocess.run(cmd, cwd=folder, env=env, capture_output=True, text=True,
                                   timeout=EXAMPLE_TIMEOUT)
                code = r.returncode
                out, err = r.stdout, r.stderr
            except subprocess.TimeoutExpired as e:
                code, out, err = "timeout", e.stdout or "", e.stderr or ""
                out = out if isinstance(out, str) else out.decode(errors="replace")
                err = err if isinstance(err, str) else err.decode(errors="replace")
            seconds, cpu = time.monotonic() - t0, child_cpu() - cpu0
            ran += 1
            if code == 0:
                print(f"ran      {b.where()} ({b.kind}, {seconds:.1f} s, CPU {cpu:.1f} s)")
            else:
                print(f"FAILED   {b.where()} ({b.kind}, {seconds:.1f} s, exit {code})")
                tail = "\n".join((out + err).strip().splitlines()[-15:])
                problems.append(f"{b.where()}: the example exits with {code}:\n{b.text}--- "
                                f"its output (last lines):\n{tail}")
    total = time.monotonic() - started
    print(f"{ran} examples ran, {skipped} not run, in {total:.1f} s (CPU {child_cpu():.1f} s)")
    if keep:
        print(f"their folders: {base}")
    else:
        subprocess.run(["rm", "-rf", str(base)], check=False)
    return problems


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--links", action="store_true", help="check links and anchors")
    ap.add_argument("--examples", action="store_true", help="run the examples")
    ap.add_argument("--binary", help="the mfswarm executable the examples run")
    ap.add_argument("--keep", action="store_true", help="keep the examples' folders")
    ap.add_argument("--module", help="the folder holding the Python module mfswarm (PYTHONPATH)")
    ap.add_argument("pages", nargs="*", help="Markdown files (default: README.md, docs/*.md)")
    args = ap.parse_args()
    if not args.links and not args.examples:
        ap.error("give --links, --examples or both")
    pages = ([pathlib.Path(p).resolve() for p in args.pages] if args.pages else
             [ROOT / "README.md"] + sorted((ROOT / "docs").glob("*.md")))
    problems = []
    if args.links:
        found, count = check_links(pages)
        problems += found
        readme = ROOT / "README.md"
        if readme in pages:
            n = len(readme.read_text(encoding="utf-8").splitlines())
            if n > README_MAX_LINES:
                problems.append(f"README.md: {n} lines, more than {README_MAX_LINES}")
        print(f"{count} links in {len(pages)} pages checked")
    if args.examples:
        if not args.binary:
            ap.error("--examples needs --binary")
        binary = pathlib.Path(args.binary).resolve()
        if not os.access(binary, os.X_OK):
            ap.error(f"{binary} is not an executable")
        module = pathlib.Path(args.module).resolve() if args.module else None
        if module and not (module / "mfswarm" / "__init__.py").exists():
            ap.error(f"{module} holds no Python module mfswarm")
        problems += run_examples(pages, binary, args.keep, module)
    for p in dict.fromkeys(problems):
        print(p, file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
