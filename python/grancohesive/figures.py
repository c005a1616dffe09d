"""Figures that stand beside Matthey and Hansen (1998), figures 2 to 6 (PNG, matplotlib Agg).

  tools/figures.py trace WALL.dat [...] [--label L ...] -o fig3.png [--shear-only] [--tmax T]
        wall shear stress, normal stress and mean slab velocity against time (figures 3, 4)
  tools/figures.py layers LAYERS.dat -o fig5.png [--t0 T --t1 T] [--every K]
        horizontal velocity of each row against time, stacked by row (figure 5)
  tools/figures.py friction TABLE.csv [...] -o fig6.png [--by packing --by jitter ...]
        mean shear stress against pressure per v_fr, with the fit a + b p (figure 6), or with
        --by one series and one fit per value of those columns (weighted by the errors);
        rows with cell_ok = 0 (the slab left the wall) are drawn grey and not fitted; from a
        tools/stickslip.py --ensemble CSV, error bars (the standard error over seeds) where
        a row averages several seeds
  tools/figures.py ensemble ENSEMBLE.csv [...] --x N --y period [--by jitter --by poly ...]
        -o law.png    a quantity against the size, log-log, one series per value of the --by
        columns (e.g. the kind and amount of disorder), error bars where several seeds exist,
        and the power law c x^a fitted to each series (tools/stickslip.py fit_power)
  tools/figures.py snapshots A.png B.png ... -o fig2.png [--titles ...]
        snapshots side by side (figure 2)
"""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from grancohesive import lammps_run, stickslip  # noqa: E402
from grancohesive.table import read_rows, where_option  # noqa: E402


def trace(args):
    panels = 1 if args.shear_only else 3
    fig, axes = plt.subplots(panels, 1, figsize=(8, 2.6 * panels + 0.6), sharex=True, squeeze=False)
    axes = axes[:, 0]
    labels = args.label or [os.path.basename(f) for f in args.files]
    for path, label in zip(args.files, labels):
        d = stickslip.load_wall(path)
        keep = d["time"] <= args.tmax if args.tmax else slice(None)
        t = d["time"][keep]
        line, = axes[0].plot(t, d["shear"][keep], lw=0.8, label=label)
        ev = stickslip.events(t, d["shear"][keep])
        if ev:
            axes[0].plot([e[0] for e in ev], [e[1] for e in ev], "v", color=line.get_color(), ms=5)
        if panels == 3:
            axes[1].plot(t, d["normal"][keep], lw=0.6)
            axes[2].plot(t, d["vslab"][keep], lw=0.6)
    axes[0].set_ylabel("wall shear stress")
    axes[0].legend(loc="upper left", fontsize=8)
    if panels == 3:
        axes[1].set_ylabel("wall normal stress")
        axes[2].set_ylabel("mean slab vx")
    axes[-1].set_xlabel("time")
    axes[0].set_title(args.title or "wall stress (triangles: detected slips)", fontsize=10)
    fig.tight_layout()
    fig.savefig(args.output, dpi=args.dpi)


def read_chunks(path):
    """fix ave/chunk file -> steps (n), values (n, nchunks) of the last column."""
    steps, blocks = lammps_run.chunk_blocks(path)
    values = [[float(row[-1]) for row in b] for b in blocks]
    n = min(len(v) for v in values)
    return np.array(steps), np.array([v[:n] for v in values])


def layers(args):
    steps, vx = read_chunks(args.file)
    t = steps * args.dt
    keep = (t >= args.t0) & (t <= (args.t1 if args.t1 else t.max()))
    t, vx = t[keep], vx[keep]
    rows = vx.shape[1]
    scale = args.scale or max(np.percentile(np.abs(vx), 99.5), 1e-12)
    fig, ax = plt.subplots(figsize=(8, 7))
    for k in range(0, rows, args.every):
        ax.plot(t, k + 1 + vx[:, k] / scale, lw=0.6, color="k")
        ax.axhline(k + 1, lw=0.3, color="0.8")
    ax.set_xlabel("time")
    ax.set_ylabel(f"row above the wall  +  vx / {scale:.3g}")
    ax.set_title("horizontal velocity of each row (row 1 touches the wall)", fontsize=10)
    fig.tight_layout()
    fig.savefig(args.output, dpi=args.dpi)


def friction(args):
    rows = read_rows(args.tables, args.where)
    # runs where the slab left the wall or the style warned of a deep overlap: shown, not fitted
    warned = [r for r in rows if r.get("overlap_warned", "0") not in ("0", "")]
    bad = [r for r in rows if r not in warned and (r.get("cell_ok") == "0" or r[args.y] in ("", "nan"))]
    rows = [r for r in rows if r not in bad and r not in warned]
    fig, ax = plt.subplots(figsize=(6.5, 5))
    for drop, marker, text in ((bad, "x", "slab left the wall"), (warned, "+", "overlap warning")):
        if drop:
            ax.plot([float(r["p"]) for r in drop], [max(float(r["mean_all"]), 1.0) for r in drop], marker,
                    color="0.5", label=f"{text} (not fitted)")
    # without --by: one series per v_fr and one fit through all; with --by: a fit per series
    # (weighted by the standard errors of an --ensemble CSV)
    label_of = (lambda r: series_label(r, args.by)) if args.by else (lambda r: f"v_fr = {r['vfr']}")
    labels = sorted({label_of(r) for r in rows}, key=lambda s: (s != "lattice", s))
    for label, marker in zip(labels, "o*sd^v<>"):
        sel = sorted([r for r in rows if label_of(r) == label], key=lambda r: float(r["p"]))
        p = np.array([float(r["p"]) for r in sel])
        tau = np.array([float(r[args.y]) for r in sel])
        err = error_bars(sel, args.y)
        text = label
        if args.by:
            fit = stickslip.fit_friction(p, tau, err)
            text = f"{label}: {fit['a']:.3g} (+- {fit['a_se']:.1g}) + {fit['b']:.3f} (+- {fit['b_se']:.1g}) p"
        line = ax.errorbar(p, tau, yerr=err, fmt=marker, ms=8, capsize=3,
                           mfc="none" if marker == "o" else None, label=text)
        if args.by and np.isfinite(fit["b"]):
            grid = np.logspace(np.log10(p.min()), np.log10(p.max()), 100)
            ax.plot(grid, fit["a"] + fit["b"] * grid, "-", lw=0.8, color=line[0].get_color())
    if not args.by:
        allp = np.array([float(r["p"]) for r in rows])
        fit = stickslip.fit_friction(allp, np.array([float(r[args.y]) for r in rows]))
        grid = np.logspace(np.log10(allp.min()), np.log10(allp.max()), 100)
        ax.plot(grid, fit["a"] + fit["b"] * grid, "k-", lw=1,
                label=f"fit {fit['a']:.3g} + {fit['b']:.3g} p")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("pressure p on the top row")
    ax.set_ylabel("mean wall shear stress over whole cycles")
    if args.title:
        ax.set_title(args.title, fontsize=10)
    ax.legend(fontsize=8)
    ax.grid(True, which="both", lw=0.3)
    fig.tight_layout()
    fig.savefig(args.output, dpi=args.dpi)


def error_bars(rows, y):
    """The standard errors of column y (y_se, from tools/stickslip.py --ensemble) where a row
    averages several seeds, 0 elsewhere; None for a table without them."""
    if not rows or y + "_se" not in rows[0]:
        return None
    err = np.array([float(r[y + "_se"]) if r[y + "_se"] not in ("", "nan") else 0.0 for r in rows])
    return err if np.any(err > 0) else None


def series_label(row, by):
    parts = [f"{k} {value_text(row[k])}" for k in by if row.get(k) not in (None, "", "0", "lattice")]
    return ", ".join(parts) or "lattice"


def value_text(value):
    """A table's value as a legend shows it: as written (1e4, 0.5), but a number given with more
    digits than a legend can hold (a sweep's 5/sqrt(10) = 1.5811388300841898) to 4 of them."""
    try:
        number = float(value)
    except ValueError:
        return value
    return f"{number:.4g}" if len(value) > 8 else value


def ensemble(args):
    rows = [r for r in read_rows(args.tables, args.where) if r.get(args.y) not in (None, "", "nan")]
    fig, ax = plt.subplots(figsize=(6.5, 5))
    labels = sorted({series_label(r, args.by) for r in rows}, key=lambda s: (s != "lattice", s))
    for label, marker in zip(labels, "osd^v<>p*h"):
        sel = sorted([r for r in rows if series_label(r, args.by) == label], key=lambda r: float(r[args.x]))
        x = np.array([float(r[args.x]) for r in sel])
        y = np.array([float(r[args.y]) for r in sel])
        err = error_bars(sel, args.y)
        fit = stickslip.fit_power(x, y, err if err is not None and np.all(err > 0) else None)
        text = label if fit["points"] < 2 else \
            f"{label}: a = {fit['a']:.2f}" + (f" +- {fit['a_se']:.2f}" if np.isfinite(fit["a_se"]) else "")
        line = ax.errorbar(x, y, yerr=err, fmt=marker, ms=7, capsize=3, mfc="none", label=text)
        if fit["points"] >= 2:
            grid = np.logspace(np.log10(x.min()), np.log10(x.max()), 50)
            ax.plot(grid, fit["c"] * grid ** fit["a"], "-", lw=0.8, color=line[0].get_color())
    if args.reference:    # the paper's law through the lattice's smallest point, for the eye
        ref = [r for r in rows if series_label(r, args.by) == "lattice"] or rows
        r0 = min(ref, key=lambda r: float(r[args.x]))
        x0, y0 = float(r0[args.x]), float(r0[args.y])
        grid = np.logspace(np.log10(min(float(r[args.x]) for r in rows)),
                           np.log10(max(float(r[args.x]) for r in rows)), 50)
        ax.plot(grid, y0 * (grid / x0) ** args.reference, "k:", lw=1, label=f"~ {args.x}^{args.reference:g} (paper)")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel(args.x)
    ax.set_ylabel(args.y + " (mean over seeds; bars: standard error)")
    ax.set_title(args.title or f"{args.y} against {args.x}; fits c {args.x}^a", fontsize=10)
    ax.legend(fontsize=8)
    ax.grid(True, which="both", lw=0.3)
    fig.tight_layout()
    fig.savefig(args.output, dpi=args.dpi)


def snapshots(args):
    images = [plt.imread(f) for f in args.files]
    fig, axes = plt.subplots(1, len(images), figsize=(4.2 * len(images), 4), squeeze=False)
    titles = args.titles or [os.path.basename(f) for f in args.files]
    for ax, img, title in zip(axes[0], images, titles):
        # crop the white margin dump image leaves around the cell
        dark = np.where(img[..., :3].mean(axis=2) < 0.97)
        if len(dark[0]):
            img = img[dark[0].min():dark[0].max() + 1, dark[1].min():dark[1].max() + 1]
        ax.imshow(img)
        ax.set_title(title, fontsize=9)
        ax.axis("off")
    fig.tight_layout()
    fig.savefig(args.output, dpi=args.dpi)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="what", required=True)
    a = sub.add_parser("trace")
    a.add_argument("files", nargs="+")
    a.add_argument("--label", action="append")
    a.add_argument("--title")
    a.add_argument("--tmax", type=float)
    a.add_argument("--shear-only", action="store_true")
    a.add_argument("-o", "--output", required=True)
    a = sub.add_parser("layers")
    a.add_argument("file")
    a.add_argument("--dt", type=float, default=1e-4)
    a.add_argument("--t0", type=float, default=0.0)
    a.add_argument("--t1", type=float)
    a.add_argument("--every", type=int, default=1, help="draw every K-th row")
    a.add_argument("--scale", type=float, help="velocity per row spacing in the plot")
    a.add_argument("-o", "--output", required=True)
    a = sub.add_parser("friction")
    a.add_argument("tables", nargs="+")
    a.add_argument("--y", default="mean")
    a.add_argument("--by", action="append", default=[], help="columns that tell the series apart (a fit each)")
    where_option(a)
    a.add_argument("--title")
    a.add_argument("-o", "--output", required=True)
    a = sub.add_parser("ensemble")
    a.add_argument("tables", nargs="+")
    a.add_argument("--x", default="N")
    a.add_argument("--y", default="period")
    a.add_argument("--by", action="append", default=[], help="columns that tell the series apart")
    where_option(a)
    a.add_argument("--reference", type=float, help="draw x^REFERENCE through the lattice's first point")
    a.add_argument("--title")
    a.add_argument("-o", "--output", required=True)
    a = sub.add_parser("snapshots")
    a.add_argument("files", nargs="+")
    a.add_argument("--titles", nargs="+")
    a.add_argument("-o", "--output", required=True)
    for a in sub.choices.values():
        a.add_argument("--dpi", type=int, default=100)
    args = ap.parse_args()
    {"trace": trace, "layers": layers, "friction": friction, "ensemble": ensemble,
     "snapshots": snapshots}[args.what](args)
    print(args.output)
    return 0


if __name__ == "__main__":
    sys.exit(main())
