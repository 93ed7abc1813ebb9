#!/usr/bin/python3
"""Plots columns of an mtsflow history (history.csv) against time, and their amplitude spectra.

Usage:
  plot_history.py HISTORY.csv --columns PATTERN [PATTERN ...] --out TIME.png [--spectrum SPEC.png]
                  [--max-frequency-hz F] [--title TEXT]

PATTERN is a shell-style pattern on column names without their unit (e.g. 'wing.xi_*').
Uses Debian's python3-matplotlib and python3-numpy (scripts/install-deps.sh installs them).
"""
import argparse
import csv
import fnmatch
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read_history(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        sys.exit(f"{path}: empty history")
    header, data = rows[0], np.array(rows[1:], dtype=float)
    if data.size == 0:
        sys.exit(f"{path}: the history has no rows")
    names = [h.split(" [")[0] for h in header]
    return names, header, data


def amplitude_spectrum(t, y):
    """One-sided amplitude spectrum of a uniformly sampled signal (mean removed, Hann window)."""
    dt = t[1] - t[0]
    y = (y - y.mean()) * np.hanning(len(y))
    amplitude = 2.0 * np.abs(np.fft.rfft(y)) / np.hanning(len(y)).sum()
    return np.fft.rfftfreq(len(y), dt), amplitude


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("history")
    p.add_argument("--columns", nargs="+", required=True)
    p.add_argument("--out", required=True)
    p.add_argument("--spectrum")
    p.add_argument("--max-frequency-hz", type=float, default=None)
    p.add_argument("--title", default="")
    a = p.parse_args()

    names, header, data = read_history(a.history)
    t = data[:, names.index("time_s")]
    chosen = [k for k, n in enumerate(names) if any(fnmatch.fnmatch(n, pat) for pat in a.columns)]
    if not chosen:
        sys.exit(f"{a.history}: no column matches {a.columns}; columns are {names}")

    fig, axes = plt.subplots(len(chosen), 1, sharex=True, figsize=(8, 1.8 * len(chosen) + 1))
    axes = np.atleast_1d(axes)
    for ax, k in zip(axes, chosen):
        ax.plot(t, data[:, k], lw=0.8)
        ax.set_ylabel(header[k], fontsize=8)
        ax.grid(alpha=0.3)
    axes[-1].set_xlabel("time [s]")
    axes[0].set_title(a.title)
    fig.tight_layout()
    fig.savefig(a.out, dpi=120)

    if a.spectrum:
        if len(t) < 8:
            sys.exit(f"{a.history}: too few rows ({len(t)}) for a spectrum")
        fig, ax = plt.subplots(figsize=(8, 4))
        for k in chosen:
            f, amp = amplitude_spectrum(t, data[:, k])
            ax.semilogy(f, amp + 1e-300, lw=0.8, label=header[k])
        if a.max_frequency_hz:
            ax.set_xlim(0, a.max_frequency_hz)
        ax.set_xlabel("frequency [Hz]")
        ax.set_ylabel("amplitude")
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=8)
        ax.set_title(a.title)
        fig.tight_layout()
        fig.savefig(a.spectrum, dpi=120)


if __name__ == "__main__":
    main()
