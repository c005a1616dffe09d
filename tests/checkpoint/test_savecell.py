#!/usr/bin/env python3
"""savecell 1 and fromcell FILE: one poured cell, several shears.

  test_savecell.py [--np N] [--deck 3d]

A poured polydisperse cell (81 discs; the 3D deck 5 x 5 x 3 spheres) run with savecell 1 writes
its poured and its settled cell, each with a settings record of its stage, and is otherwise the
run without savecell, byte for byte.  Runs from those cells, with the same settings, end byte for
byte as the run that wrote them; from the settled cell at another vfr (alone, and with
wallfreeze, norot, wallspin, outevery, layerevery changed too), byte for byte as the full run
with those values (pour and settle do not depend on them); from the poured cell under another
p, as the full run under that p.  A run from a saved cell continues from its own restart files.
Refused, naming the value, before a file is touched: a setting the stage fixes (p for a settled
cell, kn for a poured one), a saved cell given to resume, a shear's restart file given to
fromcell, a file that is not there, savecell 2.
"""
import argparse
import os
import re
import shutil
import sys

from grancohesive import lammps_run
from test_checkpoint import DECK2, DECK3, check, refused, report, run, same_files

STAGES = ("poured", "settled")


def said(log, what):
    """the deck printed it (a LAMMPS log echoes the commands too: only lines that start so)"""
    return re.search(r"^in\.shearcell: " + what, log, re.M)


def cell_vars(deck3):
    v = {"NT": 9, "packing": "poured", "poly": 0.1, "settle": 3000, "steps": 1000, "thermo": 500,
         "layerevery": 500}
    if deck3:
        v.update(NT=5, NZ=3, steps=600, shearcell=DECK2)
    return v


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--deck", choices=["2d", "3d"], default="2d")
    args = ap.parse_args()
    deck3 = args.deck == "3d"
    deck, out = (DECK3, "shearcell3d") if deck3 else (DECK2, "shearcell")
    v = cell_vars(deck3)
    with lammps_run.scratch("savecell-") as top:
        at = lambda name: os.path.join(top, name)
        saved = {s: os.path.join(at("saver"), f"{out}.{s}.restart") for s in STAGES}
        run(deck, at("plain"), v, args.np)
        _, log = run(deck, at("saver"), dict(v, savecell=1), args.np)
        for stage, path in saved.items():
            record = open(path + ".settings").read() if os.path.exists(path + ".settings") else ""
            check(os.path.exists(path) and "variable rs_wasstep string 0" in record and
                  f"variable rs_wasstage string {stage}" in record,
                  f"savecell 1 writes the {stage} cell {os.path.basename(path)} with its record (step 0, {stage})")
        same_files(at("plain"), at("saver"), "savecell 1 against the same run without it", restarts=False)

        for stage, path in saved.items():
            _, log = run(deck, at(f"from_{stage}"), dict(v, fromcell=path), args.np)
            check(said(log, f"fromcell: the {stage} cell of ") and not said(log, "poured ") and
                  bool(said(log, "settled under")) == (stage == "poured"),
                  f"from the {stage} cell: no pour" + (", a settle" if stage == "poured" else ", no settle"))
            same_files(at("saver"), at(f"from_{stage}"), f"from the {stage} cell against the run that wrote it",
                       restarts=False)

        # what the stage lets change gives the full run with that change
        shear = {"vfr": 2, "wallfreeze": 2, "norot": 3, "wallspin": 1, "outevery": 50, "layerevery": 250}
        for stage, change in (("settled", {"vfr": 2}), ("settled", shear), ("poured", {"p": "2e4"})):
            name = "_".join(f"{k}{val}" for k, val in change.items())
            run(deck, at(f"full_{name}"), dict(v, **change), args.np)
            run(deck, at(f"from_{stage}_{name}"), dict(v, fromcell=saved[stage], **change), args.np)
            same_files(at(f"full_{name}"), at(f"from_{stage}_{name}"),
                       f"from the {stage} cell with {name} against the full run with {name}", restarts=False)

        # a run from a saved cell, in chunks, resumed from its restart file of the middle
        chunked = dict(v, fromcell=saved["settled"], vfr=2, restartevery=v["steps"] // 2)
        run(deck, at("chunked"), chunked, args.np)
        shutil.copytree(at("chunked"), at("resumed"))
        _, log = run(deck, at("resumed"), dict(chunked, resume=f"{out}.restart.1"), args.np)
        check(said(log, f"resuming from {out}.restart.1 at step {v['steps'] // 2}"),
              "a run from a saved cell resumes from its own restart file (fromcell still on its command line)")
        same_files(at("chunked"), at("resumed"), "resumed against the uninterrupted run from the saved cell",
                   restarts=False)

        if deck3 or args.np > 1:
            return report()
        refusals(at, v, saved, out)
    return report()


def refusals(at, v, saved, out):
    """refused before a file is touched (refused(): the folder's files as they were)"""
    os.makedirs(at("refused"))
    settled, poured = saved["settled"], saved["poured"]
    refused(DECK2, at("refused"), dict(v, fromcell=settled, p="2e4"),
            [f"ERROR: in.shearcell: fromcell = {settled}: p = 1e4 in the restart file (its settings record "
             f"{settled}.settings), p = 2e4 in this run", "1 setting(s) differ from the settled cell"],
            "a settled cell under another p")
    refused(DECK2, at("refused"), dict(v, fromcell=poured, kn="1e6", vfr=2, p="2e4"),
            ["kn = 5e6 in the restart file", "kn = 1e6 in this run", "1 setting(s) differ from the poured cell"],
            "a poured cell with another kn (and vfr, p, which it lets change)")
    refused(DECK2, at("refused"), dict(v, resume=settled, restartevery=500),
            [f"ERROR: in.shearcell: resume = {settled} is a settled cell (savecell): start a shear from it "
             f"with -var fromcell {settled}"], "a saved cell given to resume")
    shear = os.path.join(at("chunked"), f"{out}.restart.1")
    refused(DECK2, at("refused"), dict(v, fromcell=shear),
            [f"ERROR: in.shearcell: fromcell = {shear} is a restart file of a shear (step 500): continue that "
             f"run with -var resume {shear}"], "a shear's restart file given to fromcell")
    refused(DECK2, at("refused"), dict(v, fromcell="nothere.restart"),
            ["ERROR: in.shearcell: fromcell = nothere.restart: no such file"], "a saved cell that is not there")
    refused(DECK2, at("refused"), dict(v, savecell=2),
            ["ERROR: in.shearcell: savecell = 2: must be 0 or 1"], "savecell 2")


if __name__ == "__main__":
    sys.exit(main())
