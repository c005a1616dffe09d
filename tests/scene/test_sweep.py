#!/usr/bin/env python3
"""tools/sweep: runs every combination once, skips finished runs, reruns unfinished ones."""
import os
import subprocess
import sys
import unittest

TOP = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SWEEP = os.path.join(TOP, "tools", "sweep")
DECK = os.path.join(TOP, "examples", "shearcell", "in.shearcell")
from grancohesive.lammps_run import scratch  # noqa: E402


def sweep(folder):
    out = subprocess.run([sys.executable, SWEEP, DECK, folder, "--var", "NT", "5,6", "--var", "p",
                          "1e3", "--set", "steps", "300", "--set", "thermo", "100"],
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=1200)
    print(out.stdout)
    return out


class Sweep(unittest.TestCase):
    def test_resume(self):
        with scratch() as top:
            first = sweep(top)
            self.assertEqual(first.returncode, 0)
            self.assertIn("2 runs, 0 already done, 2 to run", first.stdout)
            for name in ("NT5_p1e3", "NT6_p1e3"):
                self.assertTrue(os.path.exists(os.path.join(top, name, "done")))
                self.assertTrue(os.path.getsize(os.path.join(top, name, "run.wall.dat")) > 0)
            kept = os.path.getmtime(os.path.join(top, "NT5_p1e3", "run.wall.dat"))
            os.remove(os.path.join(top, "NT6_p1e3", "done"))    # as if interrupted
            second = sweep(top)
            self.assertIn("2 runs, 1 already done, 1 to run", second.stdout)
            self.assertIn("NT6_p1e3 done", second.stdout)
            self.assertNotIn("NT5_p1e3 done", second.stdout)
            self.assertEqual(os.path.getmtime(os.path.join(top, "NT5_p1e3", "run.wall.dat")), kept)
            # 5 rows of 5 discs on a wall of 5 (and 6 x 6 on 6): the deck saw the swept NT
            log = open(os.path.join(top, "NT6_p1e3", "log.lammps")).read()
            self.assertIn("Created 42 atoms", log)


if __name__ == "__main__":
    unittest.main()
