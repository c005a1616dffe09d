#!/usr/bin/env python3
"""Run a LAMMPS deck through tools/lmp (serially or under mpirun) and check what it printed.

  run_deck.py DECK [--np N] [--var NAME VALUE ...] [--expect REGEX ...]
              [--expect-error REGEX] [--same-as-np M [--rtol R]] [--compare-deck DECK2]

Without --expect-error the run must succeed.  --same-as-np reruns the deck on M ranks and
requires every thermo column to agree to the relative tolerance; --compare-deck runs a second
deck (same variables) and compares thermo the same way.
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile

TOP = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
LMP = os.path.join(TOP, "tools", "lmp")


def run(deck, np, variables, workdir):
    cmd = [LMP, "-in", os.path.abspath(deck), "-log", "log.lammps", "-echo", "screen"]
    for name, value in variables:
        cmd += ["-var", name, value]
    if np > 1:
        cmd = ["mpirun", "--oversubscribe", "-np", str(np)] + cmd
    proc = subprocess.run(cmd, cwd=workdir, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          text=True, timeout=1200)
    return proc.returncode, proc.stdout


def thermo(text):
    """All thermo rows of all runs, as lists of floats."""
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
                rows.append([float(w) for w in words])
            except ValueError:
                pass
    return rows


def compare(a, b, rtol, what):
    if not a or len(a) != len(b):
        return f"{what}: {len(a)} thermo rows against {len(b)}"
    worst = 0.0
    for ra, rb in zip(a, b):
        for x, y in zip(ra, rb):
            scale = max(abs(x), abs(y), 1e-300)
            worst = max(worst, abs(x - y) / scale)
    print(f"{what}: {len(a)} rows, largest relative difference {worst:.3e} (tolerance {rtol:g})")
    return None if worst <= rtol else f"{what}: difference {worst:.3e} exceeds {rtol:g}"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("deck")
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--var", nargs=2, action="append", default=[])
    ap.add_argument("--expect", action="append", default=[])
    ap.add_argument("--expect-error")
    ap.add_argument("--same-as-np", type=int, action="append", default=[])
    ap.add_argument("--compare-deck")
    ap.add_argument("--rtol", type=float, default=1e-10)
    args = ap.parse_args()

    failures = []
    with tempfile.TemporaryDirectory() as work:
        rc, out = run(args.deck, args.np, args.var, work)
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
        base = thermo(out)
        for np in args.same_as_np:
            with tempfile.TemporaryDirectory() as work2:
                rc2, out2 = run(args.deck, np, args.var, work2)
            if rc2 != 0:
                failures.append(f"the run on {np} ranks failed:\n{out2[-2000:]}")
                continue
            msg = compare(base, thermo(out2), args.rtol, f"{args.np} against {np} ranks")
            if msg:
                failures.append(msg)
        if args.compare_deck:
            with tempfile.TemporaryDirectory() as work2:
                rc2, out2 = run(args.compare_deck, args.np, args.var, work2)
            if rc2 != 0:
                failures.append(f"{args.compare_deck} failed:\n{out2[-2000:]}")
            else:
                msg = compare(base, thermo(out2), args.rtol, f"{args.deck} against {args.compare_deck}")
                if msg:
                    failures.append(msg)
    for f in failures:
        print("FAIL:", f)
    print("FAILED" if failures else "PASSED")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
