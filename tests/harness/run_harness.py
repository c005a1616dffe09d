#!/usr/bin/env python3
"""Run one of LAMMPS's YAML-driven test programs on one YAML file: the pair style harness
(unittest/force-styles' test_pair_style) or a DEM driver (unittest/granular's test_dem_NN).

  run_harness.py HARNESS YAML INPUT_DIR SUBTEST [SUBTEST ...]

HARNESS is the program of the LAMMPS in use (tools/setup builds them into the LAMMPS build
folder), YAML one of the files of tests/harness/, INPUT_DIR the folder of the in.* and data.*
files the YAML names, SUBTEST the program's tests to run: plain, omp, extract, extract_omp
(of PairStyle) or Suite.name (e.g. Dem09.newton_on); one missing from this LAMMPS version's
program is left out.  The plugin is found through LAMMPS_PLUGIN_PATH (set by the CTest test).

Exit status: 0 when the first SUBTEST ran and passed and no other failed; 77 (CTest's skip)
with the reason when there is no harness or the harness skipped the first SUBTEST (a
prerequisite missing, e.g. the OPENMP package); 1 on any failure.  A run in which nothing
ran is never a pass.
"""
import os
import re
import subprocess
import sys

SKIP = 77


def main(argv):
    if len(argv) < 4:
        sys.exit(__doc__)
    harness, yaml, input_dir, subtests = argv[0], argv[1], argv[2], argv[3:]
    if not (os.path.isfile(harness) and os.access(harness, os.X_OK)):
        print(f"SKIPPED: no {os.path.basename(harness)} at {harness}: the LAMMPS build in use "
              "was configured without -DENABLE_TESTING=on or did not build it (tools/setup "
              "builds test_pair_style, and the DEM drivers where the LAMMPS source has "
              "unittest/granular, from 2026 on; see doc/testing.md, 'LAMMPS's harness')")
        return SKIP
    listing = subprocess.run([harness, yaml, "--gtest_list_tests"], capture_output=True,
                             text=True, timeout=120)
    known, suite = set(), ""
    for line in listing.stdout.splitlines():
        if re.match(r"^\w+\.$", line):
            suite = line
        elif re.match(r"^  \w+", line):
            known.add(suite + line.split()[0])
    subtests = [t if "." in t else "PairStyle." + t for t in subtests]
    if subtests[0] not in known:
        print(f"SKIPPED: this LAMMPS version's {os.path.basename(harness)} has no {subtests[0]} "
              f"(it has {' '.join(sorted(known)) or 'none'})")
        return SKIP
    wanted = [t for t in subtests if t in known]
    command = [harness, yaml, "-d", input_dir, "--gtest_filter=" + ":".join(wanted)]
    print("running:", " ".join(command), flush=True)
    run = subprocess.run(command, capture_output=True, text=True, timeout=1200)
    out = run.stdout + run.stderr
    print(out)
    status = {name: word for word, name in
              re.findall(r"^\[ +(OK|FAILED|SKIPPED) +\] (\w+\.\w+) \(", out, re.M)}
    failed = [t for t in wanted if status.get(t) == "FAILED"]
    if run.returncode != 0 or failed:
        print(f"FAILED: harness exit status {run.returncode}; failed: {' '.join(failed)}")
        return 1
    first = subtests[0]
    if status.get(first) == "SKIPPED":
        print(f"SKIPPED: {os.path.basename(harness)} skipped {first} (see its output above: a "
              "prerequisite style or package is missing from this LAMMPS, or the YAML "
              "file's skip_tests names it)")
        return SKIP
    if status.get(first) != "OK":
        print(f"FAILED: {first} did not run")
        return 1
    print("passed: " + ", ".join(f"{t} {status.get(t, 'not run')}" for t in wanted))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
