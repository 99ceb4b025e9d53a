#!/usr/bin/env python3
"""Compare the relative errors (paper Eq. 32) of two sweeps of the same grid.

    scripts/compare-sweeps.py A/errors.csv B/errors.csv [--subset START_UTC_PREFIX]

Rows are matched on (ltan_h, start_utc, law, model, metric). Prints, per law and model, the
largest and the median |eps_A - eps_B| in percentage points, the worst row, and the number of rows
that are in one file only. Exit status 1 if no row matches. Used in the README to check
paper-fig3-fast.toml against paper-fig3.toml (0.05 pp).
"""
import argparse
import csv
import statistics
import sys


def load(path, subset):
    with open(path, newline="") as f:
        rows = {}
        for r in csv.DictReader(f):
            if subset and not r["start_utc"].startswith(subset):
                continue
            key = (float(r["ltan_h"]), r["start_utc"], r["law"], r["model"], r["metric"])
            rows[key] = float(r["eps_rel_percent"])
        return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("a")
    ap.add_argument("b")
    ap.add_argument("--subset", default="", help="only start dates beginning with this (e.g. 2023-01)")
    args = ap.parse_args()
    a, b = load(args.a, args.subset), load(args.b, args.subset)
    common = sorted(set(a) & set(b))
    if not common:
        print(f"compare-sweeps: no row of {args.a} matches one of {args.b}", file=sys.stderr)
        return 1
    groups = {}
    for k in common:
        groups.setdefault((k[2], k[3]), []).append((abs(a[k] - b[k]), k))
    print(f"{len(common)} matched rows ({len(set(a) ^ set(b))} in one file only)")
    print(f"{'law':20s} {'model':10s} {'max |d| pp':>11s} {'median pp':>10s}  worst row (LTAN h, start): A % vs B %")
    worst_all = 0.0
    for (law, model), diffs in sorted(groups.items()):
        d, k = max(diffs)
        worst_all = max(worst_all, d)
        med = statistics.median(x for x, _ in diffs)
        print(f"{law:20s} {model:10s} {d:11.4f} {med:10.2e}  {k[0]:5.2f} {k[1][:10]}: {a[k]:.4f} vs {b[k]:.4f}")
    print(f"largest difference over all rows: {worst_all:.4f} percentage points")
    return 0


if __name__ == "__main__":
    sys.exit(main())
