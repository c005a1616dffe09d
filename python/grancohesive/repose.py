"""The angle of repose of a pile in a rotating drum (examples/drum), from a LAMMPS dump.

  tools/repose.py DUMP --radius R [--out FILE] [--plot PNG] [--column W] [--trim F]
                  [--wall W] [--from-time T] [--dt DT] [--label TEXT]
                  [--compare DUMP2 [--label2 TEXT]] ...

DUMP: a `dump custom` text file with id, x, y and radius (examples/drum/in.drum writes one),
the drum's axis at x = y = 0, gravity along -y.  For each dumped step the free surface is
fitted: the discs within W (default 1.5) of the drum's wall are left out (discs the drum
carries round, or stuck to it by the attraction), the rest are cut into columns of width
--column (default 2) along x, and the top of each column (the highest disc edge, y + radius) is
taken; the columns whose x lies in the middle of the pile (the fraction --trim, default 0.2,
of the pile's extent left out at each end, where the surface meets the drum) are fitted with
a straight line by least squares.  The angle of repose is atan(slope) in degrees (positive:
the surface rises to +x, as it does for a drum turning counter-clockwise).

Output: FILE (default DUMP + ".repose"): a row per dumped step, `step angle_deg columns
rms_residual`; on the screen the mean and standard deviation of the angle over the steps
after --from-time (in steps if --dt is not given; default: the second half of the steps).
--plot: the angle against the step (or the time, with --dt) as PNG (matplotlib; each
--compare another dump drawn on the same axes, its file DUMP2.repose, its label the --label2
of the same rank).
"""
import argparse
import math
import statistics
import sys


def frames(path):
    """(step, [(x, y, radius)]) for each snapshot of a dump custom file"""
    with open(path) as f:
        lines = iter(f)
        for line in lines:
            if not line.startswith("ITEM: TIMESTEP"):
                continue
            step = int(next(lines))
            next(lines)                              # ITEM: NUMBER OF ATOMS
            n = int(next(lines))
            line = next(lines)                       # ITEM: BOX BOUNDS
            for _ in range(3):
                next(lines)
            cols = next(lines).split()[2:]           # ITEM: ATOMS id type x y radius
            ix, iy, ir = cols.index("x"), cols.index("y"), cols.index("radius")
            atoms = []
            for _ in range(n):
                w = next(lines).split()
                atoms.append((float(w[ix]), float(w[iy]), float(w[ir])))
            yield step, atoms


def fit_surface(atoms, radius, column=2.0, trim=0.2, wall=1.5):
    """(angle in degrees, columns fitted, rms residual) of the free surface, or None"""
    inner = [(x, y, r) for x, y, r in atoms if math.hypot(x, y) + r < radius - wall]
    if len(inner) < 10:
        return None
    tops = {}
    for x, y, r in inner:
        k = math.floor(x / column)
        tops[k] = max(tops.get(k, -math.inf), y + r)
    xs = sorted(tops)
    lo, hi = xs[0], xs[-1]
    cut = trim * (hi - lo + 1)
    pts = [((k + 0.5) * column, tops[k]) for k in xs if lo + cut <= k <= hi - cut]
    if len(pts) < 3:
        return None
    mx = statistics.fmean(p[0] for p in pts)
    my = statistics.fmean(p[1] for p in pts)
    sxx = sum((p[0] - mx) ** 2 for p in pts)
    sxy = sum((p[0] - mx) * (p[1] - my) for p in pts)
    slope = sxy / sxx
    res = math.sqrt(statistics.fmean((p[1] - my - slope * (p[0] - mx)) ** 2 for p in pts))
    return math.degrees(math.atan(slope)), len(pts), res


def angles(path, args):
    rows = []
    for step, atoms in frames(path):
        fit = fit_surface(atoms, args.radius, args.column, args.trim, args.wall)
        if fit:
            rows.append((step,) + fit)
    return rows


def summary(rows, args, label):
    if not rows:
        print(f"{label}: no step with a surface to fit")
        return None
    scale = args.dt or 1.0
    start = args.from_time if args.from_time is not None else rows[len(rows) // 2][0] * scale
    late = [a for s, a, _, _ in rows if s * scale >= start]
    if not late:
        print(f"{label}: no step after {start:g}")
        return None
    mean = statistics.fmean(late)
    sd = statistics.stdev(late) if len(late) > 1 else 0.0
    print(f"{label}: angle of repose {mean:.1f} deg (standard deviation {sd:.1f}, {len(late)} "
          f"steps from {'time' if args.dt else 'step'} {start:g}; {len(rows)} steps fitted)")
    return mean, sd


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dump")
    ap.add_argument("--radius", type=float, required=True)
    ap.add_argument("--out")
    ap.add_argument("--plot")
    ap.add_argument("--column", type=float, default=2.0)
    ap.add_argument("--trim", type=float, default=0.2)
    ap.add_argument("--wall", type=float, default=1.5)
    ap.add_argument("--from-time", type=float)
    ap.add_argument("--dt", type=float)
    ap.add_argument("--label", default=None)
    ap.add_argument("--compare", action="append", default=[])
    ap.add_argument("--label2", action="append", default=[])
    args = ap.parse_args()

    series = [(args.dump, args.label or args.dump)]
    for k, path in enumerate(args.compare):
        series.append((path, args.label2[k] if k < len(args.label2) else path))
    results = []
    for k, (path, label) in enumerate(series):
        rows = angles(path, args)
        out = args.out if (args.out and k == 0) else path + ".repose"
        with open(out, "w") as f:
            f.write("# step angle_deg columns rms_residual\n")
            for s, a, n, r in rows:
                f.write(f"{s} {a:.4f} {n} {r:.4f}\n")
        results.append((label, rows, summary(rows, args, label)))
    if args.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(7, 4))
        scale = args.dt or 1.0
        for label, rows, stat in results:
            text = label + (f" (mean {stat[0]:.1f} deg)" if stat else "")
            ax.plot([s * scale for s, *_ in rows], [a for _, a, *_ in rows], label=text)
        ax.set_xlabel("time" if args.dt else "step")
        ax.set_ylabel("angle of repose (deg)")
        ax.legend()
        ax.grid(alpha=0.3)
        fig.tight_layout()
        fig.savefig(args.plot, dpi=100)
    return 0 if all(stat for _, _, stat in results) else 1


if __name__ == "__main__":
    sys.exit(main())
