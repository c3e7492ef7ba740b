#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""The measured tables of docs/simulate.md: `ghpf simulate --json` on the depot, a white-noise map
and the Jacksboro terrain, for a few kick sizes, printed as markdown. From the repository root:

    OMP_NUM_THREADS=1 python3 scripts/simulate_table.py [--trials 100] [--work out/simulate]
"""
import argparse
import json
import os
import subprocess

def ghpf():
    return os.environ.get("GHPF", "build/release/apps/ghpf")


def run(args):
    return subprocess.run([ghpf()] + args, check=True, capture_output=True, text=True).stdout


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--trials", type=int, default=100)
    ap.add_argument("--work", default="out/simulate")
    a = ap.parse_args()
    os.makedirs(a.work, exist_ok=True)
    noise = os.path.join(a.work, "noise17.npy")
    run(["map", "noise", "--size", "100,75", "--seed", "17", "--low", "0.05", "--high", "1",
         "--out", noise])
    depot = ["--map", "maps/depot/depot.yaml", "--start", "2,2", "--goal", "27.5,12.5"]
    noise_problem = ["--map", noise, "--start-cell", "3,3", "--goal-cell", "96,71"]
    jacksboro = ["--map", "maps/jacksboro/jacksboro.yaml", "--start", "4500,23500",
                 "--goal", "27700,2600"]
    cases = [
        ("depot", depot, ["--kick-size", "0.1", "--kick-rate", "0.5"]),
        ("depot", depot, ["--kick-size", "0.3", "--kick-rate", "0.2"]),
        ("depot", depot, ["--kick-size", "0.3", "--kick-rate", "0.2", "--drift",
                          "uniform:0.1,0"]),
        ("noise 100x75", noise_problem, ["--kick-size", "2", "--kick-rate", "0.05"]),
        ("noise 100x75", noise_problem, ["--kick-size", "5", "--kick-rate", "0.05"]),
        ("jacksboro", jacksboro, ["--kick-size", "300", "--kick-rate", "0.0005"]),
        ("jacksboro", jacksboro, ["--kick-size", "900", "--kick-rate", "0.0005"]),
    ]
    print("| map | disturbance | agent | success | time s | deviation mean / max m | "
          "risk m | collision | left map | stuck | time out |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for name, problem, extra in cases:
        doc = json.loads(run(["simulate"] + problem + extra +
                             ["--trials", str(a.trials), "--astar", "--json"]))
        k = doc["kicks"]
        what = f"kicks {k['size']} m at {k['rate']}/m"
        if doc["drift"]:
            what += f", drift {doc['drift']}"
        for i, ag in enumerate(doc["agents"]):
            o = ag["outcomes"]
            t = ag["mean_time_s"]
            r = ag["mean_risk_m"]
            print(f"| {name if i == 0 else ''} | {what if i == 0 else ''} | {ag['name']} | "
                  f"{ag['success_rate']:.2f} | {'-' if t is None else f'{t:.1f}'} | "
                  f"{ag['mean_deviation_m']:.2f} / {ag['max_deviation_m']:.2f} | "
                  f"{'-' if r is None else f'{r:.1f}'} | {o['collision']} | {o['left_map']} | "
                  f"{o['stuck']} | {o['time_out']} |")


if __name__ == "__main__":
    main()
