"""The points of an mfswarm sweep file for the figure scripts: the loader (both layouts: one
file per point in a points folder, or the older single file) and the selections of MF points,
grid baselines, matched baselines and `local` points per model, and of the Cucker-Smale flock
(sim.control: cucker_smale, which reads no cost model and is compared with any table point whose
scenario it flies). Imported by scripts/figures.py (which first makes
sure it runs on a Python with h5py and numpy) and through it by scripts/figures_plane.py."""
import os
import sys

import h5py
import numpy as np

MODEL_TITLES = {
    "literal": "literal model (paper's equations)",
    "upwind": "literal model, first-order upwind FPK (numerical artefact)",
    "gust": "gust coupling (flocking on actual velocities)",
    "collision": "collision coupling (Lagrangian relaxation)",
}


def text(v):
    return v.decode() if isinstance(v, bytes) else str(v)


def parse_dump(yaml_text):
    """{"section.key": "value"} from mfswarm's canonical config dump (two levels, # comments)."""
    out, section, last = {}, "", None
    for line in yaml_text.splitlines():
        body = line.split("#", 1)[0].rstrip()
        if not body.strip():
            continue
        if body.lstrip().startswith("- ") and last is not None:  # a list item (users.hotspots)
            out[last] = (out[last] + "\n" + body.strip()).strip()
            continue
        if not line.startswith(" "):
            section = body.rstrip(":").strip()
        elif ":" in body:
            k, v = body.split(":", 1)
            last = f"{section}.{k.strip()}"
            out[last] = v.strip()
    return out


def same_config_except(a, b, ignore):
    """True when two parsed configs (a not empty) agree on every key for which ignore(key) is
    false. A key that only one of them has is a key the other's file predates (mfswarm gives it
    its default then, as same_config() in config/load.hpp does), and is not compared."""
    return bool(a) and all(a.get(k) == b.get(k) for k in set(a) & set(b) if not ignore(k))


def same_but_energy_weight(a, b, also=()):
    """True when two configs differ at most in costs.w_e (and the w_e = 0 selection rule), and
    in the keys `also`."""
    skip = {"costs.w_e", "costs.baseline"} | set(also)
    return same_config_except(a, b, lambda k: k in skip)


class Point:
    """One complete sweep point: its attributes, policy and run data."""

    def __init__(self, name, g):
        a = g.attrs
        self.name = name
        self.model = text(a["model"])
        self.variant = text(a["variant"]) if "variant" in a else ""
        self.baseline = bool(int(a["baseline"]))
        self.value = float(a["value"])
        self.key = text(a["key"])
        run = g["run"]
        self.t = run["time"][()]
        self.series = {}
        for s in run["series"]:
            grp = run["series"][s]
            self.series[s] = (grp["mean"][()], grp["ci95"][()])
        self.mf_collision = run["collision_fraction_mf"][()] if "collision_fraction_mf" in run else None
        # the energy-per-bit floor (P_u + a_e) / R_best [J/bit] (docs/model.md section 13); NaN in
        # files from before it was stored
        self.energy_floor = float(run.attrs.get("energy_floor", float("nan")))
        # the information the control needs: other UAVs' states read per UAV-step (0 for the
        # table, N - 1 for the Cucker-Smale flock); NaN in files from before it was stored
        self.messages = float(run.attrs.get("messages_per_uav_step", float("nan")))
        self.summaries = {}
        for s in run.get("summaries", {}):
            ds = run["summaries"][s]  # (R), attributes mean, ci95
            self.summaries[s] = (float(ds.attrs["mean"]), float(ds.attrs["ci95"]), ds[()])
        self.snap_t = self.snap = None
        if "snapshots" in run:
            self.snap_t = run["snapshots"]["time"][()]
            self.snap = run["snapshots"]["positions"][()]  # (R, ns, N, dims)
        self.config = parse_dump(text(a["config"])) if "config" in a else {}
        # how the run flew: the table, `local` control (each UAV's own rate in Proposition 1) or
        # the full-information Cucker-Smale flock (FLOCK), which flies without the table
        self.control = self.config.get("sim.control", "table")
        # an equal-reliability baseline (`match:` in the sweep): the point it matches, its tuned value
        self.matched_to = text(a["matched_to"]) if "matched_to" in a else ""
        self.tuned = (text(a["tuned_key"]), float(a["tuned_value"]), text(a["match_status"])) if self.matched_to else None
        self.converged = True
        self.density = self.x = self.tm = None
        if "policy" in g:
            p = g["policy"]
            # the flock does not fly the table the sweep solved beside it: its status is no verdict
            self.converged = self.control == FLOCK or text(p.attrs.get("status", "converged")) == "converged"
            self.density = p["density"][()]
            self.x = p["x"][()]
            self.tm = p["time"][()]


def load_folder(path, f, point_class):
    """The points of a sweep index (one file per point in its points folder; the folder is the
    truth, the index's links may lag behind it after a kill)."""
    folder = os.path.join(os.path.dirname(os.path.abspath(path)), text(f.attrs["points_folder"]))
    points = []
    for name in (text(n) for n in f["point_names"][()]) if "point_names" in f else []:
        file = os.path.join(folder, name + ".h5")
        if os.path.exists(file):
            with h5py.File(file, "r") as g:
                if int(g.attrs.get("complete", 0)) == 1:
                    points.append(point_class(name, g))
    return points


def load(path, point_class=Point):
    """The complete points of a sweep file (as point_class) and the sweep key (of a grid, the
    figures' x axis: place_on_grid)."""
    with h5py.File(path, "r") as f:
        if text(f.attrs.get("kind", "")) != "sweep":
            sys.exit(f"{os.path.basename(sys.argv[0])}: {path} is not an mfswarm sweep file "
                     "(root attribute kind != 'sweep')")
        if text(f.attrs.get("layout", "")) == "folder":
            points = load_folder(path, f, point_class)
        else:  # the older single-file layout: one group per point
            points = [point_class(n, g) for n, g in f["points"].items() if int(g.attrs.get("complete", 0)) == 1]
        key = text(f.attrs.get("sweep_key", "mfg.gamma"))
        axes = grid_axes(f, points)
    if not points:
        sys.exit(f"figures.py: {path} holds no complete sweep point")
    if len(axes) > 1:
        key = place_on_grid(points, axes)
    for p in points:
        # An MF point of a variant with its own key (e.g. the collision coupling with w_c varied)
        # is a family of its own: it enters the Pareto figure, not the claims along the sweep key.
        p.other_key = not p.baseline and p.key != key
    return points, key


def grid_axes(f, points):
    """[(key, values)] of a sweep index's grid/ (one per axis), and each point's `coords`
    {key: value text} from grid/point_index; [] for a file without a grid."""
    if "grid" not in f or "point_index" not in f["grid"]:
        return []
    g = f["grid"]
    keys = text(f.attrs["sweep_key"]).split(",")
    axes = [(k, [text(v) if isinstance(v, bytes) else "%.15g" % v for v in g[k][()]]) for k in keys]
    index = g["point_index"][()]
    names = [text(n) for n in f["point_names"][()]]
    cell_of = {}
    for cell in zip(*np.nonzero(index >= 0)):
        cell_of[names[index[cell]]] = cell[1:]
    for p in points:
        cell = cell_of.get(p.name)
        p.coords = {k: vals[i] for (k, vals), i in zip(axes, cell)} if cell is not None else None
    return axes


def place_on_grid(points, axes):
    """For a grid of several axes: the x axis of the figures is the first numeric axis (else the
    first); each point on the grid takes its value on it, and `group` (the other axes' values, as
    "k=v,k=v") selects the figures it appears in. Returns the x axis's key."""
    numeric = [k for k, vals in axes if all(is_number(v) for v in vals)]
    x = numeric[0] if numeric else axes[0][0]
    for p in points:
        if p.coords is None:
            p.group = None
            continue
        p.key = x
        p.value = float(p.coords[x]) if is_number(p.coords[x]) else float("nan")
        p.group = ",".join(f"{k}={v}" for k, v in p.coords.items() if k != x)
    return x


def is_number(v):
    try:
        float(v)
        return True
    except ValueError:
        return False


def models_in(points):
    order = [m for m in MODEL_TITLES if any(p.model == m for p in points)]
    return order + sorted({p.model for p in points} - set(order))


def mf_points(points, model, every_key=False):
    """The MF (w_e > 0) points of a model along the sweep key (with every_key: those of variants
    with a key of their own too)."""
    return sorted([p for p in points if p.model == model and not p.baseline and p.control == "table"
                   and (every_key or not p.other_key)], key=lambda p: p.value)


def local_points(points, model):
    """The w_e > 0 points of a model flown by `local` control rather than the table."""
    return sorted([p for p in points if p.model == model and not p.baseline
                   and p.control not in ("table", FLOCK)], key=lambda p: p.value)


CONTROL_KEYS = ("sim.control", "sim.local_rate")  # what a local point's table twin differs in

FLOCK = "cucker_smale"  # sim.control of the full-information Cucker-Smale flock


def flock_points(points):
    """The points flown as the Cucker-Smale flock, whatever their model and w_e (the flock reads
    neither: docs/model.md section 9), in the order of their variant and varied value."""
    return sorted([p for p in points if p.control == FLOCK], key=lambda p: (p.variant, p.key, p.value))


def flock_ignores(key):
    """True for a config key the Cucker-Smale flock does not read and the metrics do not depend
    on: the mean-field cost and solver (mfg.gamma and mfg.beta shape the flock's kernel and are
    read), the control and its own parameters, and what only decides what is stored (output.*,
    snapshots) or how collisions are counted (every engine gives the same counts). The
    simulator's step is read."""
    return (key.startswith("sim.cs_") or key in CONTROL_KEYS or key.startswith("output.")
            or key in ("sim.snapshot_every", "sim.collision_engine")
            or (key.startswith("mfg.") and key not in ("mfg.gamma", "mfg.beta"))
            or key in ("costs.w_e", "costs.w_f", "costs.congestion", "costs.w_c",
                       "costs.collision_width", "costs.baseline", "costs.rate_unit"))


def flies_like(flock, p):
    """True when the flock point `flock` flies the same scenario as the table point p: their
    configs differ only in keys the flock ignores (flock_ignores)."""
    return same_config_except(flock.config, p.config, flock_ignores)


def flock_families(points, against):
    """The Cucker-Smale families (one per variant: [(variant, points in value order)]) whose
    points fly like at least one of the table points `against`."""
    fams = {}
    for p in flock_points(points):
        if any(flies_like(p, q) for q in against):
            fams.setdefault(p.variant, []).append(p)
    return list(fams.items())


def baselines(points, model):
    """The w_e = 0 baselines of the hand-picked grid (without the matched ones and the flock)."""
    return sorted([p for p in points if p.model == model and p.baseline and not p.matched_to
                   and p.control != FLOCK], key=lambda p: p.value)


def matched(points, model):
    """The equal-reliability baselines of a model, by the name of the MF point each matches."""
    return {p.matched_to: p for p in points if p.model == model and p.matched_to and p.control != FLOCK}


def short(key):
    return key.split(".")[-1]
