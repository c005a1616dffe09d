"""Accuracy against cost: the shear cell at a ladder of timesteps and effect settings.

  tools/accuracy [--out DIR] [--figures DIR] [--NT 13] [--vfr 5] [--p 1e4] [--time 6]
                 [--settings paper,norotation,mass4] [--np 1]

Runs tests/decks/shearcell_energy.in (examples/shearcell/in.shearcell with an energy account)
once per (setting, dt), one run at a time, and reports for each the wall-clock cost (LAMMPS's
loop time) and the error against the finest run of the same setting: critical shear stress
(mean peak before a slip; slips found by tools/stickslip.py), mean shear stress, stick-slip
period (mean time between slips) and the energy balance (work by the top row - dissipation - change of energy, relative to the work).
One more run per setting at the finest dt with a tiny random initial velocity (vnoise) shows
the statistical floor: stick-slip is chaotic, so statistics of a finite run differ by more
than round-off between runs that differ by round-off.

Writes DIR/runs/*.log, DIR/accuracy.csv, DIR/accuracy.md (tables), FIGURES/accuracy.csv and
FIGURES/accuracy.png.  Run it in the background; a run whose log is complete is not redone.
"""
import argparse
import csv
import math
import os
import re
import sys
import time

import numpy as np

from grancohesive import lammps_run, stickslip
from grancohesive.lammps_run import TOP

DECK = os.path.join(TOP, "tests", "decks", "shearcell_energy.in")
SHEARCELL = os.path.join(TOP, "examples", "shearcell", "in.shearcell")

# contact period of two discs: 2 pi sqrt(m_eff / kn), m_eff = m/2
def contact_period(mass, kn):
    return 2 * math.pi * math.sqrt(0.5 * mass / kn)


SAMPLE = 2e-3    # time between wall-stress outputs (each the mean of 5 samples)
SMOOTH = 0.1     # the slip detector's smoothing at mass 1 (tools/stickslip.py's default)
SETTINGS = {
    # name: (description, extra deck variables, timestep ladder, finest first)
    "paper": ("mass 1, rotation on", {}, [1.25e-5, 2.5e-5, 5e-5, 1e-4, 2e-4, 4e-4]),
    "norotation": ("mass 1, bulk discs do not rotate", {"rotation": "0"},
                   [1.25e-5, 2.5e-5, 5e-5, 1e-4, 2e-4, 4e-4]),
    "mass4": ("mass 4 (contact period x 2), rotation on", {"mass": "4"},
              [2.5e-5, 5e-5, 1e-4, 2e-4, 4e-4]),
}


def events(t, s, mass):
    """Slips, by tools/stickslip.py's detector: a peak of the stress smoothed over
    0.1 sqrt(mass) time units followed by a fall of more than 0.3 times its spread (5th to
    95th percentile); smoothing and hysteresis keep the ringing after a slip (whose period
    grows as sqrt(mass)) from counting.  Returns (peak times, critical stresses)."""
    found = stickslip.events(t, s, smooth=SMOOTH * math.sqrt(mass))
    return np.array([e[0] for e in found]), np.array([e[1] for e in found])


def run_one(outdir, name, extra, dt, args, noise=False):
    tag = f"{name}_dt{dt:g}" + ("_noise" if noise else "")
    logfile = os.path.join(outdir, "runs", tag + ".log")
    wallfile = os.path.join(outdir, "runs", tag + ".wall.dat")
    if not (os.path.exists(logfile) and done(open(logfile).read())):
        outevery = int(round(SAMPLE / dt))
        every = outevery // 5
        assert every * 5 * dt == SAMPLE or abs(every * 5 * dt - SAMPLE) < 1e-12, dt
        var = {"shearcell": SHEARCELL, "NT": str(args.NT), "vfr": str(args.vfr), "p": str(args.p),
               "dt": repr(dt), "nrun": str(int(round(args.time / dt))), "every": str(every),
               "outevery": str(outevery), "out": os.path.join(outdir, "runs", tag),
               "ethermo": str(int(round(args.time / dt / 20)))}
        var.update(extra)
        if noise:
            var["vnoise"] = "1e-6"
        cmd = lammps_run.command(DECK, var, args.np, log=logfile, screen=False)
        t0 = time.time()
        lammps_run.run(cmd, os.path.join(outdir, "runs"), capture=False)
        print(f"{tag}: {time.time() - t0:.1f} s", flush=True)
    return analyse(logfile, wallfile, float(extra.get("mass", 1.0)))


def done(text):
    """the accounted run (after the two `run 0` of the setup) has finished"""
    return len(re.findall(r"Loop time of", text)) >= 3


def analyse(logfile, wallfile, mass=1.0):
    text = open(logfile).read()
    loops = re.findall(r"Loop time of ([0-9.eE+-]+) on", text)
    ok = done(text)
    rows = [dict(zip(header, values)) for header, values in lammps_run.thermo_rows(text)]
    last = rows[-1] if rows else {}
    d = np.loadtxt(wallfile, comments="#", ndmin=2) if os.path.exists(wallfile) else np.zeros((0, 6))
    t, s = d[:, 1], d[:, 2]
    keep = t > 0.5    # after the load ramp and the first loading
    times, peaks = events(t[keep], s[keep], mass) if keep.sum() > 10 else ([], [])
    return {
        "ok": ok and bool(last),
        "cost": float(loops[-1]) if loops else float("nan"),
        "critical": float(np.mean(peaks)) if len(peaks) else float("nan"),
        "mean": float(np.mean(s[keep])) if keep.any() else float("nan"),
        "period": float(np.mean(np.diff(times))) if len(times) > 1 else float("nan"),
        "nslips": len(peaks),
        "energy": abs(last.get("v_resid", float("nan"))) / max(
            abs(last.get("v_wdrive", 0)) + abs(last.get("v_wload", 0)), 1e-300),
        "maxoverlap": max((r.get("c_pp[3]", 0) for r in rows), default=float("nan")),
    }


def rel(a, b):
    return abs(a - b) / abs(b) if b and math.isfinite(a) and math.isfinite(b) else float("nan")


def parse_args():
    ap = argparse.ArgumentParser(prog="accuracy", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default=os.path.join(TOP, "build", "accuracy"))
    ap.add_argument("--figures", default=os.path.join(TOP, "doc", "figures"))
    ap.add_argument("--NT", type=int, default=13)
    ap.add_argument("--vfr", type=float, default=5.0)
    ap.add_argument("--p", type=float, default=1e4)
    ap.add_argument("--time", type=float, default=6.0)
    ap.add_argument("--settings", default="paper,norotation,mass4")
    ap.add_argument("--np", type=int, default=1)
    args = ap.parse_args()
    args.out, args.figures = os.path.abspath(args.out), os.path.abspath(args.figures)
    return args


def setting_rows(name, args):
    """The runs of one setting (its timestep ladder and the noise run), one table row each."""
    _, extra, ladder = SETTINGS[name]
    mass = float(extra.get("mass", 1.0))
    tc = contact_period(mass, 5e6)
    relax = 0.5 * mass / 1e3
    results = [(dt, run_one(args.out, name, extra, dt, args)) for dt in ladder]
    noise = run_one(args.out, name, extra, ladder[0], args, noise=True)
    ref = results[0][1]
    rows = []
    for dt, r in results + [(ladder[0], noise)]:
        row = {"setting": name, "dt": dt, "dt_over_Tc": dt / tc, "dt_over_relax": dt / relax,
               "noise_run": int(r is noise), "cost_s": r["cost"], "nslips": r["nslips"],
               "critical": r["critical"], "mean": r["mean"], "period": r["period"],
               "err_critical": rel(r["critical"], ref["critical"]),
               "err_mean": rel(r["mean"], ref["mean"]),
               "err_period": rel(r["period"], ref["period"]),
               "energy_resid": r["energy"], "max_overlap": r["maxoverlap"], "ok": int(r["ok"])}
        rows.append(row)
    return rows


def write_csv(table, args):
    """DIR/accuracy.csv and FIGURES/accuracy.csv"""
    fields = list(table[0].keys())
    for path in (os.path.join(args.out, "accuracy.csv"), os.path.join(args.figures, "accuracy.csv")):
        with open(path, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=fields)
            w.writeheader()
            for row in table:
                w.writerow({k: (f"{v:.4g}" if isinstance(v, float) else v) for k, v in row.items()})


def markdown(table, args):
    """The lines of DIR/accuracy.md: one table per setting."""
    md = []
    for name in args.settings.split(","):
        md.append(f"\n**{name}** ({SETTINGS[name][0]}; N_T = {args.NT}, p = {args.p:g}, "
                  f"v_fr = {args.vfr:g}, run time {args.time:g})\n")
        md.append("| dt | dt/T_c | dt gamman/m_eff | cost (s) | slips | critical | err | mean | err | "
                  "period | err | energy residual |")
        md.append("|---|---|---|---|---|---|---|---|---|---|---|---|")
        for r in table:
            if r["setting"] != name:
                continue
            label = f"{r['dt']:g}" + (" (noise)" if r["noise_run"] else "")
            md.append(f"| {label} | {r['dt_over_Tc']:.4f} | {r['dt_over_relax']:.3f} | {r['cost_s']:.1f} | "
                      f"{r['nslips']} | {r['critical']:.4g} | {r['err_critical']:.2%} | {r['mean']:.4g} | "
                      f"{r['err_mean']:.2%} | {r['period']:.4g} | {r['err_period']:.2%} | "
                      f"{r['energy_resid']:.2e} |")
    return md


def main():
    args = parse_args()
    os.makedirs(os.path.join(args.out, "runs"), exist_ok=True)
    os.makedirs(args.figures, exist_ok=True)

    table = []
    for name in args.settings.split(","):
        table += setting_rows(name, args)
    write_csv(table, args)
    md = markdown(table, args)
    with open(os.path.join(args.out, "accuracy.md"), "w") as f:
        f.write("\n".join(md) + "\n")
    print("\n".join(md))
    plot(table, args)


METRICS = (("critical", "err_critical", "C0"), ("mean", "err_mean", "C1"),
           ("period", "err_period", "C2"), ("energy balance", "energy_resid", "C3"))
MARKERS = {"paper": "o", "norotation": "s", "mass4": "^"}


def stable(r):    # a run that blew up (energy residual above the work) is not plotted here
    return r["energy_resid"] < 1.0


def plot_cost(ax, table, names, noise, args):
    """(a) the paper's setting: error against cost, each point labelled with dt / T_c"""
    ref_dt = min(r["dt"] for r in table if r["setting"] == "paper") if "paper" in names else None
    rows = sorted([r for r in table if r["setting"] == "paper" and not r["noise_run"]
                   and r["dt"] != ref_dt and stable(r)], key=lambda r: r["cost_s"])
    for label, col, color in METRICS:
        ax.loglog([r["cost_s"] for r in rows], [max(r[col], 1e-5) for r in rows], marker="o",
                  color=color, label=label)
    for r in rows:
        ax.annotate(f"T_c/{1 / r['dt_over_Tc']:.0f}", (r["cost_s"], max(r["err_period"], 1e-5)),
                    textcoords="offset points", xytext=(4, 4), fontsize=7)
    if noise:
        ax.axhline(noise, color="gray", lw=0.8, ls="--", label="rerun with 1e-6 velocity noise")
    ax.set_xlabel("wall-clock cost of the run (s)")
    ax.set_ylabel("relative error against the finest dt (T_c/160)")
    ax.set_title(f"paper setting (m = 1): N_T={args.NT}, p={args.p:g}, v_fr={args.vfr:g}, t={args.time:g}",
                 fontsize=9)
    ax.legend(fontsize=7)


def plot_statistics(ax, table, names, noise):
    """(b) critical stress and period against dt / T_c for every setting"""
    for name in names:
        ref = min(r["dt"] for r in table if r["setting"] == name)
        rows = [r for r in table if r["setting"] == name and not r["noise_run"] and r["dt"] != ref and stable(r)]
        for label, col, color in METRICS[:3]:
            ax.loglog([r["dt_over_Tc"] for r in rows], [max(r[col], 1e-5) for r in rows],
                      marker=MARKERS[name], color=color, ls="-" if name == "paper" else ":",
                      label=f"{label} ({name})")
    if noise:
        ax.axhline(noise, color="gray", lw=0.8, ls="--", label="rerun with 1e-6 velocity noise (paper)")
    ax.set_xlabel("dt / contact period T_c = 2 pi sqrt(m_eff/kn)")
    ax.set_ylabel("relative error against the finest dt")
    ax.set_title("stick-slip statistics against dt", fontsize=9)
    ax.legend(fontsize=6, ncol=2)


def plot_energy(ax, table, names):
    """(c) energy balance against dt / T_c; blown-up runs marked"""
    for name in names:
        rows = [r for r in table if r["setting"] == name and not r["noise_run"]]
        ax.loglog([r["dt_over_Tc"] for r in rows], [r["energy_resid"] for r in rows],
                  marker=MARKERS[name], label=name)
    x = np.array([0.006, 0.1])
    ax.loglog(x, 6.0 * x ** 2, "k--", lw=0.8, label="slope 2")
    ax.axhline(1.0, color="gray", lw=0.6)
    ax.text(0.0065, 1.5, "above: the run blew up", fontsize=7, color="gray")
    ax.set_xlabel("dt / contact period T_c")
    ax.set_ylabel("|work - dissipation - change of energy| / work")
    ax.set_title("energy balance against dt", fontsize=9)
    ax.legend(fontsize=8)


def plot(table, args):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.5))
    names = [n for n in MARKERS if any(r["setting"] == n for r in table)]
    # the spread that is not the timestep's: the paper setting's noise run against its reference
    noise = max((max(r["err_critical"], r["err_mean"], r["err_period"], 1e-5) for r in table
                 if r["setting"] == "paper" and r["noise_run"]), default=None)
    plot_cost(axes[0], table, names, noise, args)
    plot_statistics(axes[1], table, names, noise)
    plot_energy(axes[2], table, names)
    fig.tight_layout()
    fig.savefig(os.path.join(args.figures, "accuracy.png"), dpi=75)


if __name__ == "__main__":
    sys.exit(main())
