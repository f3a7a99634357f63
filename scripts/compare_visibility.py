#!/usr/bin/env python3
"""Compares vigil's visibility-query benchmark with the TriVis anchor measured on this machine class.

Usage: scripts/compare_visibility.py BENCH_JSON ANCHOR_RESULTS_CSV
  BENCH_JSON          output of bm_visibility --benchmark_out=... (with repetitions: medians are used)
  ANCHOR_RESULTS_CSV  ../shared/anchors/visibility/results.csv
Prints a Markdown table: microseconds per query, ours and TriVis's (median over its runs), their
ratio per map, and the geometric mean of the ratios over the Iron Harvest maps.
"""
import csv
import json
import math
import statistics
import sys
from collections import defaultdict

METRICS = {"inf": "unl_total_us", "5": "d5_lim24_total_us", "2": "d2_lim24_total_us"}


def ours(path):
    data = json.load(open(path))
    times = defaultdict(list)
    for b in data["benchmarks"]:
        name = b.get("run_name", b["name"])
        if not name.startswith("visibility/"):
            continue
        if b.get("run_type") == "aggregate" and b.get("aggregate_name") != "median":
            continue
        _, mapname, d = name.split("/")[:3]
        scale = {"ns": 1e-3, "us": 1.0, "ms": 1e3}[b["time_unit"]]
        times[(mapname.replace("_smoothed", ""), d.split("=")[1])].append(b["real_time"] * scale)
    return {k: statistics.median(v) for k, v in times.items()}


def anchor(path):
    values = defaultdict(list)
    for row in csv.DictReader(open(path)):
        if row["program"] != "trivis":
            continue
        for d, metric in METRICS.items():
            if row["metric"] == metric:
                values[(row["map"].replace("_smoothed", ""), d)].append(float(row["value"]))
    return {k: statistics.median(v) for k, v in values.items()}


def main():
    mine, theirs = ours(sys.argv[1]), anchor(sys.argv[2])
    maps = sorted({m for m, _ in mine})
    print("| map | d | vigil µs | TřiVis µs | ratio |")
    print("|---|---|---:|---:|---:|")
    ratios = defaultdict(list)
    for m in maps:
        for d in ("inf", "5", "2"):
            if (m, d) not in mine or (m, d) not in theirs:
                continue
            r = mine[(m, d)] / theirs[(m, d)]
            if m not in ("dense", "potholes"):
                ratios[d].append(r)
            print(f"| {m} | {d} | {mine[(m, d)]:.2f} | {theirs[(m, d)]:.2f} | {r:.2f} |")
    print()
    for d in ("inf", "5", "2"):
        if ratios[d]:
            g = math.exp(sum(map(math.log, ratios[d])) / len(ratios[d]))
            print(f"geometric mean of vigil/TřiVis over {len(ratios[d])} Iron Harvest maps, d = {d}: {g:.2f}")


if __name__ == "__main__":
    main()
