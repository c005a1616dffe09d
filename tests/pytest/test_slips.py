"""Slip detection (grancohesive.stickslip.events and summary) on synthetic wall stresses whose
slips are known: a sawtooth rising linearly from crit - drop to crit over each period and
falling at once, with ringing after each fall, with falls that overshoot backwards below the
stress they settle at, and with a fall at the very end of the record."""
import numpy as np
import pytest

from grancohesive import stickslip

PERIOD, CRIT, DROP, DT = 3.0, 2.5e5, 2.0e5, 0.005


def sawtooth(t_end=20.0, ring=0.0, overshoot=0.0, small=0.0):
    """The stress at t = 0, DT, ... < t_end.  ring: a damped ringing after each fall (period
    0.05, decay time 0.3, amplitude ring * DROP); overshoot: the fall goes overshoot * DROP
    further down and comes back linearly within 0.2 (a slip backwards past the new contact
    state); small: a bump of small * DROP half way up each rise (a fall too small to count)."""
    t = np.arange(0.0, t_end, DT)
    since = np.mod(t, PERIOD)
    s = CRIT - DROP + DROP * since / PERIOD
    s += ring * DROP * np.exp(-since / 0.3) * np.sin(2 * np.pi * since / 0.05)
    back = (t >= PERIOD) & (since < 0.2)
    s[back] -= overshoot * DROP * (1 - since[back] / 0.2)
    half = np.abs(since - PERIOD / 2) < 0.05
    s[half] += small * DROP
    return t, s


def falls(t_end):
    """The times of the falls in a record ending at t_end."""
    return [k * PERIOD for k in range(1, int(t_end / PERIOD) + 1) if k * PERIOD < t_end]


def check_events(ev, t_end, tol=0.1):
    assert len(ev) == len(falls(t_end))
    for (peak, crit, drop, end), fall in zip(ev, falls(t_end)):
        assert peak == pytest.approx(fall, abs=tol)
        assert crit == pytest.approx(CRIT, rel=0.01)
        assert end > peak


def test_clean_sawtooth():
    t, s = sawtooth()
    ev = stickslip.events(t, s)
    check_events(ev, 20.0)
    # the drop is measured on the smoothed signal: the whole fall, to within the smoothing
    for e in ev:
        assert e[2] == pytest.approx(DROP, rel=0.1)


def test_ringing_after_each_slip_is_not_a_slip():
    t, s = sawtooth(ring=0.4)
    check_events(stickslip.events(t, s), 20.0)


def test_ringing_unsmoothed_is_taken_for_slips():
    # the smoothing is what keeps the ringing out: without it each ringing counts
    t, s = sawtooth(ring=0.4)
    assert len(stickslip.events(t, s, smooth=0.0)) > len(falls(20.0))


def test_backward_slips_count_once_with_their_full_drop():
    t, s = sawtooth(overshoot=0.75)
    ev = stickslip.events(t, s)
    check_events(ev, 20.0)
    # the fall goes beyond crit - drop: the smoothed low lies below the level it returns to
    for e in ev:
        assert e[2] > 1.1 * DROP


def test_falls_below_the_threshold_are_no_slips():
    t, s = sawtooth(small=0.15)   # 0.15 of the drop: under drop=0.3 of the spread
    check_events(stickslip.events(t, s), 20.0)


def test_a_slip_at_the_end_of_the_record_counts():
    t_end = 18.06                 # the record stops 0.06 after the sixth fall
    t, s = sawtooth(t_end=t_end)
    ev = stickslip.events(t, s)
    check_events(ev, t_end)
    assert ev[-1][0] == pytest.approx(18.0, abs=0.1)
    assert ev[-1][3] == pytest.approx(t[-1], abs=0.1)


def test_a_record_ending_in_a_rise_adds_no_slip():
    t, s = sawtooth(t_end=19.5)
    check_events(stickslip.events(t, s), 19.5)


def test_steady_sliding_with_noise_has_no_slips():
    t = np.arange(0.0, 20.0, DT)
    s = 1.5e5 + 1e3 * np.random.default_rng(3).standard_normal(len(t))
    assert stickslip.events(t, s) == []


def test_summary_of_the_sawtooth():
    t, s = sawtooth()
    res = stickslip.summary(t, s)
    assert res["events"] == 6
    assert res["cycles"] == 5
    assert res["period"] == pytest.approx(PERIOD, rel=0.01)
    assert res["period_sd"] < 0.01 * PERIOD
    assert res["critical"] == pytest.approx(CRIT, rel=0.01)
    assert res["first"] == pytest.approx(PERIOD, abs=0.1)
    # over whole cycles the mean of a linear rise: halfway
    assert res["mean"] == pytest.approx(CRIT - DROP / 2, rel=0.01)


def test_summary_tmin_leaves_out_the_first_slips():
    t, s = sawtooth()
    res = stickslip.summary(t, s, tmin=7.0)
    assert res["events"] == 4
    assert res["first"] == pytest.approx(9.0, abs=0.1)


def test_summary_without_slips_is_nan():
    t = np.arange(0.0, 5.0, DT)
    res = stickslip.summary(t, np.full_like(t, 7.0))
    assert res["events"] == 0
    assert np.isnan(res["period"]) and np.isnan(res["critical"])
    assert res["mean_all"] == pytest.approx(7.0)


def test_smoothed_keeps_a_line_and_its_ends():
    t = np.arange(0.0, 1.0, 0.01)
    s = 2.0 * t + 1.0
    m = stickslip.smoothed(t, s, 0.11)      # 11 samples
    # a centred mean of a line is the line, except within half the width of the ends, where
    # the mean of what there is lies inwards
    assert np.allclose(m[5:-5], s[5:-5])
    assert m[0] == pytest.approx(s[0] + 5 * 0.01)
    assert m[-1] == pytest.approx(s[-1] - 5 * 0.01)
