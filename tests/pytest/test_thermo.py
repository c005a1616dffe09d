"""LAMMPS's screen and log output: the thermo tables of every run (grancohesive.lammps_run:
thermo_rows, thermo, by_step, compare; chunk_blocks, the blocks of a fix ave/chunk file) and
the last step a run's output files reached
(grancohesive.sweep.last_step)."""
import pytest

from grancohesive import lammps_run, sweep

LOG = """LAMMPS (4 Feb 2025)
Loaded 1 plugins from /some/where
Step Time c_shear v_p
  Step is a word in this line but no header
WARNING: Pair gran/hooke/cohesive: overlap 1.1 of atoms 1 and 2 exceeds overlap/warn 0.25
Per MPI rank memory allocation (min/avg/max) = 5 | 5 | 5 Mbytes
   Step          Time         c_shear          v_p
         0   0              0              10000
       100   0.01           125.5          10000
WARNING: Pair gran/hooke/cohesive: timestep 0.0005 is 0.252 of the shortest contact period
       200   0.02           -3.5e+02       10000
Loop time of 0.5 on 2 procs for 200 steps with 729 atoms

         0   0              0              0
   Step          Time          KinEng
       200   0.02           1.5
       300   0.03           nan
       400   0.04           2.5
Loop time of 0.2 on 2 procs for 200 steps with 729 atoms
"""


def test_every_row_of_every_run_with_its_header():
    rows = lammps_run.thermo_rows(LOG)
    assert [h for h, _ in rows] == [["Step", "Time", "c_shear", "v_p"]] * 3 + [["Step", "Time", "KinEng"]] * 3
    assert rows[2][1] == [200.0, 0.02, -350.0, 10000.0]
    # nan is a float LAMMPS prints: kept as one
    assert str(rows[4][1][2]) == "nan"


def test_lines_after_loop_time_and_other_lines_are_no_rows():
    values = lammps_run.thermo(LOG)
    assert len(values) == 6
    assert [0.0, 0.0, 0.0, 0.0] not in values     # a line of numbers after Loop time


def test_the_header_line_of_the_deck_echo_is_a_header_but_gives_no_rows():
    # "Step Time c_shear v_p" echoed first: the real header that follows replaces it
    assert lammps_run.thermo_rows("Step a b\nnot numbers here\nLoop time of 1\n") == []


def test_by_step_keeps_the_first_row_of_a_repeated_step():
    table = lammps_run.by_step(lammps_run.thermo_rows(LOG))
    assert sorted(table) == [0, 100, 200, 300, 400]
    assert table[200] == {"Step": 200.0, "Time": 0.02, "c_shear": -350.0, "v_p": 10000.0}


def rows(*values, header=("Step", "Temp", "Press")):
    return [(list(header), list(v)) for v in values]


def test_compare_within_and_beyond_the_tolerance(capsys):
    a = rows([0, 1.0, 2.0], [10, 1.5, 3.0])
    close = rows([0, 1.0, 2.0], [10, 1.5 * (1 + 1e-12), 3.0])
    failures, worst = lammps_run.compare(a, close, 1e-10, 0.0, "twins")
    assert failures == [] and worst == pytest.approx(1e-12, rel=1e-3)
    far = rows([0, 1.0, 2.0], [10, 1.5, 3.3])
    failures, worst = lammps_run.compare(a, far, 1e-10, 0.0, "twins")
    assert len(failures) == 1 and "Press" in failures[0] and "step 10" in failures[0]
    assert worst == pytest.approx(0.3 / 3.3)
    assert "largest relative difference" in capsys.readouterr().out


def test_compare_absolute_tolerance_and_ignored_columns():
    a = rows([0, 0.0, 5.0])
    b = rows([0, 1e-14, 6.0])
    assert lammps_run.compare(a, b, 1e-10, 1e-12, "x", ignore=("Press",))[0] == []
    assert lammps_run.compare(a, b, 1e-10, 0.0, "x", ignore=("Press",))[0] != []


def test_compare_rows_that_do_not_pair_up():
    a = rows([0, 1.0, 2.0], [10, 1.0, 2.0])
    assert "2 thermo rows against 1" in lammps_run.compare(a, a[:1], 1e-10, 0, "x")[0][0]
    shifted = rows([0, 1.0, 2.0], [20, 1.0, 2.0])
    assert "step" in lammps_run.compare(a, shifted, 1e-10, 0, "x")[0][0]
    # by step: the same steps in any number of rows
    again = rows([0, 1.0, 2.0], [0, 9.0, 9.0], [10, 1.0, 2.0])
    assert lammps_run.compare(a, again, 1e-10, 0, "x", match="step")[0] == []
    assert lammps_run.compare([], [], 1e-10, 0, "x")[0] == ["x: no thermo rows"]


def test_last_step_of_an_output_file(tmp_path):
    wall = tmp_path / "run.wall.dat"
    wall.write_text("# Time-averaged data\n# TimeStep v_t v_shear v_normal\n"
                    "1000 0.1 5.5 10000\n2000 0.2 6.5 10000\n3000 0.3 7.5\n")
    assert sweep.last_step(str(wall)) == 2000      # a row cut short is not the last row
    assert sweep.last_step(str(tmp_path / "none")) is None



def test_progress_before_and_during_the_shear(tmp_path):
    # a shear cell's log counts the pour's and the settle's steps (here 320000) before the
    # shear of 150000 steps writes its first row: that is not 213 % of the run
    (tmp_path / "params.json").write_text('{"steps": 150000}')
    (tmp_path / "log.lammps").write_text("Step Time Atoms\n  320000  32  5112  1.5  3e-4\n")
    p = sweep.progress(str(tmp_path))
    assert p == (None, 150000, 320000)
    assert sweep.describe(p) == "no output rows yet (log at step 320000)"
    (tmp_path / "run.wall.dat").write_text("# TimeStep v_t v_shear v_normal\n2000 0.2 6.5 10000\n")
    p = sweep.progress(str(tmp_path))
    assert p == (2000, 150000, None)
    assert sweep.describe(p) == "step 2000/150000 (1%)"

CHUNKS = """# Chunk-averaged data for fix rowout and group mobile
# Timestep Number-of-chunks Total-count
# Chunk Ncount vx
0 3 49
  1 7 0

  2 7 0.5
  3 0 0
100 2 49
  1 7 0.25
  2 7 -1.5e-02
"""


def test_chunk_blocks_one_block_per_step_rows_split(tmp_path):
    path = tmp_path / "layers.dat"
    path.write_text(CHUNKS)
    steps, blocks = lammps_run.chunk_blocks(str(path))
    assert steps == [0, 100]
    assert blocks == [[["1", "7", "0"], ["2", "7", "0.5"], ["3", "0", "0"]],
                      [["1", "7", "0.25"], ["2", "7", "-1.5e-02"]]]


def test_chunk_blocks_of_an_empty_file(tmp_path):
    path = tmp_path / "layers.dat"
    path.write_text("# Chunk-averaged data\n# Timestep Number-of-chunks Total-count\n")
    assert lammps_run.chunk_blocks(str(path)) == ([], [])
