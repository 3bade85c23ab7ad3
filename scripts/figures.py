#!/usr/bin/env python3
"""Draw the paper's figures from an mfswarm sweep file.

    scripts/figures.py SWEEP.h5 OUTDIR [--threshold 0.2]

Reads only the HDF5 file (layout in docs/outputs.md) and writes into OUTDIR:
  fig2_density.{png,pdf}     mean-field density m(t,x) per model and gamma, beside the empirical
                             density of the simulated UAVs;
  fig3_collisions.{png,pdf}  collision fraction over time, per model, each gamma and the baseline,
                             95% CI bands, MF prediction dotted;
  fig4_energy.{png,pdf}      swarm energy per bit (sum e / sum R) over time; the paper's heavy-tailed
                             mean over UAVs of e_i/R_i in a second row;
  fig5_pareto.{png,pdf}      time-averaged energy per bit against the time-averaged collision
                             fraction, one curve per policy family (MF points, grid baselines,
                             matched baselines, `local` control, and each Cucker-Smale flock
                             variant that flies the model's scenario, sim.control: cucker_smale),
                             95% CIs, and the energy-per-bit floor (P_u + a_e) / R_best as a line
                             (docs/model.md section 13);
  claims.txt                 each of the paper's four claims, per model, with our numbers; with a
                             Cucker-Smale flock, each table point against it at an equal
                             time-averaged collision fraction, with the messages each reads;
  summary.md, summary.csv    per point: time-averaged collision fraction, time to fall below the
                             threshold, time-averaged energy per bit, saving against the same
                             model's baseline at the same gamma and at an equal collision fraction
                             (interpolated between grid baselines, and against the matched baseline
                             of a `match:` variant, from which claim 4 is reported), each with
                             its ceiling 1 - E_floor / E_baseline beside it; the messages per
                             UAV-step of each point's control (the run file's
                             messages_per_uav_step: 0 for the table, N - 1 for the flock) and the
                             table's saving against the flock at an equal collision fraction.
The script checks that every saving is at most its ceiling and says so on its last lines.
A grid sweep (several axes, docs/guide.md) gets these along its first numeric axis once for each
value of the other axes, in OUTDIR/<key>=<value>[,...]/, and for two axes also
  grid_heatmap.{png,pdf}     time-averaged collision fraction and energy per bit of each variant
                             over both axes.
Needs numpy, h5py and matplotlib; when the running Python lacks them it re-runs itself with
Debian's /usr/bin/python3 (apt-get install python3-numpy python3-h5py python3-matplotlib).
"""
import os
import sys


def _reexec_with_a_python_that_has_the_packages():
    try:
        import h5py  # noqa: F401
        import matplotlib  # noqa: F401
        import numpy  # noqa: F401
        return
    except ImportError as e:
        missing = e.name
    for candidate in ("/usr/bin/python3",):
        if os.path.realpath(candidate) != os.path.realpath(sys.executable) and os.access(candidate, os.X_OK):
            os.execv(candidate, [candidate] + sys.argv)
    sys.exit(f"figures.py: Python module '{missing}' is missing; run scripts/setup.sh "
             "(apt-get install python3-numpy python3-h5py python3-matplotlib)")


_reexec_with_a_python_that_has_the_packages()

import argparse  # noqa: E402
import csv  # noqa: E402

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from sweep_points import (  # noqa: E402  (the loader and the point selections)
    CONTROL_KEYS, FLOCK, MODEL_TITLES, Point, baselines, flock_families, flock_points, load, load_folder,
    local_points, matched, mf_points, models_in, parse_dump, same_but_energy_weight, short, text)


def save(fig, outdir, name):
    for ext in ("png", "pdf"):
        fig.savefig(os.path.join(outdir, f"{name}.{ext}"), dpi=130, bbox_inches="tight")
    plt.close(fig)


def fig2_density(points, key, outdir):
    rows = [(m, p) for m in models_in(points) for p in mf_points(points, m) if p.density is not None]
    if not rows:
        return
    models = models_in(points)
    values = sorted({p.value for _, p in rows})
    fig, axes = plt.subplots(len(models), 2 * len(values), figsize=(3.2 * 2 * len(values), 2.8 * len(models)),
                             squeeze=False, constrained_layout=True)
    for i, m in enumerate(models):
        for j, v in enumerate(values):
            ax_mf, ax_emp = axes[i][2 * j], axes[i][2 * j + 1]
            match = [p for mm, p in rows if mm == m and p.value == v]
            if not match:
                ax_mf.axis("off")
                ax_emp.axis("off")
                continue
            p = match[0]
            dens = p.density if p.density.ndim == 2 else p.density.sum(axis=2)
            every = max(1, len(p.tm) // 200)  # about 200 time columns are plenty for the eye
            ax_mf.pcolormesh(p.tm[::every], p.x, dens[::every].T, shading="auto", cmap="inferno", rasterized=True)
            ax_mf.set_title(f"{m}, {key}={v:g}: MF m(t,x)", fontsize=8)
            if p.snap is not None and p.snap.size:
                xs = p.snap[..., 0]  # (R, ns, N)
                edges = np.linspace(p.x[0] - 0.5 * (p.x[1] - p.x[0]), p.x[-1] + 0.5 * (p.x[1] - p.x[0]), 121)
                h = np.stack([np.histogram(xs[:, k, :].ravel(), bins=edges, density=True)[0]
                              for k in range(xs.shape[1])])
                ax_emp.pcolormesh(p.snap_t, 0.5 * (edges[1:] + edges[:-1]), h.T, shading="auto", cmap="inferno", rasterized=True)
                ax_emp.set_title("simulated UAVs (histogram)", fontsize=8)
            else:
                ax_emp.text(0.5, 0.5, "no snapshots", ha="center", va="center", transform=ax_emp.transAxes)
            for ax in (ax_mf, ax_emp):
                ax.set_xlabel("time t [s]", fontsize=8)
                ax.set_ylabel("position x [m]", fontsize=8)
                ax.tick_params(labelsize=7)
    fig.suptitle("Fig. 2: UAV density over time (bright = more UAVs)")
    save(fig, outdir, "fig2_density")


def matching_baseline(points, model):
    """The w_e = 0 baseline at the same setting as the model's highest-gamma MF point, in a list
    (empty when there is none)."""
    mf = mf_points(points, model)
    if not mf:
        return []
    return [b for b in baselines(points, model) if same_but_energy_weight(mf[-1].config, b.config)][:1]


def band(ax, t, mean, ci, **kw):
    line, = ax.plot(t, mean, **kw)
    ax.fill_between(t, mean - ci, mean + ci, color=line.get_color(), alpha=0.2, linewidth=0)
    return line


def fig3_collisions(points, key, outdir):
    models = models_in(points)
    fig, axes = plt.subplots(1, len(models), figsize=(4.6 * len(models), 3.6), squeeze=False)
    for ax, m in zip(axes[0], models):
        for p in mf_points(points, m):
            mean, ci = p.series["collision_fraction"]
            line = band(ax, p.t, mean, ci, label=f"{key}={p.value:g}")
            if p.mf_collision is not None and len(p.mf_collision) == len(p.t):
                ax.plot(p.t, p.mf_collision, ":", color=line.get_color())
        b = [p for p in baselines(points, m) if p.converged]  # a non-converged one is no reference
        for k, p in enumerate(b):
            mean, _ = p.series["collision_fraction"]
            ax.plot(p.t, mean, "--", color="gray", linewidth=0.8,
                    label=f"baselines w_e=0 ({short(p.key)} = {b[0].value:g} .. {b[-1].value:g})"
                    if k == 0 else None)
        ax.set_title(MODEL_TITLES.get(m, m), fontsize=9)
        ax.set_xlabel("time t [s]")
        ax.set_ylabel("collision fraction [-]")
        ax.set_ylim(bottom=0)
        ax.legend(fontsize=7)
    fig.suptitle("Fig. 3: collision fraction over time (solid: simulated, 95% CI; dotted: mean-field prediction)")
    save(fig, outdir, "fig3_collisions")


def fig4_energy(points, key, outdir):
    models = models_in(points)
    fig, axes = plt.subplots(2, len(models), figsize=(4.6 * len(models), 6.6), squeeze=False)
    for col, m in enumerate(models):
        for row, (series, label) in enumerate((("energy_per_bit_swarm", "swarm energy per bit  sum e / sum R [J/bit]"),
                                               ("energy_per_bit_mean", "paper's mean of e_i/R_i [J/bit]"))):
            ax = axes[row][col]
            for p in mf_points(points, m):
                mean, ci = p.series[series]
                band(ax, p.t, mean, ci, label=f"{key}={p.value:g}")
            for p in matching_baseline(points, m):
                mean, ci = p.series[series]
                band(ax, p.t, mean, ci, color="gray", linestyle="--",
                     label=f"baseline w_e=0, {short(p.key)}={p.value:g}")
            ax.set_xlabel("time t [s]")
            ax.set_ylabel(label, fontsize=8)
            if row == 1:
                ax.set_yscale("log")
            if row == 0:
                ax.set_title(MODEL_TITLES.get(m, m), fontsize=9)
            ax.legend(fontsize=7)
    fig.suptitle("Fig. 4: energy per bit over time (the paper's mean is heavy-tailed: E[1/R] is infinite under Rayleigh fading)")
    save(fig, outdir, "fig4_energy")


def pareto_families(points, model):
    """The policy families of a model for the Pareto figure: (label, points in curve order)."""
    fams = []
    mf = mf_points(points, model, every_key=True)
    for k in sorted({p.key for p in mf}):
        fams.append((f"{model}, {short(k)} varied", [p for p in mf if p.key == k]))
    base = baselines(points, model)
    for k in sorted({p.key for p in base}):
        fams.append((f"{model} baseline w_e=0, {short(k)} varied", [p for p in base if p.key == k]))
    tuned = sorted(matched(points, model).values(), key=lambda p: p.tuned[1])
    if tuned:
        fams.append((f"{model} baseline w_e=0, {short(tuned[0].tuned[0])} tuned to each MF point", tuned))
    local = local_points(points, model)
    if local:
        fams.append((f"{model}, local control (own rate)", local))
    for variant, fam in flock_families(points, mf):
        fams.append((flock_label(variant, fam), fam))
    return fams


def flock_label(variant, fam):
    """The legend and report name of a Cucker-Smale family: its variant, varied key and the
    messages per UAV-step it reads."""
    msgs = sorted({p.messages for p in fam if np.isfinite(p.messages)})
    info = f", {'/'.join(f'{m:g}' for m in msgs)} msgs/UAV-step" if msgs else ""
    return f"Cucker-Smale flock {variant}, {short(fam[0].key)} varied{info}"


def fig5_pareto(points, outdir):
    """Energy per bit against the time-averaged collision fraction (both simulated, 95% CIs), one
    curve per policy family; a point below and left of another is better in both."""
    models = [m for m in models_in(points) if pareto_families(points, m)]
    if not models:
        return
    fig, axes = plt.subplots(1, len(models), figsize=(4.8 * len(models), 4.0), squeeze=False)
    for ax, m in zip(axes[0], models):
        energies = [p.summaries["time_avg_energy_per_bit"][0] for _, fam in pareto_families(points, m)
                    for p in fam]
        energies = [e for e in energies if np.isfinite(e) and e > 0]
        if energies and max(energies) > 10 * min(energies):  # decades apart (a repelling flock)
            ax.set_yscale("log")
        for label, fam in pareto_families(points, m):
            c = np.array([[p.summaries["time_avg_collision_fraction"][i] for i in (0, 1)] for p in fam])
            e = np.array([[p.summaries["time_avg_energy_per_bit"][i] for i in (0, 1)] for p in fam])
            style = dict(marker="^", linestyle="--") if fam[0].control == FLOCK \
                else dict(marker="s", linestyle=":", color="gray") if "baseline" in label and "tuned" not in label \
                else dict(marker="D", linestyle="none", color="k", markerfacecolor="none") if "tuned" in label \
                else dict(marker="o", linestyle="-")
            ax.errorbar(c[:, 0], e[:, 0], xerr=c[:, 1], yerr=e[:, 1], capsize=2, markersize=4,
                        linewidth=1, label=label, **style)
        floors = sorted({p.energy_floor for _, fam in pareto_families(points, m) for p in fam
                         if np.isfinite(p.energy_floor)})
        for k, fl in enumerate(floors):  # no policy's expected energy per bit lies below it
            ax.axhline(fl, color="tab:red", linestyle="-.", linewidth=1,
                       label="floor (P_u + a_e) / R_best" if k == 0 else None)
        ax.set_title(MODEL_TITLES.get(m, m), fontsize=9)
        ax.set_xlabel("time-averaged collision fraction [-]")
        ax.set_ylabel("time-averaged energy per bit  sum e / sum R [J/bit]", fontsize=8)
        ax.legend(fontsize=6)
    fig.suptitle("Pareto: energy per bit against reliability, per policy family (simulated, 95% CIs; "
                 "dash-dot: the floor no policy goes below)")
    fig.tight_layout()
    save(fig, outdir, "fig5_pareto")


def time_below(p, threshold):
    mean, _ = p.series["collision_fraction"]
    above = np.nonzero(mean >= threshold)[0]
    if len(above) == 0:
        return 0.0
    if above[-1] == len(mean) - 1:
        return float("nan")
    return float(p.t[above[-1] + 1])


def ratio_saving(e, e_ci, b, b_ci):
    """The saving 1 - e/b and its 95% CI half-width (delta method for the ratio of independent
    means)."""
    r = e / b
    return 1.0 - r, abs(r) * np.hypot(e_ci / e, b_ci / b)


def paired_saving(p, b, name="time_avg_energy_per_bit"):
    """The saving 1 - E_p/E_b of point p against point b and its 95% CI half-width. Two points with
    the same sim.seed and replication count fly the same random streams in each replication
    (streams are keyed by seed and replication: src/core/rng.hpp), so their replications are
    paired: the delta method then takes the covariance of the pairs into account, which the
    independent formula (ratio_saving) leaves out. Unpaired points get the independent formula."""
    e_mean, e_ci, e_reps = p.summaries[name]
    b_mean, b_ci, b_reps = b.summaries[name]
    paired = (p.config.get("sim.seed") is not None and p.config.get("sim.seed") == b.config.get("sim.seed")
              and len(e_reps) == len(b_reps) and len(e_reps) > 2)
    if not paired:
        return ratio_saving(e_mean, e_ci, b_mean, b_ci)
    ok = np.isfinite(e_reps) & np.isfinite(b_reps)
    e, b_ = np.asarray(e_reps)[ok], np.asarray(b_reps)[ok]
    n = len(e)
    if n < 3:
        return ratio_saving(e_mean, e_ci, b_mean, b_ci)
    em, bm = e.mean(), b_.mean()
    r = em / bm
    # d(E/B) = dE/B - E dB/B^2: the ratio's variance from the per-replication linearisation.
    lin = e / bm - r * b_ / bm
    se = lin.std(ddof=1) / np.sqrt(n)
    # Student t quantile from the stored CI of E (mfswarm's own t_(0.975, n - 1)).
    e_all = np.asarray(e_reps)[np.isfinite(e_reps)]
    sd_e = e_all.std(ddof=1)
    t = e_ci * np.sqrt(len(e_all)) / sd_e if sd_e > 0 and np.isfinite(e_ci) else 1.96
    return 1.0 - r, float(t * se)


HORIZON = "horizon_energy_per_bit"


def horizon(p):
    """A point's whole-horizon energy per bit, sum_t sum_i e_i / sum_t sum_i R_i (docs/model.md
    section 13): (mean, 95% CI half-width, per replication); NaN, NaN, [] in a file from before
    mfswarm stored it."""
    return p.summaries.get(HORIZON, (float("nan"), float("nan"), []))


def horizon_saving(p, b):
    """paired_saving of the whole-horizon energy per bit; NaN, NaN where either point lacks it."""
    if HORIZON not in p.summaries or HORIZON not in b.summaries:
        return float("nan"), float("nan")
    return paired_saving(p, b, HORIZON)


def ceiling(floor, b, b_ci):
    """The ceiling 1 - E_floor / E_b on any saving against a baseline of energy per bit b, and its
    95% CI half-width by the delta method, E_floor b_ci / b^2 (docs/model.md section 13); NaN, NaN
    without a floor or baseline."""
    if not (np.isfinite(floor) and np.isfinite(b) and b > 0):
        return float("nan"), float("nan")
    return 1.0 - floor / b, float(floor * b_ci / b ** 2) if np.isfinite(b_ci) else float("nan")


def interpolated_baseline_energy(base, c_mean, c_ci):
    """The baselines' time-averaged energy per bit interpolated (linear) at the time-averaged
    collision fraction c_mean along the converged grid baselines, with a 95% CI from the two
    bracketing baselines' CIs and from c_mean's own CI through the slope; NaN, NaN where the
    baselines do not bracket c_mean."""
    ok = [b for b in base if b.converged]  # a non-converged baseline is no reference
    if len(ok) < 2:
        return float("nan"), float("nan")
    bc = np.array([b.summaries["time_avg_collision_fraction"][0] for b in ok])
    be = np.array([b.summaries["time_avg_energy_per_bit"][0] for b in ok])
    bci = np.array([b.summaries["time_avg_energy_per_bit"][1] for b in ok])
    if not bc.min() <= c_mean <= bc.max():
        return float("nan"), float("nan")
    order = np.argsort(bc)
    bc, be, bci = bc[order], be[order], bci[order]
    j = int(np.clip(np.searchsorted(bc, c_mean), 1, len(bc) - 1))
    span = bc[j] - bc[j - 1]
    w = (c_mean - bc[j - 1]) / span if span > 0 else 0.0
    slope = (be[j] - be[j - 1]) / span if span > 0 else 0.0
    e_at = (1.0 - w) * be[j - 1] + w * be[j]
    return e_at, float(np.hypot(np.hypot((1.0 - w) * bci[j - 1], w * bci[j]), slope * c_ci))


def along_family(fam, c_mean, c_ci):
    """Where a family's time-averaged collision fraction equals c_mean, walking the family in the
    order of its varied value: [(energy per bit, its 95% CI half-width, value, (a, b, w, dE/dc))]
    at each crossing, linear in the collision fraction between the two neighbours a and b that
    bracket c_mean, at weight w on b (the value geometric when both are positive). The CI combines
    the two points' energy CIs, their collision CIs and c_mean's, through the slope, as
    independent (saving_along pairs them)."""
    out = []
    for a, b in zip(fam, fam[1:]):
        ca, cia, _ = a.summaries["time_avg_collision_fraction"]
        cb, cib, _ = b.summaries["time_avg_collision_fraction"]
        if ca == cb or not min(ca, cb) <= c_mean <= max(ca, cb):
            continue
        ea, eia, _ = a.summaries["time_avg_energy_per_bit"]
        eb, eib, _ = b.summaries["time_avg_energy_per_bit"]
        w = (c_mean - ca) / (cb - ca)
        slope = (eb - ea) / (cb - ca)
        ci = np.sqrt(((1 - w) * eia) ** 2 + (w * eib) ** 2 + (slope * c_ci) ** 2
                     + (slope * (1 - w) * cia) ** 2 + (slope * w * cib) ** 2)
        v = np.exp((1 - w) * np.log(a.value) + w * np.log(b.value)) if a.value > 0 and b.value > 0 \
            else (1 - w) * a.value + w * b.value
        out.append(((1 - w) * ea + w * eb, float(ci), float(v), (a, b, w, slope)))
    return out


def saving_along(p, crossing):
    """The saving 1 - E_p / E_flock of table point p against the flock interpolated at p's
    collision fraction (a crossing of along_family) and its 95% CI half-width. When p and both
    flock points fly the same random streams (same sim.seed and replication count), the
    replications are paired: replication r's flock energy and collision fraction are
    interpolated with the same weight, the ratio's CI comes from the paired linearisation, and
    the uncertainty of the crossing from the paired collision differences c_p,r - c_flock,r
    through the slope dE/dc. Otherwise the points are independent (ratio_saving)."""
    e_at, e_at_ci, _, (a, b, w, slope) = crossing
    e_mean, e_ci, e_reps = p.summaries["time_avg_energy_per_bit"]
    seed = p.config.get("sim.seed")
    reps = [np.asarray(q.summaries[n][2], dtype=float) for q in (p, a, b)
            for n in ("time_avg_energy_per_bit", "time_avg_collision_fraction")]
    paired = (seed is not None and all(q.config.get("sim.seed") == seed for q in (a, b))
              and len({len(x) for x in reps}) == 1 and len(reps[0]) > 2)
    if not paired:
        return ratio_saving(e_mean, e_ci, e_at, e_at_ci)
    ep, cp, ea, ca, eb, cb = reps
    ok = np.all(np.isfinite(np.stack(reps)), axis=0)
    n = int(ok.sum())
    if n < 3:
        return ratio_saving(e_mean, e_ci, e_at, e_at_ci)
    ep, cp, ea, ca, eb, cb = (x[ok] for x in reps)
    ef, cf = (1 - w) * ea + w * eb, (1 - w) * ca + w * cb
    r = ep.mean() / ef.mean()
    lin = ep / ef.mean() - r * ef / ef.mean()
    sd_e = ep.std(ddof=1)
    t = e_ci * np.sqrt(n) / sd_e if sd_e > 0 and np.isfinite(e_ci) else 1.96  # mfswarm's own t
    dc_ci = t * (cp - cf).std(ddof=1) / np.sqrt(n)
    ci = np.hypot(t * lin.std(ddof=1) / np.sqrt(n), r * abs(slope) * dc_ci / ef.mean())
    return 1.0 - r, float(ci)


def flock_at(points, p):
    """The Cucker-Smale flock at table point p's time-averaged collision fraction: for each flock
    family flying like p, (variant, its points, the crossings of along_family, the family's
    (lowest, highest) time-averaged collision fraction)."""
    c_mean, c_ci, _ = p.summaries["time_avg_collision_fraction"]
    out = []
    for variant, fam in flock_families(points, [p]):
        cs = [q.summaries["time_avg_collision_fraction"][0] for q in fam]
        out.append((variant, fam, along_family(fam, c_mean, c_ci), (min(cs), max(cs))))
    return out


def summary(points, key, outdir, threshold):
    rows = []
    nan = float("nan")
    for m in models_in(points) + [FLOCK]:
        if m == FLOCK:  # the flock's points, once, after every model's (it reads no cost model)
            base, by_ref, table, others = [], {}, [], flock_points(points)
        else:
            base, by_ref, table, others = baselines(points, m), matched(points, m), mf_points(points, m), \
                local_points(points, m)
        for p in table + base + sorted(by_ref.values(), key=lambda b: b.name) + others:
            # a point flown by `local` control is compared with the baselines of its table twin
            local = p.control != "table"
            also = CONTROL_KEYS if local else ()
            twin = next((t for t in table if local and same_but_energy_weight(p.config, t.config, CONTROL_KEYS)), None)
            c_mean, c_ci, _ = p.summaries["time_avg_collision_fraction"]
            e_mean, e_ci, e_reps = p.summaries["time_avg_energy_per_bit"]
            h_mean, h_ci, _ = horizon(p)
            at = p.value
            if p.control == FLOCK:  # the flock varies its own key: the sweep key's value from its config
                try:
                    at = float(p.config.get(key, "nan"))
                except ValueError:
                    at = nan
            row = {"point": p.name, "model": p.model, "baseline": int(p.baseline), key: at,
                   "collision_time_avg": c_mean, "collision_time_avg_ci95": c_ci,
                   f"time_below_{threshold:g}_s": time_below(p, threshold),
                   "energy_per_bit_time_avg_J_per_bit": e_mean, "energy_per_bit_ci95": e_ci,
                   "energy_per_bit_horizon_J_per_bit": h_mean, "energy_per_bit_horizon_ci95": h_ci,
                   "energy_floor_J_per_bit": p.energy_floor,
                   "saving_same_setting": float("nan"), "saving_same_setting_ci95": float("nan"),
                   "ceiling_same_setting": float("nan"), "ceiling_same_setting_ci95": float("nan"),
                   "saving_equal_collision": float("nan"), "saving_equal_collision_ci95": float("nan"),
                   "ceiling_equal_collision": float("nan"), "ceiling_equal_collision_ci95": float("nan"),
                   "saving_matched": float("nan"), "saving_matched_ci95": float("nan"),
                   "ceiling_matched": float("nan"), "ceiling_matched_ci95": float("nan"),
                   "saving_same_setting_horizon": nan, "saving_same_setting_horizon_ci95": nan,
                   "ceiling_same_setting_horizon": nan, "ceiling_same_setting_horizon_ci95": nan,
                   "saving_matched_horizon": nan, "saving_matched_horizon_ci95": nan,
                   "ceiling_matched_horizon": nan, "ceiling_matched_horizon_ci95": nan,
                   "matched_key": "", "matched_value": float("nan"), "matched_collision_time_avg": float("nan"),
                   "matched_collision_ci95": float("nan"), "control": p.control,
                   "varied_key": short(p.key), "varied_value": p.value,
                   "messages_per_uav_step": p.messages,
                   "flock_variant": "", "flock_value_equal_collision": nan,
                   "flock_energy_equal_collision": nan, "flock_energy_equal_collision_ci95": nan,
                   "saving_vs_flock_equal_collision": nan, "saving_vs_flock_equal_collision_ci95": nan}
            if p.tuned is not None:
                row[key] = p.tuned[1]
                row["varied_key"], row["varied_value"] = short(p.tuned[0]), p.tuned[1]
            if p.control == "table" and not p.baseline:
                # the flock at this point's reliability: its cheapest crossing over the families
                best = min(((x[0], variant, x) for variant, _, cross, _ in flock_at(points, p)
                            for x in cross), default=None, key=lambda b: b[0])
                if best is not None:
                    _, variant, x = best
                    row["flock_variant"], row["flock_value_equal_collision"] = variant, x[2]
                    row["flock_energy_equal_collision"], row["flock_energy_equal_collision_ci95"] = x[0], x[1]
                    row["saving_vs_flock_equal_collision"], row["saving_vs_flock_equal_collision_ci95"] = \
                        saving_along(p, x)
            if p.control == FLOCK:
                pass  # no baseline of its own: the table points are compared with it above
            elif not p.baseline:
                same = [b for b in base if same_but_energy_weight(p.config, b.config, also)]
                if same:
                    # saving 1 - E/E_b; delta method for the CI, paired replications
                    row["saving_same_setting"], row["saving_same_setting_ci95"] = paired_saving(p, same[0])
                    row["ceiling_same_setting"], row["ceiling_same_setting_ci95"] = \
                        ceiling(p.energy_floor, *same[0].summaries["time_avg_energy_per_bit"][:2])
                    row["saving_same_setting_horizon"], row["saving_same_setting_horizon_ci95"] = \
                        horizon_saving(p, same[0])
                    row["ceiling_same_setting_horizon"], row["ceiling_same_setting_horizon_ci95"] = \
                        ceiling(p.energy_floor, *horizon(same[0])[:2])
                # equal time-averaged collision fraction: interpolate the baseline's energy at
                # this point's collision level, along the baseline settings (must bracket it)
                e_at, e_at_ci = interpolated_baseline_energy(base, c_mean, c_ci)
                if np.isfinite(e_at):
                    row["saving_equal_collision"], row["saving_equal_collision_ci95"] = \
                        ratio_saving(e_mean, e_ci, e_at, e_at_ci)
                    row["ceiling_equal_collision"], row["ceiling_equal_collision_ci95"] = \
                        ceiling(p.energy_floor, e_at, e_at_ci)
                # the matched baseline: tuned to this point's mean-field collision level
                b = by_ref.get(twin.name if twin is not None else p.name)
                if b is not None and b.tuned[2] == "found":
                    row["saving_matched"], row["saving_matched_ci95"] = paired_saving(p, b)
                    row["ceiling_matched"], row["ceiling_matched_ci95"] = \
                        ceiling(p.energy_floor, *b.summaries["time_avg_energy_per_bit"][:2])
                    row["saving_matched_horizon"], row["saving_matched_horizon_ci95"] = horizon_saving(p, b)
                    row["ceiling_matched_horizon"], row["ceiling_matched_horizon_ci95"] = \
                        ceiling(p.energy_floor, *horizon(b)[:2])
                    row["matched_key"], row["matched_value"] = short(b.tuned[0]), b.tuned[1]
                    row["matched_collision_time_avg"], row["matched_collision_ci95"], _ = \
                        b.summaries["time_avg_collision_fraction"]
            rows.append(row)
    with open(os.path.join(outdir, "summary.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    cols = list(rows[0].keys())
    with open(os.path.join(outdir, "summary.md"), "w") as f:
        f.write("| " + " | ".join(cols) + " |\n|" + "---|" * len(cols) + "\n")
        for r in rows:
            f.write("| " + " | ".join(f"{r[c]:.4g}" if isinstance(r[c], float) else str(r[c]) for c in cols) + " |\n")
        f.write("\nSavings are 1 - E/E_baseline of the time-averaged swarm energy per bit (sum e / sum R). "
                "`saving_same_setting` compares with the w_e = 0 baseline at the same setting; "
                "`saving_equal_collision` with the baseline interpolated to the same time-averaged collision "
                "fraction (NaN where the baselines do not bracket it): that is the paper's "
                "\"under the same target collision probability\". `saving_matched` compares with the "
                "baseline whose key (`matched_value`) was tuned until its mean-field time-averaged "
                "collision fraction equals this point's (a `match:` variant of the sweep); "
                "`matched_collision_time_avg` is that baseline's simulated value. CIs are 95%, by the "
                "delta method; `saving_same_setting` and `saving_matched` pair the replications (both "
                "points fly the same random streams, replication by replication), the interpolated "
                "saving treats its points as independent. The `*_horizon` columns are the same savings and "
                "ceilings of the whole-horizon energy per bit sum_t sum_i e_i / sum_t sum_i R_i "
                "(`energy_per_bit_horizon_J_per_bit`, the summary `horizon_energy_per_bit`; NaN in a file "
                "from before it was stored): the horizon's energy over its bits, where the time average "
                "weighs every sample's ratio alike (docs/model.md section 13). "
                "Each `ceiling_*` is 1 - E_floor / E_baseline "
                "for that saving's baseline: no policy can save more, because no policy's energy per bit "
                "lies below the floor E_floor = (P_u + a_e) / R_best (`energy_floor_J_per_bit`; "
                "docs/model.md section 13); its CI maps the baseline's CI by the delta method. "
                "`messages_per_uav_step` is the information the control reads (0 for the table, N - 1 "
                "for the Cucker-Smale flock, `control` cucker_smale). `saving_vs_flock_equal_collision` "
                "is 1 - E/E_flock against the flock interpolated along its varied key "
                "(`flock_value_equal_collision`) to this point's time-averaged collision fraction, the "
                "cheapest crossing over the flock families (`flock_variant`); NaN where no flock family "
                "brackets it. `flock_energy_equal_collision_ci95` treats the points as independent; the "
                "saving's CI pairs the replications (same random streams) and includes the uncertainty "
                "of the crossing.\n")
    return rows


SAVINGS = ("same_setting", "equal_collision", "matched", "same_setting_horizon", "matched_horizon")


def check_ceilings(rows):
    """Every saving against its ceiling: the lines that say whether each saving <= its ceiling,
    and whether any exceeds it beyond the combined 95% CIs (which would contradict the floor)."""
    checked, above, beyond = 0, [], []
    for r in rows:
        for kind in SAVINGS:
            s, c = r[f"saving_{kind}"], r[f"ceiling_{kind}"]
            if not (np.isfinite(s) and np.isfinite(c)):
                continue
            checked += 1
            if s > c:
                above.append(f"{r['point']} {kind}: saving {percent(s)} > ceiling {percent(c)}")
                ci = np.hypot(r[f"saving_{kind}_ci95"], r[f"ceiling_{kind}_ci95"])
                if s - c > ci:
                    beyond.append(above[-1])
    if checked == 0:
        return ["ceilings: no saving with a known floor to check"], True
    lines = [f"ceilings: every saving <= its ceiling ({checked} savings checked)" if not above else
             f"ceilings: {len(above)} of {checked} savings above their ceiling, "
             f"{len(beyond)} beyond the combined 95% CIs"]
    lines += ["     " + t for t in above]
    return lines, not beyond


def mf_std(p):
    """Standard deviation of the mean-field density over time [m] (line: x only)."""
    dens = p.density if p.density.ndim == 2 else p.density.sum(axis=2)
    w = dens / dens.sum(axis=1, keepdims=True)
    mu = (w * p.x).sum(axis=1)
    return np.sqrt(np.maximum((w * (p.x[None, :] - mu[:, None]) ** 2).sum(axis=1), 0.0))


def verdict(ok):
    return "holds" if ok else "does not hold"


def drift_then_spread(c):
    """The paper's claim 1 on a collision-fraction curve: it first rises (drifting together) by
    more than 0.01, peaks after t = 0, then falls by more than 0.01."""
    k = int(np.nanargmax(c))
    return k > 0 and c[k] > c[0] + 0.01 and c[-1] < c[k] - 0.01, k


def percent(x, ci=None):
    return "n/a" if not np.isfinite(x) else f"{100 * x:.2f}%" + ("" if ci is None else f" +- {100 * ci:.2f}")


def claim4(top, mf_rows, key):
    """The paper's claim 4 for one model: the saving against the w_e = 0 baseline at an equal
    time-averaged collision fraction, from the matched baseline when the sweep has one (else from
    the interpolation between the grid baselines), with the same-setting saving beside it; one line
    per MF point comparing the matched saving with the interpolated one where the grid brackets it."""
    def with_ceiling(row, kind):
        text = percent(row[f"saving_{kind}"], row[f"saving_{kind}_ci95"])
        if np.isfinite(row[f"saving_{kind}"]) and np.isfinite(row[f"ceiling_{kind}"]):
            text += f" (ceiling {percent(row[f'ceiling_{kind}'], row[f'ceiling_{kind}_ci95'])})"
        return text

    same = with_ceiling(top, "same_setting")
    interp = with_ceiling(top, "equal_collision")
    head = f"4. 55% energy saving against the w_e = 0 baseline at {short(key)}={top[key]:g}: "
    if not np.isfinite(top["saving_matched"]):
        lines = [head + f"at the same setting {same}; at an equal time-averaged collision fraction "
                 f"{interp} (interpolated between the grid baselines; summary.md; n/a: no baseline or "
                 "the baselines do not bracket it)"]
        if np.isfinite(top["saving_same_setting_horizon"]):
            lines.append("     of the whole-horizon energy per bit: at the same setting "
                         f"{with_ceiling(top, 'same_setting_horizon')}")
        return lines
    lines = [head + f"at an equal time-averaged collision fraction "
             f"{with_ceiling(top, 'matched')} (matched baseline, "
             f"tuned to the MF prediction); at the same setting {same} (summary.md)"]
    if np.isfinite(top["saving_matched_horizon"]):
        lines.append(f"     of the whole-horizon energy per bit: matched {with_ceiling(top, 'matched_horizon')}, "
                     f"at the same setting {with_ceiling(top, 'same_setting_horizon')}")
    for row in mf_rows:
        if not np.isfinite(row["saving_matched"]):
            continue
        ok = ""
        if np.isfinite(row["saving_equal_collision"]):
            d = abs(row["saving_matched"] - row["saving_equal_collision"])
            ok = "; agree within the CIs" if d <= np.hypot(row["saving_matched_ci95"],
                                                           row["saving_equal_collision_ci95"]) \
                else "; DIFFER beyond the CIs"
        lines.append(f"     {short(key)}={row[key]:g}: matched {with_ceiling(row, 'matched')} "
                     f"(baseline {row['matched_key']}={row['matched_value']:.4g}; simulated c {row['collision_time_avg']:.4f} +- "
                     f"{row['collision_time_avg_ci95']:.4f}, baseline {row['matched_collision_time_avg']:.4f} +- "
                     f"{row['matched_collision_ci95']:.4f}); interpolated {with_ceiling(row, 'equal_collision')}{ok}")
    return lines


def claims(points, key, rows, threshold):
    """The paper's four claims, each per model, with the numbers and the figure that shows it.
    Claims 1-2 are judged on the simulated swarm and on the mean-field prediction; claim 3 needs
    each step up in gamma to exceed the combined 95% CIs."""
    out = []
    for m in models_in(points):
        mf = mf_points(points, m)
        if not mf:
            continue
        out.append(f"== {MODEL_TITLES.get(m, m)}")
        parts, ok_sim, ok_mf = [], True, True
        for p in mf:
            c, _ = p.series["collision_fraction"]
            ok, k = drift_then_spread(c)
            ok_sim = ok_sim and ok
            line = f"{short(p.key)}={p.value:g}: simulated c(0)={c[0]:.3f}, max {c[k]:.3f} at {p.t[k]:.1f} s, c(T)={c[-1]:.3f}"
            if p.mf_collision is not None:
                okm, km = drift_then_spread(p.mf_collision)
                ok_mf = ok_mf and okm
                line += f"; MF c(0)={p.mf_collision[0]:.3f}, c(T)={p.mf_collision[-1]:.3f}"
            if p.density is not None:
                std = mf_std(p)
                line += f"; MF std {std[0]:.2f} -> {std[-1]:.2f} m"
            parts.append(line)
        out.append(f"1. UAVs first drift together, then spread: simulated {verdict(ok_sim)}, "
                   f"mean-field {verdict(ok_mf)} (fig2_density, fig3_collisions)")
        out += ["     " + t for t in parts]
        tb = [(p.value, time_below(p, threshold)) for p in mf]
        inf = [t if np.isfinite(t) else np.inf for _, t in tb]
        ok2 = len(tb) > 1 and np.isfinite(inf[-1]) and all(a >= b for a, b in zip(inf, inf[1:])) and inf[0] > inf[-1]
        out.append(f"2. collisions vanish sooner for a higher {short(key)}: {verdict(ok2)} (fig3_collisions); "
                   f"time until the simulated c < {threshold:g}: " +
                   ", ".join(f"{short(key)}={v:g}: {'never' if not np.isfinite(t) else f'{t:.1f} s'}" for v, t in tb))
        e = [(p.value,) + p.summaries["time_avg_energy_per_bit"][:2] for p in mf]
        ok3 = len(e) > 1 and all(b[1] - a[1] > np.hypot(a[2], b[2]) for a, b in zip(e, e[1:]))
        out.append(f"3. energy per bit is higher for a higher {short(key)}: {verdict(ok3)} (fig4_energy); "
                   "time-averaged sum e / sum R: " +
                   ", ".join(f"{short(key)}={v:g}: {x:.5g} +- {ci:.2g} J/bit" for v, x, ci in e))
        h = [(p.value,) + horizon(p)[:2] for p in mf]
        if all(np.isfinite(x) for _, x, _ in h):
            out.append("     whole-horizon sum_t sum e / sum_t sum R: " +
                       ", ".join(f"{short(key)}={v:g}: {x:.5g} +- {ci:.2g} J/bit" for v, x, ci in h))
        r = [row for row in rows if row["model"] == m and not row["baseline"] and row["control"] == "table"]
        top = max(r, key=lambda row: row[key]) if r else None
        if top is not None:
            out += claim4(top, r, key)
    out += flock_report(points, key)
    return "\n".join(out) + "\n"


def flock_report(points, key):
    """The Cucker-Smale families and each table point against them at an equal time-averaged
    collision fraction (along_family), with the information each reads; [] without a flock."""
    fl = flock_points(points)
    if not fl:
        return []
    out = ["== Cucker-Smale flock (sim.control: cucker_smale, full information)"]
    fams = {}
    for p in fl:
        fams.setdefault(p.variant, []).append(p)
    for variant, fam in fams.items():
        c = [q.summaries["time_avg_collision_fraction"][0] for q in fam]
        e = [q.summaries["time_avg_energy_per_bit"][0] for q in fam]
        out.append(f"     {flock_label(variant, fam)}: {short(fam[0].key)} = {fam[0].value:g} .. {fam[-1].value:g}, "
                   f"time-averaged collision fraction {min(c):.4f} .. {max(c):.4f}, "
                   f"energy per bit {min(e):.5g} .. {max(e):.5g} J/bit")
    out.append("5. the table against the flock at an equal time-averaged collision fraction (the flock "
               "interpolated along its varied key; summary.md):")
    for m in models_in(points):
        for p in mf_points(points, m):
            c_mean, c_ci, _ = p.summaries["time_avg_collision_fraction"]
            e_mean, e_ci, _ = p.summaries["time_avg_energy_per_bit"]
            head = (f"     {m} {short(key)}={p.value:g} (table, {p.messages:g} msgs/UAV-step): c {c_mean:.4f} +- "
                    f"{c_ci:.4f}, E {e_mean:.5g} +- {e_ci:.2g} J/bit")
            against = flock_at(points, p)
            if not against:
                out.append(head + "; no flock family flies its scenario")
            for variant, fam, cross, (lo, hi) in against:
                msgs = fam[0].messages
                if not cross:
                    out.append(head + f"; flock {variant} ({msgs:g} msgs/UAV-step): its collision fractions "
                               f"{lo:.4f} .. {hi:.4f} do not bracket c: no comparison at equal reliability")
                for x in cross:
                    e_at, e_at_ci, v, _ = x
                    sv, sv_ci = saving_along(p, x)
                    out.append(head + f"; flock {variant} at {short(fam[0].key)}={v:.3g} ({msgs:g} msgs/UAV-step): "
                               f"E {e_at:.5g} +- {e_at_ci:.2g} J/bit; the table saves {percent(sv, sv_ci)}")
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("sweep", help="sweep file written by `mfswarm sweep`")
    ap.add_argument("outdir", help="folder for the figures and the summary")
    ap.add_argument("--threshold", type=float, default=0.2,
                    help="collision-fraction threshold [-] for the time to fall below it (default 0.2: "
                         "on the paper's line the initial 0.25 cannot fall below ~0.02)")
    args = ap.parse_args()
    os.makedirs(args.outdir, exist_ok=True)
    points, key = load(args.sweep)
    groups = sorted({p.group for p in points if getattr(p, "group", None) is not None})
    ok = True
    if not groups:  # one key: the figures of the whole sweep
        ok = figures(points, key, args.outdir, args.threshold)
    for g in groups:  # a grid: the figures along `key` for each value of the other axes
        ok = figures([p for p in points if getattr(p, "group", None) == g], key,
                     os.path.join(args.outdir, g), args.threshold) and ok
    heat_maps(points, key, args.outdir)
    print(f"figures.py: {len(points)} points -> {args.outdir}")
    if not ok:
        sys.exit("figures.py: a saving exceeds its ceiling beyond the CIs: the energy-per-bit floor "
                 "is violated (docs/model.md section 13)")


def figures(points, key, outdir, threshold):
    """Figures 2-5, the summary and the claims of the points along one sweep key; False when a
    saving exceeds its ceiling beyond the CIs."""
    os.makedirs(outdir, exist_ok=True)
    fig2_density(points, key, outdir)
    fig3_collisions(points, key, outdir)
    fig4_energy(points, key, outdir)
    fig5_pareto(points, outdir)
    rows = summary(points, key, outdir, threshold)
    report = claims(points, key, rows, threshold)
    lines, ok = check_ceilings(rows)
    report += "\n".join(lines) + "\n"
    with open(os.path.join(outdir, "claims.txt"), "w") as f:
        f.write(report)
    print(report, end="")
    return ok


def heat_maps(points, key, outdir):
    """For a grid of two axes: grid_heatmap.{png,pdf}, the time-averaged collision fraction and
    energy per bit of every variant over the two axes (`key` across, the other axis up)."""
    on = [p for p in points if getattr(p, "coords", None) is not None]
    if not on or len(on[0].coords) != 2:
        return
    other = [k for k in on[0].coords if k != key][0]
    xs = sorted({p.coords[key] for p in on}, key=lambda v: p_sort(v))
    ys = sorted({p.coords[other] for p in on}, key=lambda v: p_sort(v))
    variants = list(dict.fromkeys(p.variant for p in on))
    metrics = (("time_avg_collision_fraction", "collision fraction [-]"),
               ("time_avg_energy_per_bit", "energy per bit [J/bit]"))
    fig, axes = plt.subplots(len(metrics), len(variants), figsize=(4.2 * len(variants), 3.4 * len(metrics)),
                             squeeze=False, constrained_layout=True)
    for j, v in enumerate(variants):
        mine = [p for p in on if p.variant == v]
        for i, (name, label) in enumerate(metrics):
            z = np.full((len(ys), len(xs)), np.nan)
            for p in mine:
                if name in p.summaries:
                    z[ys.index(p.coords[other]), xs.index(p.coords[key])] = p.summaries[name][0]
            ax = axes[i][j]
            im = ax.imshow(z, origin="lower", aspect="auto", cmap="viridis")
            ax.set_xticks(range(len(xs)), xs, fontsize=7)
            ax.set_yticks(range(len(ys)), ys, fontsize=7)
            ax.set_xlabel(key)
            ax.set_ylabel(other)
            ax.set_title(f"{v}: {label}", fontsize=8)
            fig.colorbar(im, ax=ax)
    fig.suptitle("Time-averaged metrics over the grid (one panel per variant)")
    save(fig, outdir, "grid_heatmap")


def p_sort(v):
    """Numbers by value, then names in order."""
    try:
        return (0, float(v), "")
    except ValueError:
        return (1, 0.0, v)


if __name__ == "__main__":
    main()
