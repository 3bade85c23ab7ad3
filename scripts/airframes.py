#!/usr/bin/env python3
"""The airframe study's tables and figure (docs/airframes.md): the paper's line under the kinetic
airframe and under a multirotor's propulsion power, each coupling against its baseline matched at
equal mean-field reliability, and the rotary saving split into what flying instead of hovering
gives and what position gives.

    scripts/airframes.py STUDY.h5 OUTDIR [--plane POLICY.h5 ...]
        STUDY.h5: mfswarm sweep of configs/study_airframes.yaml; POLICY.h5: plane policies
        (configs/plane_rotary.yaml and its variants), whose rotation is measured

Writes OUTDIR/airframes.md (the tables) and OUTDIR/fig_airframes.{png,pdf}. In the plane the
rotation of the game's field of centre velocities v about the swarm's centre of mass is
Omega(t) = int m ((x - xc) v_y - (y - yc) v_x) / int m |z - zc|^2 [1/s], beside its mean speed. Needs numpy, h5py and
matplotlib (Debian's /usr/bin/python3: scripts/setup.sh installs them).
"""
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import figures  # noqa: E402  (first: it re-runs this script under a Python with the packages)

import matplotlib.pyplot as plt  # noqa: E402  (figures.py chose the Agg backend)
import numpy as np  # noqa: E402

import sweep_points as sp  # noqa: E402

EPB = "time_avg_energy_per_bit"
COLL = "time_avg_collision_fraction"
COUPLINGS = (("", "literal"), ("_gust", "gust"), ("_collision", "collision"))


class AirPoint(sp.Point):
    """A sweep point with its policy's velocity and its run's floors."""

    def __init__(self, name, g):
        super().__init__(name, g)
        a = g["run"].attrs
        self.hover_floor = float(a.get("hover_floor", self.energy_floor))
        self.loiter_floor = float(a.get("loiter_floor", float("nan")))
        self.airframe = self.config.get("airframe.model", "kinetic")

    def mf_collision_avg(self):
        c = self.mf_collision
        return float(np.nanmean(c)) if c is not None else float("nan")

    def centre_velocity(self):
        """The swarm's mean control velocity of its positions over the horizon, from the drift of
        its centre less the mean wind [m/s]: (x(T) - x(0)) / T - A (reflections aside)."""
        x, _ = self.series["mean_x"]
        wind = float(self.config.get("wind.mean_x", "-3"))
        return float((x[-1] - x[0]) / (self.t[-1] - self.t[0]) - wind)


def pct(x, ci=None):
    if not np.isfinite(x):
        return "—"
    return f"{100 * x:.2f}%" if ci is None or not np.isfinite(ci) else f"{100 * x:.2f}% ± {100 * ci:.2f}"


def energy(p):
    return p.summaries[EPB][0], p.summaries[EPB][1]


def rows(points):
    by = {p.variant: p for p in points}
    out = []
    for frame in ("kinetic", "rotary"):
        for suffix, coupling in COUPLINGS:
            p = by.get(frame + suffix)
            if p is None:
                continue
            b = by.get(frame + suffix + "_matched") or by.get(frame + "_baseline")
            hover = by.get(frame + suffix + "_matched_hover") or by.get(frame + "_baseline_hover")
            e, e_ci = energy(p)
            row = {"frame": frame, "coupling": coupling, "p": p, "b": b, "hover": hover,
                   "energy": (e, e_ci), "collision": p.summaries[COLL][:2],
                   "mf_collision": p.mf_collision_avg(), "speed": p.centre_velocity(),
                   "airspeed": float(np.nanmean(p.series["mean_speed"][0]))}
            if b is not None:
                row["saving"] = figures.paired_saving(p, b)
                row["b_energy"] = energy(b)
                row["b_collision"] = b.mf_collision_avg()
                row["matched"] = bool(b.matched_to)
                row["ceiling"] = figures.ceiling(p.energy_floor, *energy(b))
            if hover is not None:
                row["vs_hover"] = figures.paired_saving(p, hover)
                row["power_curve"] = figures.paired_saving(b, hover) if b is not None else (np.nan, np.nan)
            out.append(row)
    return out


def table(rs):
    lines = ["| airframe | coupling | MF collision (point / baseline) | energy per bit [J/bit] | "
             "baseline [J/bit] | saving at equal reliability | ceiling (floor) | "
             "vs hovering baseline | of it: flying instead of hovering | centre velocity / airspeed [m/s] |",
             "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for r in rs:
        e, e_ci = r["energy"]
        be = r.get("b_energy", (np.nan, np.nan))
        kind = "" if r.get("matched", True) else " (same setting)"
        lines.append(
            f"| {r['frame']} | {r['coupling']} | {r['mf_collision']:.4f} / {r.get('b_collision', np.nan):.4f} | "
            f"{e:.5g} ± {e_ci:.2g} | {be[0]:.5g} ± {be[1]:.2g} | {pct(*r.get('saving', (np.nan, np.nan)))}{kind} | "
            f"{pct(r.get('ceiling', (np.nan,))[0])} | {pct(*r.get('vs_hover', (np.nan, np.nan)))} | "
            f"{pct(*r.get('power_curve', (np.nan, np.nan)))} | {r['speed']:.3g} / {r['airspeed']:.3g} |")
    return "\n".join(lines)


def floors(points):
    seen, lines = set(), ["| airframe | instantaneous floor | hover floor | loiter floor |", "| --- | --- | --- | --- |"]
    for p in points:
        key = (p.airframe, p.config.get("airframe.loiter_radius"))
        if key in seen or p.airframe == "kinetic" and key[0] in {k[0] for k in seen}:
            continue
        seen.add(key)
        lf = f"{p.loiter_floor:.5g}" if np.isfinite(p.loiter_floor) else "—"
        lines.append(f"| {p.airframe} (loiter {key[1]} m) | {p.energy_floor:.5g} | {p.hover_floor:.5g} | {lf} |")
    return "\n".join(lines)


def figure(points, outdir):
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    for frame, ax in zip(("kinetic", "rotary"), axes):
        for p in points:
            if not p.variant.startswith(frame):
                continue
            e, e_ci = energy(p)
            marker = "s" if p.baseline else "o"
            face = "none" if "hover" in p.variant else None
            ax.errorbar(p.mf_collision_avg(), e, yerr=e_ci, fmt=marker, mfc=face, capsize=2)
            ax.annotate(p.variant.replace(frame + "_", "").replace(frame, "energy-aware") or frame,
                        (p.mf_collision_avg(), e), fontsize=7, xytext=(3, 3), textcoords="offset points")
        ref = next(p for p in points if p.variant.startswith(frame))
        ax.axhline(ref.energy_floor, color="k", lw=0.8, ls="--", label="instantaneous floor")
        if frame == "rotary":
            ax.axhline(ref.hover_floor, color="tab:red", lw=0.8, ls=":", label="hover floor")
            if np.isfinite(ref.loiter_floor):
                ax.axhline(ref.loiter_floor, color="tab:green", lw=0.8, ls="-.", label="loiter floor")
        ax.set_title(f"{frame} airframe")
        ax.set_xlabel("mean-field time-averaged collision fraction [-]")
        ax.set_ylabel("time-averaged energy per bit [J/bit]")
        ax.legend(fontsize=7)
    fig.tight_layout()
    figures.save(fig, outdir, "fig_airframes")


def plane_rotation(path):
    """Omega(t) and the density-weighted mean centre speed of a plane policy file, at a few
    times."""
    import h5py
    with h5py.File(path, "r") as f:
        x, y, t = f["x"][()], f["y"][()], f["time"][()]
        m, v = f["density"][()], f["velocity"][()]  # (t, x, y), (t, x, y, 2)
        status = sp.text(f.attrs.get("status", "?"))
        loiter = sp.parse_dump(sp.text(f.attrs["config"])).get("airframe.loiter_radius", "?")
    X, Y = np.meshgrid(x, y, indexing="ij")
    out = []
    for k in np.unique(np.linspace(0, len(t) - 1, 5).astype(int)):
        w = m[k] / m[k].sum()
        xc, yc = (w * X).sum(), (w * Y).sum()
        dx, dy = X - xc, Y - yc
        spin = (w * (dx * v[k, ..., 1] - dy * v[k, ..., 0])).sum() / max((w * (dx ** 2 + dy ** 2)).sum(), 1e-300)
        speed = (w * np.hypot(v[k, ..., 0], v[k, ..., 1])).sum()
        out.append((t[k], spin, speed))
    return status, loiter, out


def main():
    args = sys.argv[1:]
    plane = []
    if "--plane" in args:
        i = args.index("--plane")
        plane, args = args[i + 1:], args[:i]
    if len(args) != 2:
        sys.exit(__doc__)
    path, outdir = args
    os.makedirs(outdir, exist_ok=True)
    points, _ = sp.load(path, AirPoint)
    rs = rows(points)
    text = ["# The airframe study", "",
            "Time-averaged figures of 50 replications of 100 UAVs over 40 s on the paper's line, "
            "gamma = 10; savings with paired 95% CIs (scripts/figures.py's paired_saving).", "",
            table(rs), "", "Floors [J/bit] (docs/model.md section 13):", "", floors(points), ""]
    unconverged = [p.name for p in points if not p.converged]
    if unconverged:
        text += ["Not converged: " + ", ".join(unconverged), ""]
    for file in plane:
        status, loiter, samples = plane_rotation(file)
        text += [f"Plane policy {os.path.basename(file)} (loiter {loiter} m, {status}): rotation "
                 "Omega [1/s] and mean centre speed [m/s] at t [s]:", "",
                 "| t | Omega | mean speed |", "| --- | --- | --- |"]
        text += [f"| {t:.4g} | {w:.3g} | {v:.3g} |" for t, w, v in samples] + [""]
    with open(os.path.join(outdir, "airframes.md"), "w") as f:
        f.write("\n".join(text))
    figure(points, outdir)
    print("\n".join(text))


if __name__ == "__main__":
    main()
