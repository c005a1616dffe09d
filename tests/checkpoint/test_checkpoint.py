#!/usr/bin/env python3
"""Checkpoints of the shear-cell decks (restartevery N, resume FILE): byte-for-byte checks.

  test_checkpoint.py default [--np N] [--snapshots] [--var NAME VALUE]...
      restartevery 0 (the default) is today's deck: its wall.dat, layers.dat (and PNGs) equal
      those of the deck set up with steps 0 and then one plain `run` (plain_run.in), it writes
      no restart file, and restartevery = steps (one chunk) gives the same; restartevery <
      steps does split the run (its wall.dat differs, within 1e-2, as doc/accuracy.md says)
  test_checkpoint.py resume [--np N] [--snapshots] [--deck 3d] [--var NAME VALUE]...
      an uninterrupted chunked run, and runs resumed from the restart file of every chunk end
      (written by a run as long as that chunk end), each into a copy of the uninterrupted run's
      outputs cut in the middle of a line after that step (as a kill would leave them: rows and
      a broken line that must go): every output file and every later restart file equal, byte
      for byte
  test_checkpoint.py errors
      the deck's errors name the variables; a restart file cut short is not taken as complete
Everything runs in a scratch folder under $GRANCOH_TMP (the build folder's tests/tmp).
"""
import argparse
import filecmp
import glob
import os
import shutil
import sys

TOP = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(TOP, "tools"))
import lammps_run  # noqa: E402

DECK2 = os.path.join(TOP, "examples", "shearcell", "in.shearcell")
DECK3 = os.path.join(TOP, "examples", "shearcell", "in.shearcell3d")
PLAIN = os.path.join(os.path.dirname(os.path.abspath(__file__)), "plain_run.in")
failures = []


def check(ok, what):
    print(("ok:   " if ok else "FAIL: ") + what, flush=True)
    if not ok:
        failures.append(what)


def report():
    """the exit status: 1 and the list when a check failed (test_sweep_kill.py shares it)"""
    if failures:
        print(f"{len(failures)} check(s) failed:\n  " + "\n  ".join(failures))
        return 1
    print("all checks passed")
    return 0


def run(deck, folder, variables, np, expect_ok=True):
    os.makedirs(folder, exist_ok=True)
    cmd = lammps_run.command(deck, variables, np, screen=False)
    code, out = lammps_run.run(cmd, folder, timeout=1800)
    log = open(os.path.join(folder, "log.lammps")).read() if os.path.exists(
        os.path.join(folder, "log.lammps")) else ""
    if expect_ok and code != 0:
        print(out[-3000:], log[-3000:])
        sys.exit(f"FAIL: {' '.join(cmd)} exited with {code} in {folder}")
    return code, out + log


def outputs(folder, restarts=True):
    pats = ["*.wall.dat", "*.layers.dat", "*.png"] + (["*.restart.*"] if restarts else [])
    return sorted(os.path.basename(p) for pat in pats for p in glob.glob(os.path.join(folder, pat)))


def same_files(a, b, what, restarts=True):
    names = outputs(a, restarts)
    check(names and names == outputs(b, restarts), f"{what}: the same files ({len(names)}: {' '.join(names[:6])}...)")
    differ = [n for n in names if not filecmp.cmp(os.path.join(a, n), os.path.join(b, n), shallow=False)]
    check(not differ, f"{what}: byte for byte" + (f" (differ: {' '.join(differ)})" if differ else ""))


def base_vars(args, deck3):
    v = {"NT": 9, "steps": 3000, "thermo": 1000, "layerevery": 500}
    if deck3:
        v.update(NT=5, NZ=3, shearcell=DECK2)
    if args.snapshots:
        v["snapevery"] = 1000
    v.update({k: val for k, val in args.var})
    return v


def default(args, top):
    v = base_vars(args, False)
    plain = os.path.join(top, "plain")
    run(PLAIN, plain, dict(v, deck=DECK2, steps=0, n=v["steps"]), args.np)
    deflt = os.path.join(top, "default")
    run(DECK2, deflt, v, args.np)
    same_files(plain, deflt, "restartevery 0 against the deck's setup + one plain run")
    check(not glob.glob(os.path.join(deflt, "*.restart.*")), "restartevery 0 writes no restart file")
    one = os.path.join(top, "onechunk")
    run(DECK2, one, dict(v, restartevery=v["steps"]), args.np)
    same_files(deflt, one, "restartevery = steps (one chunk) against restartevery 0", restarts=False)
    chunked = os.path.join(top, "chunked")
    run(DECK2, chunked, dict(v, restartevery=int(v["steps"]) // 3), args.np)
    # the files print 6 digits, which may hide the split's 1e-4 (doc/accuracy.md); the restart
    # files of the last step hold the state in full
    r1 = lammps_run.newest_restart(glob.glob(os.path.join(one, "shearcell.restart.*")))
    r3 = lammps_run.newest_restart(glob.glob(os.path.join(chunked, "shearcell.restart.*")))
    check(r1 and r3 and r1[1] == r3[1] == int(v["steps"]) and
          not filecmp.cmp(r1[0], r3[0], shallow=False),
          "3 chunks are not one run: their restart files of the last step differ (the split is real)")
    a = open(os.path.join(deflt, "shearcell.wall.dat")).read()
    b = open(os.path.join(chunked, "shearcell.wall.dat")).read()
    rows = lambda t: [[float(w) for w in l.split()] for l in t.splitlines() if l and l[0] != "#"]
    ra, rb = rows(a), rows(b)
    worst = max(abs(x - y) / max(abs(x), abs(y), 1e-300) for p, q in zip(ra, rb) for x, y in zip(p, q))
    check(len(ra) == len(rb) and worst < 1e-2, f"... and the same run within 1e-2 (largest relative difference {worst:.2e})")


def cut_after(path, k):
    """Cut the file in the middle of a row after step k (a block's first row in layers.dat),
    as a kill while LAMMPS writes it would: the resumed run must drop what follows step k,
    the broken row too."""
    text = open(path, "rb").read()
    starts, pos = [], 0
    for line in text.splitlines(keepends=True):
        words = line.split()
        if len(words) > 2 and words[0].isdigit() and int(words[0]) > k:
            starts.append((pos, len(line)))
        pos += len(line)
    if starts:
        start, n = starts[len(starts) // 2]
        open(path, "wb").write(text[:start + n // 2])


def resume(args, top):
    deck3 = args.deck == "3d"
    deck = DECK3 if deck3 else DECK2
    v = base_vars(args, deck3)
    v.setdefault("restartevery", 1000)
    steps, every = int(v["steps"]), int(v["restartevery"])
    out = "shearcell3d" if deck3 else "shearcell"
    full = os.path.join(top, "full")
    run(deck, full, v, args.np)
    ends = list(range(every, steps, every)) + [steps]
    for k in ends:
        part = os.path.join(top, f"upto{k}")
        run(deck, part, dict(v, steps=k), args.np)
        newest = lammps_run.newest_restart(glob.glob(os.path.join(part, f"{out}.restart.*")))
        check(newest is not None and newest[1] == k, f"the run of {k} steps ends with a restart file of step {k}")
        res = os.path.join(top, f"resume{k}")
        shutil.copytree(full, res, ignore=shutil.ignore_patterns("*.restart.*", "log.lammps"))
        name = os.path.basename(newest[0])
        shutil.copy(newest[0], os.path.join(res, name))
        for f in glob.glob(os.path.join(res, "*.dat")):
            cut_after(f, k)
        _, log = run(deck, res, dict(v, resume=name), args.np)
        check(f"resuming from {name} at step {k} of {steps}" in log, f"resumed from {name} at step {k}")
        # the restart files the resumed run did not write are those of the copied run: only the
        # ones it wrote are compared
        later = [n for n in outputs(res) if ".restart." not in n or
                 os.path.getmtime(os.path.join(res, n)) > os.path.getmtime(os.path.join(res, name))]
        differ = [n for n in later if not filecmp.cmp(os.path.join(full, n), os.path.join(res, n), shallow=False)]
        check(outputs(res, False) == outputs(full, False),
              f"resumed at {k}: the same output files as the uninterrupted run")
        check(not differ, f"resumed at {k}: {len(later)} files (outputs and the restart files written "
              f"after step {k}) byte for byte" + (f"; differ: {' '.join(differ)}" if differ else ""))


def errors(args, top):
    v = {"NT": 5, "steps": 300}
    cases = [({"restartevery": 150}, "restartevery = 150 is not a multiple of outevery = 100"),
             ({"resume": "x.restart.1"}, "resume = x.restart.1 needs restartevery > 0"),
             ({"restartevery": -100}, "restartevery = -100: must be >= 0")]
    for extra, message in cases:
        code, out = run(DECK2, os.path.join(top, "errors"), dict(v, **extra), 1, expect_ok=False)
        check(code != 0 and message in out, f"{extra}: exits with an error saying '{message}'")
    # a restart file that is not at a chunk end of the asked run
    folder = os.path.join(top, "offgrid")
    run(DECK2, folder, dict(v, restartevery=200), 1)      # restart files of steps 200 (.1), 300 (.2)
    check(lammps_run.restart_step(os.path.join(folder, "shearcell.restart.1")) == 200,
          "restartevery 200 of 300 steps: shearcell.restart.1 is of step 200")
    code, out = run(DECK2, folder, dict(v, steps=500, restartevery=300, resume="shearcell.restart.1"), 1,
                    expect_ok=False)
    check(code != 0 and "is at step 200: not a chunk end" in out, "a restart file off the chunk ends is an error")
    # a restart file cut short (a kill while LAMMPS writes it) is not taken for a complete one
    r1, r2 = (os.path.join(folder, f"shearcell.restart.{i}") for i in (1, 2))
    check(lammps_run.newest_restart([r1, r2]) == (r2, 300), "the newest of two complete restart files")
    data = open(r2, "rb").read()
    for cut in (len(data) - 1, len(data) // 2, 40):
        open(r2, "wb").write(data[:cut])
        check(lammps_run.restart_step(r2) is None and lammps_run.newest_restart([r1, r2]) == (r1, 200),
              f"a restart file cut to {cut} of {len(data)} bytes is incomplete: the other one is the newest")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("what", choices=["default", "resume", "errors"])
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--snapshots", action="store_true", help="snapevery 1000 (dump image)")
    ap.add_argument("--deck", choices=["2d", "3d"], default="2d")
    ap.add_argument("--var", nargs=2, action="append", default=[], metavar=("NAME", "VALUE"))
    args = ap.parse_args()
    with lammps_run.scratch("checkpoint-") as top:
        {"default": default, "resume": resume, "errors": errors}[args.what](args, top)
    return report()


if __name__ == "__main__":
    sys.exit(main())
