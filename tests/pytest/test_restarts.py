"""Restart files: the step of a complete LAMMPS binary restart file and nothing of an
incomplete one (grancohesive.lammps_run.restart_step, newest_restart), and which file a
resumed sweep takes (grancohesive.sweep: candidates, checkpoint, fingerprint): the newest
complete one whose checksum still matches, an unverified one, never a damaged one."""
import json
import os
import struct

import pytest

from grancohesive import lammps_run, sweep

MAGIC = lammps_run.RESTART_MAGIC


def restart_bytes(step, revision=3, bigint=8, body=b"\x01" * 500, magic=MAGIC):
    """A file in write_restart's layout (as LAMMPS 4 Feb 2025 writes it): magic, endian flag,
    revision, the header records VERSION (string), SMALLINT, IMAGEINT (flag 48), TAGINT,
    BIGINT (their sizes), UNITS (string), NTIMESTEP, then the body and the magic string
    again (written after the last atom)."""
    def string(flag, text):
        raw = text.encode() + b"\0"
        return struct.pack("<ii", flag, len(raw)) + raw
    head = magic + struct.pack("<ii", 1, revision)
    head += string(0, "4 Feb 2025")
    for flag, size in ((1, 4), (48, 4), (2, 4), (3, bigint)):
        head += struct.pack("<ii", flag, size)
    head += string(4, "lj")
    head += struct.pack("<i", 5) + struct.pack("<q" if bigint == 8 else "<i", step)
    return head + body + magic


def write(path, data):
    with open(path, "wb") as f:
        f.write(data)
    return str(path)


def test_step_of_a_complete_file(tmp_path):
    assert lammps_run.restart_step(write(tmp_path / "a", restart_bytes(120000))) == 120000


def test_step_beyond_32_bits_and_with_4_byte_bigint(tmp_path):
    assert lammps_run.restart_step(write(tmp_path / "a", restart_bytes(2 ** 40 + 3))) == 2 ** 40 + 3
    assert lammps_run.restart_step(write(tmp_path / "b", restart_bytes(777, bigint=4))) == 777


@pytest.mark.parametrize("data", [
    pytest.param(restart_bytes(100)[:-10], id="cut short, no closing magic"),
    pytest.param(restart_bytes(100)[:30], id="cut inside the header"),
    pytest.param(b"", id="empty"),
    pytest.param(b"LAMMPS data file\n" * 40, id="not a restart file"),
    pytest.param(restart_bytes(100, revision=2), id="another format revision"),
])
def test_incomplete_or_foreign_files_have_no_step(tmp_path, data):
    assert lammps_run.restart_step(write(tmp_path / "a", data)) is None


def test_missing_file_has_no_step(tmp_path):
    assert lammps_run.restart_step(str(tmp_path / "none")) is None


def test_newest_restart_takes_the_highest_complete_step(tmp_path):
    a = write(tmp_path / "r.1", restart_bytes(100))
    b = write(tmp_path / "r.2", restart_bytes(300)[:-1])     # newest, but cut short
    c = write(tmp_path / "r.3", restart_bytes(200))
    assert lammps_run.newest_restart([a, b, c]) == (c, 200)
    assert lammps_run.newest_restart([b, str(tmp_path / "none")]) is None
    assert lammps_run.newest_restart([]) is None


# ---- a sweep's run folder -------------------------------------------------------------------
def run_folder(tmp_path, steps=(100, 200), settings=False):
    """A run folder with run.restart.1, .2 ... at steps, their checksums in sweep.json as the
    sweep takes them once a file is complete."""
    folder = tmp_path / "NT27"
    folder.mkdir()
    record = {}
    for k, step in enumerate(steps, 1):
        path = write(folder / f"run.restart.{k}", restart_bytes(step, body=bytes([k]) * 800))
        if settings:
            write(folder / f"run.restart.{k}.settings", f"NT 27\nstep {step}\n".encode())
        record[f"run.restart.{k}"] = sweep.fingerprint(path)
    (folder / "sweep.json").write_text(json.dumps({"restarts": record}))
    return folder


def damage(path, at=-100):
    """Change one byte of the body: same size, magic strings intact."""
    data = bytearray(open(path, "rb").read())
    data[at] ^= 0xFF
    write(path, bytes(data))


def test_fingerprint_of_complete_and_incomplete_files(tmp_path):
    path = write(tmp_path / "run.restart.1", restart_bytes(100))
    fp = sweep.fingerprint(path)
    assert fp["step"] == 100 and fp["size"] == os.path.getsize(path) and len(fp["sha256"]) == 64
    assert sweep.fingerprint(write(tmp_path / "run.restart.2", restart_bytes(100)[:-5])) is None


def test_both_files_verified_the_newest_taken(tmp_path):
    folder = run_folder(tmp_path)
    assert sweep.candidates(folder) == [("run.restart.2", 200, "ok"), ("run.restart.1", 100, "ok")]
    assert sweep.checkpoint(folder) == ("run.restart.2", 200, "ok")


def test_a_damaged_newest_file_is_passed_over(tmp_path):
    folder = run_folder(tmp_path)
    damage(folder / "run.restart.2")
    assert sweep.candidates(folder)[0] == ("run.restart.2", 200, "damaged")
    assert sweep.checkpoint(folder) == ("run.restart.1", 100, "ok")


def test_a_changed_settings_record_is_damage(tmp_path):
    folder = run_folder(tmp_path, settings=True)
    assert sweep.checkpoint(folder) == ("run.restart.2", 200, "ok")
    (folder / "run.restart.2.settings").write_text("NT 47\nstep 200\n")
    assert sweep.checkpoint(folder) == ("run.restart.1", 100, "ok")


def test_a_file_the_sweep_never_saw_complete_is_unverified(tmp_path):
    folder = run_folder(tmp_path)
    # the run wrote .1 again at a later step after the sweep's last checksum (then was killed)
    write(folder / "run.restart.1", restart_bytes(300, body=b"\x07" * 800))
    assert sweep.candidates(folder)[0] == ("run.restart.1", 300, "unverified")
    assert sweep.checkpoint(folder) == ("run.restart.1", 300, "unverified")


def test_cut_short_files_and_other_names_are_no_candidates(tmp_path):
    folder = run_folder(tmp_path, settings=True)
    write(folder / "run.restart.2", restart_bytes(200)[:-3])
    write(folder / "run.restart.tmp", restart_bytes(900))
    assert sweep.candidates(folder) == [("run.restart.1", 100, "ok")]


def test_every_file_damaged_leaves_nothing(tmp_path):
    folder = run_folder(tmp_path)
    damage(folder / "run.restart.1")
    damage(folder / "run.restart.2")
    assert sweep.checkpoint(folder) is None
    assert sweep.checkpoint(tmp_path) is None      # a folder with no restart file at all
