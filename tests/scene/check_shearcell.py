#!/usr/bin/env python3
"""Run a short shear cell (examples/shearcell/in.shearcell) and check its stick-slip with
tools/stickslip.py.

  check_shearcell.py [--np N] [--var NAME VALUE ...] --expect KEY LO HI [...]

Every --expect requires LO <= summary[KEY] <= HI, with KEY one of stickslip.summary()'s keys.
"""
import argparse
import os
import subprocess
import sys

TOP = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(TOP, "tools"))
import stickslip  # noqa: E402
sys.path.insert(0, os.path.join(TOP, "tests", "decks"))
from run_deck import scratch  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--var", nargs=2, action="append", default=[])
    ap.add_argument("--expect", nargs=3, action="append", default=[], metavar=("KEY", "LO", "HI"))
    args = ap.parse_args()
    deck = os.path.join(TOP, "examples", "shearcell", "in.shearcell")
    cmd = [os.path.join(TOP, "tools", "lmp"), "-in", deck, "-log", "log.lammps", "-var", "out", "cell"]
    for name, value in args.var:
        cmd += ["-var", name, value]
    if args.np > 1:
        cmd = ["mpirun", "--oversubscribe", "-np", str(args.np)] + cmd
    with scratch() as work:
        proc = subprocess.run(cmd, cwd=work, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                              text=True, timeout=900)
        print(proc.stdout[-2500:])
        if proc.returncode != 0:
            print(f"FAIL: the deck failed (exit {proc.returncode})")
            return 1
        d = stickslip.load_wall(os.path.join(work, "cell.wall.dat"))
    res = stickslip.summary(d["time"], d["shear"], normal=d["normal"])
    print("summary:", {k: round(v, 6) if isinstance(v, float) else v for k, v in res.items()})
    failures = []
    for key, lo, hi in args.expect:
        value = res[key]
        ok = float(lo) <= value <= float(hi)
        print(f"{'ok  ' if ok else 'FAIL'} {key} = {value:.6g}, expected in [{lo}, {hi}]")
        if not ok:
            failures.append(key)
    print("FAILED" if failures else "PASSED")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
