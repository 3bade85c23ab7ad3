#!/usr/bin/env python3
"""The long-horizon plane study's tables and figures (configs/study_plane_long.yaml,
docs/plane_long.md) from an mfswarm sweep file.

    scripts/plane_long.py SWEEP.h5 OUTDIR [--threshold 0.005]
    scripts/plane_long.py --run MFSWARM CONFIG OUTDIR [--quick]

With --run it first runs (or resumes) `MFSWARM sweep --config CONFIG -o OUTDIR/study.h5`;
--quick runs the pipeline's check instead: every horizon in CONFIG divided by 10, cells of 15 m,
20 UAVs and 2 replications (about a minute; the ctest PlaneLong.Quick).

Reads only the HDF5 files and writes into OUTDIR:
  plane_long.md, plane_long.csv   per point: horizon, wind, solver iterations; the time-averaged
                                  collision fraction (simulated with its 95% CI, and the MF
                                  prediction times (N - 1)/N); the collision fraction at 40, 100,
                                  200 s and T; when it first falls below the threshold (the MF
                                  prediction, and the simulated mean with its CI's upper end) and
                                  whether it stays below; the time-averaged swarm energy per bit;
                                  the per-axis std of the MF density at T; and the T = 200 s
                                  against T = 400 s comparison over the first 200 s;
  fig_long_collisions.{png,pdf}   c(t) to T per model (log scale), simulated with its CI band,
                                  the MF prediction dotted, the w_e = 0 baselines dashed, the
                                  threshold as a line;
  fig_long_std.{png,pdf}          the per-axis std of the swarm over time: the MF density's, and
                                  the agents' (x at every step, x and y at every snapshot);
  fig_long_horizon.{png,pdf}      the same model solved to T = 200 s and to T = 400 s over their
                                  common first 200 s;
and in plane_long.md the equal-reliability comparison: each coupled point against its w_e = 0
baseline (or, when that did not converge, the w_e = 0 points of the other models at its horizon
and wind) over the window where both stay below the threshold. A point whose solve did not
converge is listed, marked, and left out of the comparisons and figures.
Exit 1 when the file holds no point of the study.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import figures as F  # noqa: E402  (re-executes with Debian's python3 when packages are missing)
from figures_plane import PlanePoint  # noqa: E402

import argparse  # noqa: E402
import csv  # noqa: E402
import re  # noqa: E402
import subprocess  # noqa: E402

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from sweep_points import load, same_but_energy_weight, same_config_except  # noqa: E402

FAMILIES = [("literal", "literal model"), ("gust", "`gust` coupling"), ("collision", "`collision` coupling")]


class LongPoint(PlanePoint):
    """A plane sweep point with its horizon, mean wind, solver iterations and model family."""

    def __init__(self, name, g):
        super().__init__(name, g)
        self.horizon = float(self.config.get("time.horizon", self.t[-1]))
        self.wind = float(self.config.get("wind.mean_x", 0.0))
        self.iterations = int(g["policy"].attrs.get("iterations", 0)) if "policy" in g else 0
        self.family = next((f for f, _ in FAMILIES if self.variant.replace("wind_", "").startswith(f)), "")

    def label(self):
        return f"{self.variant} ({F.short(self.key)} = {self.value:g})"

    def mf(self):
        """MF collision fraction times (N - 1)/N on the run's time axis."""
        return None if self.mf_collision is None else self.finite_n * self.mf_collision

    def mf_std(self):
        """Per-axis std of the MF density [m] at the overview's times (tm, sx, sy)."""
        d = self.density.astype(float)  # (time, x, y)
        dx, dy = self.x[1] - self.x[0], self.y[1] - self.y[0]
        px, py = d.sum(axis=2) * dx * dy, d.sum(axis=1) * dx * dy
        mx, my = px @ self.x, py @ self.y
        sx = np.sqrt(np.maximum(px @ (self.x ** 2) - mx ** 2, 0.0))
        sy = np.sqrt(np.maximum(py @ (self.y ** 2) - my ** 2, 0.0))
        return self.tm, sx, sy

    def snapshot_std(self):
        """Per-axis std over UAVs of the snapshots, averaged over replications: (t, sx, sy)."""
        if self.snap is None or not self.snap.size:
            return None
        s = self.snap.astype(float)  # (R, ns, N, 2)
        return self.snap_t, s[..., 0].std(axis=2).mean(axis=0), s[..., 1].std(axis=2).mean(axis=0)


def first_below(t, c, threshold):
    """The first time c < threshold and whether it stays below to the end (nan, False if never)."""
    below = np.asarray(c) < threshold
    if not below.any():
        return float("nan"), False
    k = int(np.argmax(below))
    return float(t[k]), bool(below[k:].all())


def below_from(t, c, threshold):
    """The first time from which c stays below threshold to the end (nan if it ends above)."""
    above = np.flatnonzero(np.asarray(c) >= threshold)
    if not len(above):
        return float(t[0])
    return float(t[above[-1] + 1]) if above[-1] + 1 < len(t) else float("nan")


def at(t, c, time):
    k = int(np.searchsorted(t, time - 1e-9))
    return float(c[k]) if k < len(c) else float("nan")


def rows_of(points, threshold):
    rows = []
    for p in points:
        mean, ci = p.series["collision_fraction"]
        mf = p.mf()
        e_mean, e_ci, _ = p.summaries["time_avg_energy_per_bit"]
        c_mean, c_ci, _ = p.summaries["time_avg_collision_fraction"]
        t_mf, stays_mf = first_below(p.t, mf, threshold) if mf is not None else (float("nan"), False)
        t_sim, stays_sim = first_below(p.t, mean + ci, threshold)
        _, sx, sy = p.mf_std()
        rows.append({
            "point": p.name, "variant": p.variant, "key": p.key, "value": p.value, "horizon_s": p.horizon,
            "mean_wind_x_m_s": p.wind, "baseline": int(p.baseline), "converged": int(p.converged),
            "iterations": p.iterations, "c_time_avg": c_mean, "c_time_avg_ci95": c_ci,
            "c_time_avg_mf": float(np.mean(mf)) if mf is not None else float("nan"),
            "c_40": at(p.t, mean, 40), "c_100": at(p.t, mean, 100), "c_200": at(p.t, mean, 200),
            "c_T": float(mean[-1]), "c_T_mf": float(mf[-1]) if mf is not None else float("nan"),
            "below_mf_s": t_mf, "stays_below_mf": int(stays_mf),
            "below_sim_s": t_sim, "stays_below_sim": int(stays_sim),
            "energy_per_bit_J": e_mean, "energy_per_bit_ci95_J": e_ci,
            "std_x_T_mf_m": float(sx[-1]), "std_y_T_mf_m": float(sy[-1]),
        })
    return rows


def horizon_pairs(points):
    """(shorter, longer) pairs of points whose configs differ in time.horizon alone."""
    return [(s, q) for s in points for q in points
            if s.horizon < q.horizon and same_config_except(s.config, q.config, lambda k: k == "time.horizon")]


def compare(short, long_):
    """Largest |c_400 - c_200| over the shorter run's times, MF and simulated, and at its end."""
    n = len(short.t)
    assert np.allclose(short.t, long_.t[:n])
    d_mf = np.abs(long_.mf()[:n] - short.mf())
    ms, cs = short.series["collision_fraction"]
    ml, cl = long_.series["collision_fraction"]
    d_sim = np.abs(ml[:n] - ms)
    return {"variant": long_.variant, "value": long_.value, "max_gap_mf": float(d_mf.max()),
            "gap_mf_at_200": float(d_mf[-1]), "c_mf_200_at_T200": float(short.mf()[-1]),
            "c_mf_200_at_T400": float(long_.mf()[n - 1]), "max_gap_sim": float(d_sim.max()),
            "ci_sim": float(np.max(np.hypot(cs, cl[:n])))}


def reliability_pairs(points):
    """(coupled, baseline) pairs: the same point flown with its energy weight and with w_e = 0."""
    return [(p, b) for p in points if not p.baseline for b in points
            if b.baseline and p.horizon == b.horizon and same_but_energy_weight(p.config, b.config)]


def cross_pairs(points, own):
    """(coupled, baseline) pairs for a coupled point without a baseline of its own among `points`
    (its w_e = 0 solve did not converge): every w_e = 0 point of another model at the same horizon
    and mean wind, the energy-unaware swarms that may meet the same target."""
    paired = {id(p) for p, _ in own}
    return [(p, b) for p in points if not p.baseline and id(p) not in paired for b in points
            if b.baseline and b.family != p.family and b.horizon == p.horizon and b.wind == p.wind]


def equal_reliability(p, b, threshold):
    """Over [t0, T], t0 the later of the times from which each stays below the threshold (the
    simulated mean's CI upper end): the mean swarm energy per bit of each [J/bit] with the mean of
    its per-time 95% CI (an upper bound on the window mean's CI, since the std of a sum is at most
    the sum of the stds), and the mean collision fractions. None unless both end below."""
    starts = [below_from(q.t, sum(q.series["collision_fraction"]), threshold) for q in (p, b)]
    if not all(np.isfinite(starts)):  # (max() of a nan depends on the order)
        return None
    t0 = max(starts)
    w = p.t >= t0
    # per point: mean energy per bit, mean of its CI, mean collision fraction, over the window
    (e, e_ci, c), (eb, eb_ci, cb) = [
        [float(a[w].mean()) for a in (*q.series["energy_per_bit_swarm"], q.series["collision_fraction"][0])]
        for q in (p, b)]
    return {"variant": p.variant, "key": p.key, "value": p.value, "from_s": t0,
            "against": b.variant, "against_key": b.key, "against_value": b.value,
            "epb": e, "epb_ci": e_ci, "epb_baseline": eb, "epb_baseline_ci": eb_ci,
            "saving": 1.0 - e / eb, "c": c, "c_baseline": cb}


def fmt(v, spec=".4f"):
    if isinstance(v, float) and not np.isfinite(v):
        return "never"
    return format(v, spec)


def write_tables(rows, pairs, outdir, threshold, matched=()):
    with open(os.path.join(outdir, "plane_long.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    with open(os.path.join(outdir, "plane_long.md"), "w") as f:
        f.write(f"# Long horizons in the plane: when does the collision fraction fall below {threshold:g}?\n\n")
        f.write("Simulated: the mean over replications with its 95% CI; MF: the mean-field prediction "
                "times (N - 1)/N. 'below' is the first time the MF prediction, and the simulated "
                "mean's CI upper end, fall below the threshold ('+' they stay below to T); "
                "energy per bit: time-averaged swarm sum e / sum R. std: the MF density's per-axis "
                "std at T.\n\n")
        f.write("| variant | setting | T [s] | wind x [m/s] | iterations | c time-avg (sim) | c time-avg (MF) "
                "| c(40) | c(100) | c(200) | c(T) | below, MF [s] | below, sim [s] | energy per bit [nJ/bit] "
                "| std x, y at T [m] |\n")
        f.write("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n")
        for r in rows:
            f.write(f"| {r['variant']} | {F.short(r['key'])} = {r['value']:g} | {r['horizon_s']:g} | "
                    f"{r['mean_wind_x_m_s']:g} | {r['iterations']}{'' if r['converged'] else ' (not converged)'} | "
                    f"{r['c_time_avg']:.4f} ± {r['c_time_avg_ci95']:.4f} | {r['c_time_avg_mf']:.4f} | "
                    f"{r['c_40']:.4f} | {r['c_100']:.4f} | {fmt(r['c_200'])} | {r['c_T']:.4f} | "
                    f"{fmt(r['below_mf_s'], '.1f')}{'+' if r['stays_below_mf'] else ''} | "
                    f"{fmt(r['below_sim_s'], '.1f')}{'+' if r['stays_below_sim'] else ''} | "
                    f"{1e9 * r['energy_per_bit_J']:.3f} ± {1e9 * r['energy_per_bit_ci95_J']:.3f} | "
                    f"{r['std_x_T_mf_m']:.2f}, {r['std_y_T_mf_m']:.2f} |\n")
        if matched:
            f.write(f"\n## Equal reliability: energy per bit once both stay below {threshold:g}\n\n")
            f.write("Each coupled point against its w_e = 0 baseline (or, when that did not "
                    "converge, against the w_e = 0 points of the other models), over the window from the "
                    "later of the times from which each stays below the threshold (the simulated "
                    "CI's upper end) to T, where both hold it: the mean swarm energy per bit, ± the mean "
                    "of its per-time 95% CI (an upper bound on the window mean's), the saving of "
                    "energy-aware control, and the mean collision fractions. A pair of which one "
                    "ends above the threshold is not listed.\n\n")
            f.write("| variant | setting | against | window [s] | energy per bit [nJ/bit] | baseline [nJ/bit] "
                    "| saving | c | c, baseline |\n"
                    "| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n")
            for m in matched:
                f.write(f"| {m['variant']} | {F.short(m['key'])} = {m['value']:g} | "
                        f"{m['against']} ({F.short(m['against_key'])} = {m['against_value']:g}) | from {m['from_s']:.1f} | "
                        f"{1e9 * m['epb']:.3f} ± {1e9 * m['epb_ci']:.3f} | "
                        f"{1e9 * m['epb_baseline']:.3f} ± {1e9 * m['epb_baseline_ci']:.3f} | "
                        f"{100 * m['saving']:.1f}% | {m['c']:.4f} | {m['c_baseline']:.4f} |\n")
        if pairs:
            f.write("\n## The shorter horizon against the longer over the shorter one\n\n")
            f.write("The same point solved and flown to both horizons; the gaps are over the "
                    "shorter run's times, and c(200) is at its end.\n\n")
            f.write("| variant | setting | largest MF gap | MF c(200), T = 200 | MF c(200), T = 400 "
                    "| largest simulated gap | its 95% CI |\n| --- | --- | --- | --- | --- | --- | --- |\n")
            for s, l in pairs:
                c = compare(s, l)
                f.write(f"| {c['variant']} | {F.short(l.key)} = {c['value']:g} | {c['max_gap_mf']:.5f} | "
                        f"{c['c_mf_200_at_T200']:.5f} | {c['c_mf_200_at_T400']:.5f} | {c['max_gap_sim']:.5f} | "
                        f"{c['ci_sim']:.5f} |\n")


def fig_collisions(points, outdir, threshold):
    panels = [(f, t, 0.0) for f, t in FAMILIES] + [("", "under the paper's mean wind (-3, 0) m/s", -3.0)]
    panels = [(f, t, w) for f, t, w in panels
              if any(p.wind == w and (p.family == f or not f) and not p.variant.endswith("_t200") for p in points)]
    fig, axes = plt.subplots(1, len(panels), figsize=(4.8 * len(panels), 3.8), squeeze=False)
    for ax, (fam, title, wind) in zip(axes[0], panels):
        for p in points:
            if p.wind != wind or (fam and p.family != fam) or p.variant.endswith("_t200"):
                continue
            mean, ci = p.series["collision_fraction"]
            if p.baseline:
                ax.plot(p.t, mean, "--", color="gray", linewidth=0.8, label=p.label())
                continue
            line = F.band(ax, p.t, mean, ci, label=p.label())
            if p.mf() is not None:
                ax.plot(p.t, p.mf(), ":", color=line.get_color())
        ax.axhline(threshold, color="k", linewidth=0.6)
        ax.set_yscale("log")
        ax.set_title(title + (" (no mean wind)" if wind == 0.0 else ""), fontsize=9)
        ax.set_xlabel("time t [s]")
        ax.set_ylabel("collision fraction [-]")
        ax.legend(fontsize=6)
    fig.suptitle(f"Collision fraction to T (solid: simulated, 95% CI; dotted: MF x (N-1)/N; dashed: "
                 f"w_e = 0 baselines; black: {threshold:g})")
    F.save(fig, outdir, "fig_long_collisions")


def fig_std(points, outdir):
    mf = [p for p in points if not p.baseline and not p.variant.endswith("_t200")]
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.8), squeeze=False)
    for p in mf:
        tm, sx, sy = p.mf_std()
        line, = axes[0][0].plot(tm, sx, label=p.label())
        axes[0][1].plot(tm, sy, color=line.get_color(), label=p.label())
        axes[0][0].plot(p.t, np.sqrt(np.maximum(p.series["var_x"][0], 0.0)), color=line.get_color(),
                        linewidth=0.5, alpha=0.6)
        snap = p.snapshot_std()
        if snap is not None:
            axes[0][0].plot(snap[0], snap[1], "o", color=line.get_color(), markersize=2.5)
            axes[0][1].plot(snap[0], snap[2], "o", color=line.get_color(), markersize=2.5)
    for ax, axis in zip(axes[0], "xy"):
        ax.set_xlabel("time t [s]")
        ax.set_ylabel(f"std of {axis} [m]")
        ax.legend(fontsize=6)
    fig.suptitle("Per-axis spread of the swarm (lines: MF density; thin: agents' x at every step; "
                 "dots: agents' snapshots)")
    F.save(fig, outdir, "fig_long_std")


def fig_horizon(pairs, outdir):
    if not pairs:
        return
    fig, axes = plt.subplots(1, len(pairs), figsize=(4.8 * len(pairs), 3.6), squeeze=False)
    for ax, (s, l) in zip(axes[0], pairs):
        n = len(s.t)
        for p, name, t in ((l, "T = 400 s", l.t[:n]), (s, "T = 200 s", s.t)):
            mean, ci = p.series["collision_fraction"]
            line = F.band(ax, t, mean[:n], ci[:n], label=f"{name}, simulated")
            ax.plot(t, p.mf()[:n], ":", color=line.get_color(), label=f"{name}, MF")
        ax.set_title(f"{l.variant} ({F.short(l.key)} = {l.value:g})", fontsize=9)
        ax.set_xlabel("time t [s]")
        ax.set_ylabel("collision fraction [-]")
        ax.set_yscale("log")
        ax.legend(fontsize=6)
    fig.suptitle("The horizon's effect over the common first 200 s (the terminal condition psi(T) = 0)")
    F.save(fig, outdir, "fig_long_horizon")


def run_sweep(binary, config, outdir, quick):
    """Runs (or resumes) the study's sweep into OUTDIR/study.h5; returns that path."""
    os.makedirs(outdir, exist_ok=True)
    extra = []
    if quick:
        # The same variants at a tenth of every horizon, on a coarse grid with a small swarm.
        with open(config) as f:
            text_ = re.sub(r"(horizon:\s*)(\d+(?:\.\d+)?)", lambda m: m.group(1) + f"{float(m.group(2)) / 10:g}",
                           f.read())
        config = os.path.join(outdir, "study_quick.yaml")
        with open(config, "w") as f:
            f.write(text_)
        extra = ["--set", "mfg.dx=15", "--set", "geometry.num_uavs=20", "--set", "sim.replications=2",
                 "--set", "sim.snapshot_every=20"]
    sweep = os.path.join(outdir, "study.h5")
    r = subprocess.run([binary, "sweep", "--config", config, "-o", sweep] + extra)
    if r.returncode != 0:
        sys.exit(f"plane_long.py: the sweep ended with exit code {r.returncode}")
    return sweep


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("args", nargs="+", help="SWEEP.h5 OUTDIR, or with --run: MFSWARM CONFIG OUTDIR")
    ap.add_argument("--run", action="store_true", help="run the sweep first")
    ap.add_argument("--quick", action="store_true", help="with --run: the small check")
    ap.add_argument("--threshold", type=float, default=0.005)
    a = ap.parse_args()
    if len(a.args) != (3 if a.run else 2):
        ap.error("expected SWEEP.h5 OUTDIR, or --run MFSWARM CONFIG OUTDIR")
    if a.run:
        a.outdir = a.args[2]
        a.sweep = run_sweep(a.args[0], a.args[1], a.outdir, a.quick)
    else:
        a.sweep, a.outdir = a.args
    points, _ = load(a.sweep, LongPoint)
    points = [p for p in points if p.family and p.y is not None]
    if not points:
        sys.exit(f"plane_long.py: {a.sweep} holds no point of the long-horizon plane study")
    os.makedirs(a.outdir, exist_ok=True)
    # The table lists every point, marking the unconverged; only equilibria are compared and drawn.
    solved = [p for p in points if p.converged]
    pairs = horizon_pairs(solved)
    own = reliability_pairs(solved)
    matched = [m for p, b in own + cross_pairs(solved, own)
               if (m := equal_reliability(p, b, a.threshold))]
    write_tables(rows_of(points, a.threshold), pairs, a.outdir, a.threshold, matched)
    fig_collisions(solved, a.outdir, a.threshold)
    fig_std(solved, a.outdir)
    fig_horizon(pairs, a.outdir)
    print(f"plane_long.py: {len(points)} points -> {a.outdir}/plane_long.md")


if __name__ == "__main__":
    main()
