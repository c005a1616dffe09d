#!/usr/bin/env python3
"""Run LAMMPS's pair style harness (unittest/force-styles' test_pair_style) on one YAML file.

  run_harness.py HARNESS YAML INPUT_DIR SUBTEST [SUBTEST ...]

HARNESS is the test_pair_style program of the LAMMPS in use (tools/setup builds it into the
LAMMPS build folder), YAML one of the files next to this script, INPUT_DIR the folder of the
in.* and data.* files the YAML names, SUBTEST the harness's tests to run (plain, omp,
extract, extract_omp; one missing from this LAMMPS version's harness is left out).  The
plugin is found through LAMMPS_PLUGIN_PATH (set by the CTest test).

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
        print(f"SKIPPED: no LAMMPS pair style harness at {harness}: the LAMMPS build in use "
              "was configured without -DENABLE_TESTING=on or test_pair_style was not built "
              "(tools/setup builds it; see doc/testing.md, 'LAMMPS's harness')")
        return SKIP
    listing = subprocess.run([harness, yaml, "--gtest_list_tests"], capture_output=True,
                             text=True, timeout=120)
    known = set(re.findall(r"^  (\w+)", listing.stdout, re.M))
    if subtests[0] not in known:
        print(f"SKIPPED: this LAMMPS version's harness has no PairStyle.{subtests[0]} "
              f"(it has {' '.join(sorted(known)) or 'none'})")
        return SKIP
    wanted = [t for t in subtests if t in known]
    command = [harness, yaml, "-d", input_dir,
               "--gtest_filter=" + ":".join("PairStyle." + t for t in wanted)]
    print("running:", " ".join(command), flush=True)
    run = subprocess.run(command, capture_output=True, text=True, timeout=1200)
    out = run.stdout + run.stderr
    print(out)
    status = {name: word for word, name in
              re.findall(r"^\[ +(OK|FAILED|SKIPPED) +\] PairStyle\.(\w+) \(", out, re.M)}
    failed = [t for t in wanted if status.get(t) == "FAILED"]
    if run.returncode != 0 or failed:
        print(f"FAILED: harness exit status {run.returncode}; failed: {' '.join(failed)}")
        return 1
    first = subtests[0]
    if status.get(first) == "SKIPPED":
        print(f"SKIPPED: the harness skipped PairStyle.{first} (see its output above: a "
              "prerequisite style or package is missing from this LAMMPS, or the YAML "
              "file's skip_tests names it)")
        return SKIP
    if status.get(first) != "OK":
        print(f"FAILED: PairStyle.{first} did not run")
        return 1
    print("passed: " + ", ".join(f"{t} {status.get(t, 'not run')}" for t in wanted))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
