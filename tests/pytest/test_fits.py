"""Fits of grancohesive.stickslip with answers worked out by hand: the friction law
tau = a + b p (unweighted, with the errors from the scatter, and weighted by standard errors),
the power law y = c x^a, the mean and standard error over seeds, repeating critical values."""
import math

import numpy as np
import pytest

from grancohesive import stickslip


def test_friction_law_through_exact_points():
    p = [1e3, 2e3, 5e3, 1e4]
    res = stickslip.fit_friction(p, [100 + 0.4 * x for x in p])
    assert res["a"] == pytest.approx(100.0)
    assert res["b"] == pytest.approx(0.4)
    assert res["p_cross"] == pytest.approx(250.0)
    assert res["a_se"] == pytest.approx(0.0, abs=1e-9)
    assert res["points"] == 4 and res["weighted"] is False and math.isnan(res["chi2"])


def test_friction_law_errors_from_the_scatter():
    # x 0..3, y 1 3 2 4: b = 4/5, a = 1.3, residuals -0.3 0.9 -0.9 0.3, s^2 = 1.8/2,
    # b_se = sqrt(s^2 / Sxx) with Sxx = 5, a_se = sqrt(s^2 (1/n + xbar^2 / Sxx))
    res = stickslip.fit_friction([0, 1, 2, 3], [1, 3, 2, 4])
    assert res["b"] == pytest.approx(0.8)
    assert res["a"] == pytest.approx(1.3)
    assert res["b_se"] == pytest.approx(math.sqrt(0.9 / 5))
    assert res["a_se"] == pytest.approx(math.sqrt(0.9 * (0.25 + 2.25 / 5)))


def test_friction_law_weighted_errors_follow_the_weights():
    # equal standard errors sigma: b_se = sigma / sqrt(Sxx), a_se = sigma sqrt(1/n + xbar^2/Sxx),
    # and points on the line have chi2 = 0
    res = stickslip.fit_friction([0, 1, 2, 3], [2, 5, 8, 11], se=[0.5] * 4)
    assert res["weighted"] is True
    assert res["a"] == pytest.approx(2.0) and res["b"] == pytest.approx(3.0)
    assert res["b_se"] == pytest.approx(0.5 / math.sqrt(5))
    assert res["a_se"] == pytest.approx(0.5 * math.sqrt(0.25 + 2.25 / 5))
    assert res["chi2"] == pytest.approx(0.0, abs=1e-12)


def test_friction_law_weights_leave_out_an_uncertain_point():
    x = [0, 1, 2, 3, 4]
    y = [2, 5, 8, 11, 100]          # the last point far off, with a huge error
    res = stickslip.fit_friction(x, y, se=[0.1, 0.1, 0.1, 0.1, 1e6])
    assert res["a"] == pytest.approx(2.0, abs=1e-6) and res["b"] == pytest.approx(3.0, abs=1e-6)
    # chi2 with one error: ((y_i - line) / se_i)^2 summed
    assert res["chi2"] == pytest.approx((100 - 14) ** 2 / 1e12, rel=1e-3)


def test_friction_law_unusable_errors_give_an_unweighted_fit():
    res = stickslip.fit_friction([0, 1, 2, 3], [1, 3, 2, 4], se=[0.1, 0.0, 0.1, float("nan")])
    assert res["weighted"] is False
    assert res["b_se"] == pytest.approx(math.sqrt(0.9 / 5))


def test_friction_law_two_points_and_one_pressure():
    two = stickslip.fit_friction([1, 2], [3, 5])
    assert two["b"] == pytest.approx(2.0) and math.isnan(two["b_se"])
    one = stickslip.fit_friction([1, 1, 1], [3, 4, 5])
    assert math.isnan(one["a"]) and one["points"] == 3


def test_friction_law_skips_nan_rows():
    res = stickslip.fit_friction([0, 1, float("nan"), 3], [1, 4, 9, 10])
    assert res["points"] == 3
    assert res["b"] == pytest.approx(3.0) and res["a"] == pytest.approx(1.0)


def test_power_law_exact():
    x = np.array([1.0, 4.0, 9.0, 16.0])
    res = stickslip.fit_power(x, 3.0 * x ** 0.5)
    assert res["a"] == pytest.approx(0.5)
    assert res["c"] == pytest.approx(3.0)
    assert res["a_se"] == pytest.approx(0.0, abs=1e-9)


def test_power_law_weighted_by_relative_errors():
    # se = 10 % of y is an error of 0.1 in log y: a_se = 0.1 / sqrt(Sxx of log x)
    x = np.array([100.0, 400.0, 900.0, 1600.0, 2500.0])
    y = 0.7 * x ** 0.25
    res = stickslip.fit_power(x, y, se=0.1 * y)
    lx = np.log(x)
    assert res["weighted"] is True
    assert res["a"] == pytest.approx(0.25)
    assert res["a_se"] == pytest.approx(0.1 / math.sqrt(((lx - lx.mean()) ** 2).sum()))


def test_power_law_leaves_out_non_positive_values():
    res = stickslip.fit_power([0, 1, 2, 4, -1], [5, 2, 4, 8, 3])
    assert res["points"] == 3
    assert res["a"] == pytest.approx(1.0) and res["c"] == pytest.approx(2.0)


def test_mean_and_standard_error():
    mean, se, n = stickslip.mean_se([1.0, 2.0, 3.0, 4.0, float("nan"), None])
    assert (mean, n) == (2.5, 4)
    assert se == pytest.approx(math.sqrt(5.0 / 3.0) / 2.0)     # sample sd / sqrt(n)
    one = stickslip.mean_se([7.0])
    assert one[0] == 7.0 and math.isnan(one[1]) and one[2] == 1
    assert math.isnan(stickslip.mean_se([])[0])


def test_ensemble_groups_the_seeds():
    rows = [{"_params": ["NT", "seed"], "NT": 27, "seed": s, "period": p, "cell_ok": 1}
            for s, p in ((2, 3.0), (1, 5.0), (3, 4.0))]
    rows.append({"_params": ["NT", "seed"], "NT": 47, "seed": 1, "period": 8.0, "cell_ok": 0})
    groups = {g["NT"]: g for g in stickslip.ensemble(rows, keys=("period",))}
    g = groups["27"]
    assert g["seeds"] == "1;2;3" and g["runs"] == 3 and g["N"] == 27 * 27
    assert g["period"] == pytest.approx(4.0)
    assert g["period_se"] == pytest.approx(1.0 / math.sqrt(3))
    assert g["period_values"] == "5;3;4"
    assert groups["47"]["cells_ok"] == 0 and groups["47"]["period_n"] == 1


def test_ensemble_groups_runs_from_each_seeds_saved_cell():
    rows = [{"_params": ["NT", "seed", "fromcell"], "NT": 27, "seed": s, "period": float(s), "cell_ok": 1,
             "fromcell": f"../../cells/seed{s}/run.settled.restart"} for s in (1, 2)]
    rows.append({"_params": ["NT", "seed", "savecell"], "NT": 27, "seed": 3, "period": 3.0, "cell_ok": 1,
                 "savecell": 1})
    groups = stickslip.ensemble(rows, keys=("period",))
    assert len(groups) == 1 and groups[0]["seeds"] == "1;2;3" and "fromcell" not in groups[0]
    assert groups[0]["period"] == pytest.approx(2.0)


def test_repeating_critical_values():
    lags = stickslip.repeats([1.0, 5.0, 2.0] * 4)
    assert lags[3] == pytest.approx(0.0) and lags[6] == pytest.approx(0.0)
    assert lags[1] > 0.5
    assert stickslip.repeats([2.0] * 10) == {}          # no spread: nothing to say


def test_fits_read_the_rows_of_several_csv_files(tmp_path):
    # --fit and --power take further CSV files as positional arguments: the rows of all of
    # them that pass --where, as if they were one file (here a 2D and a 3D table)
    (tmp_path / "a.csv").write_text("N,p,mean,packing\n100,1e3,1400,poured\n400,1e4,5000,poured\n")
    (tmp_path / "b.csv").write_text("NT,N,p,mean,packing\n5,1600,1e5,41000,poured\n5,1600,2e5,80000,lattice\n")
    args = stickslip.parser().parse_args(
        ["--fit", str(tmp_path / "a.csv"), str(tmp_path / "b.csv"), "--where", "packing", "poured"])
    x, y, se = stickslip.fit_columns(args.fit, args)
    assert x == [1e3, 1e4, 1e5] and y == [1400, 5000, 41000] and se is None
    res = stickslip.fit_friction(x, y)
    assert res["b"] == pytest.approx(0.4) and res["a"] == pytest.approx(1000.0)
    args = stickslip.parser().parse_args(["--power", str(tmp_path / "a.csv"), str(tmp_path / "b.csv"),
                                          "--x", "N", "--y", "p"])
    x, _, _ = stickslip.fit_columns(args.power, args)
    assert x == [100, 400, 1600, 1600]
