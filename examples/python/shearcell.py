#!/usr/bin/env python3
"""The shear cell of Matthey and Hansen (1998) driven from Python through LAMMPS's own Python
module: examples/shearcell/in.shearcell run in chunks, the wall force read with numpy after
each chunk, the slips found by tools/stickslip.py, the wall shear stress drawn into a PNG.

  tools/python examples/python/shearcell.py [--NT 27] [--steps 240000] [--p 1e4] [--vfr 0.5]
                       [--chunk 100] [--var NAME VALUE ...] [--plugin FILE] [--png shearcell.png]
  mpirun -np 2 tools/python examples/python/shearcell.py ...

--var passes any other variable of the deck (dt, mu, gammas, dim, ...).  The `lammps` module
must be the one of the LAMMPS in use, from its source tree (tools/python takes the one
tools/setup built, and this project's package python/grancohesive); with another LAMMPS either
in place,
  PYTHONPATH=/path/to/lammps/python:<checkout>/python LD_LIBRARY_PATH=/path/to/lammps/build \
    python3 shearcell.py
or installed from that folder without a package index (`pip install --no-index
/path/to/lammps/python`, LAMMPS built with -DBUILD_SHARED_LIBS=on).  The plugin is loaded with
`plugin load FILE` (default grancohesiveplugin.so, found through LD_LIBRARY_PATH), unless
LAMMPS already loaded it from LAMMPS_PLUGIN_PATH.  Under mpirun every rank runs this script
and LAMMPS runs on all of them; rank 0 prints and draws.  numpy is needed, matplotlib for
the PNG.
"""
import argparse
import os
import sys
import time

import numpy as np
from lammps import LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR, lammps

HERE = os.path.dirname(os.path.abspath(__file__))
from grancohesive import stickslip  # noqa: E402

DECK = os.path.join(HERE, "..", "shearcell", "in.shearcell")


def progress(done, total, start, final=False):
    """A one-line progress bar on stderr (a line per tenth when stderr is not a terminal)."""
    frac = done / total if total else 1.0
    elapsed = time.time() - start
    eta = elapsed * (1 - frac) / frac if frac > 0 else 0.0
    bar = "#" * int(40 * frac)
    line = f"[{bar:<40}] {100 * frac:5.1f}%  step {done}/{total}  {elapsed:6.1f} s, {eta:6.1f} s left"
    if sys.stderr.isatty():
        sys.stderr.write("\r" + line + ("\n" if final else ""))
    else:
        tenth = int(10 * frac)
        if final or tenth > progress.tenth:
            sys.stderr.write(line + "\n")
            progress.tenth = tenth
    sys.stderr.flush()


progress.tenth = 0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--NT", type=int, default=27, help="discs per row = mobile rows (default 27)")
    ap.add_argument("--steps", type=int, default=240000, help="run length in steps (default 240000)")
    ap.add_argument("--p", type=float, default=1e4, help="pressure on the top row (default 1e4)")
    ap.add_argument("--vfr", type=float, default=0.5, help="top-row velocity (default 0.5)")
    ap.add_argument("--chunk", type=int, default=100, help="steps per chunk: one wall-force sample each")
    ap.add_argument("--var", nargs=2, action="append", default=[], metavar=("NAME", "VALUE"),
                    help="any other variable of the deck")
    ap.add_argument("--plugin", default="grancohesiveplugin.so", help="plugin file for `plugin load`")
    ap.add_argument("--png", default="shearcell.png", help="figure of the wall shear stress")
    ap.add_argument("--log", default="log.lammps", help="LAMMPS log file")
    args = ap.parse_args()
    if args.steps < args.chunk or args.chunk < 1:
        ap.error("--steps must be at least --chunk, and --chunk at least 1")

    variables = [("NT", str(args.NT)), ("p", repr(args.p)), ("vfr", repr(args.vfr))] + \
        [tuple(v) for v in args.var] + [("steps", "0"), ("out", "pyshearcell")]
    cmdargs = ["-log", args.log, "-screen", "none", "-nocite"]
    for name, value in variables:
        cmdargs += ["-var", name, value]
    lmp = lammps(cmdargs=cmdargs)
    me = lmp.extract_setting("world_rank")
    nprocs = lmp.extract_setting("world_size")

    def say(*words):
        if me == 0:
            print(*words, flush=True)

    if not lmp.has_style("pair", "gran/hooke/cohesive"):
        lmp.command(f"plugin load {args.plugin}")
    if not lmp.has_style("pair", "gran/hooke/cohesive"):
        say(f"shearcell.py: could not load the plugin {args.plugin} (see {args.log})")
        lmp.finalize()
        return 1
    say(f"LAMMPS {lmp.version()} on {nprocs} MPI rank(s); the deck {os.path.normpath(DECK)}: "
        + ", ".join(f"{n} = {v}" for n, v in variables[:-2]))
    # the deck builds the cell and stops after `run 0`; the chunks continue from there
    lmp.file(DECK)
    say(f"{lmp.get_natoms()} discs; {args.steps} steps in chunks of {args.chunk}")
    area = lmp.extract_variable("warea")
    dt = lmp.extract_global("dt")

    nsamples = args.steps // args.chunk
    t = np.empty(nsamples)
    force = np.empty((nsamples, 2))
    start = time.time()
    for k in range(nsamples):
        lmp.command(f"run {args.chunk} pre no post no")
        # the compute sums the wall atoms' forces over every rank: the same vector on all
        force[k] = lmp.numpy.extract_compute("fwall", LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR)[:2]
        t[k] = lmp.extract_global("ntimestep") * dt
        if me == 0:
            progress((k + 1) * args.chunk, args.steps, start, final=k == nsamples - 1)
    shear, normal = force[:, 0] / area, -force[:, 1] / area
    lmp.finalize()
    if me != 0:
        return 0

    res = stickslip.summary(t, shear, normal=normal)
    events = stickslip.events(t, shear)
    print(f"wall stress over {t[-1]:.4g} time units: mean normal {np.mean(normal):.4g} (p = {args.p:g}), "
          f"mean shear {np.mean(shear):.4g}")
    print(f"slips: {len(events)}")
    for tp, crit, drop, tend in events:
        print(f"  slip at t = {tp:8.4f}: critical stress {crit:.4g}, drop {drop:.4g}, low at t = {tend:.4f}")
    if res["events"]:
        print(f"critical stress {res['critical']:.4g} (sd {res['critical_sd']:.2g})")
    if res["cycles"]:
        print(f"period {res['period']:.4g} (sd {res['period_sd']:.2g}) over {res['cycles']} cycles; "
              f"mean normal stress over them {res['normal_mean']:.4g}")
    else:
        print("period: fewer than two slips, none measured")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(8, 3.5))
    ax.plot(t, shear, lw=0.8, color="tab:blue", label="wall shear stress")
    for tp, crit, _, _ in events:
        ax.plot(tp, crit, "v", color="tab:red")
    ax.set_xlabel("time")
    ax.set_ylabel("shear stress")
    ax.set_title(f"{args.NT}x{args.NT} discs, p = {args.p:g}, v_fr = {args.vfr:g}: {len(events)} slips")
    fig.tight_layout()
    fig.savefig(args.png, dpi=120)
    print(f"wrote {args.png}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
