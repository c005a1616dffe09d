"""Stick-slip analysis of the shear cell's wall stress (examples/shearcell/in.shearcell).

Library:  events(t, s), summary(t, s), fit_friction(p, tau), load_wall(path),
          mean_se(values), ensemble(rows), fit_power(x, y, se), repeats(values)
CLI:
  tools/stickslip.py RUN.wall.dat [...]          one summary line per file (--json for JSON)
  tools/stickslip.py --table DIR [...] [-o CSV]  a sweep's runs (tools/sweep folders) as CSV
                                                 (smoothing scaled by sqrt(mass) of each run;
                                                 settle_rest, settle_steps, settle_ke: how
                                                 near rest the shear started, from the log)
                      --skip-travel D: each run analysed from where its top has travelled D
                      (t = D / vfr), past the loading; spread_ratio (the spread that sets the
                      slip threshold over the record against over its second half) above 2
                      is warned of: the loading sets the threshold, smaller slips are missed
  tools/stickslip.py --ensemble DIR|FILE [...] [-o CSV]
                      runs that differ only in `seed` grouped: per-seed values and, for each
                      quantity Q, Q (the mean over seeds), Q_se (its standard error, sd / sqrt(n),
                      sd with n - 1), Q_n and Q_values; DIRs are tools/sweep folders, FILEs
                      wall.dat files (one group, one seed each)
  tools/stickslip.py --fit CSV [MORE.csv ...] [--x p --y mean]  fit mean shear = a + b p over the
                      rows of CSV and of the further CSV files
  tools/stickslip.py --repeats RUN.wall.dat [...]  the critical values in order and, for each lag
                      k, how far each is from the one k slips later (repeats()): near 0 at lag 4
                      for the paper's "four periodic critical values"
  tools/stickslip.py --power CSV [MORE.csv ...] --x N --y period   fit y = c x^a over the rows
                      (log-log, weighted by y_se where the CSV has it): the exponent a with its
                      standard error

An event (a slip) is a peak of the shear stress followed by a fall of more than `drop`
times the signal's spread (95th minus 5th percentile), found on the signal smoothed over
`smooth` time units; hysteresis and smoothing keep the ringing after a slip from counting.
Its critical stress is the raw peak, its stress drop the fall to the (smoothed) lowest value
before the stress rises again by the same threshold.  Period: time between successive peaks;
first: the time of the first peak.
"""
import argparse
import csv
import glob
import json
import math
import os
import re
import sys

import numpy as np

from grancohesive import table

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
    hi, lo = band(m)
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


def band(m):
    """The 95th and the 5th percentile of a smoothed signal: its spread scales the slip threshold."""
    return np.percentile(m, 95), np.percentile(m, 5)


def spread_ratio(t, s, smooth=0.1):
    """The spread that events() scales its threshold by (95th minus 5th percentile of the
    smoothed signal), over the whole signal against over its second half.  About 1 for a
    signal in its steady stick-slip; well above 1 where the loading or a slow hardening at the
    start widens it (a large cell's stress rises for tens of r of travel): then the threshold
    is too high for the steady slips, and fewer, larger ones are counted."""
    m = smoothed(np.asarray(t, float), np.asarray(s, float), smooth)
    late = m[len(m) // 2:]
    if len(late) < 2:
        return float("nan")
    (hi, lo), (late_hi, late_lo) = band(m), band(late)
    return float((hi - lo) / (late_hi - late_lo)) if late_hi > late_lo else float("nan")


# a spread_ratio above this: the start of the record sets the slip threshold (the CLI warns)
TRANSIENT_RATIO = 2.0


def summary(t, s, drop=0.3, tmin=0.0, normal=None, smooth=0.1):
    """Critical stress, period, drop and the mean over whole cycles (between the first and
    the last event after tmin); NaN where fewer than two events leave nothing to measure."""
    t, s = np.asarray(t, float), np.asarray(s, float)
    keep = t >= tmin
    t, s = t[keep], s[keep]
    ev = events(t, s, drop, smooth)
    nan = float("nan")
    out = {"spread_ratio": spread_ratio(t, s, smooth), "events": len(ev), "first": ev[0][0] if ev else nan,
           "critical": nan, "critical_sd": nan, "period": nan, "period_sd": nan, "drop": nan, "drop_sd": nan,
           "mean": nan, "cycles": 0,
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


def fit_line(x, y, sig=None):
    """Least squares y = beta0 + beta1 x: (beta, cov, chi2, weighted), weighted by
    sig (standard errors of y, used only if all finite and > 0; then cov follows from them and
    chi2 says how well the line fits) or unweighted (cov from the scatter, NaN with two points;
    chi2 NaN).  None where the points do not fix a line (fewer than two distinct x)."""
    n = len(x)
    A = np.column_stack([np.ones(n), x])
    if n < 2 or np.linalg.matrix_rank(A) < 2:
        return None
    if sig is not None and not (np.all(np.isfinite(sig)) and np.all(sig > 0)):
        sig = None
    if sig is not None:
        W = np.diag(1.0 / sig ** 2)
        cov = np.linalg.inv(A.T @ W @ A)
        beta = cov @ A.T @ W @ y
        return beta, cov, float((((y - A @ beta) / sig) ** 2).sum()), True
    beta = np.linalg.lstsq(A, y, rcond=None)[0]
    cov = np.linalg.inv(A.T @ A) * float(((y - A @ beta) ** 2).sum()) / (n - 2) if n > 2 \
        else np.full((2, 2), float("nan"))
    return beta, cov, float("nan"), False


def fit_friction(p, tau, se=None):
    """Least-squares tau = a + b p: a, b, their standard errors a_se, b_se, and the pressure
    a/b where the two terms are equal.  With se (standard errors of tau, all finite and > 0:
    ensemble means) the fit is weighted by them, and chi2 says how well the line fits (about
    points - 2 if it does); otherwise unweighted, with the errors from the scatter (NaN with
    two points)."""
    p, tau = np.asarray(p, float), np.asarray(tau, float)
    ok = np.isfinite(p) & np.isfinite(tau)
    fit = fit_line(p[ok], tau[ok], None if se is None else np.asarray(se, float)[ok])
    nan = float("nan")
    if fit is None:    # one pressure: no line
        return {"a": nan, "b": nan, "a_se": nan, "b_se": nan, "p_cross": nan, "points": int(ok.sum()),
                "weighted": False, "chi2": nan}
    beta, cov, chi2, weighted = fit
    a, b = float(beta[0]), float(beta[1])
    return {"a": a, "b": b, "a_se": float(math.sqrt(cov[0, 0])), "b_se": float(math.sqrt(cov[1, 1])),
            "p_cross": a / b if b else float("inf"), "points": int(ok.sum()), "weighted": weighted,
            "chi2": chi2}


def run_table(folders, drop, tmin, smooth=0.1, skip_travel=0.0):
    """One row per tools/sweep run folder holding run.wall.dat and params.json; with
    skip_travel, each run's analysis starts once its top has travelled that far (at t =
    skip_travel / vfr, or tmin if later): the same stretch of the shear at every v_fr."""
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
            row = {"run": os.path.relpath(sub, os.path.dirname(top.rstrip("/")) or "."),
                   "_params": list(params)}
            row.update(params)
            start = max(tmin, skip_travel / run_vfr(sub, params)) if skip_travel else tmin
            row["tmin"] = start
            row.update(summary(d["time"], d["shear"], drop, start, d.get("normal"), width))
            # the slab is still a cell on the wall: at the end the top row is less than a
            # diameter, or 10 % of the cell's height, above its start (it hops up at slips and
            # comes back; a tall poured packing dilates while it shears, by 4 to 7 r at 5041
            # discs and 15 r, 7.5 %, at 10201), and over whole cycles the wall carried the load
            # (force balance).  Both fail at v_fr = 5 with p <= 100, where the first slip
            # throws the slab off the wall
            ok = "ytop" not in d or d["ytop"][-1] - d["ytop"][0] < max(2.0, 0.1 * d["ytop"][0])
            # how far the top row rose over the run: a dilating (disordered) packing rises by a
            # few r without leaving the wall, so look at it beside cell_ok
            row["rise"] = float(d["ytop"][-1] - d["ytop"][0]) if "ytop" in d else float("nan")
            # where the cell shears: the mean vx of the bulk over the run over v_fr, about 1/2
            # for a shear spread over the height, 1 for a slab that slides on the wall as a block
            row["slab_v"] = float(np.mean(d["vslab"]) / float(params["vfr"])) \
                if "vslab" in d and float(params.get("vfr", 0)) else float("nan")
            if "p" in params:
                pn = float(params["p"])
                ok = ok and abs(row["normal_mean"] - pn) <= 0.2 * pn
            row["cell_ok"] = int(ok)
            # the style warned of an overlap beyond overlap/warn: the load was more than the
            # springs carry (or dt too large), the run's numbers are not the model's
            # in any part of the run: a resumed run (tools/sweep) keeps the logs of its earlier
            # parts as log.lammps.1, .2, ...
            logs = read_logs(sub)
            row["overlap_warned"] = int("exceeds overlap/warn" in logs)
            row["settle_rest"], row["settle_steps"], row["settle_ke"] = settle_of(sub, logs, params)
            wallclock = open(os.path.join(sub, "done")).read().split()[0]
            row["wallclock_s"] = float(wallclock)
            rows.append(row)
    return rows


def run_vfr(folder, params):
    """The run's top velocity, for --skip-travel: a run that does not move its top has no travel."""
    vfr = float(params.get("vfr", "nan"))
    if not vfr > 0:
        raise ValueError(f"{folder}: --skip-travel needs the run's vfr > 0 (params.json: vfr = "
                         f"{params.get('vfr', 'not set')})")
    return vfr


def read_logs(folder):
    """The text of a run's LAMMPS logs: a resumed run (tools/sweep) keeps the logs of its
    earlier parts as log.lammps.1, .2, ..."""
    text = ""
    for log in sorted(glob.glob(os.path.join(folder, "log.lammps*"))):
        with open(log, errors="replace") as f:
            text += f.read()
    return text


# "settled under p = 1e4: at rest after 281000 steps (kinetic energy 9.4e-05 per mobile disc, mean
# over the last 1000 steps, ...", or at the cap: "settled under p = 1e4 for 500000 steps, kinetic
# energy 0.0014 per mobile disc, ..."
SETTLED = re.compile(r"^in\.shearcell: settled under p = [^:\s]+(: at rest after| for) (\d+) steps,? \(?"
                     r"kinetic energy (\S+) per mobile", re.MULTILINE)


def settle_of(folder, logs, params):
    """How the cell settled under its load, from the deck's line in the log: at rest (1, or 0:
    stopped at the cap), after how many steps, and its kinetic energy per mobile disc (the mean
    over the last 1000 steps at rest, the last value at the cap): how near rest the shear
    started.  A run from a settled cell (fromcell, doc/checkpoints.md) reports the settle of
    the run that saved it.  NaN where no log says."""
    found = SETTLED.search(logs)
    if not found and params.get("fromcell"):
        source = os.path.dirname(os.path.join(folder, params["fromcell"]))
        if os.path.realpath(source) != os.path.realpath(folder):
            found = SETTLED.search(read_logs(source))
    if not found:
        return float("nan"), float("nan"), float("nan")
    return int(found.group(1) != " for"), int(found.group(2)), float(found.group(3))


# the quantities ensemble() averages over seeds
ENSEMBLE_KEYS = ("events", "first", "critical", "period", "drop", "mean", "mean_all", "normal_mean",
                 "cycles", "rise", "slab_v", "spread_ratio")


def mean_se(values):
    """(mean, standard error of the mean, number) of the finite values: se = sd / sqrt(n) with
    the sample sd (n - 1); NaN where there is nothing (mean) or one value (se)."""
    v = np.asarray([x for x in values if x is not None and np.isfinite(x)], float)
    n = len(v)
    if n == 0:
        return float("nan"), float("nan"), 0
    se = float(v.std(ddof=1) / math.sqrt(n)) if n > 1 else float("nan")
    return float(v.mean()), se, n


# run parameters that say where a run's cell came from, not what it is: a run from a saved cell
# (its path differs per seed) and a run without one are the same cell (doc/checkpoints.md)
PROVENANCE = ("fromcell", "savecell")


def ensemble(rows, keys=ENSEMBLE_KEYS, seed="seed"):
    """Group run_table() rows (or any dicts with the key _params, the names of the run's
    parameters) that differ only in `seed` (and in PROVENANCE); one row per group with its
    parameters, `seeds` (the seeds, ;-separated), `runs`, `cells_ok` (how many of them kept
    their slab on the wall), `overlap_warned` (how many had the style's overlap warning),
    `tmin` (where the analysis started, the latest over the seeds),
    N (NT^2, times NZ in 3D: dim 3, or NZ given without dim; where NT is a parameter) and for
    each quantity Q of keys:
    Q (mean over the seeds), Q_se, Q_n (finite values), Q_values (per seed, ;-separated)."""
    groups = {}
    for r in rows:
        names = [k for k in r.get("_params", []) if k != seed and k not in PROVENANCE]
        ident = tuple((k, str(r[k])) for k in sorted(names))
        groups.setdefault(ident, []).append(r)
    out = []
    for ident, members in groups.items():
        members = sorted(members, key=lambda r: str(r.get(seed, "")))
        g = dict(ident)
        if "NT" in g:
            # 3D: times NZ; in.shearcell3d sets dim itself, so a sweep of it has NZ but no dim
            nt = float(g["NT"])
            three = str(g.get("dim", "3" if "NZ" in g else "2")) == "3"
            g["N"] = int(round(nt * nt * (float(g.get("NZ", 4)) if three else 1)))
        g["runs"] = len(members)
        g["seeds"] = ";".join(str(r.get(seed, "")) for r in members)
        g["cells_ok"] = sum(int(r.get("cell_ok", 1)) for r in members)
        g["overlap_warned"] = sum(int(r.get("overlap_warned", 0)) for r in members)
        if "tmin" in members[0]:    # where the analysis started (--skip-travel: the same for the group)
            g["tmin"] = max(float(r["tmin"]) for r in members)
        for k in keys:
            vals = [float(r.get(k, "nan")) for r in members]
            g[k], g[k + "_se"], g[k + "_n"] = mean_se(vals)
            g[k + "_values"] = ";".join(f"{v:.6g}" for v in vals)
        out.append(g)
    return out


def fit_power(x, y, se=None):
    """Least squares of log y = log c + a log x: the exponent a, its standard error a_se, c.
    With se (standard errors of y, all finite and > 0) the fit is weighted by them and a_se
    follows from them (chi2 says how well the law fits: about points - 2 if it does); otherwise
    unweighted, a_se from the scatter (NaN with two points)."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    ok = np.isfinite(x) & np.isfinite(y) & (x > 0) & (y > 0)
    ly = np.log(y[ok])
    fit = fit_line(np.log(x[ok]), ly, None if se is None else np.asarray(se, float)[ok] / y[ok])
    nan = float("nan")
    if fit is None:
        return {"a": nan, "a_se": nan, "c": nan, "points": int(ok.sum()), "weighted": False, "chi2": nan}
    beta, cov, chi2, weighted = fit
    return {"a": float(beta[1]), "a_se": float(math.sqrt(cov[1, 1])), "c": float(math.exp(beta[0])),
            "points": int(ok.sum()), "weighted": weighted, "chi2": chi2}


def repeats(values, kmax=8):
    """{k: rms(c[i + k] - c[i]) / (sqrt 2 sd(c))} for lags k = 1 .. kmax with at least 3 pairs:
    about 1 for values in no order, near 0 at the lag of a repeating set (and its multiples)."""
    c = np.asarray(values, float)
    sd = c.std()
    out = {}
    for k in range(1, kmax + 1):
        if len(c) - k >= 3 and sd > 0:
            d = c[k:] - c[:-k]
            out[k] = float(np.sqrt(np.mean(d ** 2)) / (math.sqrt(2) * sd))
    return out


def file_rows(paths, drop, tmin, smooth):
    """wall.dat files as rows for ensemble(): one group, the file's position as its seed."""
    rows = []
    for k, path in enumerate(paths):
        d = load_wall(path)
        row = {"run": path, "seed": k + 1, "_params": ["seed"]}
        row.update(summary(d["time"], d["shear"], drop, tmin, d.get("normal"), smooth))
        rows.append(row)
    return rows


def write_csv(rows, output):
    keys = list(dict.fromkeys(k for r in rows for k in r if not k.startswith("_")))
    out = open(output, "w", newline="") if output else sys.stdout
    w = csv.DictWriter(out, keys)
    w.writeheader()
    for r in rows:
        w.writerow({k: fmt(r.get(k, "")) for k in keys})
    if output:
        out.close()


def fmt(x):
    return f"{x:.4g}" if isinstance(x, float) else str(x)


def non_negative(text):
    value = float(text)
    if not value >= 0:
        raise argparse.ArgumentTypeError(f"{text}: must be a travel >= 0")
    return value


def parser():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("files", nargs="*")
    ap.add_argument("--drop", type=float, default=0.3, help="event threshold, fraction of the spread")
    ap.add_argument("--smooth", type=float, default=0.1, help="smoothing width (time units)")
    ap.add_argument("--tmin", type=float, default=0.0, help="ignore times before this")
    ap.add_argument("--skip-travel", type=non_negative, default=0.0, metavar="D",
                    help="--table, --ensemble of sweep folders: ignore each run's times before its top "
                         "has travelled D (t < D / vfr), past the loading")
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--table", action="store_true", help="files are sweep folders: write CSV")
    ap.add_argument("-o", "--output", help="CSV file for --table (default stdout)")
    ap.add_argument("--ensemble", action="store_true",
                    help="files are sweep folders or wall.dat files: mean and standard error over seeds")
    ap.add_argument("--fit", metavar="CSV", help="fit mean shear against pressure")
    ap.add_argument("--power", metavar="CSV", help="fit --y = c --x^a (the period law: --x N --y period)")
    ap.add_argument("--x", default="p")
    ap.add_argument("--y", default="mean")
    table.where_option(ap, " (for --fit and --power)")
    ap.add_argument("--repeats", action="store_true", help="files are wall.dat files: repeating critical values")
    return ap


def show_repeats(args):
    """--repeats: for each wall.dat file, its critical values and their repeat lags."""
    for path in args.files:
        d = load_wall(path)
        keep = d["time"] >= args.tmin
        ev = events(d["time"][keep], d["shear"][keep], args.drop, args.smooth)
        crit = [e[1] for e in ev]
        lags = repeats(crit)
        best = min(lags, key=lags.get) if lags else None
        print(f"{path}: {len(crit)} slips, critical values " + " ".join(f"{c:.4g}" for c in crit))
        print("  lag k: rms difference / (sqrt 2 sd): " + ", ".join(f"{k}: {v:.2f}" for k, v in lags.items())
              + (f"; lowest at k = {best}" if best else ""))
    return 0


def fit_columns(path, args):
    """The columns --x, --y and --y's standard errors (None without a y_se column) of the rows
    that pass --where, of the CSV file path and of any CSV files given as positional files."""
    rows = table.read_rows([path] + args.files, args.where)
    se = [float(r[args.y + "_se"]) for r in rows] if rows and args.y + "_se" in rows[0] else None
    return [float(r[args.x]) for r in rows], [float(r[args.y]) for r in rows], se


def weighting(res, y):
    return f"weighted by {y}_se, chi2 {res['chi2']:.3g})" if res["weighted"] else "unweighted)"


def show_fit(args):
    """--fit CSV: the friction law --y = a + b --x."""
    res = fit_friction(*fit_columns(args.fit, args))
    print(json.dumps(res) if args.json else
          f"{args.y} = a + b {args.x}: a = {res['a']:.4g} +- {res['a_se']:.2g}, b = {res['b']:.4g} "
          f"+- {res['b_se']:.2g}, equal at {args.x} = {res['p_cross']:.4g} ({res['points']} points, "
          + weighting(res, args.y))
    return 0


def show_power(args):
    """--power CSV: the power law --y = c --x^a."""
    res = fit_power(*fit_columns(args.power, args))
    print(json.dumps(res) if args.json else
          f"{args.y} = c {args.x}^a: a = {res['a']:.3f} +- {res['a_se']:.3f}, c = {res['c']:.4g} "
          f"({res['points']} points, " + weighting(res, args.y))
    return 0


def show_group(g):
    """An ensemble's per-seed values and means, on stderr."""
    label = " ".join(f"{k} {g[k]}" for k in g if k in g and k not in ("runs", "seeds", "cells_ok", "overlap_warned")
                     and not any(k == q or k.startswith(q + "_") for q in ENSEMBLE_KEYS)
                     and k != "N")
    print(f"{label or 'files'}: seeds {g['seeds']} ({g['cells_ok']} of {g['runs']} cells on the wall"
          + (f", {g['overlap_warned']} with overlap warnings" if g["overlap_warned"] else "") + ")",
          file=sys.stderr)
    for q in ("first", "critical", "period", "drop", "mean"):
        print(f"  {q:>8}: {g[q]:.4g} +- {g[q + '_se']:.2g} (n = {g[q + '_n']}; per seed "
              f"{g[q + '_values'].replace(';', ', ')})", file=sys.stderr)


def write_table(args):
    """--table and --ensemble: the CSV of the runs (or of their ensembles) on stdout or -o."""
    if args.ensemble and args.files and all(os.path.isfile(f) for f in args.files):
        rows = file_rows(args.files, args.drop, args.tmin, args.smooth)
    else:
        try:
            rows = run_table(args.files, args.drop, args.tmin, args.smooth, args.skip_travel)
        except ValueError as err:
            raise SystemExit(f"stickslip: {err}")
    if not rows:
        print("no finished runs found", file=sys.stderr)
        return 1
    for r in rows:
        warn_transient(r["run"], r["spread_ratio"])
    if args.ensemble:
        rows = ensemble(rows)
        for g in rows:    # per-seed values and the means on stderr, the CSV on stdout or -o
            show_group(g)
    write_csv(rows, args.output)
    return 0


def warn_transient(name, ratio):
    if ratio > TRANSIENT_RATIO:
        print(f"WARNING: {name}: the shear stress spreads {ratio:.3g} times as wide over the record as over its "
              "second half: the loading at its start sets the slip threshold, so smaller slips are not counted "
              "(--tmin T or --skip-travel D start the analysis after it)", file=sys.stderr)


def show_summaries(args):
    """wall.dat files: the slips of each; exit code 2 if one has none."""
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
        warn_transient(path, res["spread_ratio"])
        if res["events"] == 0:
            status = 2
    return status


def main():
    ap = parser()
    args = ap.parse_args()
    if args.repeats:
        return show_repeats(args)
    if args.fit:
        return show_fit(args)
    if args.power:
        return show_power(args)
    if args.skip_travel and (not (args.table or args.ensemble) or all(os.path.isfile(f) for f in args.files)):
        ap.error("--skip-travel needs sweep folders (--table, --ensemble DIR): a wall.dat file has no vfr; "
                 "give --tmin T")
    if args.table or args.ensemble:
        return write_table(args)
    if not args.files:
        ap.error("give wall.dat files, --table DIR or --fit CSV")
    return show_summaries(args)

if __name__ == "__main__":
    sys.exit(main())
