#!/usr/bin/env python3
"""The shear cell under a change of its time unit: a stiffer spring is a slower shear.

  check_similarity.py [--deck 3d] [--kn-factor 10] [--var NAME VALUE]...

The model has no time scale of its own: with the time unit stretched by tau (here
tau = 1/sqrt(kn-factor)), kn -> kn / tau^2, gamman and gammas -> / tau, p -> / tau^2,
vfr -> / tau, dt and ramp -> * tau (mass, r, range and mu unchanged) give the same trajectories,
step for step; wall.dat's time scales by tau, the wall stresses by 1 / tau^2, the bulk's mean vx
by 1 / tau, the top's height not at all.  The two runs are compared to the 6 digits wall.dat
prints.  So kn = 5e7 at p = 3e5 with the damping scaled (the same restitution) is kn = 5e6 at
p = 3e4 sheared sqrt(10) times slower (doc/disorder.md, "3D: the friction law").
"""
import argparse
import math
import os
import sys

import numpy as np

TOP = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from grancohesive import lammps_run, stickslip
from check_disorder import check
from run_deck import finish

DECKS = {"2d": ("in.shearcell", "shearcell"), "3d": ("in.shearcell3d", "shearcell3d")}
RTOL = 1e-5     # 6 printed digits
BASE = {"kn": 5e6, "gamman": 1e3, "gammas": 30.0, "p": 1e4, "vfr": 0.5, "dt": 1e-4, "ramp": 0.05}
POWER = {"kn": -2, "gamman": -1, "gammas": -1, "p": -2, "vfr": -1, "dt": 1, "ramp": 1}  # value * tau^POWER
# wall.dat's columns (stickslip.COLUMNS) of the stiffer run: the reference's times tau^SCALE
SCALE = {"step": 0, "time": 1, "shear": -2, "normal": -2, "vslab": -1, "ytop": 0}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--deck", choices=sorted(DECKS), default="2d")
    ap.add_argument("--kn-factor", type=float, default=10.0)
    ap.add_argument("--var", nargs=2, action="append", default=[], metavar=("NAME", "VALUE"))
    args = ap.parse_args()
    deck, out = DECKS[args.deck]
    deck = os.path.join(TOP, "examples", "shearcell", deck)
    tau = 1.0 / math.sqrt(args.kn_factor)
    common = {"NT": 9, "steps": 3000, "thermo": 1000}
    if args.deck == "3d":
        common.update(NT=5, NZ=3, shearcell=os.path.join(TOP, "examples", "shearcell", "in.shearcell"))
    common.update(dict(args.var))
    failures = []
    with lammps_run.scratch("similarity-") as top:
        tables = {}
        for name, t in (("reference", 1.0), ("stiffer", tau)):
            folder = os.path.join(top, name)
            os.makedirs(folder)
            v = dict(common, **{k: repr(x * t ** POWER[k]) for k, x in BASE.items()})
            code, text = lammps_run.run(lammps_run.command(deck, v, 1, screen=False), folder, timeout=1800)
            if code != 0:
                sys.exit(f"FAIL: the {name} run exited with {code}:\n{text[-3000:]}")
            tables[name] = stickslip.load_wall(os.path.join(folder, f"{out}.wall.dat"))
        ref, stiff = tables["reference"], tables["stiffer"]
        n, m = len(ref["step"]), len(stiff["step"])
        check(failures, n == m and n >= 10, f"the same rows ({n} and {m})")
        if n != m:
            return finish(failures)
        for col, power in SCALE.items():
            want = ref[col] * tau ** power
            worst = float(np.max(np.abs(stiff[col] - want) / np.maximum(np.abs(want), 1e-300)))
            check(failures, worst < RTOL, f"{col} scales by tau^{power}: largest relative difference {worst:.2e}")
        check(failures, np.max(np.abs(ref["shear"])) > 0 and np.max(ref["vslab"]) > 0,
              "the reference cell carries shear and moves")
    return finish(failures)


if __name__ == "__main__":
    sys.exit(main())
