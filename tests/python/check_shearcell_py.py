#!/usr/bin/env python3
"""Run examples/python/shearcell.py (LAMMPS through its Python module) and check what it found.

  check_shearcell_py.py [--np N] [--same-as-np M] [--expect KEY LO HI ...] [--deck-rtol R]
                        -- [shearcell.py arguments]

KEY is one of: slips, critical, period, normal (the mean normal wall stress of the whole run),
ranks.  --deck-rtol R compares the critical stress and the period the script printed with
tools/stickslip.py's analysis of the wall.dat file the deck itself wrote in the same run
(block averages, where the script samples the force at the end of each chunk): within R.
--same-as-np M reruns on M ranks: the same slips to 1e-6.  The PNG must be written.
The `lammps` module and liblammps.so come from PYTHONPATH and LD_LIBRARY_PATH (CTest sets
them to the LAMMPS in use).
"""
import argparse
import math
import os
import re
import subprocess
import sys

TOP = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from grancohesive import lammps_run, stickslip  # noqa: E402
from grancohesive.lammps_run import scratch  # noqa: E402
from run_deck import finish, in_ranges  # noqa: E402

SCRIPT = os.path.join(TOP, "examples", "python", "shearcell.py")
NUMBER = r"([-+0-9.eE]+|nan)"


def run(np, args, work):
    cmd = lammps_run.mpirun(np) + [sys.executable, SCRIPT] + args + ["--png", "stress.png"]
    proc = subprocess.run(cmd, cwd=work, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                          text=True, timeout=1200)
    return proc.returncode, proc.stdout, proc.stderr


def parse(out):
    """The numbers shearcell.py printed."""
    found = {}
    for key, pattern in (("ranks", r"on (\d+) MPI rank"), ("slips", r"^slips: (\d+)"),
                         ("critical", r"^critical stress " + NUMBER),
                         ("period", r"^period " + NUMBER), ("normal", r"mean normal " + NUMBER)):
        m = re.search(pattern, out, re.M)
        if m:
            found[key] = float(m.group(1))
    found["slip_lines"] = [tuple(float(x) for x in m.groups()) for m in re.finditer(
        r"slip at t = +" + NUMBER + ": critical stress " + NUMBER + ", drop " + NUMBER, out)]
    return found


def main():
    argv = sys.argv[1:]
    cut = argv.index("--") if "--" in argv else len(argv)
    ap = argparse.ArgumentParser()
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--same-as-np", type=int)
    ap.add_argument("--expect", nargs=3, action="append", default=[], metavar=("KEY", "LO", "HI"))
    ap.add_argument("--deck-rtol", type=float)
    args = ap.parse_args(argv[:cut])
    script_args = argv[cut + 1:]

    failures = []
    with scratch() as work:
        rc, out, err = run(args.np, script_args, work)
        print(out)
        print(err[-1500:], file=sys.stderr)
        if rc != 0:
            return finish([f"shearcell.py failed (exit {rc})"])
        if "%" not in err:
            failures.append("no progress bar on stderr")
        res = parse(out)
        png = os.path.join(work, "stress.png")
        if not os.path.isfile(png) or open(png, "rb").read(8) != b"\x89PNG\r\n\x1a\n":
            failures.append("no PNG written")
        failures += in_ranges(res, args.expect)
        if args.deck_rtol is not None:
            d = stickslip.load_wall(os.path.join(work, "pyshearcell.wall.dat"))
            deck = stickslip.summary(d["time"], d["shear"], normal=d["normal"])
            for key in ("critical", "period"):
                a, b = res.get(key, math.nan), deck[key]
                ok = abs(a - b) <= args.deck_rtol * abs(b)
                print(f"{'ok  ' if ok else 'FAIL'} {key}: script {a:.6g}, the deck's wall.dat {b:.6g} "
                      f"(tolerance {args.deck_rtol:g})")
                if not ok:
                    failures.append(f"{key}: script {a:.6g} against the deck's {b:.6g}")
    if args.same_as_np:
        with scratch() as work:
            rc, out2, _ = run(args.same_as_np, script_args, work)
        if rc != 0:
            failures.append(f"the run on {args.same_as_np} ranks failed (exit {rc}):\n{out2[-1500:]}")
        else:
            a, b = res["slip_lines"], parse(out2)["slip_lines"]
            same = len(a) == len(b) and all(abs(x - y) <= 1e-6 * max(abs(x), abs(y), 1e-300)
                                            for la, lb in zip(a, b) for x, y in zip(la, lb))
            print(f"{'ok  ' if same else 'FAIL'} slips on {args.np} ranks {a} against {args.same_as_np}: {b}")
            if not same or not a:
                failures.append(f"the slips on {args.np} and {args.same_as_np} ranks differ (or none)")
    return finish(failures)


if __name__ == "__main__":
    sys.exit(main())
