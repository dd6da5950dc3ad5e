#!/usr/bin/python3
"""Plots an OWC run's chamber series: free-surface elevation eta, mean
vertical surface velocity v and pneumatic pressure p_air (5.4)-(5.5), from
DIR/results.h5 (series owc_chamber, written by the devices module).

  /usr/bin/python3 scripts/plot_owc_chamber.py RUN_DIR docs/figures/owc_base_d20_chamber.png
"""
import argparse
import json

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("run_dir")
    p.add_argument("png")
    p.add_argument("--title", default=None, help="default: the case name")
    a = p.parse_args()
    with h5py.File(a.run_dir + "/results.h5", "r") as f:
        s = f["series/owc_chamber"]
        t, eta, v, p_air = (s[k][()] for k in ("time", "eta", "v", "p_air"))
        case = json.loads(f.attrs["case"]) if "case" in f.attrs else {}
    fig, ax = plt.subplots(3, 1, figsize=(7, 5.2), sharex=True)
    for axis, y, label in zip(ax, (eta, v, p_air), ("eta (m)", "v (m/s)", "p_air (Pa)")):
        axis.plot(t, y, lw=0.8)
        axis.set_ylabel(label)
        axis.grid(alpha=0.3)
    ax[-1].set_xlabel("t (s)")
    ax[0].set_title(a.title or case.get("name", a.run_dir), fontsize=10)
    fig.tight_layout()
    fig.savefig(a.png, dpi=80)


if __name__ == "__main__":
    main()
