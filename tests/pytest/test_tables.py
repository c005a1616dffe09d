"""CSV tables and the --where filter that tools/stickslip.py (--fit, --power) and
tools/figures.py share (grancohesive.table)."""
import csv

import pytest

from grancohesive import table

ROWS = [
    {"NT": "27", "vfr": "0.5", "jitter": "", "period": "4.1"},
    {"NT": "47", "vfr": "0.5", "jitter": "0.1", "period": "7.9"},
    {"NT": "27", "vfr": "5", "jitter": "0.1", "period": "0.9"},
    {"NT": "71", "vfr": "0.5", "jitter": "0.2", "period": "12"},
]


@pytest.fixture
def tables(tmp_path):
    paths = []
    for k, rows in enumerate((ROWS[:2], ROWS[2:])):
        path = tmp_path / f"t{k}.csv"
        with open(path, "w", newline="") as f:
            w = csv.DictWriter(f, list(ROWS[0]))
            w.writeheader()
            w.writerows(rows)
        paths.append(str(path))
    return paths


def periods(rows):
    return [r["period"] for r in rows]


def test_no_filter_reads_every_row_of_every_file_in_order(tables):
    assert table.read_rows(tables) == ROWS


def test_one_value(tables):
    assert periods(table.read_rows(tables, [("vfr", "0.5")])) == ["4.1", "7.9", "12"]


def test_values_are_compared_as_text(tables):
    assert table.read_rows(tables, [("vfr", "0.50")]) == []


def test_several_conditions_all_hold(tables):
    assert periods(table.read_rows(tables, [("vfr", "0.5"), ("NT", "27")])) == ["4.1"]


def test_comma_separated_values_and_the_empty_value(tables):
    assert periods(table.read_rows(tables, [("jitter", "0.1,0.2")])) == ["7.9", "0.9", "12"]
    assert periods(table.read_rows(tables, [("jitter", "0.1,")])) == ["4.1", "7.9", "0.9"]
    assert periods(table.read_rows(tables, [("jitter", ",0.2")])) == ["4.1", "12"]
    assert periods(table.read_rows(tables, [("jitter", "")])) == ["4.1"]


def test_a_missing_column_matches_nothing(tables):
    assert table.read_rows(tables, [("seed", "1")]) == []
    assert table.read_rows(tables, [("seed", "")]) == []


def test_matches_on_one_row():
    row = {"a": "1", "b": ""}
    assert table.matches(row, [])
    assert table.matches(row, [("a", "2,1"), ("b", "")])
    assert not table.matches(row, [("a", "1"), ("b", "x")])


def test_legend_values_keep_their_form_unless_too_long():
    from grancohesive import figures
    row = {"vfr": "1.5811388300841898", "p": "1e4", "packing": "poured", "NZ": "4", "jitter": ""}
    assert figures.series_label(row, ["vfr", "p", "packing", "NZ", "jitter"]) == \
        "vfr 1.581, p 1e4, packing poured, NZ 4"
    assert figures.value_text("0.005") == "0.005"
    assert figures.value_text("123456789") == "1.235e+08"
