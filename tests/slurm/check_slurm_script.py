#!/usr/bin/env python3
"""examples/shearcell/slurm.sh on a LAMMPS without dump image: the snapshots are left out.

slurm.sh runs here outside Slurm (as check_slurm_chain.py's reference run does), on a small 2D
cell with its default SNAPEVERY (100000, which asks for dump image):

  - DUMPIMAGE=off, as on a LAMMPS built without the GRAPHICS package (from 4 Jul 2026 on, where
    dump image lives): the run ends (chain.txt says done) with its wall.dat and layers.dat, no
    PNG, and one note in its output that the snapshots were left out;
  - the default (the deck asks the LAMMPS in use): as `lmp -h` lists dump image or not, the
    snapshot of step 0 and no note, or the note naming the GRAPHICS package and no PNG.

  check_slurm_script.py [--keep]
"""
import argparse
import glob
import os
import re
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
from grancohesive import lammps_run

SCRIPT = os.path.join(TOP, "examples", "shearcell", "slurm.sh")
NOTE = "NOTE: in.shearcell: snapevery = 100000: snapshots left out: "
failures = []


def check(ok, what):
    print(("ok:   " if ok else "FAIL: ") + what, flush=True)
    if not ok:
        failures.append(what)


def has_dump_image():
    """whether `$GRANCOH_LMP -h` lists the dump style image and PNG support"""
    lmp = os.environ.get("GRANCOH_LMP") or lammps_run.host_lammps()[0]
    text = subprocess.run([lmp, "-h"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                          timeout=120).stdout
    block = re.search(r"^\* Dump styles:(.*?)^\* ", text, re.S | re.M)
    styles = block.group(1).split() if block else []
    return "image" in styles and re.search(r"-DLAMMPS_PNG\b", text) is not None, styles


def slurm_sh(run_dir, **extra):
    """slurm.sh outside Slurm on the 2D cell of 90 discs, 2000 steps: (exit code, its output)"""
    env = lammps_run.environment(DIM="2", NT="9", STEPS="2000", RESTARTEVERY="1000", OUTEVERY="100",
                                 LAYEREVERY="1000", THERMO="1000", NP="1", RUN_DIR=run_dir,
                                 SLURM_SUBMIT_DIR=TOP, **extra)
    for k in [k for k in env if k.startswith("SLURM_") and k != "SLURM_SUBMIT_DIR"]:
        del env[k]
    if "DUMPIMAGE" not in extra:
        env.pop("DUMPIMAGE", None)
    proc = subprocess.run(["bash", SCRIPT], cwd=TOP, env=env, stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, text=True, timeout=1800)
    return proc.returncode, proc.stdout


def finished(run_dir, code, out, what):
    if code != 0:
        print(out[-3000:])
    chain = open(os.path.join(run_dir, "chain.txt")).read().split("\n") if os.path.exists(
        os.path.join(run_dir, "chain.txt")) else []
    check(code == 0 and any(l.startswith("done") for l in chain), f"{what}: slurm.sh runs to the end (exit {code})")
    rows = [l.split() for l in open(os.path.join(run_dir, "shearcell.wall.dat"))
            if l.strip() and l[0] != "#"] if os.path.exists(os.path.join(run_dir, "shearcell.wall.dat")) else []
    check(rows and rows[-1][0] == "2000" and os.path.exists(os.path.join(run_dir, "shearcell.layers.dat")),
          f"{what}: wall.dat to step 2000 and layers.dat")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--keep", action="store_true", help="keep the folders of the runs")
    args = ap.parse_args()
    available, styles = has_dump_image()
    print(f"this LAMMPS {'has' if available else 'lacks'} dump image with PNG (dump styles: {' '.join(styles)})")
    with lammps_run.scratch("slurm-script-") as top:
        off = os.path.join(top, "off")
        code, out = slurm_sh(off, DUMPIMAGE="off")
        finished(off, code, out, "DUMPIMAGE=off")
        notes = [l for l in out.splitlines() if l.startswith("NOTE: in.shearcell: snapevery")]
        check(notes == [NOTE + "dumpimage = off"], f"DUMPIMAGE=off: one note that the snapshots are left out ({notes})")
        pngs = glob.glob(os.path.join(off, "*.png"))
        check(not pngs, f"DUMPIMAGE=off: no snapshot ({len(pngs)} PNGs)")

        auto = os.path.join(top, "auto")
        code, out = slurm_sh(auto)
        finished(auto, code, out, "the default (dump image if there)")
        notes = [l for l in out.splitlines() if l.startswith("NOTE: in.shearcell: snapevery")]
        pngs = sorted(os.path.basename(p) for p in glob.glob(os.path.join(auto, "*.png")))
        if available:
            check(not notes and pngs == ["shearcell.0.png"],
                  f"the default with dump image: the snapshot of step 0, no note ({pngs}, {notes})")
        else:
            check(len(notes) == 1 and ("has no dump image (the GRAPHICS package" in notes[0] or
                                       "writes no PNG" in notes[0]),
                  f"the default without dump image: one note ({notes})")
            check(not pngs, f"the default without dump image: no snapshot ({pngs})")
        if args.keep:
            shutil.copytree(top, os.path.abspath("slurm_script"), dirs_exist_ok=True)
    if failures:
        print(f"{len(failures)} check(s) failed:\n  " + "\n  ".join(failures))
        return 1
    print("all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
