#!/usr/bin/env python3
"""tools/bench's tables when a section was too short to time: on a busy machine LAMMPS reports
0 CPU time (a %CPU of 0) for a short Pair section.  The suite must report that in the table
and never divide by it; its check of its own output must find a missing row."""
import os
import tempfile
import unittest

from grancohesive import bench

TOP = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

# the end of a LAMMPS run with `timer full` whose Pair section got no CPU tick
SCREEN = """Loop time of 0.00412 on 1 procs for 20 steps with 864 atoms

97.3% CPU use with 1 MPI tasks x 1 OpenMP threads

MPI task timing breakdown:
Section |  min time  |  avg time  |  max time  |%varavg|  %CPU | %total
-----------------------------------------------------------------------
Pair    | 0.0021     | 0.0021     | 0.0021     |   0.0 |   0.0 | 50.97
Neigh   | 0          | 0          | 0          |   0.0 |   0.0 |  0.00
"""


def run(pair_wall, pair_cpu, loop_wall=4e-3, loop_cpu=4e-3, natoms=864, steps=20):
    return {"steps": steps, "natoms": natoms, "np": 1, "pair_wall": pair_wall, "pair_cpu": pair_cpu,
            "loop_wall": loop_wall, "loop_cpu": loop_cpu}


def medians(r):
    return {q: bench.med([r], q) for q in ("pair_cpu", "pair_wall", "loop_cpu", "loop_wall")}


class TooShort(unittest.TestCase):
    def setUp(self):
        self.scene = bench.Scene("3D", "pack3d.in", "nc", 6)

    def test_parse_zero_cpu(self):
        r = bench.parse(SCREEN, "3D 864")
        self.assertEqual(r["pair_cpu"], 0.0)
        self.assertAlmostEqual(r["pair_wall"], 0.0021)
        self.assertAlmostEqual(r["loop_cpu"], 0.00412 * 0.973)

    def test_terms_table(self):
        # the spring-only run (the base of the ratios) got 0 CPU time, the others did not
        res = {name: [run(2e-3, 2e-3)] for name in bench.TERMS}
        res["spring"] = [run(2e-3, 0.0)]
        res["gran/hooke"] = [run(1e-3, 1e-3)]
        rows = {r[2]: r for r in bench.term_rows_for(self.scene, res)}
        self.assertEqual(len(rows), len(bench.TERMS))
        self.assertEqual(rows["spring"][3], bench.TOO_SHORT)
        self.assertEqual(rows["spring"][6], "-")             # 0 / gran/hooke
        self.assertEqual(rows["all terms"][5], "-")          # over the spring-only run
        self.assertEqual(rows["all terms"][6], "2.00")       # over gran/hooke: measured
        self.assertEqual(rows["all terms"][3], bench.ns(2e-3 / (864 * 20) * 1e9))
        # a reference that is nan (nothing timed) is as unusable as 0
        res["gran/hooke"] = [run(float("nan"), float("nan"))]
        rows = {r[2]: r for r in bench.term_rows_for(self.scene, res)}
        self.assertEqual(rows["all terms"][6], "-")
        self.assertEqual(rows["all terms"][7], "-")

    def test_peers_and_scaling(self):
        m = {"gran/hooke/cohesive": medians(run(2e-3, 2e-3)), "granular": medians(run(1e-3, 0.0)),
             "gran/hooke": medians(run(1e-3, 1e-3, loop_wall=0.0))}
        row = bench.peer_row(self.scene, 1, 20, m)
        self.assertEqual(row[5], bench.TOO_SHORT)            # granular pair CPU
        self.assertEqual(row[7], "-")                        # coh / granular (CPU)
        self.assertEqual(row[8], "2.00")                     # coh / gran/hooke (CPU)
        self.assertEqual(row[15], "-")                       # run coh / gran/hooke (wall)
        rows = bench.scale_rows_for(self.scene, m, m)
        self.assertEqual([r[5] for r in rows], ["1.00", "1.00", "-"])

    def test_walls_table(self):
        # the Modify section parsed; the run without walls got no CPU tick: the wall fix's own
        # time (Modify less that run's) is not divided by, the Modify ratio is
        r = bench.parse(SCREEN + "Modify  | 0.001      | 0.001      | 0.001      |   0.0 |  50.0 | 24.27\n",
                        "walls 864")
        self.assertAlmostEqual(r["modify_wall"], 0.001)
        self.assertAlmostEqual(r["modify_cpu"], 0.0005)
        self.assertNotIn("modify_cpu", bench.parse(SCREEN, "3D 864"))

        def wrun(mod_cpu, mod_wall=1e-3):
            x = run(2e-3, 2e-3)
            x.update(modify_cpu=mod_cpu, modify_wall=mod_wall)
            return x
        q = ("modify_cpu", "modify_wall", "loop_cpu", "loop_wall")
        m = {k: {key: bench.med([wrun(v)], key) for key in q}
             for k, v in {"no wall": 0.0, "plane coh": 2e-3, "plane gr": 1e-3,
                          "region coh": 1e-3, "region gr": 0.0}.items()}
        scene = bench.Scene("walls", "walls.in", "nc", 6)
        plane, region = bench.wall_rows_for(scene, 1, 20, m)
        self.assertEqual(plane[4], "plane")
        self.assertEqual(plane[7], bench.TOO_SHORT)          # the run without walls
        self.assertEqual(plane[8], "2.00")                   # Modify coh / gr (CPU)
        self.assertEqual(plane[9], "-")                      # wall fix: base too short
        self.assertEqual(region[6], bench.TOO_SHORT)         # granular region Modify
        self.assertEqual(region[8], "-")

    def test_check_output(self):
        with tempfile.TemporaryDirectory() as out:
            rep = bench.Report(out)
            rep.table("terms", "terms", ["scene", "atoms", "terms"],
                      [["3D", 864, "spring"], ["3D", 864, "all terms"]])
            rep.write("test")
            self.assertEqual(bench.check_output(out, {"terms": ["3D 864"] * 2}), [])
            problems = bench.check_output(out, {"terms": ["3D 864"] * 2 + ["2D 729"]})
            self.assertTrue(any("2D 729" in p for p in problems), problems)
            self.assertTrue(bench.check_output(out, {"peers": ["3D 864"]}))
            self.assertTrue(bench.check_output(out, {}))     # nothing written is a failure


if __name__ == "__main__":
    unittest.main()
