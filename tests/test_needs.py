#!/usr/bin/env python3
"""needs.py against the LAMMPS in use ($GRANCOH_LMP): a package it has lets the command run
(its exit code comes back), a package no LAMMPS has is a skip (77) that names the package, and
a LAMMPS that cannot be asked is a failure."""
import os
import subprocess
import sys
import unittest

NEEDS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "needs.py")


def needs(*args, env=None):
    proc = subprocess.run([sys.executable, NEEDS, *args], stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, text=True, env=env)
    return proc.returncode, proc.stdout


class Needs(unittest.TestCase):
    def test_installed_package_runs_the_command(self):
        rc, out = needs("PLUGIN", "--", sys.executable, "-c", "print('ran'); raise SystemExit(5)")
        self.assertEqual(rc, 5, out)
        self.assertIn("ran", out)

    def test_missing_package_skips_and_names_it(self):
        rc, out = needs("PLUGIN", "NO-SUCH-PACKAGE", "--", sys.executable, "-c", "print('ran')")
        self.assertEqual(rc, 77, out)
        self.assertIn("without the package NO-SUCH-PACKAGE", out)
        self.assertNotIn("ran", out.splitlines())

    def test_unusable_lammps_fails(self):
        env = dict(os.environ, GRANCOH_LMP="/bin/false")
        rc, out = needs("PLUGIN", "--", sys.executable, "-c", "print('ran')", env=env)
        self.assertEqual(rc, 1, out)


if __name__ == "__main__":
    unittest.main()
