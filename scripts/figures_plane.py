#!/usr/bin/env python3
"""Draw the plane study's figures from an mfswarm sweep file (geometry.dims = 2).

    scripts/figures_plane.py SWEEP.h5 OUTDIR [--threshold 0.005] [--times 0,5,10,20,40]

Reads only the HDF5 file and writes into OUTDIR:
  fig_plane_density.{png,pdf}     per model (highest swept value): the mean-field density
                                  m(t, x, y) at several times, and beside each the simulated UAVs
                                  (every replication's positions at that time, as a histogram,
                                  replication 0 as dots);
  fig_plane_collisions.{png,pdf}  collision fraction over time per model, 95% CI bands, the MF
                                  prediction times (N - 1)/N dotted, the w_e = 0 baselines grey;
  fig_plane_energy.{png,pdf}      swarm energy per bit over time (and the paper's mean below);
  fig_plane_pareto.{png,pdf}      time-averaged energy per bit against the time-averaged
                                  collision fraction, one curve per policy family (the matched
                                  baselines as diamonds);
  claims.txt, summary.md, summary.csv   as scripts/figures.py, for the plane, plus a check that
                                  each MF point's simulated collision fraction stays within its
                                  CI of the MF prediction.
The summary, the claims, the energy and the Pareto figure are scripts/figures.py's own code.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import figures as F  # noqa: E402  (re-executes with Debian's python3 when packages are missing)

import argparse  # noqa: E402

import h5py  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


class PlanePoint(F.Point):
    """A sweep point with the plane's extras: y axis, policy times and the finite-N factor."""

    def __init__(self, name, g):
        super().__init__(name, g)
        self.y = g["policy"]["y"][()] if "policy" in g and "y" in g["policy"] else None
        run = g["run"]
        self.num_uavs = int(run.attrs["num_uavs"])
        mf = run["collision_fraction_mf"] if "collision_fraction_mf" in run else None
        self.finite_n = (float(mf.attrs["finite_n_factor"]) if mf is not None and "finite_n_factor" in mf.attrs
                         else (self.num_uavs - 1.0) / self.num_uavs)
        self.dims = int(run.attrs["dims"])


def load(path):
    points, key = F.load(path, PlanePoint)
    flat = [p.name for p in points if p.dims != 2]
    if flat:
        sys.exit(f"figures_plane.py: {path} holds points that are not in the plane ({flat[0]}); "
                 "use scripts/figures.py for the line")
    return points, key


def window(p, k, half):
    """A square [x0, x1] x [y0, y1] of half-width `half` [m] about the density's centre at level k."""
    d = p.density[k].astype(float)
    w = d / d.sum()
    cx, cy = float((w.sum(axis=1) * p.x).sum()), float((w.sum(axis=0) * p.y).sum())
    return [cx - half, cx + half, cy - half, cy + half]


def half_width(p, ti):
    """Half-width [m] of the snapshot windows: 4 standard deviations of the widest shown density
    along either axis, at least 20 m."""
    widest = 0.0
    for k in ti:
        d = p.density[k].astype(float)
        w = d / d.sum()
        for marg, ax in ((w.sum(axis=1), p.x), (w.sum(axis=0), p.y)):
            mu = (marg * ax).sum()
            widest = max(widest, float(np.sqrt(max((marg * (ax - mu) ** 2).sum(), 0.0))))
    return max(20.0, 4.0 * widest)


def fig_density(points, key, outdir, times):
    rows = [ps[-1] for m in F.models_in(points) if (ps := F.mf_points(points, m)) and ps[-1].density is not None]
    if not rows:
        return
    fig, axes = plt.subplots(2 * len(rows), len(times), figsize=(2.6 * len(times), 2.5 * 2 * len(rows)),
                             squeeze=False, constrained_layout=True)
    for r, p in enumerate(rows):
        ti = [int(np.argmin(np.abs(p.tm - t))) for t in times]
        half = half_width(p, ti)
        dx, dy = p.x[1] - p.x[0], p.y[1] - p.y[0]
        full = [p.x[0] - dx / 2, p.x[-1] + dx / 2, p.y[0] - dy / 2, p.y[-1] + dy / 2]
        for c, k in enumerate(ti):
            ext = window(p, k, half)
            ax = axes[2 * r][c]
            ax.imshow(p.density[k].T, origin="lower", extent=full, cmap="inferno", aspect="equal",
                      interpolation="nearest")
            ax.set_xlim(ext[0], ext[1])
            ax.set_ylim(ext[2], ext[3])
            ax.set_title(f"{p.model}, {F.short(key)}={p.value:g}: MF m, t={p.tm[k]:.1f} s", fontsize=7)
            ax2 = axes[2 * r + 1][c]
            if p.snap is not None and p.snap.size:
                s = int(np.argmin(np.abs(p.snap_t - p.tm[k])))
                xy = p.snap[:, s, :, :]  # (R, N, 2)
                bins = [np.linspace(ext[0], ext[1], 41), np.linspace(ext[2], ext[3], 41)]
                h, _, _ = np.histogram2d(xy[..., 0].ravel(), xy[..., 1].ravel(), bins=bins, density=True)
                ax2.imshow(h.T, origin="lower", extent=ext, cmap="inferno", aspect="equal",
                           interpolation="nearest")
                ax2.plot(xy[0, :, 0], xy[0, :, 1], ".", color="cyan", markersize=1.0, alpha=0.6)
                ax2.set_xlim(ext[0], ext[1])
                ax2.set_ylim(ext[2], ext[3])
                ax2.set_title(f"simulated UAVs, t={p.snap_t[s]:.1f} s (dots: replication 0)", fontsize=7)
            else:
                ax2.text(0.5, 0.5, "no snapshots", ha="center", va="center", transform=ax2.transAxes)
            for a in (ax, ax2):
                a.set_xlabel("x [m]", fontsize=7)
                a.set_ylabel("y [m]", fontsize=7)
                a.tick_params(labelsize=6)
    fig.suptitle("The plane: mean-field density m(t, x, y) (upper row) beside the simulated UAVs (lower row)")
    F.save(fig, outdir, "fig_plane_density")


def fig_collisions(points, key, outdir):
    models = F.models_in(points)
    fig, axes = plt.subplots(1, len(models), figsize=(4.6 * len(models), 3.6), squeeze=False)
    for ax, m in zip(axes[0], models):
        for p in F.mf_points(points, m):
            mean, ci = p.series["collision_fraction"]
            line = F.band(ax, p.t, mean, ci, label=f"{F.short(key)}={p.value:g}")
            if p.mf_collision is not None and len(p.mf_collision) == len(p.t):
                ax.plot(p.t, p.finite_n * p.mf_collision, ":", color=line.get_color())
        b = [p for p in F.baselines(points, m) if p.converged]
        for k, p in enumerate(b):
            ax.plot(p.t, p.series["collision_fraction"][0], "--", color="gray", linewidth=0.8,
                    label=f"baselines w_e=0 ({F.short(p.key)} = {b[0].value:g} .. {b[-1].value:g})" if k == 0 else None)
        ax.set_title(F.MODEL_TITLES.get(m, m), fontsize=9)
        ax.set_xlabel("time t [s]")
        ax.set_ylabel("collision fraction [-]")
        ax.set_ylim(bottom=0)
        ax.legend(fontsize=7)
    fig.suptitle("The plane: collision fraction (solid: simulated, 95% CI; dotted: mean-field x (N-1)/N)")
    F.save(fig, outdir, "fig_plane_collisions")


def mf_agreement(points):
    """Per MF point: the share of sample times where the simulated mean is within its 95% CI of
    (N - 1)/N times the MF prediction, and the largest gap in CIs."""
    out = []
    for m in F.models_in(points):
        for p in F.mf_points(points, m):
            if p.mf_collision is None:
                continue
            mean, ci = p.series["collision_fraction"]
            gap = np.abs(mean - p.finite_n * p.mf_collision)
            ok = np.isfinite(ci) & (ci > 0)
            within = float(np.mean(gap[ok] <= ci[ok])) if ok.any() else float("nan")
            worst = float(np.max(gap[ok] / ci[ok])) if ok.any() else float("nan")
            tavg_mf = float(np.mean(p.finite_n * p.mf_collision))
            out.append(f"     {m}, {F.short(p.key)}={p.value:g}: time-averaged c simulated "
                       f"{p.summaries['time_avg_collision_fraction'][0]:.4f} +- "
                       f"{p.summaries['time_avg_collision_fraction'][1]:.4f}, MF x (N-1)/N {tavg_mf:.4f}; "
                       f"within the pointwise 95% CI at {100 * within:.0f}% of the times, worst gap "
                       f"{worst:.1f} CIs")
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("sweep", help="sweep file of a plane study (`mfswarm sweep --config configs/study_plane.yaml`)")
    ap.add_argument("outdir", help="folder for the figures and the summary")
    ap.add_argument("--threshold", type=float, default=0.005,
                    help="collision-fraction threshold [-] for the time to fall below it (default 0.005: "
                         "in the plane c can approach 0, unlike on the line)")
    ap.add_argument("--times", default="0,5,10,20,40", help="times [s] of the density snapshots")
    args = ap.parse_args()
    os.makedirs(args.outdir, exist_ok=True)
    points, key = load(args.sweep)
    fig_density(points, key, args.outdir, [float(t) for t in args.times.split(",")])
    fig_collisions(points, key, args.outdir)
    F.fig4_energy(points, key, args.outdir)
    os.replace(os.path.join(args.outdir, "fig4_energy.png"), os.path.join(args.outdir, "fig_plane_energy.png"))
    os.replace(os.path.join(args.outdir, "fig4_energy.pdf"), os.path.join(args.outdir, "fig_plane_energy.pdf"))
    F.fig5_pareto(points, args.outdir)
    for ext in ("png", "pdf"):
        if os.path.exists(os.path.join(args.outdir, f"fig5_pareto.{ext}")):
            os.replace(os.path.join(args.outdir, f"fig5_pareto.{ext}"),
                       os.path.join(args.outdir, f"fig_plane_pareto.{ext}"))
    rows = F.summary(points, key, args.outdir, args.threshold)
    report = F.claims(points, key, rows, args.threshold)
    for line_name, plane_name in (("fig2_density", "fig_plane_density"), ("fig3_collisions", "fig_plane_collisions"),
                                  ("fig4_energy", "fig_plane_energy"), ("fig5_pareto", "fig_plane_pareto")):
        report = report.replace(line_name, plane_name)
    report += "== the mean-field prediction against the agents (fig_plane_collisions)\n"
    report += "\n".join(mf_agreement(points)) + "\n"
    ceiling_lines, ok = F.check_ceilings(rows)
    report += "\n".join(ceiling_lines) + "\n"
    with open(os.path.join(args.outdir, "claims.txt"), "w") as f:
        f.write(report)
    print(report, end="")
    print(f"figures_plane.py: {len(points)} points -> {args.outdir}")
    if not ok:
        sys.exit("figures_plane.py: a saving exceeds its ceiling beyond the CIs: the energy-per-bit "
                 "floor is violated (docs/model.md section 13)")


if __name__ == "__main__":
    main()
