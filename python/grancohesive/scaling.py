"""Counts for the scaling model of the 3D shear cell (doc/scaling.md), and the model itself.

  tools/scaling measure [--tiny] [--out CSV] [--cells NTxNZ,...] [--ranks 1,2,...] [--steps N]
                        [--reps N] [--mem-limit-gb G] [--resume] [--scene pack3d]
  tools/scaling model   [--counts CSV] [--timed CSV] [--pack3d CSV] [--figures DIR] [--tables FILE]

measure: runs examples/shearcell/in.shearcell3d (through tools/lmp, as grancohesive.lammps_run
launches it: `mpirun --oversubscribe -np N`) for every cell and rank count, a few tens of
steps each, and writes one CSV row per run with what LAMMPS's own output says: the MPI
processor grid, Nlocal / Nghost / Neighs per rank (ave, max, min), neighbour list builds, the
per-rank memory and the timing breakdown (wall and, with `timer full`, %CPU of every section).
Cells run from the smallest up; before a cell runs, its memory is predicted from the largest
run so far (MB per atom, local plus ghost) and the cell is skipped when the prediction passes
--mem-limit-gb.  Rows are written as each run ends, so a killed series keeps what it had;
--resume skips the (cell, ranks, rep) rows already in the CSV.

The deck runs with steps 0 (everything set up: the lattice, the load, the fixes), then a small
wrapper deck turns `timer full` on and runs --steps steps: so the counted steps are those of
the shear cell exactly as in.shearcell3d sets it up, from its first step.

Oversubscribed runs (more ranks than cores) are for counts only: their times mean nothing.

model: reads the counts (and, if given, a timed CSV of 1- and 2-rank runs from `measure
--ranks 1,2 --steps 400 --reps 3`), fits the ghost surface law and writes the tables of
doc/scaling.md (markdown, --tables) and its figures (--figures, matplotlib, imported only
there).  The model and its parameters are described in doc/scaling.md.

--tiny: a 168-sphere cell on 1 and 2 ranks, 5 steps (the CTest smoke test: it asserts that the
CSV has its rows, never a time).
"""
import argparse
import csv
import os
import re
import sys
import tempfile
import time

from grancohesive import lammps_run
from grancohesive.lammps_run import TOP

SHEAR = os.path.join(TOP, "examples", "shearcell")
DEFAULT_CELLS = "27x40,47x32,71x64,100x100"   # 30,240 / 72,192 / 327,168 / 1,010,000 spheres
DEFAULT_RANKS = "1,2,4,8,16"
SECTIONS = ("Pair", "Neigh", "Comm", "Output", "Modify", "Other")

FIELDS = (["cell", "NT", "NZ", "atoms", "ranks", "rep", "steps", "grid_x", "grid_y", "grid_z",
           "box_x", "box_y", "box_z", "ghost_cutoff"]
          + [f"{q}_{s}" for q in ("nlocal", "nghost", "neighs") for s in ("ave", "max", "min")]
          + ["neigh_builds", "dangerous_builds", "mem_min_mb", "mem_avg_mb", "mem_max_mb",
             "loop_wall_s", "cpu_pct"]
          + [f"{sec.lower()}_{k}" for sec in SECTIONS for k in ("avg_s", "cpu_pct", "pct_total")]
          + ["load1_start", "seconds"])


def atoms_of(nt, nz, scene="shearcell3d"):
    """spheres of the 3D cell: NT + 1 rows (the wall row and NT mobile rows) of NT x NZ; of
    pack3d: 4 nc^3"""
    return 4 * nt ** 3 if scene == "pack3d" else (nt + 1) * nt * nz


def parse_cells(text):
    """NTxNZ,... (pack3d: nc,...)"""
    cells = []
    for item in text.split(","):
        nt, _, nz = item.lower().partition("x")
        cells.append((int(nt), int(nz or 0)))
    return cells


def number(s):
    try:
        return float(s)
    except ValueError:
        return float("nan")


def parse_log(text):
    """What LAMMPS's output says about the last run: a dict of FIELDS' values."""
    row = {}
    m = re.findall(r"^\s*(\d+) by (\d+) by (\d+) MPI processor grid", text, re.M)
    if not m:
        raise RuntimeError("no 'MPI processor grid' line")
    row["grid_x"], row["grid_y"], row["grid_z"] = (int(v) for v in m[-1])
    m = re.findall(r"^Created orthogonal box = \((\S+) (\S+) (\S+)\) to \((\S+) (\S+) (\S+)\)", text, re.M)
    if m:
        lo, hi = [float(v) for v in m[-1][:3]], [float(v) for v in m[-1][3:]]
        row["box_x"], row["box_y"], row["box_z"] = (round(h - l, 6) for l, h in zip(lo, hi))
    m = re.findall(r"ghost atom cutoff = (\S+)", text)
    row["ghost_cutoff"] = float(m[-1]) if m else float("nan")
    m = re.findall(r"^Per MPI rank memory allocation \(min/avg/max\) = (\S+) \| (\S+) \| (\S+) Mbytes", text, re.M)
    if not m:
        raise RuntimeError("no 'Per MPI rank memory' line")
    row["mem_min_mb"], row["mem_avg_mb"], row["mem_max_mb"] = (float(v) for v in m[-1])
    m = re.findall(r"^Loop time of (\S+) on (\d+) procs for (\d+) steps with (\d+) atoms", text, re.M)
    if not m:
        raise RuntimeError("no 'Loop time' line")
    row["loop_wall_s"], row["ranks"], row["steps"], row["atoms"] = (
        float(m[-1][0]), int(m[-1][1]), int(m[-1][2]), int(m[-1][3]))
    m = re.findall(r"^(\S+)% CPU use with", text, re.M)
    row["cpu_pct"] = float(m[-1]) if m else float("nan")
    # the breakdown: with timer full the columns are min | avg | max | %varavg | %CPU | %total
    tail = text[text.rfind("MPI task timing breakdown"):]
    for sec in SECTIONS:
        m = re.search(rf"^{sec}\s*\|(.*)$", tail, re.M)
        cols = [c.strip() for c in m.group(1).split("|")] if m else []
        key = sec.lower()
        # (Other has only its avg and %total: | | avg | | | [|] %total)
        row[f"{key}_avg_s"] = number(cols[1]) if len(cols) > 1 else float("nan")
        row[f"{key}_cpu_pct"] = number(cols[4]) if len(cols) >= 6 else float("nan")
        row[f"{key}_pct_total"] = number(cols[-1]) if cols else float("nan")
    for q in ("Nlocal", "Nghost", "Neighs"):
        m = re.findall(rf"^{q}:\s+(\S+) ave\s+(\S+) max\s+(\S+) min", tail, re.M)
        if not m:
            raise RuntimeError(f"no '{q}:' line")
        for s, v in zip(("ave", "max", "min"), m[-1]):
            row[f"{q.lower()}_{s}"] = float(v)
    m = re.findall(r"^Neighbor list builds = (\d+)", tail, re.M)
    row["neigh_builds"] = int(m[-1]) if m else -1
    m = re.findall(r"^Dangerous builds = (\d+)", tail, re.M)
    row["dangerous_builds"] = int(m[-1]) if m else -1
    return row


WRAPPER = """# written by tools/scaling: the shear cell set up by its own deck (steps 0), then timed
include {deck}
timer full
run {steps}
"""


PACK_PAIR = ("pair_style gran/hooke/cohesive\n"
             "pair_coeff * * kn 5.0e6 gamman 1.0e3 gammas 30.0 mu 0.5\n")   # tools/bench's physics


def run_one(nt, nz, ranks, steps, workdir, scene="shearcell3d"):
    if scene == "pack3d":    # tests/bench/pack3d.in, nc = nt fcc cells per edge (it has timer full)
        deck = os.path.join(TOP, "tests", "bench", "pack3d.in")
        with open(os.path.join(workdir, "pair.in"), "w") as fh:
            fh.write(PACK_PAIR)
        variables = [("nc", nt), ("steps", steps), ("warm", 20), ("pairfile", "pair.in")]
    else:
        deck = os.path.join(workdir, "in.scaling")
        with open(deck, "w") as fh:
            fh.write(WRAPPER.format(deck=os.path.join(SHEAR, "in.shearcell3d"), steps=steps))
        variables = [("shearcell", os.path.join(SHEAR, "in.shearcell")), ("NT", nt), ("NZ", nz),
                     ("steps", 0), ("thermo", 1000000000), ("out", "cell")]
    cmd = lammps_run.command(deck, variables, np=ranks, log="log.lammps", screen=False)
    env = lammps_run.environment(OMP_NUM_THREADS="1")
    rc, out = lammps_run.run(cmd, workdir, timeout=3600, env=env)
    log = os.path.join(workdir, "log.lammps")
    text = open(log).read() if os.path.exists(log) else ""
    if rc != 0:
        raise RuntimeError(f"{' '.join(cmd)} exited {rc}:\n{out[-2000:]}\n{text[-2000:]}")
    return parse_log(text)


def load1():
    try:
        return float(open("/proc/loadavg").read().split()[0])
    except OSError:
        return float("nan")


def read_rows(path):
    if not os.path.exists(path):
        return []
    with open(path, newline="") as fh:
        return list(csv.DictReader(fh))


def cell_name(nt, nz, scene):
    """the cell column of the CSV: NTxNZ, pack3d: pack3d-nc"""
    return f"pack3d-{nt}" if scene == "pack3d" else f"{nt}x{nz}"


def plan(args):
    """(cells from the smallest up, ranks, steps, reps) of the series (--tiny: its own)"""
    cells = [(6, 4)] if args.tiny else parse_cells(args.cells)
    ranks = [1, 2] if args.tiny else [int(r) for r in args.ranks.split(",")]
    steps = 5 if args.tiny else args.steps
    reps = 1 if args.tiny else args.reps
    cells.sort(key=lambda c: atoms_of(*c, args.scene))
    return cells, ranks, steps, reps


def too_big(name, natoms, mb_per_atom, limit_gb):
    """Whether the cell's memory, predicted from the largest run so far, passes the limit (said)."""
    if mb_per_atom is None:
        return False
    predicted = mb_per_atom * natoms * 1.6 / 1024.0   # ghosts and slack at 16 ranks
    if predicted > limit_gb:
        print(f"scaling: {name} ({natoms} spheres) skipped: predicted {predicted:.1f} GB "
              f"> --mem-limit-gb {limit_gb}", flush=True)
        return True
    return False


def timed_run(nt, nz, np_, steps, rep, scene, root):
    """One run in a fresh folder: (its CSV row or None when it failed, failures counted)."""
    name, natoms = cell_name(nt, nz, scene), atoms_of(nt, nz, scene)
    t0, l0 = time.time(), load1()
    with tempfile.TemporaryDirectory(prefix="scaling-", dir=root) as work:
        try:
            row = run_one(nt, nz, np_, steps, work, scene)
        except (RuntimeError, OSError) as exc:
            print(f"scaling: {name} on {np_} ranks failed: {exc}", flush=True)
            return None, 1
    row.update(cell=name, NT=nt, NZ=nz, rep=rep, load1_start=l0,
               seconds=round(time.time() - t0, 1))
    if row["atoms"] != natoms:
        print(f"scaling: {name}: {row['atoms']} atoms, expected {natoms}", flush=True)
        return row, 1
    return row, 0


def say_run(name, natoms, np_, row, total_mb):
    """The line of one run: grid, counts, memory, loop time, load."""
    print(f"scaling: {name} {natoms} spheres, {np_} ranks ({row['grid_x']}x{row['grid_y']}x"
          f"{row['grid_z']}): Nlocal {row['nlocal_ave']:.0f} Nghost {row['nghost_ave']:.0f} "
          f"(max {row['nghost_max']:.0f}), memory {row['mem_max_mb']:.0f} MB/rank max, "
          f"{total_mb:.0f} MB total, loop {row['loop_wall_s']:.2f} s at {row['cpu_pct']:.0f}% CPU, "
          f"load {row['load1_start']:.1f}, {row['seconds']:.0f} s", flush=True)


def run_cells(args, cells, ranks, steps, reps, done, fh, writer):
    """Every (cell, rep, ranks) not done, a row written as each run ends: the failures."""
    mb_per_atom = None    # the largest run so far: MB per (local + ghost) atom
    failures = 0
    root = args.scratch or None
    if root:
        os.makedirs(root, exist_ok=True)
    for nt, nz in cells:
        name, natoms = cell_name(nt, nz, args.scene), atoms_of(nt, nz, args.scene)
        if too_big(name, natoms, mb_per_atom, args.mem_limit_gb):
            continue
        for rep in range(reps):
            for np_ in ranks:
                if (name, np_, rep) in done:
                    continue
                row, failed = timed_run(nt, nz, np_, steps, rep, args.scene, root)
                failures += failed
                if row is None:
                    continue
                writer.writerow({k: row.get(k, "") for k in FIELDS})
                fh.flush()
                total_mb = row["mem_avg_mb"] * np_
                per = total_mb / (natoms + np_ * row["nghost_ave"])
                mb_per_atom = per if mb_per_atom is None else max(mb_per_atom, per)
                say_run(name, natoms, np_, row, total_mb)
    return failures


def missing_runs(args, cells, ranks, reps):
    """The (cell, ranks, rep) of the series that the CSV lacks (said)."""
    rows = read_rows(args.out)
    want = {(cell_name(nt, nz, args.scene), r, k)
            for nt, nz in cells for r in ranks for k in range(reps)}
    have = {(r["cell"], int(r["ranks"]), int(r["rep"])) for r in rows}
    missing = sorted(want - have)
    if missing:
        print(f"scaling: {len(missing)} runs missing from {args.out}: {missing}", flush=True)
    return missing


def measure(args):
    cells, ranks, steps, reps = plan(args)
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    old = read_rows(args.out) if args.resume else []
    done = {(r["cell"], int(r["ranks"]), int(r["rep"])) for r in old}
    with open(args.out, "w", newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=FIELDS)
        writer.writeheader()
        for r in old:
            writer.writerow({k: r.get(k, "") for k in FIELDS})
        fh.flush()
        failures = run_cells(args, cells, ranks, steps, reps, done, fh, writer)
    missing = missing_runs(args, cells, ranks, reps)
    return 1 if failures or (missing and args.tiny) else 0


def main():
    ap = argparse.ArgumentParser(prog="scaling", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="what", required=True)
    m = sub.add_parser("measure")
    m.add_argument("--tiny", action="store_true")
    m.add_argument("--scene", choices=("shearcell3d", "pack3d"), default="shearcell3d",
                   help="pack3d: tests/bench/pack3d.in, --cells are nc values (4 nc^3 spheres)")
    m.add_argument("--out", default=os.path.join(TOP, "doc", "scaling", "counts.csv"))
    m.add_argument("--cells", default=DEFAULT_CELLS)
    m.add_argument("--ranks", default=DEFAULT_RANKS)
    m.add_argument("--steps", type=int, default=40)
    m.add_argument("--reps", type=int, default=1)
    m.add_argument("--mem-limit-gb", type=float, default=6.0)
    m.add_argument("--resume", action="store_true")
    m.add_argument("--scratch", default=os.environ.get("GRANCOH_TMP"))
    mo = sub.add_parser("model")
    mo.add_argument("--counts", default=os.path.join(TOP, "doc", "scaling", "counts.csv"))
    mo.add_argument("--timed", default=os.path.join(TOP, "doc", "scaling", "timed.csv"))
    mo.add_argument("--pack3d", default=os.path.join(TOP, "doc", "scaling", "pack3d.csv"))
    mo.add_argument("--figures", default=os.path.join(TOP, "doc", "figures"))
    mo.add_argument("--tables", default=os.path.join(TOP, "doc", "scaling", "tables.md"))
    args = ap.parse_args()
    if args.what == "measure":
        return measure(args)
    from grancohesive import scaling_model
    return scaling_model.main(args)


if __name__ == "__main__":
    sys.exit(main())
