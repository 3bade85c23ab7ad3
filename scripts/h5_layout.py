#!/usr/bin/python3
"""Prints the layout of an mfswarm HDF5 file as Markdown: every group with its attributes, every
dataset with its dimensions, type, units, description and other attributes.

    scripts/h5_layout.py FILE [--skip GROUP ...]     # print the tables
    scripts/h5_layout.py --check PAGE.md             # compare PAGE's layout blocks with the files
    scripts/h5_layout.py --update PAGE.md            # rewrite PAGE's layout blocks from the files

A layout block of a page is the text between `<!-- layout of FILE [skip G1,G2] -->` and
`<!-- end of layout -->`; FILE is read from the current folder. docs/outputs.md's first example
writes its files from configs/quick.yaml and runs --check, so the page is checked by the test
command (Docs.Examples). Needs Debian's python3-h5py.
"""

import difflib
import pathlib
import re
import sys

import h5py

SKIP_ATTRS = {"units", "description", "DIMENSION_LIST", "CLASS", "NAME", "REFERENCE_LIST",
              "_Netcdf4Dimid", "_Netcdf4Coordinates"}
BLOCK = re.compile(r"(<!-- layout of (\S+)(?: skip (\S+))? -->\n)(.*?)(<!-- end of layout -->)",
                   re.S)


def cell(value):
    if isinstance(value, bytes):
        value = value.decode()
    s = str(value).replace("|", "\\|")
    return s if "\n" not in s else "(text of several lines)"


def attrs(obj, skip=SKIP_ATTRS):
    return ", ".join(f"`{k}`" for k in obj.attrs if k not in skip)


def dims_of(ds):
    if h5py.h5ds.is_scale(ds.id):
        return "a dimension scale"
    names = [d[0].name.rsplit("/", 1)[-1] if len(d) else "?" for d in ds.dims]
    return "(" + ", ".join(names) + ")" if names else "scalar"


def walk(group, prefix, skip, groups, rows):
    groups.append((prefix or "/", attrs(group, SKIP_ATTRS - {"units", "description"}) or "—"))
    for name in group:
        path = f"{prefix}/{name}" if prefix else name
        link = group.get(name, getlink=True)
        if isinstance(link, h5py.ExternalLink):
            groups.append((path, f"an external link to the root of `{link.filename}`"))
            continue
        obj = group[name]
        if isinstance(obj, h5py.Group):
            if path in skip:
                groups.append((path, "its layout is given elsewhere on this page"))
            else:
                walk(obj, path, skip, groups, rows)
        else:
            rows.append((path, dims_of(obj), str(obj.dtype), cell(obj.attrs.get("units", "")),
                         cell(obj.attrs.get("description", "")), attrs(obj)))


def layout(path, skip=()):
    groups, rows = [], []
    with h5py.File(path, "r") as f:
        walk(f, "", set(skip), groups, rows)
    out = ["| group | attributes |", "| --- | --- |"]
    out += [f"| `{g}` | {a} |" for g, a in groups]
    out += ["", "| dataset | dimensions | type | units | description | attributes |",
            "| --- | --- | --- | --- | --- | --- |"]
    out += [f"| `{p}` | {d} | {t} | {u or '—'} | {s or '—'} | {a or '—'} |"
            for p, d, t, u, s, a in rows]
    return "\n".join(out) + "\n"


def regenerate(text):
    def block(m):
        skip = m.group(3).split(",") if m.group(3) else []
        return m.group(1) + "\n" + layout(m.group(2), skip) + "\n" + m.group(5)
    return BLOCK.sub(block, text)


def main():
    args = sys.argv[1:]
    if len(args) == 2 and args[0] in ("--check", "--update"):
        page = pathlib.Path(args[1])
        text = page.read_text(encoding="utf-8")
        fresh = regenerate(text)
        count = len(BLOCK.findall(text))
        if args[0] == "--update":
            page.write_text(fresh, encoding="utf-8")
            print(f"{page}: {count} layout blocks written")
            return 0
        if fresh != text:
            sys.stdout.writelines(difflib.unified_diff(text.splitlines(True),
                                                       fresh.splitlines(True), str(page),
                                                       "the files"))
            print(f"{page}: its layout blocks differ from the files; run "
                  f"`scripts/h5_layout.py --update {page}` where the files are", file=sys.stderr)
            return 1
        print(f"{page}: {count} layout blocks match the files")
        return 0
    if not args or args[0].startswith("--"):
        sys.exit(__doc__)
    skip = args[args.index("--skip") + 1:] if "--skip" in args else []
    sys.stdout.write(layout(args[0], skip))
    return 0


if __name__ == "__main__":
    sys.exit(main())
