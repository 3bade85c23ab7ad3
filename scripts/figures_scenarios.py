#!/usr/bin/env python3
"""Draw each scenario's expected rate R-bar beside its solved density, from mfswarm policy files.

    scripts/figures_scenarios.py OUTDIR POLICY.h5 [POLICY.h5 ...]

For each policy file (from `mfswarm solve` or `mfswarm run --keep-policy`) writes
OUTDIR/fig_scenario_<name>.{png,pdf}, <name> the file's stem:
  the line:  R-bar(x) [Mbit/s] above the mean-field density m(t, x) as a (t, x) heat map;
  the plane: R-bar(x, y) as an image, then m(t, x, y) at t = 0, T/2 and T.
and OUTDIR/scenarios.md, one row per file: the channel model, the layout, R-bar's range and its
relative variation (max / min - 1) over the domain, and the MF time-averaged collision fraction.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import figures as F  # noqa: E402  (re-executes with Debian's python3 when packages are missing)

import h5py  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from sweep_points import parse_dump  # noqa: E402


def read(path):
    with h5py.File(path, "r") as f:
        g = f["policy"] if "policy" in f else f
        out = {k: g[k][()] for k in ("x", "time", "density", "expected_rate") if k in g}
        out["y"] = g["y"][()] if "y" in g else None
        out["cf"] = g["collision_fraction"][()] if "collision_fraction" in g else None
        config = f.attrs["config"]
        out["config"] = parse_dump(config.decode() if isinstance(config, bytes) else config)
    return out


def draw(name, d, outdir):
    rate = d["expected_rate"] / 1e6
    m, t, x = d["density"], d["time"], d["x"]
    cfg = d["config"]
    title = f"{name}: {cfg['channel.scenario']} at h = {cfg['geometry.altitude']} m"
    if d["y"] is None:
        fig, (a, b) = plt.subplots(2, 1, figsize=(7, 5.5), sharex=True, constrained_layout=True,
                                   gridspec_kw={"height_ratios": [1, 2]})
        a.plot(x, rate, color="C0")
        a.set_ylabel("R-bar [Mbit/s]")
        a.set_title(title)
        im = b.pcolormesh(x, t, m, shading="auto", cmap="viridis")
        fig.colorbar(im, ax=b, label="m(t, x) [1/m]")
        b.set_xlabel("x [m]")
        b.set_ylabel("t [s]")
    else:
        y = d["y"]
        levels = [0, len(t) // 2, len(t) - 1]
        fig, axes = plt.subplots(1, 4, figsize=(16, 3.8), constrained_layout=True)
        im = axes[0].pcolormesh(x, y, rate.T, shading="auto", cmap="magma")
        fig.colorbar(im, ax=axes[0], label="R-bar [Mbit/s]")
        axes[0].set_title(title, fontsize=9)
        for ax, k in zip(axes[1:], levels):
            im = ax.pcolormesh(x, y, m[k].T, shading="auto", cmap="viridis")
            fig.colorbar(im, ax=ax, label="m [1/m^2]")
            ax.set_title(f"m(t = {t[k]:g} s, x, y), zoomed", fontsize=9)
            # Zoom on the swarm: 6 std about its centre (the domain is drawn in the R-bar panel).
            w = m[k] / m[k].sum()
            mx, my = (w.sum(1) * x).sum(), (w.sum(0) * y).sum()
            sd = max(np.sqrt((w.sum(1) * (x - mx) ** 2).sum() + (w.sum(0) * (y - my) ** 2).sum()), 2.0)
            ax.set_xlim(mx - 6 * sd, mx + 6 * sd)
            ax.set_ylim(my - 6 * sd, my + 6 * sd)
            axes[0].plot([mx], [my], "c+", ms=8)  # the swarm's centre over R-bar
        for ax in axes:
            ax.set_aspect("equal")
            ax.set_xlabel("x [m]")
        axes[0].set_ylabel("y [m]")
    F.save(fig, outdir, f"fig_scenario_{name}")


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    outdir = sys.argv[1]
    os.makedirs(outdir, exist_ok=True)
    rows = ["| scenario | channel | h [m] | users | R-bar min-max [Mbit/s] | variation | MF time-avg c |",
            "| --- | --- | --- | --- | --- | --- | --- |"]
    for path in sys.argv[2:]:
        name = os.path.splitext(os.path.basename(path))[0]
        d = read(path)
        draw(name, d, outdir)
        r = d["expected_rate"] / 1e6
        c = d["config"]
        layout = ("map " + c["users.map"] if "users.map" in c
                  else f"{c['users.hotspots'].count('- ')} hotspots" if "users.hotspots" in c
                  else f"uniform {c['users.extent']} m")
        cf = f"{np.mean(d['cf']):.4f}" if d["cf"] is not None else "-"
        rows.append(f"| {name} | {c['channel.scenario']} | {c['geometry.altitude']} | "
                    f"{layout} | {r.min():.4f}-{r.max():.4f} | {r.max() / r.min() - 1:.1%} | {cf} |")
    with open(os.path.join(outdir, "scenarios.md"), "w") as f:
        f.write("\n".join(rows) + "\n")
    print("\n".join(rows))


if __name__ == "__main__":
    main()
