#!/usr/bin/python3
"""The free heave decay linear potential flow predicts for a body released from
rest, beside SPH records of the same release (issue 31).

Linear theory with frequency-dependent coefficients (Cummins' equation in the
frequency domain): the transfer function of heave to a force,

    H(w) = 1 / (C - w^2 (M + A33(w)) - i w (B33(w) + b_extra)),

from `wecopt potential-flow CASE --periods ... --json` (A33, B33, M, C of the
body floating at Archimedes' draft). A release from rest at z0 is the body
held by the force C z0 that drops at t = 0, so z(t) = z0 (1 - C s(t)) with
s the step response, s(t) = int_0^t h, h(t) = (2/pi) int_0^inf Re H cos(w t) dw
(h is causal). Above the highest computed frequency H is taken as
-1 / (w^2 (M + A33)) at that frequency's added mass.

Each SPH record (results.h5, series of the body) is fitted over
[0, --until] by its equilibrium z_eq (the SPH floats below Archimedes by
about half a particle spacing, docs/solver.md) and an extra linear damping
b_extra (N s/m per metre) that the potential flow lacks: the damping the SPH
body feels besides radiation. Reported: the fitted b_extra, its damping
ratio b_extra / (2 (M + A) w_n), and the rms misfit with and without it.

usage: heave_decay_potential_flow.py CASE.json RUN_DIR [RUN_DIR ...]
           [--body NAME] [--until S] [--wecopt PATH] [--plot FILE.png]
"""
import argparse
import json
import subprocess
import sys

import h5py
import numpy as np


def potential_flow(case, body, wecopt, omegas):
    periods = ",".join("%.6g" % (2 * np.pi / w) for w in omegas)
    cmd = [wecopt, "potential-flow", case, "--periods", periods, "--json"] + (["--body", body] if body else [])
    out = subprocess.run(cmd, capture_output=True, text=True)
    if out.returncode != 0:
        sys.exit("wecopt potential-flow failed: " + out.stderr)
    j = json.loads(out.stdout)
    rows = sorted(j["periods"], key=lambda r: r["omega"])
    w = np.array([r["omega"] for r in rows])
    return j, w, np.array([r["A33"] for r in rows]), np.array([r["B33"] for r in rows])


def release(t, z0, w, A, B, M, C, b_extra):
    """z(t) of a release from rest at z0 (linear theory, with b_extra)."""
    # Below the lowest computed frequency A and B are held at its values.
    low = np.arange(0.01, w[0], 0.01)
    wm = np.concatenate((low, w))
    Am = np.concatenate((np.full_like(low, A[0]), A))
    Bm = np.concatenate((np.full_like(low, B[0]), B))
    H = 1 / (C - wm**2 * (M + Am) - 1j * wm * (Bm + b_extra))
    # Step response s(t) = int_0^t h: with h = (2/pi) int Re H cos(w t) dw,
    # s(t) = (2/pi) int Re H sin(w t) / w dw (term by term; at w -> 0 the
    # integrand is Re H(0) t = t / C), plus the tail above w_max where
    # H ~ -1 / (w^2 (M + A(w_max))).
    wm = np.concatenate(([0.0], wm))
    ReH = np.concatenate(([1 / C], H.real))
    s = np.zeros_like(t)
    for k, tt in enumerate(t):
        if tt <= 0:
            continue
        f = ReH * np.where(wm > 0, np.sin(wm * tt) / np.where(wm > 0, wm, 1), tt)
        s[k] = np.trapz(f, wm)
        # tail: -1/(M + A_inf) int_wmax^inf sin(w t) / w^3 dw, integrated numerically on a fine grid
        wt = np.linspace(w[-1], w[-1] * 8, 4000)
        s[k] += np.trapz(-np.sin(wt * tt) / (wt**3 * (M + A[-1])), wt)
    return z0 * (1 - C * (2 / np.pi) * s)


def record(run, body):
    f = h5py.File(run + "/results.h5", "r")["series"]
    names = [body] if body else [k for k in f.keys() if "z" in f[k] and "time" in f[k]]
    g = f[names[0]]
    return g["time"][:], g["z"][:]


def fit(t, z, until, w, A, B, M, C):
    """z_eq and b_extra by least squares (z_eq in closed form for each b)."""
    m = t <= until
    t, z = t[m], z[m]
    def misfit(b):
        # z - z_eq = (z(0) - z_eq) u(t), u the unit release: linear in z_eq.
        u = release(t, 1.0, w, A, B, M, C, b)
        # z = z_eq (1 - u) + z(0) u  ->  z - z(0) u = z_eq (1 - u)
        a = 1 - u
        z_eq = np.dot(a, z - z[0] * u) / np.dot(a, a)
        model = z_eq + (z[0] - z_eq) * u
        return np.sqrt(np.mean((z - model) ** 2)), z_eq, model
    bs = np.linspace(-200, 1000, 61)
    errs = [misfit(b)[0] for b in bs]
    k = int(np.argmin(errs))
    lo, hi = bs[max(k - 1, 0)], bs[min(k + 1, len(bs) - 1)]
    for _ in range(30):  # golden-section refinement
        a1, a2 = lo + 0.382 * (hi - lo), lo + 0.618 * (hi - lo)
        if misfit(a1)[0] < misfit(a2)[0]:
            hi = a2
        else:
            lo = a1
    b = 0.5 * (lo + hi)
    return b, misfit(b), misfit(0.0), t


def turning_points(t, z):
    """Times of the extrema of z after the release, by a parabola through each
    sampled extremum and its neighbours."""
    out = []
    for k in range(1, len(z) - 1):
        if (z[k] - z[k - 1]) * (z[k + 1] - z[k]) < 0:
            d = z[k - 1] - 2 * z[k] + z[k + 1]
            dt = t[k + 1] - t[k]
            out.append(t[k] + (0.5 * (z[k - 1] - z[k + 1]) / d * dt if d != 0 else 0))
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("case")
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--body", default="")
    ap.add_argument("--until", type=float, default=2.0)
    ap.add_argument("--wecopt", default="wecopt")
    ap.add_argument("--plot", default="")
    a = ap.parse_args()
    # Fine enough at low frequency that the step response's long-time limit holds (checked against
    # the damped oscillator for constant A and B: within 0.01 mm of a 30 mm release over 2 s);
    # periods above about 31 s do not mesh within the BEM's panel limit in 1.1 m of water.
    omegas = np.concatenate((np.arange(0.2, 1.01, 0.1), np.arange(1.2, 20.01, 0.2)))
    j, w, A, B = potential_flow(a.case, a.body, a.wecopt, omegas)
    h = j["heave"]
    M, C = h["inertia"], h["stiffness"]
    wn = h["natural_omega"]
    An = np.interp(wn, w, A)
    print("potential flow: M %.2f kg/m, C %.1f N/m^2, natural period %.4f s, A33(w_n) %.2f, B33(w_n) %.2f, "
          "radiation damping ratio %.4f" % (M, C, h["natural_period_s"], An, np.interp(wn, w, B), h["damping_ratio"]))
    curves = []
    for run in a.runs:
        t, z = record(run, a.body)
        b, (e_fit, z_eq, model), (e_pf, z_eq0, model0), tf = fit(t, z, a.until, w, A, B, M, C)
        zeta_extra = b / (2 * (M + An) * wn)
        print("%s: over 0-%.2f s: potential flow alone rms %.2f mm (z_eq %.4f m); with b_extra %.1f N s/m "
              "(damping ratio +%.4f) rms %.2f mm (z_eq %.4f m)" %
              (run, a.until, 1e3 * e_pf, z_eq0, b, zeta_extra, 1e3 * e_fit, z_eq))
        curves.append((run, tf, z[t <= a.until], model0, model))
        print("  turning points (s): SPH %s; potential flow %s" %
              (" ".join("%.3f" % v for v in turning_points(tf, z[t <= a.until])),
               " ".join("%.3f" % v for v in turning_points(tf, model0))))
    if a.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(8, 4))
        for run, tf, z, m0, m1 in curves:
            ax.plot(tf, 1e3 * z, label="SPH " + run)
            ax.plot(tf, 1e3 * m0, "--", label="potential flow (%s's z_eq)" % run)
            ax.plot(tf, 1e3 * m1, ":", label="potential flow + fitted b_extra")
        ax.set_xlabel("t (s)")
        ax.set_ylabel("z (mm)")
        ax.legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(a.plot, dpi=120)


if __name__ == "__main__":
    main()
