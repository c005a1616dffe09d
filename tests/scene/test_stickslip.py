#!/usr/bin/env python3
"""tools/stickslip.py on synthetic signals whose answers are known."""
import json
import os
import sys
import unittest

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
import stickslip  # noqa: E402
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "decks"))
from run_deck import scratch  # noqa: E402


def sawtooth(period=3.0, crit=2.5e5, drop=2.0e5, t_end=20.0, dt=0.005, ring=0.0, noise=0.0, seed=1):
    """Linear rise from crit - drop to crit over one period, then an instant drop; optional
    ringing after each drop (period 0.05, as in the shear cell) and white noise."""
    t = np.arange(0.0, t_end, dt)
    phase = np.mod(t, period) / period
    s = crit - drop + drop * phase
    since = np.mod(t, period)
    s += ring * drop * np.exp(-since / 0.3) * np.sin(2 * np.pi * since / 0.05)
    s += noise * drop * np.random.default_rng(seed).standard_normal(len(t))
    return t, s


class Sawtooth(unittest.TestCase):
    def check(self, res, period=3.0, crit=2.5e5, drop=2.0e5, rtol=0.02):
        self.assertAlmostEqual(res["period"] / period, 1.0, delta=rtol)
        self.assertAlmostEqual(res["critical"] / crit, 1.0, delta=rtol)
        self.assertAlmostEqual(res["drop"] / drop, 1.0, delta=3 * rtol)

    def test_clean(self):
        t, s = sawtooth()
        res = stickslip.summary(t, s)
        self.assertEqual(res["events"], 6)    # peaks at 3, 6, ... 18
        self.check(res)
        # whole cycles of a sawtooth from crit - drop to crit average crit - drop / 2
        self.assertAlmostEqual(res["mean"] / (2.5e5 - 1.0e5), 1.0, delta=0.01)

    def test_ringing_and_noise(self):
        # ringing of 40 % of the drop must not count as slips
        t, s = sawtooth(ring=0.4, noise=0.02)
        res = stickslip.summary(t, s)
        self.assertEqual(res["events"], 6)
        self.check(res, rtol=0.05)

    def test_unsmoothed_ringing_is_miscounted(self):
        # the same signal without smoothing: the guard above is what makes it pass
        t, s = sawtooth(ring=0.4)
        self.assertGreater(len(stickslip.events(t, s, smooth=0.0)), 6)

    def test_other_scale(self):
        t, s = sawtooth(period=0.4, crit=3e3, drop=1e3, t_end=4.0, dt=0.002)
        res = stickslip.summary(t, s, smooth=0.02)
        self.check(res, period=0.4, crit=3e3, drop=1e3)

    def test_tmin_skips_transient(self):
        t, s = sawtooth()
        s = np.where(t < 7.0, 1e4 * t, s)    # a ramp instead of the first two cycles
        res = stickslip.summary(t, s, tmin=7.0)
        self.assertEqual(res["events"], 4)
        self.check(res)


class NoSlip(unittest.TestCase):
    def test_steady_sliding(self):
        t = np.arange(0.0, 20.0, 0.005)
        s = 1e5 + 1e3 * np.random.default_rng(2).standard_normal(len(t))
        res = stickslip.summary(t, s)
        self.assertEqual(res["events"], 0)
        self.assertTrue(np.isnan(res["period"]))

    def test_ramp(self):
        t = np.arange(0.0, 20.0, 0.005)
        self.assertEqual(stickslip.events(t, 1e4 * t), [])


class Fit(unittest.TestCase):
    def test_coulomb_with_cohesion(self):
        p = np.array([10, 1e2, 1e3, 1e4, 1e5, 3e5, 1e6])
        tau = 7e4 + 0.3 * p
        res = stickslip.fit_friction(p, tau)
        self.assertAlmostEqual(res["a"] / 7e4, 1.0, places=6)
        self.assertAlmostEqual(res["b"], 0.3, places=6)
        self.assertAlmostEqual(res["p_cross"] / (7e4 / 0.3), 1.0, places=6)

    def test_nan_rows_are_skipped(self):
        res = stickslip.fit_friction([1, 2, 3, 4], [1, 3, float("nan"), 7])
        self.assertEqual(res["points"], 3)
        self.assertAlmostEqual(res["b"], 2.0, places=9)


class SweepTable(unittest.TestCase):
    """run_table reads tools/sweep folders and flags runs whose slab left the wall."""

    def make_run(self, top, name, p, ytop_end, normal):
        t, s = sawtooth()
        folder = os.path.join(top, name)
        os.makedirs(folder)
        ytop = np.full_like(t, 46.7)
        ytop[-1] = ytop_end
        rows = np.column_stack([np.round(t / 1e-4), t, s, np.full_like(t, normal), 0 * t, ytop])
        np.savetxt(os.path.join(folder, "run.wall.dat"), rows, header="fix ave/time")
        json.dump({"p": p, "vfr": "0.5"}, open(os.path.join(folder, "params.json"), "w"))
        open(os.path.join(folder, "done"), "w").write("12.5 s wall clock\n")

    def test_flags_and_values(self):
        with scratch() as top:
            self.make_run(top, "p1e4", "1e4", 46.7, 1e4)
            self.make_run(top, "thrown", "10", 300.0, 10.0)     # the slab flew off
            self.make_run(top, "unloaded", "1e3", 46.7, 50.0)   # the wall does not carry p
            os.makedirs(os.path.join(top, "unfinished"))        # no done marker: skipped
            rows = {r["run"].split("/")[-1]: r for r in stickslip.run_table([top], 0.3, 0.0)}
        self.assertEqual(sorted(rows), ["p1e4", "thrown", "unloaded"])
        self.assertEqual([rows[n]["cell_ok"] for n in ("p1e4", "thrown", "unloaded")], [1, 0, 0])
        self.assertAlmostEqual(rows["p1e4"]["period"], 3.0, delta=0.05)
        self.assertEqual(rows["p1e4"]["wallclock_s"], 12.5)


if __name__ == "__main__":
    unittest.main()
