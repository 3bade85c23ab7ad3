#!/usr/bin/python3
"""Reference values of the 3GPP TR 36.777 Annex B UMa-AV and RMa-AV channels for mfswarm's tests.

Computed from the published formulas (docs/model.md section 4), independently of mfswarm's C++
code, with numpy in double precision. Writes one CSV to stdout:

    scripts/channel_reference.py uma_av > tests/data/channel_uma_av_vectors.csv
    scripts/channel_reference.py rma_av > tests/data/channel_rma_av_vectors.csv

The link is the paper's (fc = 2 GHz, Pu = 23 dBm, N0 = -173 dBm/Hz, B = 20 MHz / 100 UAVs =
200 kHz, users on the ground; src/config/defaults.cpp), at unit gain g = 1 and without
shadowing, so no exponential integral is needed. Values are printed with 12 significant digits.
"""
import datetime
import sys

import numpy as np

FC_GHZ = 2.0
PU_W = 10.0 ** (23.0 / 10.0) / 1e3  # 23 dBm
N0_W_PER_HZ = 10.0 ** (-173.0 / 10.0) / 1e3  # -173 dBm/Hz
B_HZ = 20e6 / 100
H_USER = 0.0
FS_1M = 20.0 * np.log10(40.0 * np.pi * FC_GHZ / 3.0)  # free space at 1 m [dB]


def los_probability(d2d, d1, p1):
    """Table B-1: 1 up to d1, then d1/d2D + exp(-d2D/p1) (1 - d1/d2D)."""
    if d2d <= d1:
        return 1.0
    return d1 / d2d + np.exp(-d2d / p1) * (1.0 - d1 / d2d)


def uma_av(h, d2d, d3d):
    lh, ld = np.log10(h), np.log10(d3d)
    los = 28.0 + 22.0 * ld + 20.0 * np.log10(FC_GHZ)
    nlos = -17.5 + (46.0 - 7.0 * lh) * ld + FS_1M
    p = 1.0 if h > 100.0 else los_probability(d2d, max(460.0 * lh - 700.0, 18.0),
                                              4300.0 * lh - 3800.0)
    return los, nlos, p, 4.64 * np.exp(-0.0066 * h), 6.0


def rma_av(h, d2d, d3d):
    lh, ld = np.log10(h), np.log10(d3d)
    los = max(23.9 - 1.8 * lh, 20.0) * ld + FS_1M
    nlos = max(los, -12.0 + (35.0 - 5.3 * lh) * ld + FS_1M)
    p = 1.0 if h > 40.0 else los_probability(d2d, max(1350.8 * lh - 1602.0, 18.0),
                                             max(15021.0 * lh - 16053.0, 1000.0))
    return los, nlos, p, 4.2 * np.exp(-0.0046 * h), 6.0


# Heights on both sides of every branch (P_LOS = 1 above 100 m / 40 m; RMa's max(.., 20) at
# 146.8 m); distances from 0 to the model's limit, around d1 = 18 m and the larger d1 of low h.
MODELS = {
    "uma_av": ("UMa-AV", uma_av, [22.6, 50.0, 99.9, 100.0, 100.1, 300.0],
               [0.0, 10.0, 17.9, 18.1, 50.0, 100.0, 150.0, 219.0, 221.0, 500.0, 1000.0, 2500.0,
                4000.0]),
    "rma_av": ("RMa-AV", rma_av, [10.1, 25.0, 39.9, 40.0, 40.1, 146.0, 148.0, 300.0],
               [0.0, 10.0, 17.9, 18.1, 100.0, 286.0, 287.0, 560.0, 561.0, 1000.0, 3000.0, 6000.0,
                10000.0]),
}


def rate(pl_db):
    snr = PU_W * 10.0 ** (-pl_db / 10.0) / (N0_W_PER_HZ * B_HZ)
    return B_HZ * np.log2(1.0 + snr)


def main():
    if len(sys.argv) != 2 or sys.argv[1] not in MODELS:
        sys.exit("usage: scripts/channel_reference.py {" + ",".join(MODELS) + "}")
    key = sys.argv[1]
    name, model, heights, distances = MODELS[key]
    out = sys.stdout
    out.write(f"# 3GPP TR 36.777 {name} reference values (Annex B, Tables B-1 and B-2, as in "
              "docs/model.md section 4),\n")
    out.write("# used by tests/channel_path_loss_test.cpp. Columns: UAV height [m], horizontal "
              "and 3-D UAV-user\n")
    out.write("# distances [m], LOS and NLOS path loss [dB], LOS probability [-], LOS and NLOS "
              "rate at g = 1 without\n")
    out.write("# shadowing [bit/s], `3gpp` shadowing stds LOS and NLOS [dB]. Link: fc = 2 GHz, "
              "Pu = 23 dBm,\n")
    out.write("# N0 = -173 dBm/Hz, B = 200 kHz, user at 0 m. 12 significant digits.\n")
    out.write(f"# Produced by: scripts/channel_reference.py {key} "
              f"(Debian /usr/bin/python3, numpy {np.__version__}), {datetime.date.today().isoformat()}.\n")
    out.write("h_m,d2d_m,d3d_m,pl_los_db,pl_nlos_db,p_los,rate_los_bps,rate_nlos_bps,"
              "sigma_los_db,sigma_nlos_db\n")
    for h in heights:
        for d in distances:
            d3d = np.sqrt(d * d + (h - H_USER) ** 2)
            los, nlos, p, s_los, s_nlos = model(h, d, d3d)
            row = [h, d, d3d, los, nlos, p, rate(los), rate(nlos), s_los, s_nlos]
            out.write(",".join(f"{float(v):.12g}" for v in row) + "\n")


if __name__ == "__main__":
    main()
