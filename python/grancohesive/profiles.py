"""Profiles against height of the 2D shear cell (examples/shearcell/in.shearcell): how dense the
packing is, how many contacts a disc has and how far it moved, band by band above the wall.

Input: LAMMPS text dumps (`write_dump all custom FILE id type x y xu yu radius ...`, sorted by
id) of the cell, the wall row at y = 0, the height along y, periodic in x.  Types as the deck
has them: 1 and 4 bulk, 2 wall (with wallfreeze: the frozen discs too), 3 top layer.

Library:
  read_dump(path)                   box and columns of a dump
  laguerre_areas(x, y, r, lx)       the area of each disc's cell of the radical (Laguerre)
                                    tessellation, periodic in x: the area fraction of a disc's
                                    neighbourhood is pi r^2 / area
  contacts(x, y, r, lx)             the number of discs each disc touches (overlaps, or comes
                                    within 1e-6 r of)
  crossing(x, y, r, lx, heights)    touching pairs across each plane y = h, per unit length
  structure(dump, edges)            per band of centre heights: discs, area fraction, contacts
  displacement(start, end, edges)   per band of starting heights: the mean x displacement
                                    between two dumps of the same cell (unwrapped xu)
  read_layers(path), layer_profile(path, vfr, dt)
                                    the deck's layers.dat: per initial row, vx against time
  mean_se(values)                   mean, standard error (sd with n - 1, over sqrt(n)), n
CLI (tools/python -m grancohesive.profiles ...):
  structure DUMP [...] [--edges 0.5,2.5,...] [--frozen D]
                      per band: the mean over the dumps (seeds) +- its standard error
  displacement START END [START END ...] [--edges ...] [--travel L]
                      per band: the mean displacement over L (the top's travel: v_fr times
                      the shear's duration), over the pairs (seeds) +- its standard error
  layers LAYERS.dat [...] --vfr V [--tmin T]
                      per initial row of the deck's layers.dat (layerevery > 0): mean vx / vfr
                      from time T on and the share of samples above 0.5 vfr, over the files
  figure OUT.png --phi LABEL D1,D2,... [...] --move PANEL LABEL S1:E1,S2:E2,... [...]
                      the two against height in bins of --width r (figure())

Bands are given by their edges in r above the wall row's centres: a disc belongs to the band
[a, b) that holds its centre (for displacement: its centre in START).  The wall discs (type 2)
and the top layer (type 3) are generators of the tessellation but are counted in no band of
structure(); the discs frozen into the wall by wallfreeze D have type 2 as well (--frozen D
counts the discs of type 2 above D/2 as bulk instead: the same cell before the freezing).
"""
import argparse
import math
import sys
import warnings

import numpy as np

from grancohesive import lammps_run


def read_dump(path):
    """(box, columns) of a LAMMPS text dump of one step: box[(lo, hi)] per dimension,
    columns a dict of numpy arrays by the dump's column names."""
    with open(path) as f:
        lines = f.readlines()
    box, i = [], 0
    while i < len(lines):
        if lines[i].startswith("ITEM: BOX BOUNDS"):
            box = [tuple(float(w) for w in lines[i + 1 + k].split()[:2]) for k in range(3)]
        if lines[i].startswith("ITEM: ATOMS"):
            names = lines[i].split()[2:]
            data = np.loadtxt(lines[i + 1:], ndmin=2)
            return box, {n: data[:, k] for k, n in enumerate(names)}
        i += 1
    raise ValueError(f"{path}: no ITEM: ATOMS section")


def laguerre_areas(x, y, r, lx, cutoff=6.0, ytop=None):
    """Area of each disc's cell of the radical tessellation (the power bisector of discs i and j:
    |p - x_i|^2 - r_i^2 = |p - x_j|^2 - r_j^2), periodic in x with period lx.  Each cell is a
    box around the disc (cutoff wide each way, up to ytop if given) clipped by the half-planes
    of the discs (and their periodic images) within 2 cutoff; cells at the edges of the packing
    (the wall row's lower half, the top layer's upper half) are bounded by that box only."""
    n = len(x)
    areas = np.empty(n)
    px = np.concatenate([x - lx, x, x + lx])
    py = np.concatenate([y, y, y])
    pr = np.concatenate([r, r, r])
    for i in range(n):
        hi = y[i] + cutoff if ytop is None else min(y[i] + cutoff, ytop)
        poly = [(x[i] - cutoff, y[i] - cutoff), (x[i] + cutoff, y[i] - cutoff),
                (x[i] + cutoff, hi), (x[i] - cutoff, hi)]
        dx, dy = px - x[i], py - y[i]
        d2 = dx * dx + dy * dy
        near = np.nonzero((d2 < 4 * cutoff * cutoff) & (d2 > 1e-12))[0]
        for j in near[np.argsort(d2[near])]:
            # half-plane a . p <= c (p relative to disc i): the side of i's power bisector
            a = (dx[j], dy[j])
            c = 0.5 * (d2[j] + r[i] ** 2 - pr[j] ** 2)
            poly = _clip(poly, a, c, (x[i], y[i]))
            if not poly:
                break
        areas[i] = _area(poly)
    return areas


def _clip(poly, a, c, o):
    """The part of polygon poly (absolute coordinates) where a . (p - o) <= c."""
    out = []
    m = len(poly)
    for k in range(m):
        p, q = poly[k], poly[(k + 1) % m]
        fp = a[0] * (p[0] - o[0]) + a[1] * (p[1] - o[1]) - c
        fq = a[0] * (q[0] - o[0]) + a[1] * (q[1] - o[1]) - c
        if fp <= 0:
            out.append(p)
        if (fp < 0) != (fq < 0) and fp != fq:
            t = fp / (fp - fq)
            out.append((p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])))
    return out


def _area(poly):
    if len(poly) < 3:
        return 0.0
    s = 0.0
    for k in range(len(poly)):
        p, q = poly[k], poly[(k + 1) % len(poly)]
        s += p[0] * q[1] - q[0] * p[1]
    return abs(s) / 2


def contacts(x, y, r, lx, tol=1e-6):
    """Number of discs each disc touches (centre distance below r_i + r_j + tol), periodic in x:
    the discs it overlaps under the load and those it just touches (the lattice's neighbours in a
    row are exactly 2 r apart)."""
    dx = x[:, None] - x[None, :]
    dx -= lx * np.round(dx / lx)
    dy = y[:, None] - y[None, :]
    d = np.hypot(dx, dy)
    touch = d < r[:, None] + r[None, :] + tol
    np.fill_diagonal(touch, False)
    return touch.sum(axis=1)


def crossing(x, y, r, lx, heights, tol=1e-6):
    """For each height h: the number of touching pairs (as contacts()) with one centre below h
    and the other at or above it, per unit length of the cell: how many contacts hold the
    plane y = h together."""
    dx = x[:, None] - x[None, :]
    dx -= lx * np.round(dx / lx)
    dy = y[:, None] - y[None, :]
    touch = np.hypot(dx, dy) < r[:, None] + r[None, :] + tol
    np.fill_diagonal(touch, False)
    out = []
    for h in heights:
        below = y < h
        out.append(float(np.sum(touch & below[:, None] & ~below[None, :])) / lx)
    return out


def _band(y, edges):
    """Index of the band [edges[k], edges[k + 1]) holding each y; -1 outside."""
    k = np.searchsorted(edges, y, side="right") - 1
    k[(y < edges[0]) | (y >= edges[-1])] = -1
    return k


def structure(dump, edges, frozen=0.0):
    """Per band of centre heights: (discs, mean area fraction pi r^2 / cell area, mean number
    of contacts, contacts across the band's lower edge per unit length), the bulk discs only
    (types 1 and 4; with frozen D also the type-2 discs above D / 2: the discs wallfreeze D
    froze); the contacts across an edge count every disc."""
    box, c = read_dump(dump)
    lx = box[0][1] - box[0][0]
    x, y, r, t = c["x"], c["y"], c["radius"], c["type"].astype(int)
    areas = laguerre_areas(x, y, r, lx)
    z = contacts(x, y, r, lx)
    bulk = (t == 1) | (t == 4) | ((t == 2) & (y > frozen / 2) & (frozen > 0))
    k = _band(y, np.asarray(edges, float))
    across = crossing(x, y, r, lx, edges[:-1])
    rows = []
    for b in range(len(edges) - 1):
        m = bulk & (k == b)
        phi = float(np.mean(np.pi * r[m] ** 2 / areas[m])) if m.any() else float("nan")
        rows.append((int(m.sum()), phi, float(np.mean(z[m])) if m.any() else float("nan"),
                     across[b]))
    return rows


def displacement(start, end, edges):
    """Per band of the starting heights: (discs, mean of xu(end) - xu(start)) over the discs of
    start that are not wall (types 1, 3, 4 in end: discs frozen between the two count as wall)."""
    _, a = read_dump(start)
    _, b = read_dump(end)
    if not np.array_equal(a["id"], b["id"]):
        raise ValueError(f"{start} and {end}: not the same discs (ids differ)")
    move = b["xu"] - a["xu"]
    t = b["type"].astype(int)
    k = _band(a["y"], np.asarray(edges, float))
    rows = []
    for band in range(len(edges) - 1):
        m = (k == band)
        mobile = m & (t != 2)
        rows.append((int(mobile.sum()), float(np.mean(move[m])) if m.any() else float("nan")))
    return rows


def read_layers(path):
    """(steps, vx) of a layers.dat (fix ave/chunk of in.shearcell, layerevery > 0): vx[k, c] is
    the mean vx of initial row c + 1 at the k-th step (NaN where the row has no mobile disc)."""
    steps, blocks = lammps_run.chunk_blocks(path)
    rows = [[float(w[2]) if int(w[1]) > 0 else float("nan") for w in b] for b in blocks]
    width = max(len(b) for b in rows)
    vx = np.full((len(rows), width), np.nan)
    for k, b in enumerate(rows):
        vx[k, :len(b)] = b
    return np.asarray(steps), vx


def layer_profile(path, vfr, dt, tmin=1.0, moving=0.5):
    """Per initial row (1 = on the wall): the mean of vx / vfr over the samples from time tmin
    on, and the share of those samples in which the row moves at more than moving vfr."""
    steps, vx = read_layers(path)
    keep = steps * dt >= tmin
    u = vx[keep] / vfr
    with np.errstate(invalid="ignore"), warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)    # rows without a mobile disc: NaN
        return np.nanmean(u, axis=0), np.nanmean(np.where(np.isnan(u), np.nan, u > moving), axis=0)


def mean_se(values):
    """(mean, standard error sd / sqrt(n) with the sample sd, n) of the finite values."""
    v = np.asarray([x for x in values if np.isfinite(x)], float)
    if len(v) == 0:
        return float("nan"), float("nan"), 0
    se = float(v.std(ddof=1) / math.sqrt(len(v))) if len(v) > 1 else float("nan")
    return float(v.mean()), se, len(v)


def _fmt(m, se, digits=3):
    if not np.isfinite(m):
        return "-"
    if not np.isfinite(se):
        return f"{m:.{digits}f}"
    return f"{m:.{digits}f} ± {se:.{digits}f}"


def binned(y, v, width, ymax, start=0.5):
    """Centres and means of v over bins [start + k width, start + (k + 1) width) of y up to
    ymax (NaN: empty)."""
    edges = np.arange(start, ymax + width, width)
    k = np.searchsorted(edges, y, side="right") - 1
    mid = edges[:-1] + width / 2
    out = np.full(len(mid), np.nan)
    for b in range(len(mid)):
        m = k == b
        if m.any():
            out[b] = v[m].mean()
    return mid, out


def _phi_panel(ax, phi, width, ymax):
    """The left panel: the area fraction of the bulk discs against height, one curve per label."""
    for label, dumps in phi:
        curves = []
        for path in dumps:
            box, c = read_dump(path)
            t = c["type"].astype(int)
            r = c["radius"]
            f = np.pi * r ** 2 / laguerre_areas(c["x"], c["y"], r, box[0][1] - box[0][0])
            bulk = (t == 1) | (t == 4)
            curves.append(binned(c["y"][bulk], f[bulk], width, ymax)[1])
        mid = binned(np.zeros(1), np.zeros(1), width, ymax)[0]
        ax.plot(np.nanmean(curves, axis=0), mid, "o-", ms=3, label=label)
    ax.set_xlabel(f"area fraction (bands of {width:g} r)")
    ax.set_ylabel("height above the wall row (r)")
    lo = ax.get_xlim()
    ax.set_xlim(lo[0] - 0.4 * (lo[1] - lo[0]), lo[1])    # room for the legend on the left
    ax.legend(fontsize=7, loc="upper left")


def _move_panel(ax, panel, move, travel, width, ymax, frozen):
    """One panel of displacement against starting height: the curves of move in panel."""
    for p, label, pairs in move:
        if p != panel:
            continue
        curves = []
        for start, end in pairs:
            _, a = read_dump(start)
            _, b = read_dump(end)
            curves.append(binned(a["y"], (b["xu"] - a["xu"]) / travel, width, ymax)[1])
        mid = binned(np.zeros(1), np.zeros(1), width, ymax)[0]
        ax.plot(np.nanmean(curves, axis=0), mid, "o-", ms=3, label=label)
    for h in frozen:
        ax.axhline(h, color="gray", lw=0.6, ls=":")
    ax.set_xlim(-0.05, 1.05)
    ax.set_title(panel, fontsize=9)
    ax.set_xlabel(f"x displacement / {travel:g}")
    ax.legend(fontsize=7, loc="upper left")


def figure(output, phi=(), move=(), travel=1.0, width=2.0, ymax=16.0, frozen=()):
    """A PNG: on the left the area fraction of the bulk discs against height (phi: (label,
    [dumps]), the mean over the dumps of the per-disc fraction in bins of width r from 0.5 r
    up: those of the tables with the default width); then one
    panel per kind of cell (move: (panel, label, [(start, end)]): the mean displacement over
    travel of the discs of each bin of starting height, over the pairs; frozen: heights
    drawn as dotted lines, the wallfreeze D of the runs)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    panels = []
    for panel, _, _ in move:
        if panel not in panels:
            panels.append(panel)
    fig, axes = plt.subplots(1, 1 + len(panels), figsize=(3.2 * (1 + len(panels)), 4.2),
                             sharey=True, squeeze=False)
    axes = axes[0]
    _phi_panel(axes[0], phi, width, ymax)
    for ax, panel in zip(axes[1:], panels):
        _move_panel(ax, panel, move, travel, width, ymax, frozen)
    axes[0].set_ylim(0, ymax)
    fig.tight_layout()
    fig.savefig(output, dpi=90)


DEFAULT_EDGES = "0.5,2.5,4.5,6.5,8.5,20,35"


def parser():
    ap = argparse.ArgumentParser(prog="python3 -m grancohesive.profiles",
                                 description=__doc__.split("\n\n")[0])
    sub = ap.add_subparsers(dest="what", required=True)
    s = sub.add_parser("structure", help="area fraction and contacts per band, over dumps")
    s.add_argument("dumps", nargs="+")
    s.add_argument("--edges", default=DEFAULT_EDGES, help="band edges in r above the wall row")
    s.add_argument("--frozen", type=float, default=0.0,
                   help="wallfreeze D of the dumps: count its frozen discs as bulk")
    d = sub.add_parser("displacement", help="mean x displacement per band, over START END pairs")
    d.add_argument("pairs", nargs="+", metavar="START END")
    d.add_argument("--edges", default=DEFAULT_EDGES)
    d.add_argument("--travel", type=float, default=1.0,
                   help="divide by this (the top's travel, v_fr times the duration)")
    f = sub.add_parser("figure", help="area fraction and displacement against height, a PNG")
    f.add_argument("output")
    f.add_argument("--phi", nargs=2, action="append", default=[], metavar=("LABEL", "DUMPS"),
                   help="a curve of the area fraction: DUMPS comma-separated (the seeds)")
    f.add_argument("--move", nargs=3, action="append", default=[],
                   metavar=("PANEL", "LABEL", "PAIRS"),
                   help="a displacement curve in panel PANEL: PAIRS comma-separated START:END")
    f.add_argument("--travel", type=float, default=1.0)
    f.add_argument("--width", type=float, default=2.0, help="bin width (r), from 0.5 r up")
    f.add_argument("--ymax", type=float, default=16.0)
    f.add_argument("--frozen", default="", help="heights to mark (comma-separated)")
    g = sub.add_parser("layers", help="per initial row: mean vx / vfr and the share of time it "
                                      "moves with the top, over layers.dat files (seeds)")
    g.add_argument("files", nargs="+")
    g.add_argument("--vfr", type=float, required=True)
    g.add_argument("--dt", type=float, default=1e-4)
    g.add_argument("--tmin", type=float, default=1.0, help="leave out the time before this")
    g.add_argument("--rows", type=int, default=6, help="show the rows 1 .. this")
    return ap


def layers_main(args):
    """layers: per initial row, over the files."""
    per = [layer_profile(p, args.vfr, args.dt, args.tmin) for p in args.files]
    print(f"initial row\tvx / vfr (from t = {args.tmin:g})\tshare of time above 0.5 vfr\tvx / vfr per file")
    for c in range(args.rows):
        u = [row[0][c] if c < len(row[0]) else float("nan") for row in per]
        f = [row[1][c] if c < len(row[1]) else float("nan") for row in per]
        print(f"{c + 1}\t{_fmt(*mean_se(u)[:2])}\t{_fmt(*mean_se(f)[:2], 2)}\t"
              + " ".join(f"{v:.3f}" for v in u))
    return 0


def figure_main(args):
    """figure: the PNG of figure() from the command line's curves."""
    figure(args.output, [(label, dumps.split(",")) for label, dumps in args.phi],
           [(p, label, [tuple(q.split(":")) for q in pairs.split(",")])
            for p, label, pairs in args.move],
           args.travel, args.width, args.ymax,
           [float(v) for v in args.frozen.split(",") if v])
    return 0


def structure_main(args, edges, names):
    """structure: per band, over the dumps."""
    per = [structure(p, edges, args.frozen) for p in args.dumps]
    print("band (r above the wall row)\tdiscs\tarea fraction\tcontacts per disc\t"
          "contacts across its lower edge per r\tarea fraction per dump")
    for k, name in enumerate(names):
        n = mean_se([row[k][0] for row in per])
        phi = mean_se([row[k][1] for row in per])
        z = mean_se([row[k][2] for row in per])
        a = mean_se([row[k][3] for row in per])
        print(f"{name}\t{n[0]:.1f}\t{_fmt(*phi[:2])}\t{_fmt(z[0], z[1], 2)}\t{_fmt(*a[:2])}\t"
              + " ".join(f"{row[k][1]:.3f}" for row in per))
    return 0


def displacement_main(ap, args, edges, names):
    """displacement: per band, over the START END pairs."""
    if len(args.pairs) % 2:
        ap.error("displacement: START END in pairs")
    pairs = list(zip(args.pairs[0::2], args.pairs[1::2]))
    per = [displacement(a, b, edges) for a, b in pairs]
    print(f"band (r above the wall row, at the start)\tmobile discs\tdisplacement / {args.travel:g}"
          "\tper pair")
    for k, name in enumerate(names):
        n = mean_se([row[k][0] for row in per])
        values = [row[k][1] / args.travel for row in per]
        u = mean_se(values)
        print(f"{name}\t{n[0]:.1f}\t{_fmt(*u[:2])}\t" + " ".join(f"{v:.3f}" for v in values))
    return 0


def main(argv=None):
    ap = parser()
    args = ap.parse_args(argv)
    if args.what == "layers":
        return layers_main(args)
    if args.what == "figure":
        return figure_main(args)
    edges = [float(v) for v in args.edges.split(",")]
    names = [f"[{a:g}, {b:g})" for a, b in zip(edges, edges[1:])]
    if args.what == "structure":
        return structure_main(args, edges, names)
    return displacement_main(ap, args, edges, names)


if __name__ == "__main__":
    sys.exit(main())
