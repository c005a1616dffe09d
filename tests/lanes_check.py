#!/usr/bin/env python3
"""Which packed lanes a run takes: a deck's plain steps (friction on, no energy) reach the AVX
lanes where the CPU has AVX, and the SSE2 lanes with GRANCOH_NO_AVX=1.  Both give the same
numbers bit for bit, so the output cannot tell them apart: callgrind lists the functions that
ran.  Without valgrind or without AVX the test is skipped (exit 77).

  lanes_check.py DECK [--var NAME VALUE ...]
"""
import argparse
import glob
import os
import shutil
import sys

TOP = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
from grancohesive import lammps_run  # noqa: E402

SKIP = 77


def functions_run(deck, variables, no_avx):
    """The names of the packed lane functions that ran (callgrind's fn= records)."""
    env = lammps_run.environment()
    env.pop("GRANCOH_NO_AVX", None)
    if no_avx:
        env["GRANCOH_NO_AVX"] = "1"
    with lammps_run.scratch("grancoh-lanes-") as folder:
        cmd = ["valgrind", "--tool=callgrind", "--trace-children=yes",
               "--callgrind-out-file=" + os.path.join(folder, "callgrind.%p")]
        cmd += lammps_run.command(deck, variables, log="none", screen=False)
        rc, out = lammps_run.run(cmd, folder, timeout=1200, env=env)
        if rc != 0:
            sys.exit(f"lanes_check: the run failed ({rc}):\n{out[-3000:]}")
        names = set()
        for path in glob.glob(os.path.join(folder, "callgrind.*")):
            with open(path, errors="replace") as f:
                for line in f:
                    if line.startswith(("fn=", "cfn=")) and "packed_" in line:
                        for lanes in ("packed_sse2", "packed_avx"):
                            if lanes in line:
                                names.add(lanes)
        return names


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("deck")
    ap.add_argument("--var", nargs=2, action="append", default=[], metavar=("NAME", "VALUE"))
    args = ap.parse_args()
    if not shutil.which("valgrind"):
        print("lanes_check: no valgrind: skipped")
        return SKIP
    with open("/proc/cpuinfo") as f:
        if " avx" not in f.read():
            print("lanes_check: the CPU has no AVX, there is no choice of lanes: skipped")
            return SKIP
    status = 0
    for no_avx, want, never in ((False, "packed_avx", "packed_sse2"), (True, "packed_sse2", "packed_avx")):
        ran = functions_run(args.deck, args.var, no_avx)
        setting = "GRANCOH_NO_AVX=1" if no_avx else "default"
        verdict = "ok" if want in ran and never not in ran else "FAIL"
        print(f"lanes_check: {setting}: ran {', '.join(sorted(ran)) or 'no packed lanes'} "
              f"(want {want}, never {never}): {verdict}")
        if verdict != "ok":
            status = 1
    return status


if __name__ == "__main__":
    sys.exit(main())
