#!/usr/bin/env python3
"""Run a LAMMPS deck through tools/lmp (serially or under mpirun) and check what it printed.

  run_deck.py DECK [--np N] [--grid PXxPYxPZ] [--var NAME VALUE ...] [--expect REGEX ...]
              [--reject REGEX ...] [--expect-error REGEX] [--same-as-np M ...]
              [--same-as-grid M PXxPYxPZ ...] [--rtol R] [--atol A] [--compare-deck DECK2]
              [--expect-files GLOB N ...] [--log-only]

Without --expect-error the run must succeed.  --expect-files requires exactly N non-empty
files matching GLOB in the run's working folder.  --same-as-np reruns the deck on M ranks and
requires every thermo column to agree to the tolerance (|a - b| <= atol + rtol max(|a|, |b|);
atol is 0 unless given); --compare-deck runs a second deck (same variables) and compares
thermo the same way.  --reject fails the test if the output matches REGEX.  --log-only runs
with `-screen none`, as on a cluster, and checks log.lammps (what rank 0 wrote) instead.
Processor grids: --grid and --same-as-grid M PXxPYxPZ pass -var px PX -var py PY -var pz PZ
(on M ranks), for a deck that says `processors ${px} ${py} ${pz}` (with `variable px index *`
and so on as its defaults).
"""
import argparse
import glob
import os
import re
import sys

from grancohesive import lammps_run
from grancohesive.lammps_run import compare, scratch, thermo_rows


def run(deck, np, variables, workdir, log_only=False):
    """Run deck through tools/lmp on np ranks in workdir, echoing its commands: (exit code,
    what it printed), or with log_only (-screen none) (exit code, its log.lammps)."""
    cmd = lammps_run.command(deck, variables, np, echo="log" if log_only else "screen",
                             screen=not log_only)
    rc, out = lammps_run.run(cmd, workdir, timeout=1200)
    if log_only:
        log = os.path.join(workdir, "log.lammps")
        with open(log) if os.path.exists(log) else open(os.devnull) as f:
            return rc, f.read()
    return rc, out


def grid_vars(grid):
    """'2x1x1' -> the deck variables px py pz"""
    parts = grid.lower().split("x")
    if len(parts) != 3:
        raise SystemExit(f"run_deck.py: grid {grid!r} is not PXxPYxPZ")
    return [["px", parts[0]], ["py", parts[1]], ["pz", parts[2]]]


def in_ranges(values, expects):
    """The checks --expect KEY LO HI of the scene checkers: LO <= values[KEY] <= HI for each
    (KEY, LO, HI) of expects (a missing KEY fails).  Prints a line per check; returns the
    failures."""
    failures = []
    for key, lo, hi in expects:
        value = values.get(key, float("nan"))
        ok = float(lo) <= value <= float(hi)
        print(f"{'ok  ' if ok else 'FAIL'} {key} = {value:.6g}, expected in [{lo}, {hi}]")
        if not ok:
            failures.append(f"{key} = {value:.6g} not in [{lo}, {hi}]")
    return failures


def finish(failures):
    """Print the verdict; the exit code for CTest."""
    for f in failures:
        print("FAIL:", f)
    print("FAILED" if failures else "PASSED")
    return 1 if failures else 0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("deck")
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--grid")
    ap.add_argument("--var", nargs=2, action="append", default=[])
    ap.add_argument("--expect", action="append", default=[])
    ap.add_argument("--expect-error")
    ap.add_argument("--same-as-np", type=int, action="append", default=[])
    ap.add_argument("--same-as-grid", nargs=2, action="append", default=[])
    ap.add_argument("--reject", action="append", default=[])
    ap.add_argument("--log-only", action="store_true")
    ap.add_argument("--expect-files", nargs=2, action="append", default=[], metavar=("GLOB", "N"))
    ap.add_argument("--atol", type=float, default=0.0)
    ap.add_argument("--compare-deck")
    ap.add_argument("--rtol", type=float, default=1e-10)
    args = ap.parse_args()

    failures = []
    with scratch() as work:
        base_vars = args.var + (grid_vars(args.grid) if args.grid else [])
        rc, out = run(args.deck, args.np, base_vars, work, args.log_only)
        print(out[-4000:])
        if args.expect_error:
            if rc == 0:
                failures.append("the deck was expected to fail but succeeded")
            if not re.search(args.expect_error, out):
                failures.append(f"no error matching {args.expect_error!r}")
        elif rc != 0 or "Total wall time" not in out:
            failures.append(f"the deck failed (exit code {rc})")
        for pattern in args.expect:
            if not re.search(pattern, out, re.MULTILINE):
                failures.append(f"output lacks {pattern!r}")
        for pattern in args.reject:
            if re.search(pattern, out, re.MULTILINE):
                failures.append(f"output has {pattern!r}")
        for pattern, count in args.expect_files:
            files = [f for f in glob.glob(os.path.join(work, pattern)) if os.path.getsize(f) > 0]
            print(f"{len(files)} non-empty files {pattern}: {sorted(map(os.path.basename, files))}")
            if len(files) != int(count):
                failures.append(f"{len(files)} non-empty files {pattern}, expected {count}")
        base = thermo_rows(out)
        what = f"{args.np} ranks" + (f" ({args.grid})" if args.grid else "")
        others = [(np, None) for np in args.same_as_np] + [(int(np), g) for np, g in args.same_as_grid]
        for np, grid in others:
            with scratch() as work2:
                rc2, out2 = run(args.deck, np, args.var + (grid_vars(grid) if grid else []), work2)
            if rc2 != 0:
                failures.append(f"the run on {np} ranks failed:\n{out2[-2000:]}")
                continue
            other = f"{np} ranks" + (f" ({grid})" if grid else "")
            failures += compare(base, thermo_rows(out2), args.rtol, args.atol,
                                f"{what} against {other}")[0]
        if args.compare_deck:
            with scratch() as work2:
                rc2, out2 = run(args.compare_deck, args.np, args.var, work2)
            if rc2 != 0:
                failures.append(f"{args.compare_deck} failed:\n{out2[-2000:]}")
            else:
                failures += compare(base, thermo_rows(out2), args.rtol, args.atol,
                                    f"{args.deck} against {args.compare_deck}")[0]
    return finish(failures)


if __name__ == "__main__":
    sys.exit(main())
