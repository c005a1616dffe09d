#!/usr/bin/python3
"""Stick-slip analysis of the shear cell's wall stress (examples/shearcell/in.shearcell).

Library:  events(t, s), summary(t, s), fit_friction(p, tau), load_wall(path)
CLI:
  tools/stickslip.py RUN.wall.dat [...]          one summary line per file (--json for JSON)
  tools/stickslip.py --table DIR [...] [-o CSV]  a sweep's runs (tools/sweep folders) as CSV
                                                 (smoothing scaled by sqrt(mass) of each run)
  tools/stickslip.py --fit CSV [--x p --y mean]  fit mean shear = a + b p over CSV rows

An event (a slip) is a peak of the shear stress followed by a fall of more than `drop`
times the signal's spread (95th minus 5th percentile), found on the signal smoothed over
`smooth` time units; hysteresis and smoothing keep the ringing after a slip from counting.
Its critical stress is the raw peak, its stress drop the fall to the (smoothed) lowest value
before the stress rises again by the same threshold.  Period: time between successive peaks.
"""
import argparse
import csv
import json
import math
import os
import sys

import numpy as np

# wall.dat columns written by fix ave/time in in.shearcell
COLUMNS = ("step", "time", "shear", "normal", "vslab", "ytop")


def load_wall(path):
    data = np.loadtxt(path, comments="#", ndmin=2)
    return {name: data[:, k] for k, name in enumerate(COLUMNS[: data.shape[1]])}


def smoothed(t, s, width):
    """Centred running mean over `width` time units (the edges average what they have)."""
    if width <= 0 or len(s) < 3:
        return s.copy()
    n = int(round(width / np.median(np.diff(t))))
    if n < 2:
        return s.copy()
    kernel = np.ones(n)
    return np.convolve(s, kernel, "same") / np.convolve(np.ones_like(s), kernel, "same")


def events(t, s, drop=0.3, smooth=0.1, floor=0.05):
    """Slip events as a list of (peak time, critical stress, stress drop, end time).

    The hysteresis runs on the signal smoothed over `smooth` time units, so that the
    ringing after a slip (period ~0.05 with the paper's kn and m = 1) is not taken for
    slips; the critical stress is the raw maximum within `smooth` of the smoothed peak.
    A fall counts if it exceeds `drop` times the spread and `floor` times the level."""
    t, s = np.asarray(t, float), np.asarray(s, float)
    if len(s) < 3:
        return []
    m = smoothed(t, s, smooth)
    hi, lo = np.percentile(m, 95), np.percentile(m, 5)
    # a fall must also exceed `floor` of the stress level: noise on steady sliding is no slip
    thr = max(drop * (hi - lo), floor * max(abs(hi), abs(lo)))
    if thr <= 0:
        return []
    found = []

    def record(ip, il):
        near = np.abs(t - t[ip]) <= max(smooth, 0.0)
        crit = float(s[near].max())
        found.append((float(t[near][np.argmax(s[near])]), crit, crit - float(m[il]), float(t[il])))

    i_peak, i_low, falling = 0, 0, False
    for i in range(1, len(m)):
        if not falling:
            if m[i] > m[i_peak]:
                i_peak = i
            elif m[i_peak] - m[i] > thr:
                falling, i_low = True, i
        else:
            if m[i] < m[i_low]:
                i_low = i
            elif m[i] - m[i_low] > thr:
                record(i_peak, i_low)
                falling, i_peak = False, i
    if falling:    # the series ends in a fall: the slip happened, its low may be later
        record(i_peak, i_low)
    return found


def summary(t, s, drop=0.3, tmin=0.0, normal=None, smooth=0.1):
    """Critical stress, period, drop and the mean over whole cycles (between the first and
    the last event after tmin); NaN where fewer than two events leave nothing to measure."""
    t, s = np.asarray(t, float), np.asarray(s, float)
    keep = t >= tmin
    t, s = t[keep], s[keep]
    ev = events(t, s, drop, smooth)
    nan = float("nan")
    out = {"events": len(ev), "critical": nan, "critical_sd": nan, "period": nan,
           "period_sd": nan, "drop": nan, "drop_sd": nan, "mean": nan, "cycles": 0,
           "mean_all": float(np.mean(s)) if len(s) else nan, "normal_mean": nan}
    if ev:
        peaks = np.array([e[1] for e in ev])
        drops = np.array([e[2] for e in ev])
        out.update(critical=float(peaks.mean()), critical_sd=float(peaks.std()),
                   drop=float(drops.mean()), drop_sd=float(drops.std()))
    if len(ev) >= 2:
        times = np.array([e[0] for e in ev])
        gaps = np.diff(times)
        out.update(period=float(gaps.mean()), period_sd=float(gaps.std()), cycles=len(gaps))
        cyc = (t >= times[0]) & (t < times[-1])
        out["mean"] = float(np.mean(s[cyc]))
        if normal is not None:
            out["normal_mean"] = float(np.mean(np.asarray(normal, float)[keep][cyc]))
    return out


def fit_friction(p, tau):
    """Least-squares tau = a + b p; returns a, b and the pressure a/b where they are equal."""
    p, tau = np.asarray(p, float), np.asarray(tau, float)
    ok = np.isfinite(p) & np.isfinite(tau)
    b, a = np.polyfit(p[ok], tau[ok], 1)
    return {"a": float(a), "b": float(b), "p_cross": float(a / b) if b else float("inf"),
            "points": int(ok.sum())}


def run_table(folders, drop, tmin, smooth=0.1):
    """One row per tools/sweep run folder holding run.wall.dat and params.json."""
    rows = []
    for top in folders:
        subs = [top] if os.path.exists(os.path.join(top, "run.wall.dat")) else \
            [os.path.join(top, d) for d in sorted(os.listdir(top))]
        for sub in subs:
            wall = os.path.join(sub, "run.wall.dat")
            if not os.path.exists(wall) or not os.path.exists(os.path.join(sub, "done")):
                continue
            params = json.load(open(os.path.join(sub, "params.json")))
            d = load_wall(wall)
            # the ringing after a slip has the contact period, which grows as sqrt(mass)
            width = smooth * math.sqrt(float(params.get("mass", 1.0)))
            row = {"run": os.path.relpath(sub, os.path.dirname(top.rstrip("/")) or ".")}
            row.update(params)
            row.update(summary(d["time"], d["shear"], drop, tmin, d.get("normal"), width))
            # the slab is still a cell on the wall: at the end the top row is less than a
            # diameter above its start (it hops up at slips and comes back), and over whole cycles the wall carried the load (force balance).  Both
            # fail at v_fr = 5 with p <= 100, where the first slip throws the slab off the wall
            ok = "ytop" not in d or d["ytop"][-1] - d["ytop"][0] < 2.0
            if "p" in params:
                pn = float(params["p"])
                ok = ok and abs(row["normal_mean"] - pn) <= 0.2 * pn
            row["cell_ok"] = int(ok)
            wallclock = open(os.path.join(sub, "done")).read().split()[0]
            row["wallclock_s"] = float(wallclock)
            rows.append(row)
    return rows


def fmt(x):
    return f"{x:.4g}" if isinstance(x, float) else str(x)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("files", nargs="*")
    ap.add_argument("--drop", type=float, default=0.3, help="event threshold, fraction of the spread")
    ap.add_argument("--smooth", type=float, default=0.1, help="smoothing width (time units)")
    ap.add_argument("--tmin", type=float, default=0.0, help="ignore times before this")
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--table", action="store_true", help="files are sweep folders: write CSV")
    ap.add_argument("-o", "--output", help="CSV file for --table (default stdout)")
    ap.add_argument("--fit", metavar="CSV", help="fit mean shear against pressure")
    ap.add_argument("--x", default="p")
    ap.add_argument("--y", default="mean")
    ap.add_argument("--where", nargs=2, action="append", default=[], metavar=("COL", "VALUE"),
                    help="only rows with COL == VALUE (for --fit)")
    args = ap.parse_args()

    if args.fit:
        rows = [r for r in csv.DictReader(open(args.fit))
                if all(r.get(c) == v for c, v in args.where)]
        res = fit_friction([float(r[args.x]) for r in rows], [float(r[args.y]) for r in rows])
        print(json.dumps(res) if args.json else
              f"{args.y} = a + b {args.x}: a = {res['a']:.4g}, b = {res['b']:.4g}, "
              f"equal at {args.x} = {res['p_cross']:.4g} ({res['points']} points)")
        return 0
    if args.table:
        rows = run_table(args.files, args.drop, args.tmin, args.smooth)
        if not rows:
            print("no finished runs found", file=sys.stderr)
            return 1
        keys = list(dict.fromkeys(k for r in rows for k in r))
        out = open(args.output, "w", newline="") if args.output else sys.stdout
        w = csv.DictWriter(out, keys)
        w.writeheader()
        for r in rows:
            w.writerow({k: fmt(r.get(k, "")) for k in keys})
        return 0
    if not args.files:
        ap.error("give wall.dat files, --table DIR or --fit CSV")
    status = 0
    for path in args.files:
        d = load_wall(path)
        res = summary(d["time"], d["shear"], args.drop, args.tmin, d.get("normal"), args.smooth)
        if args.json:
            print(json.dumps(dict(file=path, **res)))
        else:
            print(f"{path}: {res['events']} slips; critical {res['critical']:.4g} "
                  f"(sd {res['critical_sd']:.2g}), period {res['period']:.4g} "
                  f"(sd {res['period_sd']:.2g}), drop {res['drop']:.4g}, mean over "
                  f"{res['cycles']} cycles {res['mean']:.4g}")
        if res["events"] == 0:
            status = 2
    return status


if __name__ == "__main__":
    sys.exit(main())
