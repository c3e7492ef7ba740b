#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""The heading-drift differential of Fig. 22 / 25 from `ghpf plan --drift-profile P.csv`.

Usage: plot_drift_profile.py P.csv OUT.png [--title TEXT] [--no-blind]

Plots heading minus drift angle (radians, wrapped to (-pi, pi]) against arc length for the
drift-aware path (red) and the drift-blind one (orange, dashed), with the energy-harvesting zone
|difference| < pi/2 shaded. Needs matplotlib (Debian: python3-matplotlib).
"""
import argparse
import csv
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    series = {"aware": ([], []), "blind": ([], [])}
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            if row["difference_rad"] == "":
                continue  # no drift there: no angle
            s, d = series[row["path"]]
            s.append(float(row["s_m"]))
            d.append(float(row["difference_rad"]))
    return series


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("profile")
    ap.add_argument("out")
    ap.add_argument("--title", default="heading - drift angle along the path")
    ap.add_argument("--no-blind", action="store_true")
    args = ap.parse_args()
    series = read(args.profile)
    fig, ax = plt.subplots(figsize=(4.8, 2.6), dpi=100)
    ax.axhspan(-math.pi / 2, math.pi / 2, color="#d8f0d8", label="harvesting zone")
    if not args.no_blind:
        s, d = series["blind"]
        ax.plot(s, d, color="#ff9600", lw=1.2, ls="--", label="drift-blind")
    s, d = series["aware"]
    ax.plot(s, d, color="#e61e23", lw=1.6, label="drift-aware")
    ax.set_ylim(-math.pi, math.pi)
    ax.set_yticks([-math.pi, -math.pi / 2, 0, math.pi / 2, math.pi])
    ax.set_yticklabels(["-π", "-π/2", "0", "π/2", "π"])
    ax.set_xlabel("arc length s (m)")
    ax.set_title(args.title, fontsize=9)
    ax.legend(fontsize=7, loc="lower right")
    fig.tight_layout()
    fig.savefig(args.out)


if __name__ == "__main__":
    main()
