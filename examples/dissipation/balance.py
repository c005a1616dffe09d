#!/usr/bin/python3
"""The energy account of in.dissipation, slip cycle by slip cycle.

  tools/python examples/dissipation/balance.py LOG WALL.dat [--frames DIR] [-o PNG]

LOG is what in.dissipation printed (its screen output or log.lammps), WALL.dat the shear cell's
wall stress file (${out}.wall.dat).  The slips are the events tools/stickslip.py finds in the
wall shear stress; for each cycle from one slip to the next it prints the work the top row did
and the shares of it that the normal dashpot and the shear friction dissipated, that went into
the elastic and kinetic energy, and the residual of the account (the integration error), from
the thermo rows nearest the two slips (every dissevery steps).

--rows DUMP T0 T1: the energy each initial row (1 = on the wall) dissipated from time T0 to T1,
as a share of all, from the dump ${out}.heat.dump (the powers of its samples times their spacing;
the rows from the first sample's heights, in units of the row spacing sqrt(3) r).

--frames DIR: the snapshots in.dissipation wrote with -var heatsnap N (DIR/*.heat.STEP.png)
around the first slip (--offsets, from its peak stress), tiled into one figure (-o PNG, default
heat_slip.png).
"""
import argparse
import glob
import os
import re

TOP = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from grancohesive import lammps_run, stickslip  # noqa: E402

COLUMNS = ("v_work", "v_wdash", "v_wfric", "v_resid")


def account(log):
    """[(time, work, dashpot, friction, residual)] of the accounted run's thermo rows"""
    with open(log) as f:
        rows = lammps_run.thermo_rows(f.read())
    out = []
    for header, values in rows:
        if all(c in header for c in COLUMNS) and "Time" in header:
            row = dict(zip(header, values))
            out.append((row["Time"],) + tuple(row[c] for c in COLUMNS))
    return out


def nearest(rows, t):
    return min(rows, key=lambda r: abs(r[0] - t))


def cycles(rows, slips):
    """per cycle between consecutive slips: (t0, t1, work, dashpot, friction, stored, residual)"""
    out = []
    for ta, tb in zip(slips, slips[1:]):
        a, b = nearest(rows, ta), nearest(rows, tb)
        work, dash, fric, resid = (b[k] - a[k] for k in range(1, 5))
        out.append((a[0], b[0], work, dash, fric, work - dash - fric - resid, resid))
    return out


def frames(folder, t_slip, dt, offsets, output):
    """the snapshots nearest t_slip + each offset, tiled 2 x 3"""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.image as mpimg
    import matplotlib.pyplot as plt
    files = {}
    for path in glob.glob(os.path.join(folder, "*.heat.*.png")):
        m = re.search(r"\.heat\.(\d+)\.png$", path)
        if m:
            files[int(m.group(1))] = path
    if not files:
        raise SystemExit(f"balance.py: no *.heat.STEP.png in {folder}")
    pick = [min(files, key=lambda s: abs(s * dt - (t_slip + o))) for o in offsets]
    fig, axes = plt.subplots(2, 3, figsize=(10.5, 7.2))
    for ax, step, o in zip(axes.flat, pick, offsets):
        ax.imshow(mpimg.imread(files[step]))
        ax.set_title(f"t = {step * dt:.2f} ({step * dt - t_slip:+.2f} from the peak stress)", fontsize=9)
        ax.axis("off")
    for ax in list(axes.flat)[len(pick):]:
        ax.axis("off")
    fig.suptitle("Power dissipated at each disc (dashpot + friction) through a slip:\n"
                 "white 0, yellow 2 %, orange 20 %, red 100 % of hmax", fontsize=10)
    fig.tight_layout()
    fig.savefig(output, dpi=72)
    try:    # a palette of 96 colours: a tenth of the bytes, no visible change
        from PIL import Image
        Image.open(output).convert("RGB").quantize(colors=96).save(output, optimize=True)
    except ImportError:
        pass
    print(f"wrote {output} (steps {', '.join(map(str, pick))})")


def rows_share(dump, t0, t1, dt):
    """[(row, share)] of the energy the discs of each initial row dissipated in [t0, t1]"""
    import numpy as np
    blocks = open(dump).read().split("ITEM: TIMESTEP\n")[1:]
    y0, energy, last = None, None, None
    for blk in blocks:
        lines = blk.split("\n")
        step, n = int(lines[0]), int(lines[2])
        cols = lines[7].split()[2:]
        a = np.array([[float(x) for x in line.split()] for line in lines[8:8 + n]])
        a = a[np.argsort(a[:, cols.index("id")])]
        if y0 is None:
            y0 = a[:, cols.index("y")].copy()
        if last is not None and t0 <= step * dt <= t1:
            e = a[:, cols.index("f_diss[3]")] * (step - last) * dt
            energy = e if energy is None else energy + e
        last = step
    if energy is None:
        raise SystemExit(f"balance.py: no samples of {dump} within {t0} to {t1}")
    row = np.round(y0 / np.sqrt(3.0)).astype(int)
    total = energy.sum()
    return [(r + 1, float(energy[row == r].sum() / total)) for r in range(row.max() + 1)]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("log")
    ap.add_argument("wall")
    ap.add_argument("--frames", metavar="DIR")
    ap.add_argument("--rows", nargs=3, metavar=("DUMP", "T0", "T1"))
    ap.add_argument("-o", "--output", default="heat_slip.png")
    ap.add_argument("--dt", type=float, default=1e-4, help="the run's timestep (for --frames)")
    ap.add_argument("--offsets", default="-0.1,0,0.05,0.1,0.2,0.4",
                    help="--frames: times of the six snapshots from the slip's peak stress")
    args = ap.parse_args()
    rows = account(args.log)
    if not rows:
        raise SystemExit(f"balance.py: no thermo rows with {', '.join(COLUMNS)} in {args.log}")
    wall = stickslip.load_wall(args.wall)
    slips = [e[0] for e in stickslip.events(wall["time"], wall["shear"])]
    print(f"{len(slips)} slips at t = {', '.join(f'{t:.2f}' for t in slips)}")
    table = cycles(rows, slips)
    if not table:
        print("fewer than two slips: no whole cycle")
    else:
        print("cycle        work       dashpot  friction  stored  residual  (% of the work)")
        for t0, t1, work, dash, fric, stored, resid in table:
            print(f"{t0:5.2f}-{t1:5.2f} {work:11.5g}  {100 * dash / work:7.2f}  {100 * fric / work:8.3f}"
                  f"  {100 * stored / work:6.2f}  {100 * resid / work:8.4f}")
        tot = [sum(c[k] for c in table) for k in range(2, 7)]
        print(f"all cycles  {tot[0]:11.5g}  {100 * tot[1] / tot[0]:7.2f}  {100 * tot[2] / tot[0]:8.3f}"
              f"  {100 * tot[3] / tot[0]:6.2f}  {100 * tot[4] / tot[0]:8.4f}")
    if args.rows:
        shares = rows_share(args.rows[0], float(args.rows[1]), float(args.rows[2]), args.dt)
        print(f"energy dissipated from t = {args.rows[1]} to {args.rows[2]}, by initial row "
              "(1 = on the wall): share of all")
        print("  ".join(f"{r}: {100 * f:.1f} %" for r, f in shares))
    if args.frames:
        if not slips:
            raise SystemExit("balance.py: --frames: no slip")
        frames(args.frames, slips[0], args.dt, [float(o) for o in args.offsets.split(",")][:6],
               args.output)


if __name__ == "__main__":
    main()
