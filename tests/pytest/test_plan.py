"""tools/sweep's plan (grancohesive.sweep.plan): one run per combination of the swept values,
named after them, with the fixed values; a fixed value's {X} takes the run's value of the swept
X, and a field that names no swept variable is found before anything runs."""
import subprocess
import sys

from grancohesive import sweep


def test_one_run_per_combination_named_after_the_swept_values():
    runs = list(sweep.plan([("NT", ["9", "15"]), ("vfr", ["0.5", "5"])], [("p", "1e4")]))
    assert [name for name, _ in runs] == ["NT9_vfr0.5", "NT9_vfr5", "NT15_vfr0.5", "NT15_vfr5"]
    assert runs[1][1] == {"NT": "9", "vfr": "5", "p": "1e4"}


def test_a_fixed_value_takes_each_runs_swept_values():
    runs = dict(sweep.plan([("seed", ["1", "2"]), ("vfr", ["0.5"])],
                           [("fromcell", "../../cells/seed{seed}/run.settled.restart"), ("out", "v{vfr}_s{seed}")]))
    assert runs["seed2_vfr0.5"]["fromcell"] == "../../cells/seed2/run.settled.restart"
    assert runs["seed1_vfr0.5"]["fromcell"] == "../../cells/seed1/run.settled.restart"
    assert runs["seed1_vfr0.5"]["out"] == "v0.5_s1"


def test_fields_that_name_no_swept_variable():
    swept = [("seed", ["1"])]
    assert sweep.unknown_fields(swept, [("fromcell", "cells/seed{seed}/x"), ("steps", "1000")]) == []
    assert sweep.unknown_fields(swept, [("fromcell", "cells/sed{sed}/x{NT}")]) == [("fromcell", "sed"), ("fromcell", "NT")]


def test_an_unknown_field_stops_the_sweep_before_it_makes_its_folder(tmp_path):
    folder = tmp_path / "never"
    out = subprocess.run([sys.executable, "-m", "grancohesive.sweep", "deck.in", str(folder), "--var", "seed", "1",
                          "--set", "fromcell", "cells/sed{sed}/run.settled.restart"],
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    assert out.returncode == 2
    assert "--set fromcell: {sed} names no --var" in out.stdout
    assert not folder.exists()
