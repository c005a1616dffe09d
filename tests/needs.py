#!/usr/bin/env python3
"""Run a test only if the LAMMPS in use has the optional packages it needs.

  needs.py PACKAGE [PACKAGE ...] -- COMMAND [ARG ...]

The packages are read from `$GRANCOH_LMP -h` ("Installed packages:").  With all of them
there, COMMAND replaces this process; with one missing, it prints which and exits with 77,
which CTest reports as a skip (the test's SKIP_RETURN_CODE).  A LAMMPS that cannot be asked
is a failure, never a skip.
"""
import os
import subprocess
import sys

from grancohesive.lammps_run import lammps_info    # python/, on PYTHONPATH in the tests

SKIP = 77


def main(argv):
    if "--" not in argv or argv.index("--") == len(argv) - 1:
        sys.exit("usage: needs.py PACKAGE [PACKAGE ...] -- COMMAND [ARG ...]")
    cut = argv.index("--")
    wanted, command = argv[:cut], argv[cut + 1:]
    lmp = os.environ.get("GRANCOH_LMP")
    if not lmp:
        sys.exit("needs.py: GRANCOH_LMP (the LAMMPS executable) is not set")
    try:
        version, installed = lammps_info(lmp)
    except (OSError, RuntimeError, subprocess.TimeoutExpired) as e:
        print(f"needs.py: cannot tell the packages of {lmp}: {e}")
        return 1
    missing = [p for p in wanted if p not in installed]
    if missing:
        print(f"SKIPPED: LAMMPS {version} ({lmp}) was built without the package"
              f"{'s' if len(missing) > 1 else ''} {' '.join(missing)} that this test needs "
              f"(installed: {' '.join(sorted(installed))})")
        return SKIP
    sys.stdout.flush()
    os.execvp(command[0], command)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
