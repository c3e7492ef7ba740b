#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Sharper paths: risk and length of the GHPF path for gamma in {1, 2, 4, 8} against gamma = 1.

Runs build/release/apps/ghpf (or $GHPF) on the demo maps, a white-noise map and blurred MovingAI
maps, and prints the markdown table of docs/benchmarks.md ("Sharper paths: gamma"). Risk is
eq. (5) on the user's P in every row (never on P^gamma). Usage, from the repository root:

    OMP_NUM_THREADS=1 python3 scripts/gamma_table.py [--count 8] [--work out/gamma]
"""
import argparse
import json
import os
import statistics
import subprocess
import sys

GAMMAS = [1, 2, 4, 8]
M = "../shared/data/movingai"


def ghpf():
    return os.environ.get("GHPF", "build/release/apps/ghpf")


def run(args):
    out = subprocess.run([ghpf()] + args, check=True, capture_output=True, text=True)
    return out.stdout


def plan_rows(name, args):
    """One problem: (length, risk, min P) per gamma from `ghpf plan --json`."""
    rows = {}
    for g in GAMMAS:
        doc = json.loads(run(["plan"] + args + ["--gamma", str(g), "--json"]))
        rows[g] = [(doc["length_m"], doc["risk"], doc["min_fitness"])]
    return name, rows


def bench_rows(name, map_file, scen, count, blur, work):
    """Problems of a .scen: per gamma, the GHPF (length, risk, min P) of each problem, in order."""
    rows = {}
    for g in GAMMAS:
        jsonl = os.path.join(work, f"{os.path.basename(map_file)}_gamma{g}.jsonl")
        run(["bench", "movingai", map_file, scen, "--count", str(count), "--blur", str(blur),
             "--gamma", str(g), "--jsonl", jsonl])
        with open(jsonl) as f:
            recs = [json.loads(line) for line in f if line.startswith("{")]
        recs = [r for r in recs if r.get("planner") == "ghpf" and "problem" in r]
        rows[g] = [(r["length"], r["risk"], r["min_fitness"]) if r["ok"] else None for r in recs]
    return name, rows


def ratios(rows, g, k):
    """Median over problems of the value at gamma g over the value at gamma 1 (k: 0 length,
    1 risk), and the fraction of problems where it went down."""
    out = []
    for a, b in zip(rows[1], rows[g]):
        if a is None or b is None or not a[k] or a[k] != a[k] or b[k] is None:
            continue
        out.append(b[k] / a[k])
    if not out:
        return float("nan"), float("nan")
    return statistics.median(out), sum(1 for r in out if r < 1.0) / len(out)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--count", type=int, default=8, help="problems per MovingAI map")
    ap.add_argument("--work", default="out/gamma", help="folder for the generated noise map")
    a = ap.parse_args()
    os.makedirs(a.work, exist_ok=True)
    noise = os.path.join(a.work, "noise17.npy")
    run(["map", "noise", "--size", "100,75", "--seed", "17", "--low", "0.05", "--high", "1",
         "--out", noise])
    problems = [
        plan_rows("jacksboro (demo)", ["--map", "maps/jacksboro/jacksboro.yaml",
                                       "--start", "4500,23500", "--goal", "27700,2600"]),
        plan_rows("depot", ["--map", "maps/depot/depot.yaml", "--start", "2,2",
                            "--goal", "27.5,12.5"]),
        plan_rows("noise 100x75 (seed 17, P in [0.05, 1])",
                  ["--map", noise, "--start-cell", "3,3", "--goal-cell", "96,71"]),
        bench_rows("dao/den312d, blur 2", f"{M}/maps/dao/den312d.map",
                   f"{M}/scenarios/dao/den312d.map.scen", a.count, 2, a.work),
        bench_rows("dao/arena, blur 2", f"{M}/maps/dao/arena.map",
                   f"{M}/scenarios/dao/arena.map.scen", a.count, 2, a.work),
        bench_rows("cities/Berlin_0_256, blur 2", f"{M}/maps/cities/Berlin_0_256.map",
                   f"{M}/scenarios/cities/Berlin_0_256.map.scen", a.count, 2, a.work),
    ]
    print("| map | problems | gamma | length / gamma 1 | risk / gamma 1 | risk lower in | "
          "min P (median) |")
    print("|---|---|---|---|---|---|---|")
    for name, rows in problems:
        n = sum(1 for r in rows[1] if r is not None)
        for g in GAMMAS:
            lr, _ = ratios(rows, g, 0)
            rr, better = ratios(rows, g, 1)
            min_p = statistics.median([r[2] for r in rows[g] if r is not None])
            label = name if g == 1 else ""
            count = str(n) if g == 1 else ""
            print(f"| {label} | {count} | {g} | {lr:.3f} | {rr:.3f} | {100 * better:.0f} % | "
                  f"{min_p:.3f} |")
    sys.stdout.flush()


if __name__ == "__main__":
    main()
