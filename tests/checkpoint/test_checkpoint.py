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
  test_checkpoint.py settings
      every restart file goes with its settings record; a resume whose settings differ (each
      setting that defines the cell in turn, two at once), a 3D file given to the 2D deck and a
      2D one to the 3D deck, missing outputs, a missing or foreign record, a missing file: an
      error naming the setting and both values (or the file), and not a byte of the run's files
      changed, no file added; what a resume may change (steps, restartevery, thermo, numbers
      written otherwise) resumes
Everything runs in a scratch folder under $GRANCOH_TMP (the build folder's tests/tmp).
"""
import argparse
import filecmp
import glob
import os
import shutil
import sys

TOP = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from grancohesive import lammps_run  # noqa: E402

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
        shutil.copy(newest[0] + ".settings", os.path.join(res, name + ".settings"))
        for f in glob.glob(os.path.join(res, "*.dat")):
            cut_after(f, k)
        _, log = run(deck, res, dict(v, resume=name), args.np)
        check(f"resuming from {name} at step {k} of {steps}" in log, f"resumed from {name} at step {k}")
        # the restart files the resumed run did not write are those of the copied run: only the
        # ones it wrote are compared
        later = [n for n in outputs(res) if ".restart." not in n or
                 os.path.getmtime(os.path.join(res, n)) > os.path.getmtime(os.path.join(res, name + ".settings"))]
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


def snapshot(folder):
    """{file name: bytes} of every file in folder but log.lammps"""
    return {n: open(os.path.join(folder, n), "rb").read() for n in sorted(os.listdir(folder))
            if n != "log.lammps"}


def refused(deck, folder, variables, messages, what):
    """A resume in folder that must stop with an error printing every one of messages and
    leave the folder's files as they were (not one byte changed, none added)."""
    before = snapshot(folder)
    code, out = run(deck, folder, variables, 1, expect_ok=False)
    missing = [m for m in messages if m not in out]
    check(code != 0 and not missing, f"{what}: an error saying " + "; ".join(f"'{m}'" for m in messages) +
          (f" (exit {code}; missing: {missing})" if code == 0 or missing else ""))
    if code != 0 and missing:
        print("\n".join(l for l in out.splitlines() if "ERROR" in l)[-2000:])
    after = snapshot(folder)
    changed = sorted(n for n in set(before) | set(after) if before.get(n) != after.get(n))
    check(not changed, f"{what}: the folder's files as they were" + (f" (changed or added: {changed})" if changed else ""))


def settings(args, top):
    v = {"NT": 5, "steps": 300, "restartevery": 100, "thermo": 100, "layerevery": 100}
    cell = os.path.join(top, "cell")
    r1, r2 = settings_records(cell, v)
    resume = dict(v, resume="shearcell.restart.2")
    refused_each_setting(cell, resume)
    refused_other_changes(cell, resume)
    refused_missing_files(top, cell, v, resume, r1, r2)
    refused_other_dimension(top, cell, resume)
    resumes_with_free_changes(top, cell, resume)


def settings_records(cell, v):
    """The run whose restart files the resumes below take: its files of steps 200 and 300,
    and the record of step 200's settings; the two restart files (.1 and .2)"""
    run(DECK2, cell, v, 1)       # restart files of steps 100 and 300 (.1), 200 (.2), with records
    r1, r2 = (os.path.join(cell, f"shearcell.restart.{i}") for i in (1, 2))
    check(lammps_run.restart_step(r2) == 200 and lammps_run.restart_step(r1) == 300,
          "restartevery 100 of 300 steps: shearcell.restart.2 of step 200, .1 of step 300")
    record = open(r2 + ".settings").read() if os.path.exists(r2 + ".settings") else ""
    check("variable rs_wasstep string 200" in record and "variable rs_wasname index dim NT NZ p vfr dt" in record
          and "variable rs_was index 2 5 4 1e4 0.5 1e-4" in record,
          "shearcell.restart.2.settings: the step and the settings as LAMMPS index variables")
    return r1, r2


def refused_each_setting(cell, resume):
    """every setting that defines the cell, changed alone: the error names it with both values"""
    changed = [("NT", 5, 7), ("NZ", 4, 6), ("p", "1e4", "2e4"), ("vfr", 0.5, 1), ("dt", "1e-4", "5e-5"),
               ("mass", "1.0", 2), ("kn", "5e6", "1e6"), ("gamman", "1e3", 500), ("range", 0.05, 0.1),
               ("gammas", 30, 10), ("mu", 0.5, 0.3), ("dashpot", 1, 0), ("attract", 1, 0), ("friction", 1, 0),
               ("toprot", 0, 1), ("ramp", 0.05, 0.1), ("seed", 4928459, 1234), ("vnoise", 0, 0.01),
               ("every", 10, 20), ("outevery", 100, 50), ("layerevery", 100, 50), ("jitter", 0, 0.1),
               ("poly", 0, 0.1), ("settle", 0, 100), ("wallfreeze", 0, 1), ("pourg", 100, 50),
               ("poursteps", 500000, 1000), ("restke", "1e-4", "1e-3")]
    for name, was, now in changed:
        refused(DECK2, cell, dict(resume, **{name: now}),
                [f"ERROR: in.shearcell: resume = shearcell.restart.2: {name} = {was} in the restart file "
                 f"(its settings record shearcell.restart.2.settings), {name} = {now} in this run",
                 "1 setting(s) of the cell differ"], f"{name} {was} -> {now}")


def refused_other_changes(cell, resume):
    """two settings at once (packing poured brings settle along), dim, and a setting left out
    of the resume's command line: each named with both values"""
    refused(DECK2, cell, dict(resume, packing="poured"),
            ["packing = lattice in the restart file", "packing = poured in this run",
             "settle = 0 in the restart file", "settle = 500000 in this run", "2 setting(s) of the cell differ"],
            "packing lattice -> poured (which settles, at most 500000 steps)")
    refused(DECK2, cell, dict(resume, NT=7, kn="1e6"),
            ["NT = 5 in the restart file", "NT = 7 in this run", "kn = 5e6 in the restart file",
             "kn = 1e6 in this run", "2 setting(s) of the cell differ"], "NT and kn changed at once")
    refused(DECK2, cell, dict(resume, dim=3),
            ["resume = shearcell.restart.2 holds a 2D cell (dim = 2 in shearcell.restart.2.settings) "
             "and this run is 3D (dim = 3)"], "dim 2 -> 3")
    # the deck's own defaults count too: a setting left out of the resume's command line
    refused(DECK2, cell, {k: val for k, val in resume.items() if k != "layerevery"},
            ["layerevery = 100 in the restart file", "layerevery = 0 in this run"], "layerevery left out")


def refused_missing_files(top, cell, v, resume, r1, r2):
    """the files a resume needs: the restart file, its record, wall.dat, layers.dat, each
    missing in turn (in a folder filled one file at a time), and the record of another file"""
    refused(DECK2, cell, dict(v, resume="shearcell.restart.7"),
            ["ERROR: in.shearcell: resume = shearcell.restart.7: no such file"], "a restart file that is not there")
    bare = os.path.join(top, "bare")
    os.makedirs(bare)
    shutil.copy(r2, bare)
    refused(DECK2, bare, resume, ["its settings record shearcell.restart.2.settings is missing"], "no record")
    if os.path.exists(r2 + ".settings"):
        shutil.copy(r2 + ".settings", bare)
    refused(DECK2, bare, resume, ["ERROR: in.shearcell: resume = shearcell.restart.2: shearcell.wall.dat is missing"],
            "no wall.dat")
    shutil.copy(os.path.join(cell, "shearcell.wall.dat"), bare)
    refused(DECK2, bare, resume, ["shearcell.layers.dat is missing (layerevery = 100)"], "no layers.dat")
    shutil.copy(os.path.join(cell, "shearcell.layers.dat"), bare)
    if os.path.exists(r1 + ".settings"):
        shutil.copy(r1 + ".settings", os.path.join(bare, "shearcell.restart.2.settings"))
    refused(DECK2, bare, resume, ["resume = shearcell.restart.2 is of step 200 and its settings record "
                                  "shearcell.restart.2.settings of step 300"], "the record of another restart file")


def refused_other_dimension(top, cell, resume):
    """3D into the 2D deck and 2D into the 3D deck: refused before a file is touched"""
    cell3 = os.path.join(top, "cell3d")
    v3 = {"NT": 5, "NZ": 3, "steps": 200, "restartevery": 100, "thermo": 100, "layerevery": 100, "shearcell": DECK2}
    run(DECK3, cell3, v3, 1)
    refused(DECK2, cell3, dict(v3, out="shearcell3d", resume="shearcell3d.restart.1"),
            ["ERROR: in.shearcell: resume = shearcell3d.restart.1 holds a 3D cell (dim = 3 in "
             "shearcell3d.restart.1.settings) and this run is 2D (dim = 2): a 3D cell goes to in.shearcell3d"],
            "a 3D restart file given to in.shearcell")
    refused(DECK3, cell, dict(resume, shearcell=DECK2, out="shearcell"),
            ["ERROR: in.shearcell: resume = shearcell.restart.2 holds a 2D cell (dim = 2 in "
             "shearcell.restart.2.settings) and this run is 3D (dim = 3): a 3D cell goes to in.shearcell3d, "
             "a 2D cell to in.shearcell"], "a 2D restart file given to in.shearcell3d")


def resumes_with_free_changes(top, cell, resume):
    """what a resume may change: steps, restartevery (at a chunk end of it), thermo; the
    numbers compare by value (1e-4 is 0.0001, 1e4 is 10000)"""
    ok = os.path.join(top, "free")
    shutil.copytree(cell, ok)
    code, out = run(DECK2, ok, dict(resume, steps=400, restartevery=200, thermo=50, dt="0.0001", p=10000), 1,
                    expect_ok=False)
    check(code == 0 and "resuming from shearcell.restart.2 at step 200 of 400" in out,
          "steps 400, restartevery 200, thermo 50, dt 0.0001, p 10000: resumes" + ("" if code == 0 else f" (exit {code})"))
    if code != 0:
        print("\n".join(l for l in out.splitlines() if "ERROR" in l)[-2000:])


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("what", choices=["default", "resume", "errors", "settings"])
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--snapshots", action="store_true", help="snapevery 1000 (dump image)")
    ap.add_argument("--deck", choices=["2d", "3d"], default="2d")
    ap.add_argument("--var", nargs=2, action="append", default=[], metavar=("NAME", "VALUE"))
    args = ap.parse_args()
    with lammps_run.scratch("checkpoint-") as top:
        {"default": default, "resume": resume, "errors": errors, "settings": settings}[args.what](args, top)
    return report()


if __name__ == "__main__":
    sys.exit(main())
