#!/usr/bin/python3
"""Plots of the ROM commands (mtsflow rom ...), from the CSV files they write.

Usage:
  plot_rom.py signal TRAINING.csv VERIFYING.csv --spectrum SPECTRUM.csv [--max-frequency-hz F]
              --out PNG
  plot_rom.py check CHECK.csv [--title TEXT] --out PNG
  plot_rom.py flutter FLUTTER.csv [--flutter-q Q] [--title TEXT] --out PNG

signal: the 3211 training inputs xi_j(t), the verifying free vibration, and the training amplitude
spectra (log scale) with the band limit. check: each generalized force measured and predicted by
the ROM. flutter: damping ratio and frequency of every pole versus dynamic pressure.
Uses Debian's python3-matplotlib and python3-numpy (scripts/install-deps.sh installs them).
"""
import argparse
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if len(rows) < 2:
        sys.exit(f"{path}: no data rows")
    names = [h.split(" [")[0] for h in rows[0]]
    return names, np.array(rows[1:], dtype=float)


def columns(names, data, prefix):
    return [(n, data[:, k]) for k, n in enumerate(names) if n.startswith(prefix)]


def plot_signal(a):
    names, train = read_csv(a.csv)
    vnames, verify = read_csv(a.second)
    snames, spec = read_csv(a.spectrum)
    fig, axes = plt.subplots(3, 1, figsize=(8, 9))
    t = train[:, names.index("time_s")]
    for n, y in columns(names, train, "xi_"):
        axes[0].plot(t, y, lw=0.8, label=n)
    axes[0].set_title("3211 training signal")
    tv = verify[:, vnames.index("time_s")]
    for n, y in columns(vnames, verify, "xi_"):
        axes[1].plot(tv, y, lw=0.8, label=n)
    axes[1].set_title("free-vibration verifying signal")
    for ax in axes[:2]:
        ax.set_xlabel("time [s]")
        ax.set_ylabel("xi [kg^0.5]")
    f = spec[:, 0]
    for n, y in columns(snames, spec, "amplitude_"):
        axes[2].semilogy(f[1:], y[1:] + 1e-300, lw=0.8, label=n)
    if a.max_frequency_hz:
        axes[2].axvline(a.max_frequency_hz, color="k", ls="--", lw=0.8, label="band limit")
        axes[2].set_xlim(0, 3 * a.max_frequency_hz)
    axes[2].set_xlabel("frequency [Hz]")
    axes[2].set_ylabel("amplitude")
    axes[2].set_title("amplitude spectra of the training signal")
    for ax in axes:
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(a.out, dpi=120)


def plot_check(a):
    names, data = read_csv(a.csv)
    t = data[:, names.index("time_s")]
    measured = [n for n in names if n.startswith("fa_") and not n.endswith("_rom")]
    fig, axes = plt.subplots(len(measured), 1, sharex=True, figsize=(8, 1.8 * len(measured) + 1))
    axes = np.atleast_1d(axes)
    for ax, n in zip(axes, measured):
        ax.plot(t, data[:, names.index(n)], lw=1.6, label="samples")
        ax.plot(t, data[:, names.index(n + "_rom")], "--", lw=0.9, label="ROM")
        ax.set_ylabel(n, fontsize=8)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7)
    axes[0].set_title(a.title)
    axes[-1].set_xlabel("time [s]")
    fig.tight_layout()
    fig.savefig(a.out, dpi=120)


def plot_flutter(a):
    names, data = read_csv(a.csv)
    q = data[:, 0]
    freq = columns(names, data, "frequency_hz_")
    damp = columns(names, data, "damping_")
    fig, axes = plt.subplots(2, 1, sharex=True, figsize=(8, 7))
    for (_, f), (_, z) in zip(freq, damp):
        oscillatory = f > 1e-6
        if not oscillatory.any():
            continue
        axes[0].plot(q[oscillatory], z[oscillatory], ".", ms=2)
        axes[1].plot(q[oscillatory], f[oscillatory], ".", ms=2)
    axes[0].axhline(0.0, color="k", lw=0.8)
    axes[0].set_ylim(-0.3, 0.1)
    axes[0].set_ylabel("damping ratio")
    axes[1].set_ylabel("frequency [Hz]")
    axes[1].set_xlabel("dynamic pressure [Pa]")
    if a.flutter_q:
        for ax in axes:
            ax.axvline(a.flutter_q, color="r", ls="--", lw=0.8)
    axes[0].set_title(a.title)
    for ax in axes:
        ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(a.out, dpi=120)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("kind", choices=["signal", "check", "flutter"])
    p.add_argument("csv")
    p.add_argument("second", nargs="?")
    p.add_argument("--spectrum")
    p.add_argument("--max-frequency-hz", type=float)
    p.add_argument("--flutter-q", type=float)
    p.add_argument("--title", default="")
    p.add_argument("--out", required=True)
    a = p.parse_args()
    if a.kind == "signal":
        if not a.second or not a.spectrum:
            sys.exit("signal: give TRAINING.csv VERIFYING.csv --spectrum SPECTRUM.csv")
        plot_signal(a)
    elif a.kind == "check":
        plot_check(a)
    else:
        plot_flutter(a)


if __name__ == "__main__":
    main()
