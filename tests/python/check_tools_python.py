#!/usr/bin/env python3
"""tools/python from a clean environment (no PYTHONPATH, no LD_LIBRARY_PATH; only the
project's GRANCOH_LMP and GRANCOH_BUILD to name the LAMMPS and plugin under test): LAMMPS's
Python module imports, loads the plugin and runs a two-disc contact; under mpirun on 2 ranks
each rank sees a world of 2 and the same force.

  check_tools_python.py [--np N]
"""
import argparse
import os
import subprocess
import sys

TOP = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCRIPT = """
from lammps import lammps
L = lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite"])
for line in ["plugin load grancohesiveplugin.so", "units lj", "atom_style sphere",
             "boundary f f f", "region box block -5 5 -5 5 -5 5", "create_box 1 box",
             "create_atoms 1 single 0 0 0", "create_atoms 1 single 0.99 0 0",
             "set atom * diameter 1.0", "pair_style gran/hooke/cohesive", "pair_coeff * * kn 1e4",
             "compute f2 all reduce max fx", "run 0 post no"]:
    L.command(line)
print("ranks", L.extract_setting("world_size"), "force", L.extract_compute("f2", 0, 0), flush=True)
L.close()
L.finalize()
"""


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--np", type=int, default=1)
    args = ap.parse_args()
    env = {"PATH": "/usr/bin:/bin", "HOME": os.environ.get("HOME", "/root")}
    for key in ("GRANCOH_LMP", "GRANCOH_BUILD", "GRANCOH_CACHE"):
        if key in os.environ:
            env[key] = os.environ[key]
    if args.np > 1:
        env.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
                   OMPI_MCA_rmaps_base_oversubscribe="1")
    cmd = (["mpirun", "-np", str(args.np)] if args.np > 1 else []) + \
        [os.path.join(TOP, "tools", "python"), "-c", SCRIPT]
    proc = subprocess.run(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                          timeout=600)
    print(proc.stdout)
    lines = [ln.split() for ln in proc.stdout.splitlines() if ln.startswith("ranks ")]
    problems = []
    if proc.returncode != 0:
        problems.append(f"exit code {proc.returncode}")
    if len(lines) != args.np:
        problems.append(f"{len(lines)} ranks reported, expected {args.np}")
    for words in lines:
        if int(words[1]) != args.np:
            problems.append(f"a rank saw a world of {words[1]}")
        if abs(float(words[3]) - 100.0) > 1e-9:    # kn 1e4 times the overlap 0.01
            problems.append(f"force {words[3]}, expected 100")
    for p in problems:
        print("FAIL:", p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
