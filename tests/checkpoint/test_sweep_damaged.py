#!/usr/bin/env python3
"""tools/sweep and a damaged restart file: a run continued from a restart file whose middle was
overwritten (its markers and header intact, so that it looks complete) does not use it, and
ends byte for byte as the sweep that was never interrupted.

Each case starts from a copy of a finished sweep (NT9, 3000 steps in chunks of 1000: the
restart files of steps 2000 and 3000, with the checksums the sweep took) with its `done`
removed, as if the sweep had been killed at the last chunk end:

  checksum    the newest file damaged: its checksum differs, the older one is taken
  unverified  the same, its checksum never taken (a sweep killed before it saw the file
              complete, or a folder of an older sweep): LAMMPS fails to read it, the sweep
              tries the older file
  both        both damaged: no usable file, the run starts again from step 0

  test_sweep_damaged.py [--np N]
"""
import argparse
import filecmp
import glob
import json
import os
import shutil
import subprocess
import sys

TOP = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from grancohesive import lammps_run

SWEEP = os.path.join(TOP, "tools", "sweep")
DECK = os.path.join(TOP, "examples", "shearcell", "in.shearcell")
from test_checkpoint import check, report

STEPS = 3000


def command(folder, np):
    return [sys.executable, SWEEP, DECK, folder, "--var", "NT", "9", "--set", "steps", str(STEPS),
            "--set", "restartevery", "1000", "--set", "layerevery", "1000", "--set", "thermo", "1000",
            "--np", str(np)]


def sweep(folder, np):
    out = subprocess.run(command(folder, np), stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                         text=True, timeout=1800, env=lammps_run.environment())
    print(out.stdout)
    return out


def damage(path):
    """Overwrite 4 kB in the middle of the file (the atoms' data) with 0xff bytes: NaN doubles,
    among them atoms' value counts; the header and both markers stay."""
    size = os.path.getsize(path)
    start = size // 2 - 2048
    check(start > 1024, f"{os.path.basename(path)} ({size} bytes) has room for the damage")
    with open(path, "r+b") as f:
        f.seek(start)
        f.write(b"\xff" * 4096)
    check(lammps_run.restart_step(path) is not None,
          f"damaged {os.path.basename(path)} still looks complete (header and markers intact)")


def record(run):
    """the sweep's record of a run (sweep.json: its restart files' checksums), {} if none"""
    try:
        with open(os.path.join(run, "sweep.json")) as f:
            return json.load(f)
    except (OSError, ValueError):
        return {}


def by_step(run):
    """{step: name} of a run's restart files"""
    return {lammps_run.restart_step(p): os.path.basename(p) for p in glob.glob(os.path.join(run, "run.restart.*"))
            if lammps_run.restart_step(p) is not None}


def same_as(ref, folder, what):
    files = sorted(os.path.basename(p) for p in glob.glob(os.path.join(ref, "run.*")))
    got = sorted(os.path.basename(p) for p in glob.glob(os.path.join(folder, "run.*")))
    outputs = {"run.wall.dat", "run.layers.dat", "run.restart.1", "run.restart.2"}
    check(files == got and outputs <= set(files), f"{what}: the same files ({' '.join(got)})")
    differ = [f for f in files if f in got and not filecmp.cmp(os.path.join(ref, f), os.path.join(folder, f),
                                                                shallow=False)]
    check(not differ, f"{what}: byte for byte as the uninterrupted sweep"
          + (f" (differ: {' '.join(differ)})" if differ else ""))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--np", type=int, default=1)
    args = ap.parse_args()
    with lammps_run.scratch("sweepdamaged-") as top:
        ref = os.path.join(top, "ref")
        out = sweep(ref, args.np)
        check(out.returncode == 0 and "finished, 0 failed" in out.stdout, "the uninterrupted sweep")
        run = os.path.join(ref, "NT9")
        files = by_step(run)
        check(sorted(files) == [STEPS - 1000, STEPS], f"restart files of steps {STEPS - 1000} and {STEPS}")
        sums = record(run).get("restarts", {})
        check(sorted(r["step"] for r in sums.values()) == [STEPS - 1000, STEPS],
              "the sweep took the checksum of both (sweep.json)")
        newest, older = files[STEPS], files[STEPS - 1000]

        for case in ("checksum", "unverified", "both"):
            print(f"---- {case}")
            folder = os.path.join(top, case)
            shutil.copytree(ref, folder)
            nt9 = os.path.join(folder, "NT9")
            os.remove(os.path.join(nt9, "done"))
            damage(os.path.join(nt9, newest))
            if case == "both":
                damage(os.path.join(nt9, older))
            if case == "unverified":
                rec = record(nt9)
                rec.get("restarts", {}).pop(newest, None)
                with open(os.path.join(nt9, "sweep.json"), "w") as f:
                    json.dump(rec, f)
            status = subprocess.run([sys.executable, SWEEP, "--status", folder], stdout=subprocess.PIPE,
                                    text=True, timeout=60).stdout
            print(status)
            again = sweep(folder, args.np)
            check(again.returncode == 0 and "finished, 0 failed" in again.stdout, f"{case}: the sweep ends")
            if case == "checksum":
                check(f"damaged: {newest} (step {STEPS})" in status, "checksum: --status names the damaged file")
                check(f"last restart file {older} at step {STEPS - 1000} (checksum ok)" in status,
                      "checksum: --status names the file a resume takes")
                check(f"NT9: {newest} (step {STEPS}) is damaged" in again.stdout, "checksum: the damage is seen")
                check(f"NT9: resuming from {older} (step {STEPS - 1000} of {STEPS}; its checksum matches)"
                      in again.stdout, "checksum: ... and the older file taken")
                check("failed" not in again.stdout.replace("0 failed", ""), "checksum: no resume failed")
            elif case == "unverified":
                check(f"NT9: resuming from {newest} (step {STEPS} of {STEPS}; no checksum" in again.stdout,
                      "unverified: the newest file is tried")
                check(f"NT9: the resume from {newest} failed" in again.stdout, "unverified: ... and fails")
                check(f"NT9: resuming from {older} (step {STEPS - 1000} of {STEPS}; its checksum matches)"
                      in again.stdout, "unverified: the older file is taken next")
                logs = sorted(glob.glob(os.path.join(nt9, "log.lammps.*")))
                check(len(logs) == 2, f"unverified: the logs of both earlier attempts are kept ({len(logs)})")
            else:
                check(f"NT9: {older} (step {STEPS - 1000}) is damaged" in again.stdout, "both: both damaged ...")
                check("NT9: no usable restart file, starting again from step 0" in again.stdout,
                      "both: ... the run starts again from step 0")
            same_as(run, nt9, case)
    return report()


if __name__ == "__main__":
    sys.exit(main())
