"""mfswarm's output files in xarray: open(path) for any file the CLI or the module writes, and
the same view of a file image built in memory (a Run, nash(), ceiling(), tune()).

With an xarray that has DataTree (xarray >= 2024.10) a file opens as one DataTree; otherwise as
a dict of Datasets, one per group, keyed by the group's path ("/", "/series/collision_fraction",
...). Each group opens with xr.open_dataset(..., engine="h5netcdf", group=...), so the names,
dimensions and attributes are those of the file (docs/outputs.md); a group's dimension whose
coordinate lives in a parent group (a run's `time`) gets that coordinate, as in a DataTree. External links (a sweep
index's points/<name>) are not followed: open the point files themselves.
"""
import builtins
import io
import os

from . import _core

# h5py and xarray are imported when a file is first opened: xarray alone takes about a second,
# which `import mfswarm` need not pay.


def _groups(source):
    """The paths of every group (the root first), not following external links."""
    import h5py
    out = ["/"]
    with h5py.File(source, "r") as f:  # visititems (H5Ovisit) does not cross external links
        f.visititems(lambda name, obj: out.append("/" + name)
                     if isinstance(obj, h5py.Group) else None)
    return out


def _tree(make_source):
    """The file `make_source()` gives (a path, or a fresh file object each call) as a DataTree
    when xarray has one, else a dict of Datasets per group."""
    import xarray as xr
    if hasattr(xr, "open_datatree"):
        return xr.open_datatree(make_source(), engine="h5netcdf")
    tree = {g: xr.open_dataset(make_source(), engine="h5netcdf", group=None if g == "/" else g)
            for g in _groups(make_source())}
    return {g: _inherit_coordinates(tree, g) for g in tree}


def _inherit_coordinates(tree, group):
    """The group's Dataset with the coordinates of its dimensions that live in a parent group
    (a run's `time` at the root, used by /series/*), nearest parent first, as a DataTree shows
    them."""
    ds = tree[group]
    parts = [p for p in group.split("/") if p]
    for dim in ds.dims:
        if dim in ds.coords:
            continue
        for depth in range(len(parts) - 1, -1, -1):
            parent = tree.get("/" + "/".join(parts[:depth]))
            if parent is not None and dim in parent.coords and parent.sizes[dim] == ds.sizes[dim]:
                ds = ds.assign_coords({dim: parent[dim]})
                break
    return ds


def open(path):  # noqa: A001 - mfswarm.open, as the issue names it
    """Any mfswarm output file (policy, run, sweep, tune, nash, ceiling) as a DataTree, or a dict
    of xarray Datasets keyed by group path. OSError when the file cannot be read, ConfigError
    when it is not an mfswarm file."""
    path = os.fspath(path)
    with builtins.open(path, "rb"):
        pass
    _core.file_kind(path)  # refuses a file mfswarm did not write, with the CLI's message
    return _tree(lambda: path)


def open_image(data):
    """The bytes of an mfswarm file (an in-memory image) as open() gives a file."""
    return _tree(lambda: io.BytesIO(data))


def group_with_root(data, group):
    """One group of an image as a Dataset, with the root's attributes (provenance, the study's
    results) beside the group's own."""
    import xarray as xr
    root = xr.open_dataset(io.BytesIO(data), engine="h5netcdf")
    ds = xr.open_dataset(io.BytesIO(data), engine="h5netcdf", group=group)
    ds.attrs = {**root.attrs, **ds.attrs}
    return ds
