#!/usr/bin/python3
"""The wave height along a flume from a run's particle snapshots: where a
regular wave loses (or gains) its height, which two gauges cannot say.

At each snapshot after --from, the free surface is the top fluid particle
of each dx-wide column (plus nothing: the half spacing cancels in a
height); over one wavelength centred on each x asked for, the fundamental
a cos(kx) + b sin(kx) + c is fitted by least squares and H = 2 sqrt(a^2 +
b^2). The fit, not the range max - min, because the range picks the noise
of the top particles and the second harmonic (it reads a few per cent
high). Averaged over the snapshots; their spread is printed beside it. A
partial standing wave (reflection Kr) moves H by up to +-Kr between
snapshots and along x.

usage: wave_height_along_flume.py RUN_DIR --wavelength L --dx DX --target H
           [--from S] [--x X1,X2,...]
"""
import argparse

import h5py
import numpy as np


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("run")
    ap.add_argument("--wavelength", type=float, required=True)
    ap.add_argument("--dx", type=float, required=True)
    ap.add_argument("--target", type=float, required=True, help="the target wave height, m")
    ap.add_argument("--from", dest="start", type=float, default=0.0, help="first snapshot time used, s")
    ap.add_argument("--x", default="", help="centres, comma separated (default: every half wavelength)")
    a = ap.parse_args()
    k = 2 * np.pi / a.wavelength
    snaps = h5py.File(a.run + "/results.h5", "r")["snapshots"]
    heights = {}
    for name in sorted(snaps.keys()):
        g = snaps[name]
        if g.attrs["time"] < a.start:
            continue
        kind = g["kind"][:]
        x, z = g["x"][:][kind == 0], g["z"][:][kind == 0]
        n = int(np.ceil(x.max() / a.dx)) + 1
        col = np.floor(x / a.dx).astype(int)
        top = np.full(n, -np.inf)
        np.maximum.at(top, col, z)
        centres = (np.arange(n) + 0.5) * a.dx
        xs = [float(v) for v in a.x.split(",")] if a.x else list(np.arange(a.wavelength, x.max() - a.wavelength / 2, a.wavelength / 2))
        for xc in xs:
            sel = (np.abs(centres - xc) <= a.wavelength / 2) & np.isfinite(top)
            if sel.sum() < 8:
                continue
            X, Y = centres[sel], top[sel]
            A = np.vstack([np.cos(k * X), np.sin(k * X), np.ones_like(X)]).T
            c = np.linalg.lstsq(A, Y, rcond=None)[0]
            heights.setdefault(round(xc, 6), []).append(2 * np.hypot(c[0], c[1]))
    print("x (m)     H (m)    against %.4g m   sd over %s snapshots" % (a.target, "the"))
    for xc in sorted(heights):
        v = np.array(heights[xc])
        print("%7.3f  %8.4f   %+6.1f %%          %.4f (%d)" % (xc, v.mean(), 100 * (v.mean() / a.target - 1), v.std(), len(v)))


if __name__ == "__main__":
    main()
