#!/usr/bin/env python3
"""tools/bench on a LAMMPS without an optional package: without OPENMP the threads table is
left out with a note, without GRANULAR (the peers) it stops at once naming the package.  The
LAMMPS is the host's behind a wrapper whose `-h` leaves the package out of its list."""
import os
import stat
import subprocess
import sys
import tempfile
import unittest

TOP = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
REAL = os.environ.get("GRANCOH_LMP") or os.path.expanduser(
    "~/.cache/grancohesive/lammps-20250204/build/lmp")
WRAPPER = """#!/bin/sh
# the LAMMPS at {real}, which says it was built without {package}
if [ "$1" = -h ]; then exec "{real}" -h | sed 's/\\<{package}\\>//g'; fi
exec "{real}" "$@"
"""


def bench_without(package, *args):
    """(exit code, output, bench.md or '') of tools/bench run on a LAMMPS without package"""
    root = os.environ.get("GRANCOH_TMP") or None
    if root:
        os.makedirs(root, exist_ok=True)
    with tempfile.TemporaryDirectory(prefix="grancoh-nopkg-", dir=root) as folder:
        lmp = os.path.join(folder, "lmp")
        with open(lmp, "w") as fh:
            fh.write(WRAPPER.format(real=REAL, package=package))
        os.chmod(lmp, os.stat(lmp).st_mode | stat.S_IXUSR)
        out = os.path.join(folder, "bench")
        proc = subprocess.run([sys.executable, os.path.join(TOP, "tools", "bench"), "--tiny", "--out", out,
                               *args], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                              env=dict(os.environ, GRANCOH_LMP=lmp), timeout=600)
        md = os.path.join(out, "bench.md")
        return proc.returncode, proc.stdout, open(md).read() if os.path.exists(md) else ""


class WithoutPackages(unittest.TestCase):
    def test_without_openmp_the_threads_table_is_left_out(self):
        rc, out, md = bench_without("OPENMP", "--no-callgrind", "--no-mpi")
        self.assertEqual(rc, 0, out)
        self.assertIn("The threads table is left out: the LAMMPS in use was built without the "
                      "OPENMP package", md)
        self.assertNotIn("OpenMP threads against MPI ranks", md)
        self.assertIn("Same physics (range 0)", md, "the other tables are there")

    def test_threads_only_without_openmp_is_an_error(self):
        rc, out, md = bench_without("OPENMP", "--threads-only")
        self.assertNotEqual(rc, 0, out)
        self.assertIn("built without the OPENMP package", out)

    def test_without_granular_it_stops_naming_the_package(self):
        rc, out, md = bench_without("GRANULAR", "--no-callgrind", "--no-mpi")
        self.assertNotEqual(rc, 0, out)
        self.assertIn("built without the GRANULAR package", out)
        self.assertEqual(md, "", "no tables written")


if __name__ == "__main__":
    unittest.main()
