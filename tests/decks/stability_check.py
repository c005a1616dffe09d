#!/usr/bin/env python3
"""Deck-level checks of the stability tests (tests/stability.cmake), on top of run_deck.py's
way of running a deck (tools/lmp, serially or under mpirun, in a scratch folder).

  stability_check.py DECK [--np N] [--var NAME VALUE ...] [--may-fail]
      [--expect REGEX ...]     the output must match REGEX (multiline)
      [--first REGEX]          REGEX must match, and before any sign of trouble: an ERROR line
                               (other than the one REGEX matches), lost atoms, a nan or inf
      [--finite]               every thermo value of every run is finite, no nan or inf printed
      [--bound COLUMN MAX ...] |value| <= MAX in every thermo row that has the column COLUMN
      [--compare-var NAME VALUE ...] rerun the deck with these variables changed as well and
                               compare thermo row by row, matched by step (the first row of
                               each step: a run that starts where the last ended repeats it)
      [--ignore COLUMN ...]    a thermo column the comparison leaves out
      [--rtol R] [--atol A] [--min-diff D]  the comparison's tolerance; with --min-diff the
                               largest relative difference must also be at least D (a check
                               that measures something)

Without --may-fail the run must succeed.  The largest difference of each thermo column is
printed, so a test's output documents what it measured.
"""
import argparse
import math
import re
import sys

from grancohesive.lammps_run import compare, scratch, thermo_rows
from run_deck import finish, run

TROUBLE = re.compile(r"^ERROR.*$|Lost atoms", re.MULTILINE)


def trouble(text):
    """Signs that something went wrong, as (start, end, text): ERROR lines, lost atoms, and
    lines of numbers (thermo rows) holding a nan or inf.  Echoed commands (INF in a region)
    do not count."""
    found = [(t.start(), t.end(), t.group(0)) for t in TROUBLE.finditer(text)]
    pos = 0
    for line in text.splitlines(keepends=True):
        words = line.split()
        if words:
            try:
                values = [float(w) for w in words]
                if not all(math.isfinite(x) for x in values):
                    found.append((pos, pos + len(line), line.strip()))
            except ValueError:
                pass
        pos += len(line)
    return sorted(found)


def parse_args():
    ap = argparse.ArgumentParser()
    ap.add_argument("deck")
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--var", nargs=2, action="append", default=[])
    ap.add_argument("--may-fail", action="store_true")
    ap.add_argument("--expect", action="append", default=[])
    ap.add_argument("--first")
    ap.add_argument("--finite", action="store_true")
    ap.add_argument("--bound", nargs=2, action="append", default=[])
    ap.add_argument("--compare-var", nargs=2, action="append", default=[])
    ap.add_argument("--rtol", type=float, default=1e-10)
    ap.add_argument("--atol", type=float, default=0.0)
    ap.add_argument("--min-diff", type=float)
    ap.add_argument("--ignore", action="append", default=[])
    return ap.parse_args()


def check_first(first, out):
    """--first: the report is in the output, and no trouble comes wholly before it"""
    failures = []
    m = re.search(first, out, re.MULTILINE)
    if not m:
        failures.append(f"output lacks {first!r}")
    else:
        # trouble wholly before the report (an ERROR line holding the report is the report)
        for start, end, what in trouble(out):
            if end <= m.start():
                failures.append(f"{what[:120]!r} comes before {first!r}")
                break
        print(f"first report: {m.group(0)[:200]}")
        later = [what[:80] for start, end, what in trouble(out) if start > m.end()]
        print(f"after it: {later[:3] if later else 'nothing else went wrong'}")
    return failures


def check_finite(rows, out):
    """--finite: thermo rows, all of them finite, and no sign of trouble in the output"""
    failures = []
    bad = [(h, v) for h, v in rows if not all(math.isfinite(x) for x in v)]
    if bad or not rows:
        failures.append(f"{len(bad)} thermo rows with nan or inf (of {len(rows)})")
    signs = trouble(out)
    if signs:
        failures.append(f"the output shows {signs[0][2][:120]!r}")
    return failures


def check_bounds(bounds, rows):
    """--bound: each column is there and |value| <= its limit in every row that has it"""
    failures = []
    for col, limit in bounds:
        values = [v[h.index(col)] for h, v in rows if col in h]
        if not values:
            failures.append(f"no thermo column {col}")
            continue
        worst = max(abs(x) if math.isfinite(x) else math.inf for x in values)
        print(f"bound: max |{col}| = {worst:.4g} over {len(values)} rows (limit {limit})")
        if not worst <= float(limit):
            failures.append(f"max |{col}| = {worst:.4g} exceeds {limit}")
    return failures


def check_comparison(args, rows):
    """--compare-var: the rerun with the variables changed succeeds, and its thermo agrees
    with rows within the tolerance (and differs by at least --min-diff)"""
    failures = []
    with scratch() as work2:
        changed = dict(args.compare_var)
        variables = [[k, v] for k, v in args.var if k not in changed] + args.compare_var
        rc2, out2 = run(args.deck, args.np, variables, work2)
    if rc2 != 0 or "Total wall time" not in out2:
        failures.append(f"the run with {args.compare_var} failed:\n{out2[-2000:]}")
    else:
        what = f"{args.np} rank(s): {args.var} against {variables}"
        msgs, worst = compare(rows, thermo_rows(out2), args.rtol, args.atol, what, args.ignore,
                              match="step")
        failures += msgs
        if args.min_diff is not None and worst < args.min_diff:
            failures.append(f"largest difference {worst:.3e} below {args.min_diff:g}: "
                            "the comparison measures nothing")
    return failures


def main():
    args = parse_args()
    failures = []
    with scratch() as work:
        rc, out = run(args.deck, args.np, args.var, work)
    print(out[-5000:])
    if not args.may_fail and (rc != 0 or "Total wall time" not in out):
        failures.append(f"the deck failed (exit code {rc})")
    for pattern in args.expect:
        if not re.search(pattern, out, re.MULTILINE):
            failures.append(f"output lacks {pattern!r}")
    if args.first:
        failures += check_first(args.first, out)
    rows = thermo_rows(out)
    if args.finite:
        failures += check_finite(rows, out)
    failures += check_bounds(args.bound, rows)
    if args.compare_var:
        failures += check_comparison(args, rows)
    return finish(failures)


if __name__ == "__main__":
    sys.exit(main())
