#!/usr/bin/env python3
"""Run a test only if the LAMMPS in use has the optional packages it needs.

  needs.py PACKAGE [PACKAGE ...] -- COMMAND [ARG ...]

The packages are read from `$GRANCOH_LMP -h` ("Installed packages:").  With all of them
there, COMMAND replaces this process; with one missing, it prints which and exits with 77,
which CTest reports as a skip (the test's SKIP_RETURN_CODE).  A LAMMPS that cannot be asked
is a failure, never a skip.
"""
import os
import re
import subprocess
import sys

SKIP = 77


def lammps_info(lmp):
    """(version string, set of installed packages) of the LAMMPS executable lmp."""
    proc = subprocess.run([lmp, "-h"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          text=True, timeout=120)
    if proc.returncode != 0:
        raise RuntimeError(f"`{lmp} -h` failed (exit {proc.returncode}):\n{proc.stdout[-2000:]}")
    version = re.search(r"Simulator - (.+)", proc.stdout)
    block = re.search(r"Installed packages:\s*\n\s*\n(.*?)\n\s*\n", proc.stdout, re.S)
    if not block:
        raise RuntimeError(f"`{lmp} -h` lists no installed packages")
    return (version.group(1).strip() if version else "of unknown version"), set(block.group(1).split())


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
