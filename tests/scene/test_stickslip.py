#!/usr/bin/env python3
"""tools/stickslip.py on synthetic signals whose answers are known."""
import csv
import io
import json
import math
import os
import subprocess
import sys
import unittest

import numpy as np

TOOLS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools")
from grancohesive import stickslip  # noqa: E402
from grancohesive.lammps_run import scratch  # noqa: E402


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

    def test_errors_from_scatter_and_from_weights(self):
        # a line through noise of known size: the unweighted errors follow from the scatter,
        # the weighted ones from the given se, and both match the textbook formulas
        rng = np.random.default_rng(3)
        p = np.repeat([1e3, 1e4, 1e5, 3e5, 1e6], 40)
        sig = 1e3 + 0.01 * p
        tau = 7e4 + 0.3 * p + rng.normal(0, 1, len(p)) * sig
        res = stickslip.fit_friction(p, tau)
        resid = tau - res["a"] - res["b"] * p
        s2 = (resid ** 2).sum() / (len(p) - 2)
        sxx = ((p - p.mean()) ** 2).sum()
        self.assertAlmostEqual(res["b_se"] / np.sqrt(s2 / sxx), 1.0, places=9)
        self.assertAlmostEqual(res["a_se"] / np.sqrt(s2 * (1 / len(p) + p.mean() ** 2 / sxx)), 1.0, places=9)
        self.assertFalse(res["weighted"])
        w = stickslip.fit_friction(p, tau, sig)
        self.assertTrue(w["weighted"])
        self.assertLess(abs(w["b"] - 0.3), 3 * w["b_se"])
        self.assertLess(abs(w["a"] - 7e4), 3 * w["a_se"])
        self.assertLess(abs(w["chi2"] / (len(p) - 2) - 1), 0.3)
        self.assertLess(w["a_se"], res["a_se"])    # the weights trust the small-p points

    def test_nan_rows_are_skipped(self):
        res = stickslip.fit_friction([1, 2, 3, 4], [1, 3, float("nan"), 7])
        self.assertEqual(res["points"], 3)
        self.assertAlmostEqual(res["b"], 2.0, places=9)


class LoadingTransient(unittest.TestCase):
    """A long loading ramp before the stick-slip widens the spread that scales the slip
    threshold: spread_ratio says so, and starting after the ramp counts the slips."""

    def signal(self):
        t, s = sawtooth(period=1.0, crit=1e4, drop=1.5e3, t_end=40.0)
        ramp = t < 10.0
        s[ramp] = 1e4 * t[ramp] / 10.0     # 10 time units from 0 to the level of the slips
        return t, s

    def write_run(self, folder, t, s, vfr):
        """a tools/sweep run folder with this shear stress and top velocity"""
        os.makedirs(folder)
        np.savetxt(os.path.join(folder, "run.wall.dat"),
                   np.column_stack([np.round(t / 1e-4), t, s, 0 * t + 1e4, 0 * t, 0 * t + 46.7]))
        json.dump({"p": "1e4", "vfr": vfr}, open(os.path.join(folder, "params.json"), "w"))
        open(os.path.join(folder, "done"), "w").write("1.0 s wall clock\n")
        return os.path.join(folder, "run.wall.dat")

    def test_ramp_hides_slips(self):
        t, s = self.signal()
        whole, after = stickslip.summary(t, s), stickslip.summary(t, s, tmin=10.0)
        self.assertGreater(whole["spread_ratio"], stickslip.TRANSIENT_RATIO)
        self.assertLess(after["spread_ratio"], 1.2)
        self.assertLess(whole["events"], 5)           # the threshold is 0.3 of the ramp's height
        self.assertEqual(after["events"], 29)         # one slip per period, at t = 11 to 39
        self.assertAlmostEqual(after["period"], 1.0, delta=0.02)

    def test_skip_travel_and_warning(self):
        t, s = self.signal()
        with scratch() as top:
            for name, vfr in (("fast", "5"), ("slow", "0.5")):
                self.write_run(os.path.join(top, name), t * 5.0 / float(vfr), s, vfr)   # the same travel
            rows = {r["run"].split("/")[-1]: r for r in stickslip.run_table([top], 0.3, 0.0, skip_travel=50.0)}
            plain = {r["run"].split("/")[-1]: r for r in stickslip.run_table([top], 0.3, 0.0)}
            out = subprocess.run([sys.executable, os.path.join(TOOLS, "stickslip.py"), "--table", top],
                                 capture_output=True, text=True)
        self.assertEqual([rows[n]["tmin"] for n in ("fast", "slow")], [10.0, 100.0])
        self.assertEqual([rows[n]["events"] for n in ("fast", "slow")], [29, 29])
        self.assertAlmostEqual(rows["slow"]["period"], 10.0, delta=0.2)
        self.assertLess(plain["fast"]["events"], 5)
        self.assertEqual(out.returncode, 0, out.stderr)
        self.assertEqual(out.stderr.count("WARNING: "), 2, out.stderr)
        self.assertIn("--skip-travel D", out.stderr)

    def test_skip_travel_refusals(self):
        t, s = self.signal()
        with scratch() as top:
            wall = self.write_run(os.path.join(top, "still"), t, s, "0")
            tool = [sys.executable, os.path.join(TOOLS, "stickslip.py")]
            runs = [subprocess.run(tool + args, capture_output=True, text=True) for args in
                    (["--table", top, "--skip-travel", "5"], [wall, "--skip-travel", "5"],
                     ["--ensemble", wall, "--skip-travel", "5"], ["--table", top, "--skip-travel", "-1"])]
        self.assertIn("--skip-travel needs the run's vfr > 0 (params.json: vfr = 0)", runs[0].stderr)
        self.assertIn("a wall.dat file has no vfr; give --tmin T", runs[1].stderr)
        self.assertIn("a wall.dat file has no vfr; give --tmin T", runs[2].stderr)
        self.assertIn("-1: must be a travel >= 0", runs[3].stderr)
        self.assertTrue(all(r.returncode != 0 for r in runs))


class SweepTable(unittest.TestCase):
    """run_table reads tools/sweep folders and flags runs whose slab left the wall."""

    def make_run(self, top, name, p, ytop_end, normal, ytop_start=46.7):
        t, s = sawtooth()
        folder = os.path.join(top, name)
        os.makedirs(folder)
        ytop = np.full_like(t, ytop_start)
        ytop[-1] = ytop_end
        rows = np.column_stack([np.round(t / 1e-4), t, s, np.full_like(t, normal), 0 * t + 0.25, ytop])
        np.savetxt(os.path.join(folder, "run.wall.dat"), rows, header="fix ave/time")
        json.dump({"p": p, "vfr": "0.5"}, open(os.path.join(folder, "params.json"), "w"))
        open(os.path.join(folder, "done"), "w").write("12.5 s wall clock\n")

    def test_flags_and_values(self):
        with scratch() as top:
            self.make_run(top, "p1e4", "1e4", 46.7, 1e4)
            self.make_run(top, "thrown", "10", 300.0, 10.0)     # the slab flew off
            self.make_run(top, "unloaded", "1e3", 46.7, 50.0)   # the wall does not carry p
            self.make_run(top, "risen", "1e4", 52.0, 1e4)       # 5.3 r: 10 % of 46.7 is 4.7
            self.make_run(top, "dilated", "1e4", 217.4, 1e4, 202.3)   # a tall cell, 15 r: 7.5 %
            self.make_run(top, "resumed", "1e4", 46.7, 1e4)     # warned in an earlier part
            open(os.path.join(top, "resumed", "log.lammps.1"), "w").write(
                "WARNING: Pair gran/hooke/cohesive: overlap 0.5 of atoms 9 and 8 exceeds overlap/warn 0.25\n")
            open(os.path.join(top, "resumed", "log.lammps"), "w").write("in.shearcell: resuming from run.restart.1\n")
            os.makedirs(os.path.join(top, "unfinished"))        # no done marker: skipped
            open(os.path.join(top, "unloaded", "log.lammps"), "w").write(
                "WARNING: Pair gran/hooke/cohesive: overlap 0.5 of atoms 5 and 4 exceeds overlap/warn 0.25\n")
            # the settle, in the log of the run or, from a settled cell, of the run that saved it
            open(os.path.join(top, "p1e4", "log.lammps"), "w").write(
                "in.shearcell: settled under p = 1e4 for 273000 steps, kinetic energy 8.5e-05 per mobile disc, "
                "top row at y = 46.7\n")
            self.make_run(top, "fromcell", "1e4", 46.7, 1e4)
            with open(os.path.join(top, "fromcell", "params.json"), "w") as f:
                json.dump({"p": "1e4", "vfr": "0.5", "fromcell": "../p1e4/run.settled.restart"}, f)
            open(os.path.join(top, "risen", "log.lammps"), "w").write(
                "in.shearcell: settled under p = 1e4: at rest after 28000 steps (kinetic energy 9.4e-05 per mobile "
                "disc, mean over the last 1000 steps, below restke = 1e-4; settle = 500000 at most), "
                "top row at y = 46.7\n")
            rows = {r["run"].split("/")[-1]: r for r in stickslip.run_table([top], 0.3, 0.0)}
        self.assertEqual([rows[n]["overlap_warned"] for n in ("p1e4", "thrown", "unloaded", "resumed")], [0, 0, 1, 1])
        self.assertEqual(sorted(rows), ["dilated", "fromcell", "p1e4", "resumed", "risen", "thrown", "unloaded"])
        self.assertEqual([rows[n]["settle_steps"] for n in ("p1e4", "fromcell", "risen")], [273000, 273000, 28000])
        self.assertEqual([rows[n]["settle_ke"] for n in ("p1e4", "fromcell", "risen")], [8.5e-5, 8.5e-5, 9.4e-5])
        self.assertEqual([rows[n]["settle_rest"] for n in ("p1e4", "fromcell", "risen")], [0, 0, 1])
        self.assertTrue(math.isnan(rows["thrown"]["settle_ke"]))
        self.assertEqual([rows[n]["cell_ok"] for n in ("p1e4", "thrown", "unloaded", "risen", "dilated")],
                         [1, 0, 0, 0, 1])
        self.assertAlmostEqual(rows["p1e4"]["period"], 3.0, delta=0.05)
        self.assertEqual(rows["p1e4"]["wallclock_s"], 12.5)
        self.assertEqual(rows["p1e4"]["slab_v"], 0.5)    # mean vslab 0.25 at v_fr 0.5


class Ensemble(unittest.TestCase):
    """Seeds of one cell grouped: per-seed values, the mean and its standard error."""

    def make_run(self, top, name, params, period):
        t, s = sawtooth(period=period)
        folder = os.path.join(top, name)
        os.makedirs(folder)
        rows = np.column_stack([np.round(t / 1e-4), t, s, np.full_like(t, 1e4), 0 * t, 0 * t + 46.7])
        np.savetxt(os.path.join(folder, "run.wall.dat"), rows, header="fix ave/time")
        json.dump(params, open(os.path.join(folder, "params.json"), "w"))
        open(os.path.join(folder, "done"), "w").write("1.0 s wall clock\n")
        return os.path.join(folder, "run.wall.dat")

    def test_mean_se(self):
        m, se, n = stickslip.mean_se([3.0, 3.3, 2.7, float("nan")])
        self.assertEqual(n, 3)
        self.assertAlmostEqual(m, 3.0, places=12)
        self.assertAlmostEqual(se, 0.3 / np.sqrt(3), places=12)    # sd with n - 1 is 0.3
        self.assertTrue(np.isnan(stickslip.mean_se([1.0])[1]))
        self.assertEqual(stickslip.mean_se([])[2], 0)

    def test_seeds_grouped(self):
        with scratch() as top:
            for seed, period in ((1, 3.0), (2, 3.3), (3, 2.7)):
                self.make_run(top, f"jitter0.1_seed{seed}", {"NT": "9", "jitter": "0.1", "seed": str(seed)}, period)
            self.make_run(top, "jitter0.2_seed1", {"NT": "9", "jitter": "0.2", "seed": "1"}, 2.0)
            groups = {g["jitter"]: g for g in stickslip.ensemble(stickslip.run_table([top], 0.3, 0.0))}
        self.assertEqual(sorted(groups), ["0.1", "0.2"])
        g = groups["0.1"]
        self.assertEqual((g["runs"], g["seeds"], g["N"], g["period_n"]), (3, "1;2;3", 81, 3))
        per_seed = [float(v) for v in g["period_values"].split(";")]
        for got, want in zip(per_seed, (3.0, 3.3, 2.7)):
            self.assertAlmostEqual(got, want, delta=0.02)
        self.assertAlmostEqual(g["period"], np.mean(per_seed), places=9)
        self.assertAlmostEqual(g["period_se"], np.std(per_seed, ddof=1) / np.sqrt(3), places=9)
        self.assertAlmostEqual(g["period_se"], 0.3 / np.sqrt(3), delta=0.02)
        self.assertTrue(np.isnan(groups["0.2"]["period_se"]))    # one seed: no error bar

    def test_size_in_3d(self):
        # N counts every particle: NT^2 NZ for a 3D sweep (dim 3, or in.shearcell3d's NZ alone)
        with scratch() as top:
            for name, params in (("a", {"NT": "9", "seed": "1"}), ("b", {"NT": "9", "NZ": "4", "seed": "1"}),
                                 ("c", {"NT": "9", "NZ": "4", "dim": "2", "seed": "1"}),
                                 ("d", {"NT": "9", "dim": "3", "seed": "1"})):
                self.make_run(top, name, params, 3.0)
            sizes = sorted(g["N"] for g in stickslip.ensemble(stickslip.run_table([top], 0.3, 0.0)))
        self.assertEqual(sizes, [81, 81, 324, 324])    # dim 3 without NZ: in.shearcell's default 4

    def test_wall_files_cli(self):
        with scratch() as top:
            files = [self.make_run(top, f"s{k}", {"seed": str(k)}, p) for k, p in ((1, 3.0), (2, 3.3), (3, 2.7))]
            out = subprocess.run([sys.executable, os.path.join(TOOLS, "stickslip.py"), "--ensemble"] + files,
                                 stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=120)
        self.assertEqual(out.returncode, 0, out.stderr)
        row = next(csv.DictReader(io.StringIO(out.stdout)))
        self.assertEqual(row["runs"], "3")
        self.assertAlmostEqual(float(row["period"]), 3.0, delta=0.02)
        self.assertAlmostEqual(float(row["period_se"]), 0.3 / np.sqrt(3), delta=0.02)
        self.assertIn("period", out.stderr)    # the per-seed report

    def test_power_law(self):
        x = np.array([729.0, 2209.0, 5041.0])
        res = stickslip.fit_power(x, 2.0 * x ** 0.5, se=0.05 * 2.0 * x ** 0.5)
        self.assertAlmostEqual(res["a"], 0.5, places=9)
        self.assertAlmostEqual(res["c"], 2.0, places=7)
        self.assertTrue(res["weighted"])
        # 5 % errors on each point: the exponent's error from the lever arm of log x
        lx = np.log(x)
        self.assertAlmostEqual(res["a_se"], 0.05 / np.sqrt(((lx - lx.mean()) ** 2).sum()), places=6)
        # without errors, from the scatter; two points leave none
        noisy = stickslip.fit_power(x, 2.0 * x ** 1.0 * np.array([1.05, 0.95, 1.02]))
        self.assertAlmostEqual(noisy["a"], 1.0, delta=0.1)
        self.assertGreater(noisy["a_se"], 0.0)
        self.assertTrue(np.isnan(stickslip.fit_power(x[:2], x[:2])["a_se"]))


class Repeats(unittest.TestCase):
    def test_set_of_four(self):
        rng = np.random.default_rng(3)
        four = np.tile([1.0e5, 1.2e5, 0.97e5, 1.29e5], 6) + 5e2 * rng.standard_normal(24)
        lags = stickslip.repeats(four)
        self.assertLess(lags[4], 0.1)    # the noise: 500 against a spread of 1.3e4
        self.assertLess(lags[8], 0.1)
        self.assertGreater(lags[1], 0.5)
        self.assertEqual(min(lags, key=lags.get) % 4, 0)

    def test_no_order(self):
        lags = stickslip.repeats(np.random.default_rng(4).normal(1.2e5, 7e3, 40))
        self.assertTrue(all(0.6 < v < 1.4 for v in lags.values()), lags)


class EnsembleFigures(unittest.TestCase):
    """tools/figures.py draws error bars from an --ensemble CSV (a smoke test: the PNG is made,
    and the bars are the standard errors)."""

    def test_error_bars(self):
        from grancohesive import figures  # noqa: E402
        rows = [{"N": "729", "period": "8.0", "period_se": "0.5"}, {"N": "2209", "period": "9.0", "period_se": "nan"}]
        self.assertEqual(list(figures.error_bars(rows, "period")), [0.5, 0.0])
        self.assertIsNone(figures.error_bars([{"period": "8"}], "period"))
        with scratch() as top:
            table = os.path.join(top, "e.csv")
            with open(table, "w", newline="") as f:
                w = csv.DictWriter(f, ["N", "jitter", "vfr", "p", "period", "period_se", "mean", "mean_se", "mean_all"])
                w.writeheader()
                for n, jit, per in ((729, "", 8.0), (2209, "", 9.7), (729, "0.1", 6.0), (2209, "0.1", 11.0)):
                    w.writerow({"N": n, "jitter": jit, "vfr": "0.5", "p": "1e4", "period": per,
                                "period_se": 0.3 if jit else "nan", "mean": 4e4, "mean_se": 2e3, "mean_all": 4e4})
            for what in (["ensemble", table, "--by", "jitter", "--reference", "1"], ["friction", table],
                         ["friction", table, "--by", "jitter"]):
                png = os.path.join(top, what[0] + ".png")
                out = subprocess.run([sys.executable, os.path.join(TOOLS, "figures.py")] + what + ["-o", png],
                                     stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=300)
                self.assertEqual(out.returncode, 0, out.stdout)
                self.assertGreater(os.path.getsize(png), 1000)


if __name__ == "__main__":
    unittest.main()
