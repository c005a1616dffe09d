#!/usr/bin/env python3
"""The shear cell's disorder options (examples/shearcell/in.shearcell: jitter, poly, packing,
settle), checked on small cells.

  check_disorder.py defaults [--np N] [--old-commit HASH]
      the default deck, the deck with jitter 0 poly 0 packing lattice settle 0 given, and (with
      --old-commit) the deck as it was at that commit (git show, into the scratch folder) write
      the same wall.dat, layers.dat and thermo rows, byte for byte; without git or without that
      commit (a shallow clone, a tarball) the comparison with the old deck is skipped (exit 77
      if it was the only one asked)
  check_disorder.py jitter   the jittered cell: the same from the same seed (and on 2 ranks),
      another from another seed, every coordinate within jitter r of its site, no overlap
  check_disorder.py poly [--dim 3]   radii in [r(1-P), r(1+P)], the wall at r, mean mobile mass
      1, masses ~ r^dim, no overlap, the same on 2 ranks
  check_disorder.py poured [--np N] [--poly P] [--dim 3]   NT^2 discs poured (NT^2 NZ spheres),
      NT (NT NZ) in the top layer, no overlap deeper than overlap/warn (0.25 of R_i + R_j) after
      settling, no overlap warning; in 3D the turned cell has the lattice's wall plane and depth
  check_disorder.py poured-resume   a poured cell sheared in two chunks (restartevery) and resumed
      from the restart file of the first: no second pour, wall.dat as in the uninterrupted run
  check_disorder.py rest [--dim 3]   the pour and the settle stop at rest (restke, doc/disorder.md):
      a poured cell where a fixed settle ends with the cell moving (729 discs: the 20000 steps
      poured cells settled for before; 900 spheres in 3D: 10000 steps): with that settle the
      warning, the kinetic energy per disc at the end above restke; with the default cap it stops
      at the first check below restke, later, and the kinetic energy it prints is the mean of the
      thermo's over the last 1000 steps, below restke, the check before it above; the pour likewise.  In 2D also: a stopped settle is the settle of
      that many steps (restke 0), bit for bit; a larger restke stops sooner; restke < 0 an error
  check_disorder.py wallfreeze   a settled jittered cell with wallfreeze D: the wall gains
      exactly the mobile discs centred below D r, where they settled, and they stay there under
      shear; the same on 2 ranks (counts); a D that reaches the top layer, or D < 0, is an error;
      resumed from a restart file it continues as uninterrupted (no second freeze)

GRANCOH_SHEARCELL_DECK runs another copy of the deck instead (a mutant).  The cells are written
after the deck (steps 0, or a few steps) with write_dump by a wrapper deck
that includes in.shearcell.
"""
import argparse
import math
import os
import re
import subprocess
import sys

import numpy as np

TOP = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
# GRANCOH_SHEARCELL_DECK: another copy of the deck (a mutant, to see that these checks fail)
DECK = os.environ.get("GRANCOH_SHEARCELL_DECK") or os.path.join(TOP, "examples", "shearcell", "in.shearcell")
from grancohesive import lammps_run  # noqa: E402
from run_deck import finish  # noqa: E402

WRAP = """include ${deck}
write_dump all custom ${out}.atoms id type x y z radius mass modify sort id format float %.17g
"""
OVERLAP_WARN = 0.25    # the style's default overlap/warn, a fraction of R_i + R_j


def run(work, variables, np_=1, deck=DECK, name="cell", wrap=True):
    """Run the deck (through the wrapper that dumps the cell) in work; (exit code, output)."""
    if wrap:
        with open(os.path.join(work, "wrap.in"), "w") as f:
            f.write(WRAP)
        deckfile, variables = os.path.join(work, "wrap.in"), [("deck", deck)] + list(variables)
    else:
        deckfile = deck
    cmd = lammps_run.command(deckfile, [("out", name)] + list(variables), np_)
    rc, out = lammps_run.run(cmd, work, timeout=1200)
    if rc != 0:
        print(out[-3000:])
    return rc, out


def atoms(work, name="cell"):
    """The dumped cell: a structured view {id, type, x, y, z, radius, mass} sorted by id, and
    the box (lo, hi) per dimension."""
    with open(os.path.join(work, name + ".atoms")) as f:
        lines = f.read().splitlines()
    k = lines.index(next(l for l in lines if l.startswith("ITEM: BOX BOUNDS")))
    box = [tuple(map(float, lines[k + 1 + d].split()[:2])) for d in range(3)]
    data = np.loadtxt(lines[k + 5:], ndmin=2)
    cols = ("id", "type", "x", "y", "z", "radius", "mass")
    return {c: data[:, i] for i, c in enumerate(cols)}, box


def by_position(a):
    """The cell as rows (type, x, y, z, radius, mass) sorted by position: create_atoms numbers
    the atoms by rank, so two rank counts give the same cell under other IDs."""
    rows = np.column_stack([a[c] for c in ("type", "x", "y", "z", "radius", "mass")])
    return rows[np.lexsort((rows[:, 3], rows[:, 2], rows[:, 1]))]


def deepest_overlap(a, box, dim):
    """Largest (R_i + R_j - distance) / (R_i + R_j) over all pairs but wall-wall (x periodic,
    and z in 3D); negative when no two discs touch."""
    pos = np.column_stack([a["x"], a["y"], a["z"]])
    lx, lz = box[0][1] - box[0][0], box[2][1] - box[2][0]
    worst = -np.inf
    for i in range(len(pos) - 1):
        d = pos[i + 1:] - pos[i]
        d[:, 0] -= lx * np.round(d[:, 0] / lx)
        if dim == 3:
            d[:, 2] -= lz * np.round(d[:, 2] / lz)
        dist = np.sqrt((d ** 2).sum(axis=1))
        rsum = a["radius"][i + 1:] + a["radius"][i]
        rel = (rsum - dist) / rsum
        rel[(a["type"][i + 1:] == 2) & (a["type"][i] == 2)] = -np.inf
        worst = max(worst, rel.max())
    return worst


def make_cells(work, specs, failures):
    """Run the deck for each (name, variables, ranks) and read each dumped cell back:
    {name: (atoms, box)}, or None when one could not be made."""
    cells = {}
    for name, variables, np_ in specs:
        rc, _ = run(work, variables, np_, name=name)
        check(failures, rc == 0, f"cell {name} ({np_} rank(s)) is made")
        if rc:
            return None
        cells[name] = atoms(work, name)
    return cells


def check(failures, ok, message):
    print(("ok   " if ok else "FAIL ") + message)
    if not ok:
        failures.append(message)


def read(path):
    with open(path, "rb") as f:
        return f.read()


def defaults(args):
    failures = []
    base = [("NT", 9), ("steps", 3000), ("thermo", 500), ("outevery", 50), ("layerevery", 500)]
    explicit = base + [("jitter", 0), ("poly", 0), ("packing", "lattice"), ("settle", 0), ("wallfreeze", 0)]
    outputs = {}
    with lammps_run.scratch() as work:
        decks = [("default", DECK, base), ("explicit", DECK, explicit)]
        old_reason = None
        if args.old_commit:
            try:
                text = subprocess.run(["git", "-C", TOP, "show",
                                       f"{args.old_commit}:examples/shearcell/in.shearcell"],
                                      stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                                      timeout=60, check=True).stdout
                old = os.path.join(work, "in.shearcell.old")
                with open(old, "w") as f:
                    f.write(text)
                decks.append((f"deck at {args.old_commit[:10]}", old, base))
            except (OSError, subprocess.SubprocessError) as e:
                old_reason = f"no deck at commit {args.old_commit} ({e}): not compared"
                print("SKIP", old_reason)
        for name, deck, variables in decks:
            sub = os.path.join(work, name.split()[0])
            os.makedirs(sub)
            rc, out = run(sub, variables, args.np, deck=deck, wrap=False)
            check(failures, rc == 0, f"{name} deck runs on {args.np} rank(s)")
            if rc:
                return finish(failures)
            outputs[name] = {"wall.dat": read(os.path.join(sub, "cell.wall.dat")),
                             "layers.dat": read(os.path.join(sub, "cell.layers.dat")),
                             "thermo": repr(lammps_run.thermo(out)).encode()}
    ref = outputs["default"]
    nlines = ref["wall.dat"].count(b"\n")
    print(f"default: {ref['thermo'].count(b'[') - 1} thermo rows, {nlines} lines of wall.dat")
    for name, got in outputs.items():
        if name == "default":
            continue
        for what in ref:
            check(failures, got[what] == ref[what], f"{what} of the {name} deck is the default's, byte for byte")
    if old_reason and len(outputs) == 1:
        return 77
    return finish(failures)


def jitter(args):
    failures = []
    amp = 0.1
    base = [("NT", 9), ("steps", 0), ("jitter", amp)]
    with lammps_run.scratch() as work:
        cells = make_cells(work, [("a", base + [("seed", 11)], 1), ("a2", base + [("seed", 11)], 1),
                                  ("b", base + [("seed", 12)], 1), ("a_np2", base + [("seed", 11)], 2),
                                  # the same sites (spacing s = 1 + sqrt(2) 0.1) without the jitter
                                  ("sites", [("NT", 9), ("steps", 0), ("poly", math.sqrt(2) * amp)], 1)],
                           failures)
        if cells is None:
            return finish(failures)
    a, box = cells["a"]
    check(failures, np.array_equal(by_position(a), by_position(cells["a2"][0])),
          "the same seed gives the same cell, bit for bit")
    check(failures, np.array_equal(by_position(a), by_position(cells["a_np2"][0])),
          "the same seed on 2 ranks gives the same cell, bit for bit")
    b = cells["b"][0]
    moved = np.abs(a["x"] - b["x"]) + np.abs(a["y"] - b["y"])
    check(failures, (moved[a["type"] != 2] > 1e-6).mean() > 0.9,
          f"another seed moves {100 * (moved[a['type'] != 2] > 1e-6).mean():.0f} % of the mobile discs elsewhere")
    sites = cells["sites"][0]
    # IDs are the same on one rank: the displacement of each disc from its site
    dx, dy = a["x"] - sites["x"], a["y"] - sites["y"]
    mob = a["type"] != 2
    check(failures, np.abs(dx[mob]).max() <= amp + 1e-9 and np.abs(dy[mob]).max() <= amp + 1e-9,
          f"every coordinate within jitter r = {amp} of its site (largest {max(np.abs(dx[mob]).max(), np.abs(dy[mob]).max()):.4f})")
    check(failures, np.abs(dx[mob]).max() > 0.8 * amp and np.abs(dy[mob]).max() > 0.8 * amp,
          "the displacements fill the range (largest beyond 0.8 jitter r)")
    check(failures, abs(dx[mob].mean()) < 0.2 * amp and abs(dy[mob].mean()) < 0.2 * amp,
          f"mean displacement near 0 ({dx[mob].mean():.4f}, {dy[mob].mean():.4f})")
    check(failures, np.array_equal(dx[~mob], 0 * dx[~mob]) and np.array_equal(dy[~mob], 0 * dy[~mob]),
          "the wall stays on its sites")
    worst = deepest_overlap(a, box, 2)
    check(failures, worst < 0, f"no two discs overlap at the start (closest: {worst:.4f} of R_i + R_j)")
    return finish(failures)


def poly(args):
    failures = []
    P, dim = 0.2, args.dim
    base = [("NT", 9 if dim == 2 else 5), ("steps", 0), ("poly", P), ("dim", dim), ("NZ", 3)]
    with lammps_run.scratch() as work:
        cells = make_cells(work, [("p", base, 1), ("p_np2", base, 2)], failures)
        if cells is None:
            return finish(failures)
    a, box = cells["p"]
    mob = a["type"] != 2
    r, m = a["radius"][mob], a["mass"][mob]
    check(failures, r.min() >= 1 - P and r.max() <= 1 + P,
          f"radii in [{1 - P}, {1 + P}]: {r.min():.4f} .. {r.max():.4f}")
    check(failures, r.min() < 1 - 0.8 * P and r.max() > 1 + 0.8 * P, "the radii fill the range")
    check(failures, abs(r.mean() - 1) < 3 * P / math.sqrt(3 * len(r)),
          f"mean radius {r.mean():.4f} (1 within 3 standard errors)")
    check(failures, np.all(a["radius"][~mob] == 1.0) and np.all(a["mass"][~mob] == 1.0),
          "the wall keeps r = 1 and m = 1")
    check(failures, abs(m.mean() - 1) < 1e-12, f"mean mobile mass 1 (off by {m.mean() - 1:.1e})")
    # one density, up to the deck's rounding of r^dim to 2^-30 (which makes the mean exact)
    ratio = m / r ** dim
    check(failures, np.ptp(ratio) < 4 * 2.0 ** -30 * ratio.mean(),
          f"mass ~ r^{dim}: one density to 2^-30 (relative spread {np.ptp(ratio) / ratio.mean():.1e})")
    check(failures, np.array_equal(by_position(a), by_position(cells["p_np2"][0])),
          "the same cell on 2 ranks, bit for bit")
    worst = deepest_overlap(a, box, dim)
    check(failures, worst < 0, f"no two discs overlap at the start (closest: {worst:.4f} of R_i + R_j)")
    return finish(failures)


def poured(args):
    failures = []
    NT, NZ = 9, (3 if args.dim == 3 else 1)    # NZ: the depth in 3D, in spheres
    variables = [("NT", NT), ("steps", 500), ("thermo", 100), ("packing", "poured"), ("poly", args.poly)]
    if args.dim == 3:
        variables += [("dim", 3), ("NZ", NZ)]
    with lammps_run.scratch() as work:
        rc, out = run(work, variables, args.np, name="poured")
        check(failures, rc == 0, f"the poured cell is made and sheared on {args.np} rank(s)")
        if rc:
            return finish(failures)
        a, box = atoms(work, "poured")
    print("\n".join(l for l in out.splitlines() if l.startswith("in.shearcell:")))
    mob = a["type"] != 2
    check(failures, mob.sum() == NT * NT * NZ and (~mob).sum() == NT * NZ,
          f"{mob.sum()} mobile discs ({NT * NT * NZ} asked) on {(~mob).sum()} wall discs ({NT * NZ})")
    check(failures, (a["type"] == 3).sum() == NT * NZ,
          f"{(a['type'] == 3).sum()} discs in the top layer ({NT * NZ} asked)")
    # the top layer: the highest disc of each column (NT in x, times NZ in z in 3D)
    def column(q, d, n):
        return np.minimum(np.floor((a[q] - box[d][0]) / (box[d][1] - box[d][0]) * n), n - 1)
    cols = column("x", 0, NT) + (NT * column("z", 2, NZ) if args.dim == 3 else 0)
    top = [a["y"][mob & (cols == c)].max() for c in range(NT * NZ)]
    tops = np.sort(a["y"][a["type"] == 3])
    if args.dim == 2:
        check(failures, np.all(np.abs(np.sort(top) - tops) < 0.5),
              "the top layer is (still, within 0.5 r) the highest disc of each column")
    else:
        # in 3D a top sphere, held in x and z while it settles, can sink between the spheres
        # below it (doc/disorder.md): it stays in its column, one per column
        check(failures, sorted(cols[a["type"] == 3]) == list(range(NT * NZ)),
              "one top sphere in each column")
    r = a["radius"][mob]
    P = args.poly
    check(failures, r.min() >= 1 - P - 1e-12 and r.max() <= 1 + P + 1e-12, f"radii in [{1 - P}, {1 + P}]")
    check(failures, abs(a["mass"][mob].mean() - 1) < 1e-12, "mean mobile mass 1")
    worst = deepest_overlap(a, box, args.dim)
    check(failures, worst < OVERLAP_WARN,
          f"deepest overlap {worst:.4f} of R_i + R_j, below overlap/warn {OVERLAP_WARN}")
    if args.dim == 3:
        # the turned cell: the wall is the lattice's wall plane (y = 0, 2r s apart in x and z),
        # the box periodic in z with the lattice's depth, every sphere inside it
        wall = a["type"] == 2
        s = 1 + args.poly
        sites = sorted((round(x / (2 * s)), round(z / (2 * s))) for x, z in zip(a["x"][wall], a["z"][wall]))
        check(failures, np.all(np.abs(a["y"][wall]) < 1e-12) and sites == [(i, k) for i in range(NT) for k in range(NZ)],
              "the wall is the lattice's wall plane (y = 0, NT x NZ sites 2r s apart)")
        check(failures, abs(box[2][0] + s) < 1e-12 and abs(box[2][1] - (2 * NZ - 1) * s) < 1e-12
              and a["z"].min() >= box[2][0] and a["z"].max() < box[2][1],
              f"the depth is the lattice's, z in [{box[2][0]:g}, {box[2][1]:g}), every sphere inside")
    check(failures, "overlap" not in out.lower().replace("overlap/warn", ""),
          "no overlap warning from the style")
    check(failures, a["y"][mob].min() > 0.5, "no disc fell through the wall")
    return finish(failures)


def wallfreeze(args):
    failures = []
    NT, D = 9, 2.5
    base = [("NT", NT), ("jitter", 0.1), ("seed", 11), ("settle", 3000), ("thermo", 1000)]
    with lammps_run.scratch() as work:
        cells = make_cells(work, [("settled", base + [("steps", 0)], 1),
                                  ("frozen", base + [("steps", 0), ("wallfreeze", D)], 1),
                                  ("sheared", base + [("steps", 2000), ("vfr", 5), ("wallfreeze", D)], 1),
                                  ("frozen_np2", base + [("steps", 0), ("wallfreeze", D)], 2)], failures)
        if cells is None:
            return finish(failures)
        errors = {}
        for value in (30, -1):
            errors[value] = run(work, base + [("steps", 0), ("wallfreeze", value)], name=f"bad{value}")
    settled, frozen, sheared = cells["settled"][0], cells["frozen"][0], cells["sheared"][0]
    below = (settled["type"] != 2) & (settled["y"] < D)
    check(failures, below.sum() == NT, f"{below.sum()} mobile discs centred below {D} r after settling (one row, {NT})")
    wall = frozen["type"] == 2
    check(failures, np.array_equal(wall, (settled["type"] == 2) | below),
          f"the wall is the wall row and exactly those discs ({wall.sum()} wall discs)")
    check(failures, np.array_equal(frozen["x"][below], settled["x"][below]) and
          np.array_equal(frozen["y"][below], settled["y"][below]), "frozen where they settled, bit for bit")
    check(failures, np.array_equal(sheared["type"] == 2, wall) and
          np.array_equal(sheared["x"][wall], frozen["x"][wall]) and np.array_equal(sheared["y"][wall], frozen["y"][wall]),
          "under shear the wall, frozen discs included, does not move")
    top = sheared["type"] == 3
    check(failures, np.abs(sheared["x"][top] - frozen["x"][top]).min() > 0.5 * 5 * 2000 * 1e-4,
          "the top layer moves")
    check(failures, (cells["frozen_np2"][0]["type"] == 2).sum() == 2 * NT, "on 2 ranks: the same count of wall discs")
    rc, out = errors[30]
    check(failures, rc != 0 and "wallfreeze = 30: reaches" in out, "wallfreeze 30 reaches the top layer: an error")
    rc, out = errors[-1]
    check(failures, rc != 0 and "wallfreeze = -1: must be >= 0" in out, "wallfreeze -1: an error")
    return finish(failures)


def poured_resume(args):
    return resumes([("packing", "poured"), ("poly", 0.1)])


def wallfreeze_resume(args):
    return resumes([("jitter", 0.1), ("settle", 2000), ("wallfreeze", 2.5)])


def resumes(cell):
    """The cell (its deck variables) sheared in two chunks and resumed from the restart file of
    the first ends as the uninterrupted run, and prepares nothing again."""
    failures = []
    variables = [("NT", 9), ("steps", 2000), ("thermo", 500), ("outevery", 50), ("restartevery", 1000)] + cell
    with lammps_run.scratch() as work:
        full, resumed = os.path.join(work, "full"), os.path.join(work, "resumed")
        os.makedirs(full)
        os.makedirs(resumed)
        rc, _ = run(full, variables, name="cell", wrap=False)
        check(failures, rc == 0, "the cell runs in two chunks with restart files")
        if rc:
            return finish(failures)
        for name in ("cell.wall.dat", "cell.restart.1", "cell.restart.1.settings"):
            with open(os.path.join(full, name), "rb") as f, open(os.path.join(resumed, name), "wb") as g:
                g.write(f.read())
        rc, out = run(resumed, variables + [("resume", "cell.restart.1")], name="cell", wrap=False)
        check(failures, rc == 0, "it resumes from the restart file of step 1000")
        if rc:
            return finish(failures)
        check(failures, "in.shearcell: poured" not in out and "in.shearcell: wallfreeze" not in out
              and "in.shearcell: settled" not in out, "the resumed run does not pour, settle or freeze again")
        check(failures, read(os.path.join(full, "cell.wall.dat")) == read(os.path.join(resumed, "cell.wall.dat")),
              "wall.dat of the resumed run is the uninterrupted run's, byte for byte")
    return finish(failures)


RESTKE = 1e-4    # the deck's default restke


def rest_report(out):
    """What the deck printed about its pour and its settle: {'pour'|'settle': (at rest, steps,
    kinetic energy per disc)}, and the warnings."""
    found = {}
    for line in out.splitlines():
        m = re.match(r"in.shearcell: poured \d+ discs: at rest after (\d+) steps \(kinetic energy (\S+) per disc", line)
        if m:
            found["pour"] = (True, int(m[1]), float(m[2]))
        m = re.match(r"in.shearcell: poured \d+ discs in (\d+) steps, kinetic energy (\S+) per disc", line)
        if m:
            found["pour"] = (False, int(m[1]), float(m[2]))
        m = re.match(r"in.shearcell: settled under p = \S+: at rest after (\d+) steps \(kinetic energy (\S+) per mobile disc", line)
        if m:
            found["settle"] = (True, int(m[1]), float(m[2]))
        m = re.match(r"in.shearcell: settled under p = \S+ for (\d+) steps, kinetic energy (\S+) per mobile disc", line)
        if m:
            found["settle"] = (False, int(m[1]), float(m[2]))
    warnings = [l for l in out.splitlines() if l.startswith("WARNING: in.shearcell:")]
    return found, warnings


def ke_per_disc(out, column, what=None):
    """{step: kinetic energy per disc} from the thermo rows that have the column (the pour's
    v_kepourdisc, the settle's v_kedisc); what="Atoms": the atom counts of those rows."""
    rows = {}
    for header, values in lammps_run.thermo_rows(out):
        if column in header:
            rows[int(values[0])] = values[header.index(what or column)]
    return rows


def check_stop(failures, what, report, ke, atoms_at, cap, after):
    """The stop of a pour or a settle: at rest at a check (a multiple of 1000) later than after
    and before the cap; the printed kinetic energy is the mean of the 10 thermo values of its last
    1000 steps and below restke, the window before it (when it was a check) was not."""
    atrest, step, printed = report
    check(failures, atrest and after < step < cap and step % 1000 == 0,
          f"{what}: at rest after {step} steps (a check every 1000; after {after}, before the cap {cap})")
    window = [ke.get(step - k) for k in range(0, 1000, 100)]
    mean = sum(window) / 10 if None not in window else float("nan")
    check(failures, printed < RESTKE and abs(mean - printed) <= 5e-3 * printed,
          f"{what}: kinetic energy {printed:.3g} per disc printed, below restke {RESTKE:g}, the mean over "
          f"its last 1000 steps (thermo: {mean:.4g})")
    # the check before: its mean above restke (or, pouring, not every disc in yet: fewer atoms)
    before = [ke.get(step - 1000 - k) for k in range(0, 1000, 100)]
    if step - 1000 >= 1000 and None not in before:
        filling = atoms_at.get(step - 1000, 0) < atoms_at.get(step, 0)
        check(failures, sum(before) / 10 >= RESTKE or filling,
              f"{what}: the check before, at step {step - 1000}, was not at rest (mean {sum(before) / 10:.3g}"
              + (", not every disc in)" if filling else ")"))


def rest(args):
    failures = []
    # a settle of `short` steps leaves these cells moving (kinetic energy per disc 0.07 at 729
    # discs after 20000, the settle of poured cells before restke; 0.2 at 900 spheres after 10000)
    if args.dim == 2:
        cell, short = [("NT", 27), ("packing", "poured")], 20000
    else:
        cell, short = [("dim", 3), ("NT", 15), ("NZ", 4), ("packing", "poured")], 10000
    # thermo every 100 steps: the 10 samples of each check's mean are thermo rows
    common = cell + [("steps", 0), ("thermo", 100)]
    with lammps_run.scratch() as work:
        rc, shortout = run(work, common + [("settle", short)], name="short", wrap=False)
        check(failures, rc == 0, f"settle {short}: the run ends")
        rc2, full = run(work, common, name="full", wrap=False)
        check(failures, rc2 == 0, "the default cap: the run ends")
        small = {}
        if args.dim == 2:
            base = [("NT", 9), ("jitter", 0.1), ("steps", 0), ("thermo", 1000)]
            for name, extra in (("stop", [("settle", 50000)]), ("loose", [("settle", 50000), ("restke", 1e-2)])):
                small[name] = run(work, base + extra, name=name)
            stop = rest_report(small["stop"][1])[0].get("settle", (False, 0, 0))
            small["fixed"] = run(work, base + [("settle", stop[1]), ("restke", 0)], name="fixed")
            small["bad"] = run(work, base + [("restke", -1)], name="bad", wrap=False)
        if rc or rc2 or any(r[0] for k, r in small.items() if k != "bad"):
            return finish(failures)
        cells = {k: atoms(work, k)[0] for k in ("stop", "fixed")} if small else {}
    s_found, s_warn = rest_report(shortout)
    f_found, f_warn = rest_report(full)
    print("\n".join(l for l in full.splitlines() if l.startswith("in.shearcell:")))
    # settle `short`: the cap ends it, the cell still moving, and the deck says so
    atrest, step, ke = s_found.get("settle", (None, 0, 0.0))
    check(failures, atrest is False and step == short and ke >= RESTKE,
          f"settle {short}: ends at the cap, kinetic energy {ke:.3g} per mobile disc, not below restke {RESTKE:g}")
    check(failures, any(f"not at rest after settle = {short} steps" in w and "asked below restke = 1e-4" in w
                        for w in s_warn), f"settle {short}: the warning, naming restke")
    check(failures, ke_per_disc(shortout, "v_kedisc").get(short, 0) >= RESTKE,
          f"settle {short}: the thermo's kinetic energy per disc at step {short} is above restke too")
    # the default: the pour and the settle stop at rest, the settle later than `short`
    check(failures, not f_warn, "the default cap: no warning" + (f" ({f_warn})" if f_warn else ""))
    if "pour" in f_found:
        check_stop(failures, "the pour", f_found["pour"], ke_per_disc(full, "v_kepourdisc"),
                   ke_per_disc(full, "v_kepourdisc", "Atoms"), 500000, 0)
    else:
        check(failures, False, "the pour says it is at rest")
    check(failures, s_found.get("pour") == f_found.get("pour"), "both runs pour the same cell")
    if "settle" in f_found:
        check_stop(failures, "the settle", f_found["settle"], ke_per_disc(full, "v_kedisc"),
                   ke_per_disc(full, "v_kedisc", "Atoms"), 500000, short)
    else:
        check(failures, False, "the settle says it is at rest")
    if args.dim == 2:
        stop = rest_report(small["stop"][1])[0].get("settle", (False, 0, 0))
        loose = rest_report(small["loose"][1])[0].get("settle", (False, 0, 0))
        fixed = rest_report(small["fixed"][1])
        check(failures, stop[0] and loose[0] and loose[1] < stop[1],
              f"NT 9 jittered: at rest after {stop[1]} steps with restke 1e-4, sooner with 1e-2: {loose[1]}")
        check(failures, fixed[0].get("settle", (None,))[0] is False and fixed[0]["settle"][1] == stop[1]
              and not fixed[1], f"restke 0, settle {stop[1]}: exactly that many steps, no warning")
        check(failures, np.array_equal(by_position(cells["stop"]), by_position(cells["fixed"])),
              "the settle stopped at rest is the settle of that many steps, bit for bit")
        rc, out = small["bad"]
        check(failures, rc != 0 and "restke = -1: must be >= 0" in out, "restke -1: an error")
    return finish(failures)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("what", choices=("defaults", "jitter", "poly", "poured", "poured-resume", "wallfreeze",
                                     "wallfreeze-resume", "rest"))
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--dim", type=int, default=2)
    ap.add_argument("--poly", type=float, default=0.0)
    ap.add_argument("--old-commit")
    args = ap.parse_args()
    return {"defaults": defaults, "jitter": jitter, "poly": poly, "poured": poured,
            "poured-resume": poured_resume, "wallfreeze": wallfreeze,
            "wallfreeze-resume": wallfreeze_resume, "rest": rest}[args.what](args)


if __name__ == "__main__":
    sys.exit(main())
