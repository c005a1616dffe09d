#!/usr/bin/env python3
"""tools/sweep --longer: runs made with fewer steps continued to more from their restart files.

A poured cell (25 discs, settled, sheared 600 steps in chunks of 200) made longer to 1200 steps
ends byte for byte as the sweep that asked 1200 steps from the start (every output and restart
file), without pouring or settling again; without --longer the same sweep is refused, naming
steps; a run made without restart files, asked for fewer steps or to go on on other ranks is
refused with --longer too.
"""
import filecmp
import glob
import os
import re
import subprocess
import sys

TOP = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from grancohesive import lammps_run

SWEEP = os.path.join(TOP, "tools", "sweep")
DECK = os.path.join(TOP, "examples", "shearcell", "in.shearcell")
from test_checkpoint import check, report

CELL = ["--var", "seed", "7", "--set", "NT", "5", "--set", "packing", "poured", "--set", "settle", "2000",
        "--set", "layerevery", "200", "--set", "thermo", "200"]


def sweep(folder, steps, *extra, restartevery=200):
    cmd = [sys.executable, SWEEP, DECK, folder] + CELL + ["--set", "steps", str(steps)] + \
        (["--set", "restartevery", str(restartevery)] if restartevery else []) + list(extra)
    out = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=1800,
                         env=lammps_run.environment())
    print(out.stdout)
    return out


def main():
    with lammps_run.scratch("sweeplonger-") as top:
        ref, short, bare = (os.path.join(top, n) for n in ("ref", "short", "bare"))
        check(sweep(ref, 1200).returncode == 0, "the sweep of 1200 steps")
        check(sweep(short, 600).returncode == 0, "the sweep of 600 steps")
        plain = sweep(short, 1200)
        check(plain.returncode == 2 and "steps = 600 there, 1200 here" in plain.stdout,
              "without --longer more steps are refused, naming steps")
        ranks = sweep(short, 1200, "--longer", "--np", "2")
        check(ranks.returncode == 2 and "--np 1 there, 2 here" in ranks.stdout,
              "--longer on other ranks than the run's is refused (its outputs would differ)")
        more = sweep(short, 1200, "--longer")
        check(more.returncode == 0 and "seed7: made longer, steps 600 -> 1200" in more.stdout
              and "resuming from run.restart.1 (step 600 of 1200" in more.stdout,
              "--longer continues the run from its restart file of step 600")
        run, done = os.path.join(short, "seed7"), os.path.join(ref, "seed7")
        check(os.path.exists(os.path.join(run, "done")) and os.path.exists(os.path.join(run, "done.steps600")),
              "done again, the first part's done kept as done.steps600")
        log = open(os.path.join(run, "log.lammps")).read()
        first = open(os.path.join(run, "log.lammps.1")).read()
        said = lambda text, what: re.search(r"^in\.shearcell: " + what, text, re.M)    # printed, not echoed
        check(said(first, "poured 25 discs") and said(first, "settled") and not said(log, "poured")
              and not said(log, "settled") and said(log, "resuming from run.restart.1 at step 600 of 1200"),
              "the continued run neither pours nor settles again")
        files = sorted(os.path.basename(p) for p in glob.glob(os.path.join(done, "run.*")))
        got = sorted(os.path.basename(p) for p in glob.glob(os.path.join(run, "run.*")))
        check(files == got and {"run.wall.dat", "run.layers.dat", "run.restart.1"} <= set(files),
              f"the same files ({' '.join(got)})")
        differ = [f for f in files if f in got and not filecmp.cmp(os.path.join(done, f), os.path.join(run, f),
                                                                    shallow=False)]
        check(not differ, "byte for byte as the sweep of 1200 steps" + (f" (differ: {' '.join(differ)})" if differ else ""))
        fewer = sweep(short, 800, "--longer")
        check(fewer.returncode == 2 and "steps = 1200 there, 800 here" in fewer.stdout, "fewer steps are refused")
        check(sweep(bare, 600, restartevery=0).returncode == 0, "a sweep without restart files")
        none = sweep(bare, 1200, "--longer", restartevery=0)
        check(none.returncode == 2 and "this run has none (made without restartevery)" in none.stdout,
              "--longer refuses a run with no restart file to continue from")
    return report()


if __name__ == "__main__":
    sys.exit(main())
