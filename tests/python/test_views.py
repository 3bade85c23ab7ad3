"""A Policy's arrays are read-only NumPy views of the C++ table's own memory: two reads share
it, the xarray view shares it, and writing through them is refused."""
import numpy as np
import pytest

import mfswarm
from conftest import PLANE, QUICK


@pytest.fixture(scope="module")
def policies():
    return {"line": mfswarm.solve(QUICK),
            "plane": mfswarm.solve(mfswarm.load_config(QUICK, PLANE))}


@pytest.mark.parametrize("where", ["line", "plane"])
def test_arrays_are_read_only_views_of_one_memory(policies, where):
    p = policies[where]
    nt, nx = len(p.time), len(p.x)
    shape = (nt, nx) if where == "line" else (nt, nx, len(p.y))
    assert p.density.shape == shape
    assert p.velocity.shape == (shape if where == "line" else shape + (2,))
    assert p.expected_rate.shape == shape[1:] and p.collision_fraction.shape == (nt,)
    for name in ("velocity", "grad_psi", "flock_q", "flock_s", "density", "value",
                 "expected_rate", "collision_fraction"):
        a, b = getattr(p, name), getattr(p, name)
        assert a is not b and np.shares_memory(a, b), name  # two views, one memory: no copy
        assert a.base is not None and not a.flags.owndata and not a.flags.writeable, name
        with pytest.raises(ValueError):
            a[(0,) * a.ndim] = 1.0
    # Physical sanity of what the views show: the density integrates to 1 at every level.
    cell = np.diff(p.x[:2])[0] * (1.0 if where == "line" else np.diff(p.y[:2])[0])
    mass = p.density.reshape(nt, -1).sum(axis=1) * cell
    assert np.allclose(mass, 1.0, atol=1e-6)


@pytest.mark.parametrize("where", ["line", "plane"])
def test_to_xarray_copies_none_of_the_tables_arrays(policies, where):
    p = policies[where]
    ds = p.to_xarray()
    for name in ("velocity", "density", "value", "expected_rate", "collision_fraction"):
        assert np.shares_memory(ds[name].values, getattr(p, name)), name
        assert not ds[name].values.flags.writeable
    assert ds.velocity.dims[:2] == ("time", "x")


def test_views_outlive_the_policy_object():
    """A view keeps the table alive after the Policy is dropped."""
    v = mfswarm.solve(QUICK).velocity
    import gc
    gc.collect()
    assert np.isfinite(v).all() and v.shape[0] > 1


def test_config_and_policy_are_immutable():
    c = mfswarm.load_config(QUICK)
    with pytest.raises(AttributeError):
        c.anything = 1
    p = mfswarm.solve(c)
    with pytest.raises(AttributeError):
        p.velocity = None
