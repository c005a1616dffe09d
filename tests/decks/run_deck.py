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
import subprocess
import sys
import tempfile

TOP = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
LMP = os.path.join(TOP, "tools", "lmp")


def scratch():
    """A fresh working folder for one run, removed afterwards: under $GRANCOH_TMP when set
    (CTest sets it to tests/tmp of the build folder, so that two suites never share a path),
    else in the system's temporary folder."""
    root = os.environ.get("GRANCOH_TMP") or None
    if root:
        os.makedirs(root, exist_ok=True)
    return tempfile.TemporaryDirectory(prefix="grancoh-", dir=root)


def run(deck, np, variables, workdir, log_only=False):
    cmd = [LMP, "-in", os.path.abspath(deck), "-log", "log.lammps", "-echo",
           "log" if log_only else "screen"] + (["-screen", "none"] if log_only else [])
    for name, value in variables:
        cmd += ["-var", name, value]
    if np > 1:
        cmd = ["mpirun", "--oversubscribe", "-np", str(np)] + cmd
    proc = subprocess.run(cmd, cwd=workdir, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          text=True, timeout=1200)
    if log_only:
        log = os.path.join(workdir, "log.lammps")
        with open(log) if os.path.exists(log) else open(os.devnull) as f:
            return proc.returncode, f.read()
    return proc.returncode, proc.stdout


def thermo_rows(text):
    """Every thermo row of every run, as (header, values)."""
    rows, header = [], None
    for line in text.splitlines():
        words = line.split()
        if words[:1] == ["Step"]:
            header = words
            continue
        if header and line.startswith("Loop time"):
            header = None
            continue
        if header and len(words) == len(header):
            try:
                rows.append((header, [float(w) for w in words]))
            except ValueError:
                pass
    return rows


def thermo(text):
    """All thermo rows of all runs, as lists of floats."""
    return [values for _, values in thermo_rows(text)]


def compare(a, b, rtol, what, atol=0.0):
    if not a or len(a) != len(b):
        return f"{what}: {len(a)} thermo rows against {len(b)}"
    worst, excess, where = 0.0, 0.0, ""
    for row, (ra, rb) in enumerate(zip(a, b)):
        if len(ra) != len(rb):
            return f"{what}: thermo rows of {len(ra)} and {len(rb)} columns"
        for col, (x, y) in enumerate(zip(ra, rb)):
            scale = max(abs(x), abs(y), 1e-300)
            if abs(x - y) / scale > worst:
                where = f" at row {row} column {col + 1}: {x!r} against {y!r}"
            worst = max(worst, abs(x - y) / scale)
            excess = max(excess, abs(x - y) / (atol + rtol * scale) if atol + rtol * scale > 0 else
                         (0.0 if x == y else float("inf")))
    extra = f", atol {atol:g}" if atol > 0 else ""
    print(f"{what}: {len(a)} rows, largest relative difference {worst:.3e} (tolerance {rtol:g}{extra})"
          + (where if worst > 0 else ""))
    return None if excess <= 1.0 else f"{what}: difference {worst:.3e} exceeds {rtol:g}{extra}"


def grid_vars(grid):
    """'2x1x1' -> the deck variables px py pz"""
    parts = grid.lower().split("x")
    if len(parts) != 3:
        raise SystemExit(f"run_deck.py: grid {grid!r} is not PXxPYxPZ")
    return [["px", parts[0]], ["py", parts[1]], ["pz", parts[2]]]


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
        base = thermo(out)
        what = f"{args.np} ranks" + (f" ({args.grid})" if args.grid else "")
        others = [(np, None) for np in args.same_as_np] + [(int(np), g) for np, g in args.same_as_grid]
        for np, grid in others:
            with scratch() as work2:
                rc2, out2 = run(args.deck, np, args.var + (grid_vars(grid) if grid else []), work2)
            if rc2 != 0:
                failures.append(f"the run on {np} ranks failed:\n{out2[-2000:]}")
                continue
            other = f"{np} ranks" + (f" ({grid})" if grid else "")
            msg = compare(base, thermo(out2), args.rtol, f"{what} against {other}", args.atol)
            if msg:
                failures.append(msg)
        if args.compare_deck:
            with scratch() as work2:
                rc2, out2 = run(args.compare_deck, args.np, args.var, work2)
            if rc2 != 0:
                failures.append(f"{args.compare_deck} failed:\n{out2[-2000:]}")
            else:
                msg = compare(base, thermo(out2), args.rtol, f"{args.deck} against {args.compare_deck}",
                              args.atol)
                if msg:
                    failures.append(msg)
    return finish(failures)


if __name__ == "__main__":
    sys.exit(main())
