#!/usr/bin/env python3
"""Run a short shear cell (examples/shearcell/in.shearcell) and check its stick-slip with
tools/stickslip.py.

  check_shearcell.py [--np N] [--var NAME VALUE ...] --expect KEY LO HI [...]

Every --expect requires LO <= summary[KEY] <= HI, with KEY one of stickslip.summary()'s keys.
"""
import argparse
import os
import sys

TOP = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from grancohesive import lammps_run, stickslip  # noqa: E402
from run_deck import finish, in_ranges  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--var", nargs=2, action="append", default=[])
    ap.add_argument("--expect", nargs=3, action="append", default=[], metavar=("KEY", "LO", "HI"))
    args = ap.parse_args()
    deck = os.path.join(TOP, "examples", "shearcell", "in.shearcell")
    cmd = lammps_run.command(deck, [("out", "cell")] + args.var, args.np)
    with lammps_run.scratch() as work:
        rc, out = lammps_run.run(cmd, work, timeout=1800)    # CTest's TIMEOUT of the test
        print(out[-2500:])
        if rc != 0:
            return finish([f"the deck failed (exit {rc})"])
        d = stickslip.load_wall(os.path.join(work, "cell.wall.dat"))
    res = stickslip.summary(d["time"], d["shear"], normal=d["normal"])
    print("summary:", {k: round(v, 6) if isinstance(v, float) else v for k, v in res.items()})
    return finish(in_ranges(res, args.expect))


if __name__ == "__main__":
    sys.exit(main())
