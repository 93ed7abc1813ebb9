#!/usr/bin/env python3
"""Observed order of accuracy in the physical time step from unsteady run histories.

Usage: temporal_order.py [--column cl] [--plot out.png] [--table out.csv] H_1 H_2 ... H_n

H_k are history.csv files of the same case run with physical steps dt_1 > dt_2 > ... (each
halving the previous one). The column is compared at the times of the coarsest run (which every
finer run also reaches). With d_k = max_t |y_k(t) - y_(k+1)(t)| (the change from one level to
the next, over the times >= --from), the observed order is p_k = log2(d_k / d_(k+1)); second order gives p -> 2. A Richardson
estimate of the finest run's error, d_(n-1) / (2^p - 1), is printed as well.
"""
import argparse
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path, column):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    head = [h.split(" ")[0] for h in rows[0]]
    if "time_s" not in head or column not in head:
        sys.exit(f"{path}: expected columns time_s and {column}, found {', '.join(head)}")
    it, iy = head.index("time_s"), head.index(column)
    return [(float(r[it]), float(r[iy])) for r in rows[1:] if r]


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("histories", nargs="+")
    p.add_argument("--column", default="cl")
    p.add_argument("--plot")
    p.add_argument("--table")
    p.add_argument("--from", dest="start", type=float, default=0.0,
                   help="compare only at times >= this (s), e.g. after a start-up transient")
    a = p.parse_args()
    if len(a.histories) < 3:
        sys.exit("need at least three histories (two changes give one observed order)")
    runs = [read(h, a.column) for h in a.histories]
    steps = [r[1][0] - r[0][0] for r in runs]
    for k in range(1, len(steps)):
        if abs(steps[k - 1] / steps[k] - 2.0) > 1e-6:
            sys.exit(f"{a.histories[k]}: its step {steps[k]:.6g} s is not half of {steps[k-1]:.6g} s")
    coarse = runs[0]

    def at(run, t):
        best = min(run, key=lambda x: abs(x[0] - t))
        if abs(best[0] - t) > 1e-9 * max(1.0, abs(t)):
            sys.exit(f"a finer run does not reach t = {t:.9g} s")
        return best[1]

    times = [t for t, _ in coarse[1:] if t >= a.start - 1e-12]
    if not times:
        sys.exit(f"no time of the coarsest run is >= {a.start} s")
    values = [[at(r, t) for t in times] for r in runs]
    changes = [max(abs(x - y) for x, y in zip(values[k], values[k + 1])) for k in range(len(runs) - 1)]
    lines = ["dt_s,change_to_next_level,observed_order"]
    print(f"{'dt [s]':>14} {'max change to next':>20} {'observed order':>16}")
    for k, d in enumerate(changes):
        order = math.log2(changes[k - 1] / d) if k > 0 and d > 0 else float("nan")
        print(f"{steps[k]:14.6g} {d:20.6e} {order:16.3f}")
        lines.append(f"{steps[k]:.9g},{d:.9e},{order:.6f}")
    if changes[-1] > 0 and changes[-2] > 0:
        p_last = math.log2(changes[-2] / changes[-1])
        if p_last > 0:
            print(f"Richardson estimate of the finest run's error: {changes[-1] / (2**p_last - 1):.3e}")
    if a.table:
        with open(a.table, "w") as f:
            f.write("\n".join(lines) + "\n")
    if a.plot:
        fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 4))
        for r, dt in zip(runs, steps):
            ax1.plot([x[0] for x in r], [x[1] for x in r], label=f"dt = {dt:.4g} s")
        ax1.set_xlabel("t [s]")
        ax1.set_ylabel(a.column)
        ax1.legend()
        ax1.grid(True)
        ax2.loglog(steps[:-1], changes, "o-", label="max change to the next level")
        ref = [changes[-1] * (s / steps[-2]) ** 2 for s in steps[:-1]]
        ax2.loglog(steps[:-1], ref, "k--", label="slope 2")
        ax2.set_xlabel("physical step dt [s]")
        ax2.set_ylabel(f"max |{a.column}(dt) - {a.column}(dt/2)|")
        ax2.legend()
        ax2.grid(True, which="both")
        fig.tight_layout()
        fig.savefig(a.plot, dpi=110)


if __name__ == "__main__":
    main()
