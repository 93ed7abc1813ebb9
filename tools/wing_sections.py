#!/usr/bin/python3
"""Cp and skin friction along chordwise sections of the AGARD 445.6 wing from surface_wing.vtp.

Picks the wall points of a run's surface_wing.vtp that lie on a spanwise station (|y - y0| below
--tolerance; on the structured wing surface of the layered grids the stations are mesh lines,
docs/geometry.md), orders them by x/c on the upper (z >= 0) and lower sides, and prints or plots
Cp and the streamwise skin friction cf_x. The planform is the AGARD wing's (root chord 0.5587 m,
tip chord 0.3682 m, semi-span 0.762 m, tip leading edge x = 0.8094 m). The flat-plate line is
the turbulent estimate 0.0576 Re_x^(-1/5) with the compressibility factor 0.93 (adiabatic wall,
Mach 0.7), Re_x on the local distance from the leading edge; a guide, not a reference.

    tools/wing_sections.py RUN/surface_wing.vtp [--stations 0 0.381 0.658] [--plot out.png]
                           [--table] [--reynolds 1.58e6 --reynolds-length 0.5587]
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plate_blasius import read_vtk_xml  # noqa: E402

ROOT_CHORD, TIP_CHORD, SEMI_SPAN, TIP_LE_X = 0.5587, 0.3682, 0.762, 0.8094


def section(data, y0, tolerance):
    """x/c, Cp, cf_x of the upper and lower sides at station y0, each ordered by x/c."""
    p = data['Points']
    on = np.abs(p[:, 1] - y0) < tolerance
    if not on.any():
        raise SystemExit('no wall point within %g m of y = %g' % (tolerance, y0))
    xle = y0 / SEMI_SPAN * TIP_LE_X
    c = ROOT_CHORD - y0 / SEMI_SPAN * (ROOT_CHORD - TIP_CHORD)
    xc = (p[on, 0] - xle) / c
    cp, cf = data['cp'][on], data['skin_friction'][on, 0]
    sides = {}
    for name, mask in (('upper', p[on, 2] >= 0.0), ('lower', p[on, 2] <= 0.0)):
        o = np.argsort(xc[mask])
        sides[name] = (xc[mask][o], cp[mask][o], cf[mask][o])
    return c, sides


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('surface', help="a run's surface_wing.vtp")
    ap.add_argument('--stations', type=float, nargs='+', default=[0.0, 0.381, 0.658])
    ap.add_argument('--tolerance', type=float, default=1e-4, help='station half-width [m]')
    ap.add_argument('--plot', help='PNG: Cp and cf_x against x/c')
    ap.add_argument('--table', action='store_true', help='print x/c, Cp, cf_x at a few stations')
    ap.add_argument('--reynolds', type=float, default=1.58e6)
    ap.add_argument('--reynolds-length', type=float, default=0.5587)
    args = ap.parse_args()
    data = read_vtk_xml(args.surface)
    cuts = {y0: section(data, y0, args.tolerance) for y0 in args.stations}
    if args.table:
        for y0, (c, sides) in cuts.items():
            for name, (xc, cp, cf) in sides.items():
                for target in (0.05, 0.1, 0.2, 0.4, 0.6, 0.8, 0.95):
                    k = np.argmin(np.abs(xc - target))
                    print('y %.3f %s x/c %.3f Cp %+.4f cf_x %.5f' % (y0, name, xc[k], cp[k], cf[k]))
            print('y %.3f chord %.4f m: Cp min %+.4f' % (y0, c, min(s[1].min() for s in
                                                                   sides.values())))
    if args.plot:
        import matplotlib
        matplotlib.use('Agg')
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(1, 2, figsize=(12, 4.5))
        styles = ['-', '--', ':', '-.']
        for i, (y0, (c, sides)) in enumerate(cuts.items()):
            for name, colour in (('upper', 'b'), ('lower', 'r')):
                xc, cp, cf = sides[name]
                st = colour + styles[i % len(styles)]
                ax[0].plot(xc, cp, st, lw=1, label='y = %.3f m, %s' % (y0, name))
                ax[1].plot(xc, cf, st, lw=1)
        x = np.linspace(0.02, 1.0, 50)
        c_mid = ROOT_CHORD - 0.5 * (ROOT_CHORD - TIP_CHORD)
        re_x = args.reynolds / args.reynolds_length * x * c_mid
        ax[1].plot(x, 0.93 * 0.0576 * re_x ** -0.2, 'k-', lw=0.8,
                   label='turbulent flat plate (mid-span chord)')
        ax[0].invert_yaxis()
        ax[0].set_xlabel('x/c')
        ax[0].set_ylabel('Cp')
        ax[0].legend(fontsize=7)
        ax[1].set_xlabel('x/c')
        ax[1].set_ylabel('cf_x')
        ax[1].set_ylim(-0.001, 0.008)
        ax[1].legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(args.plot, dpi=100)


if __name__ == '__main__':
    main()
