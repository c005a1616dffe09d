"""Benchmark suite of pair_style gran/hooke/cohesive against pair_style granular and gran/hooke.

  tools/bench [--quick | --tiny] [--reps N] [--out DIR] [--no-callgrind] [--no-mpi]
  tools/bench --callgrind-only [--only NAME ...]   # instruction counts alone (a few minutes)
  tools/bench --threads-only [--reps N]            # OpenMP threads against MPI ranks alone
  tools/bench --walls-only [--quick | --tiny]       # the walls' tables alone (times, callgrind)

Scenes (tests/bench/): the 2D shear cell (shear2d.in, nt x nt discs) and a dense 3D packing
(pack3d.in, 4 nc^3 spheres); for the walls' table, that packing between two walls in z
(walls.in).  Every style runs the same scene with the same contact physics,
range 0 (kn 5e6, gamman 1e3, gammas 30, mu 0.5; gran/hooke's dashpots are scaled by the
effective mass 1/2, so it gets 2 gamman and 2 gammas); runs of the styles alternate
(A B C A B C ...) so that a drift of the machine hits them alike.  Then gran/hooke/cohesive runs
with each term on in turn.  Reported per run: LAMMPS's Pair time and the whole loop time per
atom-step, as wall time and as CPU time (wall x the %CPU that `timer full` reports: on a machine
shared with other work the CPU time is the steadier one); the tables give medians over the
repeats and ratios of medians.  The walls' table times the same deck with fix
wall/gran/cohesive against fix wall/gran granular hooke (same physics, range 0) and fix
wall/gran/cohesive/region against wall/gran/region granular, the pair gran/hooke/cohesive in
all four, interleaved: LAMMPS's Modify section (which holds the fixes' time) and the whole
loop per atom-step, and their ratios (with valgrind, also the instructions of the wall fixes'
post_force).  With valgrind installed, a second table counts the instructions
(callgrind) of Pair::compute and of the whole Verlet::run per atom-step: these do not depend on
the load of the machine.

A section too short for LAMMPS's timer (on a busy machine the CPU time of a short section
rounds to zero) is reported as "too short" in the tables, and ratios with it as "-": the suite
never divides by such a time.  At the end the suite checks its own output: every table written
(bench.md and the CSV files) with a row for every scene and variant it ran; it exits non-zero
when one is missing.  That, and not any time, is what `--tiny` (the CTest smoke test) asserts.

Output: DIR/bench.md (all tables) and DIR/*.csv (one per table).  Default DIR: bench/ in the
build folder (GRANCOH_BUILD, else build/).  --quick: a few minutes; default (full): sizes up
to 101761 discs and 108000 spheres, < 20 min on a quiet 2-core machine; --tiny: a smoke test
of a few seconds (with the threads table at its smallest sizes).
"""
import argparse
import collections
import csv
import math
import os
import platform
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
import types

from grancohesive import lammps_run
from grancohesive.lammps_run import TOP

DECKS = os.path.join(TOP, "tests", "bench")

# the contact physics shared by the three styles (range 0)
KN, GAMMAN, GAMMAS, MU, RANGE = 5.0e6, 1.0e3, 30.0, 0.5, 0.05
PEERS = {
    "gran/hooke/cohesive":
        f"pair_style gran/hooke/cohesive\npair_coeff * * kn {KN} gamman {GAMMAN} gammas {GAMMAS} mu {MU}\n",
    "granular":
        "pair_style granular\n"
        f"pair_coeff * * hooke {KN} {GAMMAN} damping velocity tangential linear_nohistory "
        f"{GAMMAS / GAMMAN} {MU}\n",
    "gran/hooke":
        f"pair_style gran/hooke {KN} NULL {2 * GAMMAN} {2 * GAMMAS} {MU} 1\npair_coeff * *\n",
}
TERMS = {
    "spring": f"kn {KN}",
    "spring+dashpot": f"kn {KN} gamman {GAMMAN}",
    "spring+attraction": f"kn {KN} range {RANGE}",
    "spring+friction": f"kn {KN} gammas {GAMMAS} mu {MU}",
    "dashpot+friction (range 0)": f"kn {KN} gamman {GAMMAN} gammas {GAMMAS} mu {MU}",
    "all terms": f"kn {KN} gamman {GAMMAN} range {RANGE} gammas {GAMMAS} mu {MU}",
}
# the peers' function that the Pair section times, for callgrind
COMPUTE = {"gran/hooke/cohesive": "PairGranHookeCohesive::compute",
           "granular": "PairGranular::compute", "gran/hooke": "PairGranHooke::compute"}
ALL_TERMS_AGAINST_GH = "all terms"


# the walls' table: the same deck (tests/bench/walls.in: the 3D packing between two walls in z
# pressing its outer layers), the pair gran/hooke/cohesive in every run, the walls ours against
# LAMMPS's fix wall/gran(/region) granular with the same physics (range 0)
WALL_PAIR = PEERS["gran/hooke/cohesive"]
WALL_OURS = f"kn {KN} gamman {GAMMAN} gammas {GAMMAS} mu {MU}"
WALL_GRANULAR = (f"granular hooke {KN} {GAMMAN} tangential linear_nohistory {GAMMAS / GAMMAN} {MU} "
                 "damping velocity")
WALLS = {
    # fix nve/sphere alone; z made periodic, so that the packing, relieved of the walls' 1%
    # overlap, flies apart without leaving the box in the longer runs
    "no wall": WALL_PAIR + "change_box all boundary p p p\n",
    "plane coh": WALL_PAIR + f"fix walls all wall/gran/cohesive {WALL_OURS} zplane ${{zlo}} ${{zhi}}\n",
    "plane gr": WALL_PAIR + f"fix walls all wall/gran {WALL_GRANULAR} zplane ${{zlo}} ${{zhi}}\n",
    "region coh": WALL_PAIR + f"fix walls all wall/gran/cohesive/region {WALL_OURS} region slab\n",
    "region gr": WALL_PAIR + f"fix walls all wall/gran/region {WALL_GRANULAR} region slab\n",
}


# the wall fixes' post_force, for callgrind
WALL_FUNCTION = {"plane coh": "FixWallGranCohesive::post_force", "plane gr": "FixWallGran::post_force",
                 "region coh": "FixWallGranCohesiveRegion::post_force",
                 "region gr": "FixWallGranRegion::post_force"}


def wall_scenes(mode):
    return [Scene("walls", "walls.in", "nc", s)
            for s in {"tiny": [3], "quick": [6, 13], "full": [6, 13, 22]}[mode]]


def wall_rows_for(sc, np, steps, m):
    """rows of the walls' table (plane, region) from the medians m[variant][quantity]; the wall
    fix's own time is the Modify time less that of the run without walls (fix nve/sphere)"""
    rows = []
    base = m["no wall"]["modify_cpu"]
    for kind in ("plane", "region"):
        c, g = m[kind + " coh"], m[kind + " gr"]
        cw, gw = ((x["modify_cpu"] - base) if timed(x["modify_cpu"]) and timed(base) else math.nan
                  for x in (c, g))
        rows.append([sc.key, sc.natoms, np, steps, kind,
                     ns(c["modify_cpu"]), ns(g["modify_cpu"]), ns(base),
                     ratio(c["modify_cpu"], g["modify_cpu"]), ratio(cw, gw),
                     ratio(c["modify_wall"], g["modify_wall"]),
                     ns(c["loop_cpu"]), ns(g["loop_cpu"]), ratio(c["loop_cpu"], g["loop_cpu"]),
                     ratio(c["loop_wall"], g["loop_wall"])])
    return rows


def terms_pair(name):
    return f"pair_style gran/hooke/cohesive\npair_coeff * * {TERMS[name]}\n"


class Scene:
    every = 1    # neigh_modify every N (tools/bench --neigh-every)

    def __init__(self, key, deck, var, size):
        self.key, self.deck, self.var, self.size = key, deck, var, size

    @property
    def natoms(self):
        return self.size ** 2 if self.key == "2D" else 4 * self.size ** 3

    def label(self):
        return f"{self.key} {self.natoms}"


def scenes(mode):
    sizes = {"tiny": ([27], [6]), "quick": ([27, 149, 319], [6, 20]),
             "full": ([27, 71, 149, 319], [6, 13, 22, 30])}[mode]
    return ([Scene("2D", "shear2d.in", "nt", s) for s in sizes[0]]
            + [Scene("3D", "pack3d.in", "nc", s) for s in sizes[1]])


def steps_for(scene, mode):
    budget = {"tiny": 2.0e4, "quick": 1.0e6, "full": 3.0e6}[mode]
    lo = {"tiny": 10, "quick": 40, "full": 60}[mode]
    return max(lo, int(round(budget / scene.natoms / 10.0)) * 10)


def parse(text, what):
    """Pair and loop time (wall, CPU) of the last run in LAMMPS's screen output."""
    loops = re.findall(r"^Loop time of (\S+) on (\d+) procs for (\d+) steps with (\d+) atoms", text, re.M)
    cpus = re.findall(r"^(\S+)% CPU use with", text, re.M)
    pairs = re.findall(r"^Pair\s*\|\s*(\S+)\s*\|\s*(\S+)\s*\|\s*(\S+)\s*\|\s*(\S+)\s*\|\s*(\S+)\s*\|\s*(\S+)",
                       text, re.M)
    if not loops or not cpus or not pairs:
        raise RuntimeError(f"{what}: no timing in the output:\n" + text[-3000:])
    loop, nprocs, steps, natoms = loops[-1]
    avg, pcpu = float(pairs[-1][1]), float(pairs[-1][4])
    out = {"steps": int(steps), "natoms": int(natoms), "np": int(nprocs),
           "loop_wall": float(loop), "loop_cpu": float(loop) * float(cpus[-1]) / 100.0,
           "pair_wall": avg, "pair_cpu": avg * pcpu / 100.0}
    # the Modify section: the fixes' time (the walls' table)
    mods = re.findall(r"^Modify\s*\|\s*(\S+)\s*\|\s*(\S+)\s*\|\s*(\S+)\s*\|\s*(\S+)\s*\|\s*(\S+)\s*\|"
                      r"\s*(\S+)", text, re.M)
    if mods:
        out["modify_wall"] = float(mods[-1][1])
        out["modify_cpu"] = float(mods[-1][1]) * float(mods[-1][4]) / 100.0
    return out


def run_lammps(scene, pair_text, steps, np, workdir, warm=20, args=(), pin=None):
    """one run of scene; pin: the CPU a serial run is held to (taskset)"""
    pairfile = os.path.join(workdir, "pair.in")
    with open(pairfile, "w") as fh:
        fh.write(pair_text)
    cmd = lammps_run.command(os.path.join(DECKS, scene.deck), scene_vars(scene, steps, warm, pairfile),
                             np, log="none", args=args)
    if pin is not None:
        cmd = ["taskset", "-c", str(pin)] + cmd
    rc, out = lammps_run.run(cmd, workdir, timeout=1800, env=lammps_run.environment(OMP_NUM_THREADS="1"))
    if rc != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed:\n" + out[-3000:])
    return parse(out, scene.label())


def scene_vars(scene, steps, warm, pairfile):
    """the deck variables of a run of scene"""
    return [(scene.var, scene.size), ("steps", steps), ("warm", warm), ("pairfile", pairfile),
            ("every", scene.every)]


def interleaved(scene, variants, steps, np, reps, workdir, log):
    """variants: {name: pair text}; runs them in turn, reps times; returns {name: [results]}"""
    out = {name: [] for name in variants}
    for rep in range(reps):
        for name, text in variants.items():
            r = run_lammps(scene, text, steps, np, workdir)
            out[name].append(r)
            sec = "modify" if scene.key == "walls" else "pair"
            log(f"  {scene.label():>10} np {np} {name:28s} rep {rep + 1}: {sec} "
                f"{per_atom_step(r, sec + '_cpu'):8.1f} ns CPU, "
                f"{per_atom_step(r, sec + '_wall'):8.1f} ns wall per atom-step")
    return out


def per_atom_step(r, key):
    """a time of run r (LAMMPS's seconds) in ns per atom-step"""
    return 1e9 * r.get(key, math.nan) / (r["natoms"] * r["steps"])


def med(results, key):
    return statistics.median(per_atom_step(r, key) for r in results)


def fmt(x, digits=1):
    return f"{x:.{digits}f}"


TOO_SHORT = "too short"


def timed(x):
    """a measured time that can be divided by: LAMMPS prints 0 for a section too short for its
    timer (and a %CPU of 0 when the CPU clock did not tick), nan when there was nothing to time"""
    return x is not None and math.isfinite(x) and x > 0


def ns(x):
    """a time per atom-step for the tables"""
    return fmt(x) if timed(x) else TOO_SHORT


def ratio(a, b, digits=2):
    """a / b for the tables, '-' when either was too short to time"""
    return fmt(a / b, digits) if timed(a) and timed(b) else "-"


THREAD_VARIANTS = [("plain, 1 rank", 1, 0), ("omp, 1 thread", 1, 1), ("omp, 2 threads", 1, 2),
                   ("plain, 2 ranks", 2, 0)]
# the threads table: ours with every term (attraction on), LAMMPS's gran/hooke with the peers'
# physics (it has no attraction); both run every variant but "omp, 1 thread"
THREAD_STYLES = {"gran/hooke/cohesive": terms_pair(ALL_TERMS_AGAINST_GH), "gran/hooke": PEERS["gran/hooke"]}


def thread_scenes(mode):
    return [Scene("2D", "shear2d.in", "nt", 27 if mode == "tiny" else 149),
            Scene("3D", "pack3d.in", "nc", 6 if mode == "tiny" else 20)]


def spread(results, key):
    """the lowest and highest of the repeats, ns per atom-step"""
    vals = [per_atom_step(r, key) for r in results]
    return f"{fmt(min(vals))}-{fmt(max(vals))}" if all(timed(v) for v in vals) else TOO_SHORT


def threads_runs(sc, steps, reps, workdir, log, variants):
    """{(style, variant): [results]}: every style and variant in turn, reps times"""
    res = collections.defaultdict(list)
    for r in range(reps):
        for style, text in THREAD_STYLES.items():
            for name, np, threads in variants:
                if threads == 1 and style != "gran/hooke/cohesive":
                    continue
                omp = ["-sf", "omp", "-pk", "omp", str(threads)] if threads else []
                t = run_lammps(sc, text, steps, np, workdir, args=omp)
                res[style, name].append(t)
                log(f"  threads: {sc.label()} {style} {name} rep {r + 1}: pair "
                    f"{ns(per_atom_step(t, 'pair_wall'))}, loop {ns(per_atom_step(t, 'loop_wall'))} "
                    "ns wall per atom-step")
    return res


def threads_table(mode, reps, workdir, log, variants=THREAD_VARIANTS):
    """rows: each style and variant (name, ranks, threads) on the 22201-disc 2D cell and the
    32000-sphere 3D packing: wall time per atom-step of Pair and of the whole loop (median and
    the spread of the repeats), and against the same style's plain run on 1 rank the Pair gain
    (plain / variant) and the loop ratio (variant / plain)"""
    rows = []
    for sc in thread_scenes(mode):
        # ten times the other tables' steps: a 2-thread run of the quick 2D cell would last 50 ms
        steps = 20 if mode == "tiny" else 10 * steps_for(sc, mode)
        res = threads_runs(sc, steps, reps, workdir, log, variants)
        for style in THREAD_STYLES:
            one = {q: med(res[style, "plain, 1 rank"], q) for q in ("pair_wall", "loop_wall")}
            for name, _, _ in variants:
                if (style, name) not in res:
                    continue
                runs = res[style, name]
                pair, loop = med(runs, "pair_wall"), med(runs, "loop_wall")
                rows.append([sc.key, sc.natoms, steps, style, name, ns(pair), spread(runs, "pair_wall"),
                             ns(loop), spread(runs, "loop_wall"), ratio(one["pair_wall"], pair),
                             ratio(loop, one["loop_wall"])])
    return rows


def peer_row(sc, np, steps, m):
    """a row of the peers table from the medians m[style][quantity]"""
    c, gr, gh = m["gran/hooke/cohesive"], m["granular"], m["gran/hooke"]
    return [sc.key, sc.natoms, np, steps,
            ns(c["pair_cpu"]), ns(gr["pair_cpu"]), ns(gh["pair_cpu"]),
            ratio(c["pair_cpu"], gr["pair_cpu"]), ratio(c["pair_cpu"], gh["pair_cpu"]),
            ratio(c["pair_wall"], gr["pair_wall"]), ratio(c["pair_wall"], gh["pair_wall"]),
            ns(c["loop_cpu"]), ns(gr["loop_cpu"]), ns(gh["loop_cpu"]),
            ratio(c["loop_wall"], gr["loop_wall"]), ratio(c["loop_wall"], gh["loop_wall"])]


def scale_rows_for(sc, serial, m):
    """rows of the scaling table: serial medians against 2-rank ones, per style"""
    return [[sc.key, sc.natoms, k, ns(serial[k]["loop_wall"]), ns(m[k]["loop_wall"]),
             ratio(serial[k]["loop_wall"], m[k]["loop_wall"]),
             ratio(serial[k]["pair_wall"], m[k]["pair_wall"])] for k in PEERS]


def term_rows_for(sc, res):
    """rows of the terms table from the runs res[variant] (TERMS and gran/hooke)"""
    gh, ghw = med(res["gran/hooke"], "pair_cpu"), med(res["gran/hooke"], "pair_wall")
    base = med(res["spring"], "pair_cpu")
    rows = []
    for name in TERMS:
        pc, pw = med(res[name], "pair_cpu"), med(res[name], "pair_wall")
        rows.append([sc.key, sc.natoms, name, ns(pc), ns(pw), ratio(pc, base), ratio(pc, gh),
                     ratio(pw, ghw), ns(med(res[name], "loop_cpu"))])
    return rows


def check_output(out, expected):
    """expected: {table: [scene label, ...]} with one label per row the table must hold (in
    its CSV file and its section of bench.md); returns what is missing"""
    problems = []
    try:
        with open(os.path.join(out, "bench.md")) as fh:
            md = fh.read()
    except OSError as e:
        return [f"no bench.md: {e}"]
    for table, labels in expected.items():
        try:
            with open(os.path.join(out, table + ".csv"), newline="") as fh:
                rows = list(csv.reader(fh))[1:]
        except OSError as e:
            problems.append(f"no {table}.csv: {e}")
            continue
        have = collections.Counter(f"{r[0]} {r[1]}" for r in rows if len(r) > 1)
        for label, count in collections.Counter(labels).items():
            if have[label] != count:
                problems.append(f"{table}.csv: {have[label]} rows of {label}, expected {count}")
        if len(rows) != len(labels):
            problems.append(f"{table}.csv: {len(rows)} rows, expected {len(labels)}")
    # bench.md: the rows of all tables, counted by their scene label
    md_rows = collections.Counter()
    for line in md.splitlines():
        cells = [c.strip() for c in line.split("|")]
        if len(cells) > 3 and line.startswith("| "):
            md_rows[f"{cells[1]} {cells[2]}"] += 1
    for label, count in collections.Counter(sum(expected.values(), [])).items():
        if md_rows[label] != count:
            problems.append(f"bench.md: {md_rows[label]} rows of {label}, expected {count}")
    if not expected:
        problems.append("no table was written")
    return problems


# ---- callgrind ------------------------------------------------------------------------------
def callgrind(scene, pair_text, function, steps, workdir):
    """instructions per atom-step of function (inclusive) and of Verlet::run"""
    lmp, env = lammps_run.host_lammps(OMP_NUM_THREADS="1")    # valgrind must see lmp itself
    pairfile = os.path.join(workdir, "pair.in")
    with open(pairfile, "w") as fh:
        fh.write(pair_text)
    out = os.path.join(workdir, "callgrind.out")
    warm = 5
    lammps = lammps_run.command(os.path.join(DECKS, scene.deck), scene_vars(scene, steps, warm, pairfile),
                                log="none", lmp=lmp)
    cmd = ["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}", "--collect-atstart=no",
           "--toggle-collect=LAMMPS_NS::Verlet::run(int)"] + lammps
    rc, text = lammps_run.run(cmd, workdir, timeout=3600, env=env)
    if rc != 0:
        raise RuntimeError("callgrind run failed:\n" + text[-3000:])
    ann = subprocess.run(["callgrind_annotate", "--inclusive=yes", "--threshold=100", out],
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True).stdout
    counts = {}
    for line in ann.splitlines():
        m = re.match(r"^\s*([\d,]+)\s.*?(LAMMPS_NS::[\w:]+)\(", line)
        if m:
            counts.setdefault(m.group(2), int(m.group(1).replace(",", "")))
    os.remove(out)
    atom_steps = scene.natoms * (steps + warm)
    name = "LAMMPS_NS::" + function
    if name not in counts or "LAMMPS_NS::Verlet::run" not in counts:
        raise RuntimeError(f"callgrind: {name} not found")
    return counts[name] / atom_steps, counts["LAMMPS_NS::Verlet::run"] / atom_steps


# ---- tables ---------------------------------------------------------------------------------
class Report:
    def __init__(self, out):
        self.out, self.md = out, []

    def table(self, name, title, header, rows, note=None):
        with open(os.path.join(self.out, name + ".csv"), "w", newline="") as fh:
            w = csv.writer(fh)
            w.writerow(header)
            w.writerows(rows)
        self.md.append(f"### {title}\n")
        if note:
            self.md.append(note + "\n")
        self.md.append("| " + " | ".join(header) + " |")
        self.md.append("|" + "|".join("---" for _ in header) + "|")
        for r in rows:
            self.md.append("| " + " | ".join(str(c) for c in r) + " |")
        self.md.append("")

    def write(self, preamble):
        path = os.path.join(self.out, "bench.md")
        with open(path, "w") as fh:
            fh.write(preamble + "\n" + "\n".join(self.md) + "\n")
        return path


def machine():
    cpu = "?"
    try:
        for line in subprocess.run(["lscpu"], stdout=subprocess.PIPE, text=True).stdout.splitlines():
            if line.startswith("Model name:"):
                cpu = line.split(":", 1)[1].strip()
    except OSError:
        pass
    gxx = subprocess.run(["g++", "--version"], stdout=subprocess.PIPE, text=True).stdout.splitlines()[0]
    load = os.getloadavg()
    return (f"{cpu}, {os.cpu_count()} CPUs, {platform.system()} {platform.release()}; {gxx}; "
            f"load average at the start {load[0]:.2f}")


def parser():
    ap = argparse.ArgumentParser(prog="bench", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    g = ap.add_mutually_exclusive_group()
    g.add_argument("--quick", action="store_const", dest="mode", const="quick")
    g.add_argument("--tiny", action="store_const", dest="mode", const="tiny")
    ap.add_argument("--reps", type=int, help="repeats of each run (default 5 full, 3 quick, 1 tiny)")
    ap.add_argument("--out", default=os.path.join(os.environ.get("GRANCOH_BUILD") or
                                                  os.path.join(TOP, "build"), "bench"))
    ap.add_argument("--no-callgrind", action="store_true")
    ap.add_argument("--no-mpi", action="store_true")
    ap.add_argument("--neigh-every", type=int, default=1, metavar="N",
                    help="neigh_modify every N check yes in the bench decks (default 1, "
                         "LAMMPS's default): with threads the check of every step is a serial pass "
                         "over all positions")
    ap.add_argument("--callgrind-only", action="store_true",
                    help="skip the timed runs: only the callgrind table (quick-mode scenes)")
    ap.add_argument("--threads-only", action="store_true",
                    help="skip the other tables: only gran/hooke/cohesive/omp's threads table")
    ap.add_argument("--walls-only", action="store_true",
                    help="skip the other tables: only the walls' table (fix wall/gran/cohesive(/region) "
                    "against wall/gran(/region) granular)")
    ap.add_argument("--only", action="append", metavar="NAME",
                    help="callgrind variants to run (repeatable): a style of the peers table or "
                    "'coh TERMS' of the terms table; default all")
    return ap


def check_packages(s, pre):
    """Stop without GRANULAR (the peers); leave the threads table out without OPENMP (noted in
    pre, the report's preamble).  Returns whether the threads table is run."""
    args, mode, log = s.args, s.mode, s.log
    # the peers are GRANULAR's styles; the threads table needs OPENMP (gran/hooke/cohesive/omp)
    packages = lammps_run.installed_packages()
    if "GRANULAR" not in packages:
        sys.exit("tools/bench: the LAMMPS in use was built without the GRANULAR package, whose "
                 "pair granular and gran/hooke the benchmark compares with; build one with it "
                 "(tools/setup does)")
    with_threads = args.threads_only or (mode != "quick" and not args.callgrind_only
                                         and not args.walls_only)
    if with_threads and "OPENMP" not in packages:
        if args.threads_only:
            sys.exit("tools/bench --threads-only: the LAMMPS in use was built without the OPENMP "
                     "package, which gran/hooke/cohesive/omp needs")
        with_threads = False
        pre.append("The threads table is left out: the LAMMPS in use was built without the "
                   "OPENMP package (gran/hooke/cohesive/omp needs it).\n")
        log("threads table left out: LAMMPS without the OPENMP package")
    return with_threads


def peers_tables(s):
    """1. the three styles, same physics, serial (and 2 ranks): the peers and scaling tables."""
    mode, reps, workdir, log, expected = s.mode, s.reps, s.workdir, s.log, s.expected
    all_scenes = s.all_scenes
    peer_rows, scale_rows = [], []
    serial = {}
    for sc in ([] if s.others else all_scenes):
        steps = steps_for(sc, mode)
        for np in s.nps:
            if np == 2 and mode != "full" and sc is not max((x for x in all_scenes if x.key == sc.key),
                                                            key=lambda x: x.natoms):
                continue    # quick modes: 2 ranks only on the largest cell of each scene
            log(f"peers: {sc.label()}, {steps} steps, np {np}")
            res = interleaved(sc, PEERS, steps, np, reps, workdir, log)
            m = {k: {q: med(v, q) for q in ("pair_cpu", "pair_wall", "loop_cpu", "loop_wall")}
                 for k, v in res.items()}
            if np == 1:
                serial[sc.label()] = m
            peer_rows.append(peer_row(sc, np, steps, m))
            expected["peers"].append(sc.label())
            if np == 2 and sc.label() in serial:
                # speedup: serial time per atom-step over the 2-rank one (loop, wall)
                scale_rows += scale_rows_for(sc, serial[sc.label()], m)
                expected["scaling"] += [sc.label()] * len(PEERS)
    if peer_rows:
        s.rep.table("peers", "Same physics (range 0): gran/hooke/cohesive (coh) against granular (gr) and gran/hooke (gh)",
                    ["scene", "atoms", "ranks", "steps", "coh pair CPU ns", "gr pair CPU ns",
                     "gh pair CPU ns", "pair coh/gr (CPU)", "pair coh/gh (CPU)",
                     "pair coh/gr (wall)", "pair coh/gh (wall)", "coh run CPU ns", "gr run CPU ns",
                     "gh run CPU ns", "run coh/gr (wall)", "run coh/gh (wall)"], peer_rows,
                    "Pair: LAMMPS's Pair section; run: the whole loop. With 2 ranks the times are "
                    "per rank, so ns per atom-step is about half the serial one when it scales.")
    if scale_rows:
        s.rep.table("scaling", "2 ranks against 1 (speedup = serial time / 2-rank time, wall clock)",
                    ["scene", "atoms", "style", "serial run wall ns", "2-rank run wall ns",
                     "speedup run", "speedup pair"], scale_rows,
                    "Wall clock: on a machine where other jobs use the second core this "
                    "understates the speedup.")


def terms_table(s):
    """2. each term on in turn (and against gran/hooke with attraction on)."""
    mode, reps, workdir, log, expected = s.mode, s.reps, s.workdir, s.log, s.expected
    term_rows = []
    for sc in ([] if s.others else s.all_scenes):
        steps = steps_for(sc, mode)
        log(f"terms: {sc.label()}, {steps} steps")
        variants = {name: terms_pair(name) for name in TERMS}
        variants["gran/hooke"] = PEERS["gran/hooke"]
        res = interleaved(sc, variants, steps, 1, reps, workdir, log)
        term_rows += term_rows_for(sc, res)
        expected["terms"] += [sc.label()] * len(TERMS)
    if term_rows:
        s.rep.table("terms", "gran/hooke/cohesive, one term at a time (serial)",
                    ["scene", "atoms", "terms", "pair CPU ns", "pair wall ns", "pair / spring only",
                     "pair / gran/hooke (CPU)", "pair / gran/hooke (wall)", "run CPU ns"], term_rows,
                    "gran/hooke here has the range-0 physics (dashpot and friction), run in the "
                    "same interleaved series; 'all terms' adds the attraction (range 0.05).")


def callgrind_table(s):
    """3. instruction counts (valgrind's callgrind) of the peers and the terms."""
    args, mode, workdir, log, expected = s.args, s.mode, s.workdir, s.log, s.expected
    cg_rows = []
    if (args.no_callgrind or args.threads_only or args.walls_only
            or not shutil.which("valgrind") or not shutil.which("callgrind_annotate")):
        return
    cg_scenes = [Scene("2D", "shear2d.in", "nt", 27 if mode == "tiny" else 71),
                 Scene("3D", "pack3d.in", "nc", 6 if mode == "tiny" else 8)]
    cg_steps = 10 if mode == "tiny" else 100
    variants = [(k, PEERS[k], COMPUTE[k]) for k in PEERS]
    if mode != "tiny":
        variants += [("coh " + name, terms_pair(name), COMPUTE["gran/hooke/cohesive"])
                     for name in TERMS]
    if args.only:
        variants = [v for v in variants if v[0] in args.only]
    for sc in cg_scenes:
        counts = {}
        for name, text, fn in variants:
            log(f"callgrind: {sc.label()} {name}")
            counts[name] = callgrind(sc, text, fn, cg_steps, workdir)
        gr, gh = counts.get("granular"), counts.get("gran/hooke")
        for name, (pair, run) in counts.items():
            cg_rows.append([sc.key, sc.natoms, name, fmt(pair, 0), fmt(run, 0),
                            ratio(pair, gr and gr[0]), ratio(pair, gh and gh[0]),
                            ratio(run, gr and gr[1]), ratio(run, gh and gh[1])])
            expected["callgrind"].append(sc.label())
    s.rep.table("callgrind", "Instructions per atom-step (valgrind callgrind; independent of the machine's load)",
                ["scene", "atoms", "style / terms", "Pair::compute Ir", "Verlet::run Ir",
                 "pair / granular", "pair / gran/hooke", "run / granular", "run / gran/hooke"],
                cg_rows, f"{cg_steps} + 5 steps, inclusive counts of the style's compute() "
                "and of the whole Verlet::run; the 'coh ...' rows are gran/hooke/cohesive with "
                "those terms, the first three rows the range-0 comparison.")


def walls_timed(s):
    """The walls' timed runs, interleaved: the rows of the walls table."""
    args, mode, reps, workdir, log, expected = s.args, s.mode, s.reps, s.workdir, s.log, s.expected
    wall_rows = []
    wscenes = [] if (args.callgrind_only or args.threads_only) else wall_scenes(mode)
    for sc in wscenes:
        steps = 3 * steps_for(sc, mode)     # Modify is a small section: longer runs
        for np in s.nps:
            if np == 2 and sc is not wscenes[-1]:
                continue    # 2 ranks only on the largest packing
            log(f"walls: {sc.label()}, {steps} steps, np {np}")
            res = interleaved(sc, WALLS, steps, np, reps, workdir, log)
            m = {k: {q: med(v, q) for q in ("modify_cpu", "modify_wall", "loop_cpu", "loop_wall")}
                 for k, v in res.items()}
            wall_rows += wall_rows_for(sc, np, steps, m)
            expected["walls"] += [sc.label()] * 2
    return wall_rows


def walls_callgrind(s):
    """The walls' instruction counts (post_force of each wall fix, and the whole run): their
    table, with valgrind."""
    args, mode, workdir, log, expected = s.args, s.mode, s.workdir, s.log, s.expected
    if (args.no_callgrind or args.threads_only or not shutil.which("valgrind")
            or not shutil.which("callgrind_annotate")):
        return
    sc = Scene("walls", "walls.in", "nc", 3 if mode == "tiny" else 6)
    cg_steps = 10 if mode == "tiny" else 100
    counts = {}
    for name, fn in WALL_FUNCTION.items():
        log(f"callgrind: {sc.label()} {name}")
        counts[name] = callgrind(sc, WALLS[name], fn, cg_steps, workdir)
    wcg_rows = []
    for kind in ("plane", "region"):
        (cf, cr), (gf, gr_) = counts[kind + " coh"], counts[kind + " gr"]
        wcg_rows.append([sc.key, sc.natoms, kind, fmt(cf, 0), fmt(gf, 0), ratio(cf, gf),
                         fmt(cr, 0), fmt(gr_, 0), ratio(cr, gr_)])
        expected["walls_callgrind"].append(sc.label())
    s.rep.table("walls_callgrind", "The walls: instructions per atom-step (valgrind callgrind)",
                ["scene", "atoms", "wall", "coh post_force Ir", "gr post_force Ir",
                 "post_force coh/gr", "coh Verlet::run Ir", "gr Verlet::run Ir", "run coh/gr"],
                wcg_rows, f"{cg_steps} + 5 steps of tests/bench/walls.in, inclusive counts of "
                "the wall fix's post_force (FixWallGranCohesive(Region) against "
                "FixWallGran(Region)) and of the whole Verlet::run.")


def walls_table(s, wall_rows):
    """The walls' table of times, when there are rows."""
    if wall_rows:
        s.rep.table("walls", "The walls: fix wall/gran/cohesive(/region) (coh) against fix "
                    "wall/gran(/region) granular (gr), same deck, same physics (range 0)",
                    ["scene", "atoms", "ranks", "steps", "wall", "coh Modify CPU ns",
                     "gr Modify CPU ns", "no-wall Modify CPU ns", "Modify coh/gr (CPU)",
                     "wall fix coh/gr (CPU)", "Modify coh/gr (wall)",
                     "coh run CPU ns", "gr run CPU ns", "run coh/gr (CPU)", "run coh/gr (wall)"],
                    wall_rows,
                    "tests/bench/walls.in: the 3D packing between two walls in z (plane: zplane "
                    "lo hi; region: a block region between the same planes), the pair "
                    "gran/hooke/cohesive in every run, and once without walls; the five variants "
                    "interleaved. Modify: LAMMPS's Modify section (the wall fix and fix nve/sphere); "
                    "wall fix: Modify less that of the run without walls (fix nve/sphere alone, the "
                    "box made periodic in z); run: the whole loop.")


def walls_tables(s):
    """4. the walls: ours against LAMMPS's granular walls, same deck, same physics (range 0)."""
    wall_rows = walls_timed(s)
    walls_callgrind(s)
    walls_table(s, wall_rows)


def core_check(sc, steps, workdir, log):
    """the plain 2D cell on each CPU alone (taskset): a core that the host slows down (a busy
    neighbour on the machine under a VM) holds every other thread at each barrier, while a
    1-thread run goes where the scheduler finds room.  Returns a line for the report, or None
    without taskset."""
    if not shutil.which("taskset"):
        return None
    text = THREAD_STYLES["gran/hooke/cohesive"]
    loops = []
    for cpu in range(os.cpu_count() or 1):
        t = run_lammps(sc, text, steps, 1, workdir, args=(), pin=cpu)
        loops.append(per_atom_step(t, "loop_wall"))
        log(f"  core check: CPU {cpu}: loop {fmt(loops[-1])} ns wall per atom-step")
    slowest = max(loops) / min(loops)
    verdict = ("the CPUs were alike" if slowest < 1.1 else
               "the CPUs were NOT alike: thread timings of this run are held by the slowest")
    return (f"Core check before the threads table ({sc.label()}, {steps} steps, plain, 1 rank, pinned "
            f"with taskset): loop ns per atom-step {', '.join(f'CPU {c}: {fmt(v)}' for c, v in enumerate(loops))}"
            f"; slowest / fastest {slowest:.2f}: {verdict}.")


def threads_table_section(s):
    """5. OpenMP threads against MPI ranks: gran/hooke/cohesive/omp beside LAMMPS's gran/hooke/omp."""
    args, mode, reps, workdir, log, expected = s.args, s.mode, s.reps, s.workdir, s.log, s.expected
    variants = [v for v in THREAD_VARIANTS if v[1] == 1 or not args.no_mpi]
    sc = thread_scenes(mode)[0]
    check = core_check(sc, 20 if mode == "tiny" else 10 * steps_for(sc, mode), workdir, log)
    thread_rows = threads_table(mode, reps, workdir, log, variants)
    expected["threads"] += [r[0] + " " + str(r[1]) for r in thread_rows]
    s.rep.table("threads", "OpenMP threads against MPI ranks, gran/hooke/cohesive beside gran/hooke "
                "(wall clock)",
                ["scene", "atoms", "steps", "style", "variant", "pair wall ns", "pair spread",
                 "run wall ns", "run spread", "pair gain over plain 1 rank",
                 "run time / plain 1 rank"], thread_rows,
                "ns per atom-step of the whole cell (wall time / (atoms x steps)), medians over the "
                "repeats and the lowest-highest of them, runs interleaved; 'plain': the style without "
                "a suffix, 'omp': its /omp version (-sf omp -pk omp N, which also takes fix "
                "nve/disc/omp and enforce2d/omp in 2D, nve/sphere/omp in 3D).  gran/hooke/cohesive "
                f"with every term ({TERMS[ALL_TERMS_AGAINST_GH]}), gran/hooke with the peers' "
                "physics (range 0)." + (" " + check if check else ""))


def main():
    args = parser().parse_args()
    if args.neigh_every < 1:
        sys.exit(f"tools/bench: --neigh-every {args.neigh_every}: must be >= 1 (steps)")
    Scene.every = args.neigh_every
    mode = args.mode or "full"
    reps = args.reps or {"full": 5, "quick": 3, "tiny": 1}[mode]
    os.makedirs(args.out, exist_ok=True)
    logfile = open(os.path.join(args.out, "bench.log"), "w")
    t0 = time.time()

    def log(msg):
        print(msg, flush=True)
        logfile.write(msg + "\n")
        logfile.flush()

    tmp = os.environ.get("GRANCOH_TMP") or None     # CTest: tests/tmp of the build folder
    if tmp:
        os.makedirs(tmp, exist_ok=True)
    workdir = tempfile.mkdtemp(prefix="grancoh-bench-", dir=tmp)
    s = types.SimpleNamespace(
        args=args, mode=mode, reps=reps, log=log, workdir=workdir, rep=Report(args.out),
        all_scenes=scenes(mode), nps=[1] if args.no_mpi else [1, 2],
        others=args.callgrind_only or args.threads_only or args.walls_only,
        expected=collections.defaultdict(list))    # table: a scene label per row it must hold
    pre = [f"## Benchmark results ({mode} mode, {reps} repeats)\n",
           f"Machine: {machine()}.  Command: `tools/bench{'' if mode == 'full' else ' --' + mode}"
           f"{'' if args.neigh_every == 1 else ' --neigh-every ' + str(args.neigh_every)}`.\n",
           "ns per atom-step = time / (atoms x steps); CPU = wall x %CPU of LAMMPS's `timer full`; "
           "medians over the repeats; ratios are gran/hooke/cohesive over the peer; "
           f"'{TOO_SHORT}': a section too brief for the timer, ratios with it '-'.\n"]
    with_threads = check_packages(s, pre)
    try:
        peers_tables(s)
        terms_table(s)
        callgrind_table(s)
        walls_tables(s)
        if with_threads:
            threads_table_section(s)
    finally:
        shutil.rmtree(workdir, ignore_errors=True)
    pre.append(f"Suite time: {time.time() - t0:.0f} s.\n")
    path = s.rep.write("\n".join(pre))
    log(f"wrote {path} and the CSV files in {args.out}")
    problems = check_output(args.out, s.expected)
    for p in problems:
        log(f"FAIL: {p}")
    log(f"checked {', '.join(f'{t} ({len(v)} rows)' for t, v in s.expected.items())}: "
        + ("FAILED" if problems else "every table has a row for every scene and variant run"))
    return 1 if problems else 0

if __name__ == "__main__":
    sys.exit(main())
