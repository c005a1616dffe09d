#!/usr/bin/env python3
"""Deck test of examples/drum/in.drum (tests/drum.cmake): the drum run with and without the
attraction, short, then checked:

  check_drum.py --workdir DIR [--np N] [--range R] [--var NAME VALUE ...] [--from-step S]
                [--min-angle A] [--min-steeper D]

Both runs must end (no disc lost: the deck's thermo_modify lost error), every disc edge must
stay within the drum (the largest distance of a disc edge from the axis, the deck's c_redge,
at most R + 0.05 on every thermo row: a disc resting on the wall overlaps it by about 1e-3,
one thrown at it by up to 0.02), the angle of
repose (tools/repose.py, mean over the dumped steps from --from-step) must be above
--min-angle degrees in both, and the cohesive pile's at least --min-steeper degrees steeper
than the other's.  DIR/summary.json holds the numbers.
"""
import argparse
import json
import os
import sys

TOP = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from grancohesive import lammps_run
from grancohesive import repose
from run_deck import finish

DECK = os.path.join(TOP, "examples", "drum", "in.drum")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--workdir", required=True)
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--range", default="0.005")
    ap.add_argument("--var", nargs=2, action="append", default=[])
    ap.add_argument("--from-step", type=int, default=0)
    ap.add_argument("--min-angle", type=float, default=5.0)
    ap.add_argument("--min-steeper", type=float, default=5.0)
    args = ap.parse_args()
    variables = dict(args.var)
    radius = float(variables.get("R", 20))
    failures, summary = [], {"np": args.np, "range": args.range, "vars": variables}
    for name, rng in (("dry", "0"), ("cohesive", args.range)):
        work = os.path.join(os.path.abspath(args.workdir), name)
        os.makedirs(work, exist_ok=True)
        cmd = lammps_run.command(DECK, list(variables.items()) + [("range", rng), ("out", name)],
                                 args.np, log="none")
        rc, out = lammps_run.run(cmd, work, timeout=1800)
        if rc != 0 or "Total wall time" not in out:
            print(out[-3000:])
            failures.append(f"{name}: the run failed (exit code {rc}); output in {work}")
            continue
        with open(os.path.join(work, name + ".thermo")) as f:
            edges = [float(line.split()[4]) for line in f if line.strip() and not line.startswith("#")]
        worst = max(edges)
        print(f"{name}: range {rng}, {len(edges)} thermo rows, the farthest disc edge {worst:.5f} "
              f"from the axis (drum radius {radius:g})")
        if worst > radius + 0.05:
            failures.append(f"{name}: a disc edge {worst:.5f} from the axis, outside the drum ({radius:g})")

        opts = argparse.Namespace(radius=radius, column=2.0, trim=0.2, wall=1.5, dt=None,
                                  from_time=args.from_step)
        rows = repose.angles(os.path.join(work, name + ".dump"), opts)
        stat = repose.summary(rows, opts, name)
        if stat is None:
            failures.append(f"{name}: no angle of repose measured")
            continue
        summary[name] = {"angle_mean": stat[0], "angle_sd": stat[1], "max_edge": worst,
                         "steps_fitted": len(rows)}
        if stat[0] < args.min_angle:
            failures.append(f"{name}: angle of repose {stat[0]:.1f} deg < {args.min_angle:g}")
    if "dry" in summary and "cohesive" in summary:
        d = summary["cohesive"]["angle_mean"] - summary["dry"]["angle_mean"]
        print(f"the cohesive pile is {d:.1f} deg steeper")
        summary["steeper"] = d
        if d < args.min_steeper:
            failures.append(f"the cohesive pile is {d:.1f} deg steeper than the dry one, "
                            f"expected at least {args.min_steeper:g}")
    with open(os.path.join(args.workdir, "summary.json"), "w") as f:
        json.dump(summary, f, indent=1)
    return finish(failures)


if __name__ == "__main__":
    sys.exit(main())
