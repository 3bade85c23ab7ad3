#!/usr/bin/python3
"""Checks that every group of mfswarm output files opens in xarray with named dimensions.

Usage: /usr/bin/python3 scripts/check_xarray.py FILE...

For every group of every file (the root included; external links, such as a sweep index's
points/<name>, are skipped: give the point files themselves), the group must open with
xr.open_dataset(path, engine="h5netcdf", group=...), and then
  - no dimension is a phony_dim (an axis without a dimension scale),
  - every axis of every variable is a dimension scale of that group or of a parent group,
  - every variable has a `units` attribute (EXEMPT lists the ones that need not, with reasons).
Prints one line per problem and a summary; exits 1 when a group fails, 2 on bad usage.
Needs Debian's python3-xarray and python3-h5netcdf (scripts/setup.sh installs them).
"""
import sys

import h5py
import xarray as xr

# Variables (by name) that need no `units` attribute, with the reason. Empty: mfswarm writes
# `units` on every dataset, "none" for strings (phase and point names).
EXEMPT = {}


def groups_of(f):
    """Paths of every group below (and including) the root, not following external links."""
    out = ["/"]

    def walk(g, path):
        for name in g:
            link = g.get(name, getlink=True)
            if not isinstance(link, h5py.HardLink):
                continue
            child = g[name]
            if isinstance(child, h5py.Group):
                p = path.rstrip("/") + "/" + name
                out.append(p)
                walk(child, p)

    walk(f, "/")
    return out


def scale_names(f, group):
    """Names of the dimension scales visible from `group`: its own and its parents'."""
    names = set()
    parts = [p for p in group.split("/") if p]
    for depth in range(len(parts) + 1):
        g = f["/" + "/".join(parts[:depth])]
        for name in g:
            if not isinstance(g.get(name, getlink=True), h5py.HardLink):
                continue
            obj = g[name]
            if isinstance(obj, h5py.Dataset) and obj.attrs.get("CLASS") == b"DIMENSION_SCALE":
                names.add(name)
    return names


def check_group(path, f, group):
    problems = []
    try:
        ds = xr.open_dataset(path, engine="h5netcdf", group=group)
    except Exception as e:  # noqa: BLE001 - any failure to open is the finding
        return ["cannot open: %s: %s" % (type(e).__name__, str(e).splitlines()[0])]
    with ds:
        scales = scale_names(f, group)
        for dim in ds.dims:
            if str(dim).startswith("phony_dim"):
                problems.append("dimension %s: an axis without a dimension scale" % dim)
        for name, var in ds.variables.items():
            for dim in var.dims:
                if dim not in scales:
                    problems.append("%s: dimension %r is not a dimension scale of the group or "
                                    "a parent" % (name, dim))
            if "units" not in var.attrs and name not in EXEMPT:
                problems.append("%s: no units attribute" % name)
    return problems


def main(argv):
    if len(argv) < 2:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    failed = checked = 0
    for path in argv[1:]:
        try:
            f = h5py.File(path, "r")
        except OSError as e:
            print("%s: cannot open with h5py: %s" % (path, e))
            failed += 1
            continue
        with f:
            for group in groups_of(f):
                checked += 1
                problems = check_group(path, f, group)
                if problems:
                    failed += 1
                for p in problems:
                    print("%s:%s: %s" % (path, group, p))
    print("check_xarray: %d of %d groups fail" % (failed, checked))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
