#!/usr/bin/python3
"""R-bar and the policy for a user layout of one's own: two hotspots of users on the line, a
dense one and a wide one. R-bar (the expected rate averaged over the users, mfswarm.channel) is
drawn over x beside the table's own expected_rate, then the solved control v*(t, x) and the
mean-field density m(t, x) under it.

    PYTHONPATH=build/python /usr/bin/python3 examples/layout_policy.py [--quick] [-o layout.png]

--quick solves a 10 s horizon on 1 m cells (seconds); without it the paper's 40 s on 0.5 m.
"""
import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import mfswarm  # noqa: E402

LAYOUT = {
    "geometry": {"altitude": 25.0, "num_uavs": 50},
    "users": {"hotspots": [
        {"center_x": 90.0, "shape": "uniform", "extent": 20.0, "share": 0.7},
        {"center_x": 220.0, "shape": "gaussian", "std": 12.0, "share": 0.3},
    ]},
    "wind": {"mean_x": -1.0},
    "costs": {"congestion": "gust"},
}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="10 s on 1 m cells")
    ap.add_argument("-o", "--output", default="layout.png", help="the figure (PNG)")
    args = ap.parse_args()
    config = mfswarm.load_config(LAYOUT, {"time.horizon": 10.0, "mfg.dx": 1.0}
                                 if args.quick else None)
    x = np.linspace(config["geometry.x_min"], config["geometry.x_max"], 601)
    rbar = mfswarm.channel.user_averaged_rate(config, x)
    policy = mfswarm.solve(config)
    print(f"{policy}; R_best {policy.rate_best / 1e6:.3f} Mbit/s, R-bar from "
          f"{rbar.min() / 1e6:.3f} to {rbar.max() / 1e6:.3f} Mbit/s")

    fig, axes = plt.subplots(1, 3, figsize=(13.5, 3.6))
    axes[0].plot(x, rbar / 1e6, label="mfswarm.channel.user_averaged_rate")
    axes[0].plot(policy.x, policy.expected_rate / 1e6, ":", label="policy.expected_rate")
    axes[0].axhline(policy.rate_best / 1e6, color="gray", linewidth=0.8, label="R_best")
    axes[0].set_xlabel("x [m]")
    axes[0].set_ylabel("R-bar [Mbit/s]")
    axes[0].legend(fontsize=7)
    ds = policy.to_xarray()  # the table's own memory, with the policy file's names
    ds.velocity.plot(ax=axes[1], x="x", y="time", cmap="RdBu_r", robust=True)
    axes[1].set_title("control v*(t, x) [m/s]", fontsize=9)
    ds.density.plot(ax=axes[2], x="x", y="time", cmap="viridis")
    axes[2].set_title("mean-field density m(t, x) [1/m]", fontsize=9)
    fig.tight_layout()
    fig.savefig(args.output, dpi=130, bbox_inches="tight")
    print(f"-> {args.output}")


if __name__ == "__main__":
    main()
