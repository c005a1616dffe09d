#!/usr/bin/env python3
"""Run one of LAMMPS's own granular example decks with gran/hooke/cohesive and with
pair_style granular in place of its pair style, and compare their thermo output
(tests/peer.cmake, doc/crosscheck.md "Peer decks").

  peer_decks.py DECK --workdir DIR [--np N] [--steps N] [--thermo N] [--meff EXPR]
                [--skin-factor F] [--rtol R] [--rtol-ours R2] [--ignore COLUMN ...]
                [--var NAME VALUE ...] [--walls [--meff-wall EXPR] [--wall-friction]]
                [--hooke KN GAMMAN XT MU [--wall-hooke KN GAMMAN XT MU]] [--pour N]

The deck's pair style (gran/hooke, gran/hooke/history or gran/hertz/history, also as the one
sub-style of pair_style hybrid; or granular, with --hooke, below) is replaced in four runs:
  ours          pair_style gran/hooke/cohesive (after plugin load)
                pair_coeff * * kn K gamman G gammas S mu M   (range 0)
  granular      pair_style granular
                pair_coeff * * hooke K G damping velocity tangential linear_nohistory S/G M
  granular-skin granular with the neighbor skin times F (default 1.5): every sum over
                several contacts in another order
  granular-ulp  granular with K, G, S/G and M each one unit in the last place (or two) up:
                every contact force rounded differently, as ours rounds it differently
K and M are the deck's kn and xmu; G and S its gamman and gammat (NULL: gamman/2, as those
styles default it) times EXPR, a LAMMPS equal-style formula (default 1): those styles scale
their dashpots by the pair's effective mass, ours and `damping velocity` do not, so EXPR is
the effective mass of the deck's typical pair.  The deck's insertion (fix pour, fix deposit)
stays as it is, and every run starts from the deck's empty box.  Its walls (fix wall/gran,
wall/gran/region) stay as they are, unless --walls: then their classic styles (hooke,
hooke/history, hertz/history) are replaced as the pair is, in every run:
  ours          fix ID G wall/gran/cohesive kn K gamman G [gammas S mu M] <wall args>
                (wall/gran/region: wall/gran/cohesive/region ... region RID)
  granular      fix ID G wall/gran granular hooke K G tangential linear_nohistory S/G M
                damping velocity <wall args>   (wall/gran/region likewise)
with the wall's own coefficients mapped as the pair's, but for the effective mass: a wall
contact's is the particle's mass m, not m/2, so the wall's dashpots are scaled by
--meff-wall (default 2*(EXPR), the mass of the particle of the deck's typical size).  The
wall's friction is off in both (gammas, mu, xt all 0) unless --wall-friction: LAMMPS's wall
puts the tangential force's torque at the lever R_i, ours at R_i + gap/2 (the pair's rule,
R_i - overlap/2 in contact), so with friction the two differ by the law, not by round-off,
from the first sliding wall contact on; --wall-friction measures that (summary.json), and
the check below then fails by design.
A deck with pair_style granular (examples/granular: hertz/material, jkr, mindlin, rolling,
twisting ...) has no classic numbers to map: --hooke gives the Hookean law's kn, gamman, xt
and mu (LAMMPS equal-style formulas; gammas = xt gamman), the same for every pair_coeff line
of the deck, and --wall-hooke those of its fix wall/gran(/region) granular lines (with
--walls; friction off as above unless --wall-friction); the models left out are listed in
summary.json (granular_models_replaced).  --pour N makes each fix pour insert N particles
instead of the deck's number.  Dumps go; the runs are cut to N steps in all (--steps; the
rest of the deck is dropped); thermo every --thermo steps, with 15 digits, and three
columns more: c_peer_ke and c_peer_rot (translational and rotational kinetic energy; the
funnel's `ke` is -0 all along its first run, its temperature having counted the degrees of
freedom of the empty box) and c_peer_contacts (compute contact/atom summed: twice the
touching pairs).

The difference of two thermo rows is the largest over the columns (but Step, CPU,
c_peer_contacts and --ignore) of |a - b| / max(|a|, |b|).  The chaos step is the first row
where granular-skin or granular-ulp differs from granular by more than --rtol (1e-8).  On
every row before it (all rows if there is none) ours must agree with granular within
--rtol-ours (1e-6: ours rounds every contact force differently from granular by a few units
in the last place, granular-ulp by one or two, so ours may run a row or two of growth ahead
of the yardsticks, which grow about tenfold per 100 steps once particles collide: in the box
deck of LAMMPS 4 Jul 2026 ours has 1.9e-8 at step 1100 where granular-ulp has 3.8e-9, and
1.5e-5 at step 1400 where it has 1.3e-7; a threshold of 1e-6 for the chaos step let that
row in), and at
least one of those rows must have contacts (c_peer_contacts of granular), so that the
comparison covers collisions.

Every file goes under DIR (one folder per run); DIR/summary.json holds the numbers.
"""
import argparse
import json
import os
import re
import sys

from grancohesive.lammps_run import by_step, thermo_rows
from run_deck import finish, run

GRAN_STYLES = ("gran/hooke", "gran/hooke/history", "gran/hertz/history")
DROP = ("dump", "dump_modify", "undump", "write_dump", "restart", "write_restart")
FILE_ARG = {"molecule": 2, "read_data": 1, "read_restart": 1, "include": 1}
# the thermo columns the driver adds to the deck's own
CONTACTS = "c_peer_contacts"
EXTRA = ["compute peer_ke all ke", "compute peer_rot all erotate/sphere",
         "compute peer_contact_atom all contact/atom",
         "compute peer_contacts all reduce sum c_peer_contact_atom"]
EXTRA_COLUMNS = ["c_peer_ke", "c_peer_rot", CONTACTS]


def commands(text):
    """The deck as a list of commands: comments stripped, continuation lines (&) joined."""
    out, pending = [], ""
    for line in text.splitlines():
        # a '#' outside quotes starts a comment
        quote, cut = None, len(line)
        for i, ch in enumerate(line):
            if ch in "\"'":
                quote = None if quote == ch else (quote or ch)
            elif ch == "#" and quote is None:
                cut = i
                break
        line = line[:cut].rstrip()
        if line.endswith("&"):
            pending += line[:-1] + " "
            continue
        line = pending + line
        pending = ""
        if line.strip():
            out.append(" ".join(line.split()))
    if pending.strip():
        out.append(" ".join(pending.split()))
    return out


def formula(token):
    """A deck token (a number, ${name} or $x) as a term of an equal-style formula."""
    token = re.sub(r"\$\{(\w+)\}", r"v_\1", token)
    return "(" + re.sub(r"\$([A-Za-z0-9_])", r"v_\1", token) + ")"


def mapping(style, args, meff, prefix="peer", friction=True, what="pair_style"):
    """Variable definitions (prefix_kn, _gn, _xt, _gs, _mu) for the mapped coefficients of a
    gran/* pair style line, or of a wall/gran(/region) fix's classic style (what); without
    friction the tangential terms are 0 (xt, gammas and mu)."""
    if style not in GRAN_STYLES or len(args) < 6:
        raise SystemExit(f"peer_decks.py: cannot map {what} {style} {' '.join(args)}")
    kn, _kt, gamman, gammat, xmu = args[:5]
    gn = formula(gamman)
    # the ratio first, so that granular's xt * gamman is ours' gammas to the last bit
    xt = "0.5" if gammat == "NULL" else f"{formula(gammat)}/{gn}"
    if not friction:
        xt, xmu = "0", "0"
    return [f"variable {prefix}_kn equal {formula(kn)}",
            f"variable {prefix}_gn equal {gn}*({meff})",
            f"variable {prefix}_xt equal {xt}",
            f"variable {prefix}_gs equal v_{prefix}_xt*v_{prefix}_gn",
            f"variable {prefix}_mu equal {formula(xmu)}"]


WALL_FIXES = ("wall/gran", "wall/gran/region")
# the first word of a wall fix's geometry, after its contact model
WALL_STYLES = ("region", "xplane", "yplane", "zplane", "zcylinder")


def hooke_mapping(hooke, prefix="peer", friction=True):
    """Variable definitions (prefix_kn, _gn, _xt, _gs, _mu) for the Hookean coefficients
    given as formulas (KN, GAMMAN, XT, MU: --hooke, --wall-hooke), for a deck whose
    pair_style granular or fix wall/gran(/region) granular has no classic numbers to map;
    without friction the tangential terms are 0."""
    kn, gn, xt, xmu = (f"({h})" for h in hooke)
    if not friction:
        xt, xmu = "0", "0"
    return [f"variable {prefix}_kn equal {kn}",
            f"variable {prefix}_gn equal {gn}",
            f"variable {prefix}_xt equal {xt}",
            f"variable {prefix}_gs equal v_{prefix}_xt*v_{prefix}_gn",
            f"variable {prefix}_mu equal {xmu}"]


def wall_fix(words, variant, meff_wall, friction, wall_hooke=None, dropped=None):
    """A deck's fix wall/gran or wall/gran/region line (words) with its classic style
    replaced (or its granular models, by the Hookean coefficients wall_hooke): variable
    definitions and the new fix command; the granular models left out go to dropped"""
    fid, group, fstyle, gstyle = words[1:5]
    prefix = "peer_w_" + re.sub(r"\W", "_", fid)
    if gstyle == "granular":
        at = next((k for k in range(5, len(words)) if words[k] in WALL_STYLES), None)
        if wall_hooke is None or at is None:
            raise SystemExit(f"peer_decks.py: cannot map fix {' '.join(words[1:])}"
                             + ("" if wall_hooke else ": a granular wall needs --wall-hooke"))
        if dropped is not None:
            dropped.append(f"fix {fid}: " + " ".join(words[5:at]))
        out = hooke_mapping(wall_hooke, prefix, friction)
        rest = words[at:]
    else:
        coeffs = words[5:11]
        rest = words[11:]
        if len(coeffs) < 6:
            raise SystemExit(f"peer_decks.py: cannot map fix {' '.join(words[1:])}")
        if rest and rest[0] == "limit_damping":
            rest = rest[1:]
        out = mapping("gran/" + gstyle, coeffs, meff_wall, prefix, friction, f"fix {fid} {fstyle}")
    vals = {key: (f"$(v_{prefix}_{key}*(1+2.220446049250313e-16))" if variant == "granular-ulp"
                  else f"$(v_{prefix}_{key})") for key in ("kn", "gn", "gs", "xt", "mu")}
    if variant == "ours":
        law = "kn {kn} gamman {gn}" + (" gammas {gs} mu {mu}" if friction else "")
        out.append(f"fix {fid} {group} {fstyle.replace('wall/gran', 'wall/gran/cohesive')} "
                   + law.format(**vals) + " " + " ".join(rest))
    else:
        out.append(f"fix {fid} {group} {fstyle} granular hooke {vals['kn']} {vals['gn']} "
                   f"tangential linear_nohistory {vals['xt']} {vals['mu']} damping velocity "
                   + " ".join(rest))
    return out


# each run's pair style and pair_coeff arguments.  $(v_x) gives the mapped values to the last
# bit (${x} would round them to 15 digits); granular-ulp takes each one unit in the last place
# (or two) up: the same law with its coefficients rounded the other way
STYLES = {
    "ours": ("gran/hooke/cohesive", "kn {kn} gamman {gn} gammas {gs} mu {mu}"),
    "granular": ("granular", "hooke {kn} {gn} damping velocity tangential linear_nohistory {xt} {mu}"),
}
EXACT = {key: f"$(v_peer_{key})" for key in ("kn", "gn", "gs", "xt", "mu")}
ULP = {key: f"$(v_peer_{key}*(1+2.220446049250313e-16))" for key in EXACT}
VARIANTS = ["ours", "granular", "granular-skin", "granular-ulp"]
YARDSTICKS = ["granular-skin", "granular-ulp"]


def rewrite(cmds, variant, deckdir, steps, thermo, meff, skin_factor, walls=False,
            meff_wall=None, wall_friction=False, hooke=None, wall_hooke=None, pour=None,
            dropped=None):
    """The deck's commands for one variant (ours, granular, granular-skin, granular-ulp);
    with walls, its fix wall/gran and wall/gran/region lines too.  A pair_style granular
    takes the Hookean coefficients hooke (KN, GAMMAN, XT, MU formulas), its walls with
    granular models wall_hooke; each fix pour inserts pour particles (None: the deck's
    number).  The granular models left out are listed in dropped."""
    style, coeffs = STYLES["ours" if variant == "ours" else "granular"]
    coeffs = coeffs.format(**(ULP if variant == "granular-ulp" else EXACT))
    out = ["plugin load grancohesiveplugin.so"] if variant == "ours" else []
    hybrid, granular, left, replaced, skin, nwalls = False, False, steps, False, False, 0
    for cmd in cmds:
        words = cmd.split()
        name = words[0]
        if name in DROP:
            continue
        if name in FILE_ARG and len(words) > FILE_ARG[name]:
            path = os.path.join(deckdir, words[FILE_ARG[name]])
            if os.path.exists(path):
                words[FILE_ARG[name]] = path
            cmd = " ".join(words)
        if name == "pair_style":
            hybrid = words[1] == "hybrid"
            gran = words[2:] if hybrid else words[1:]
            # six arguments and limit_damping: anything more is another sub-style of hybrid
            if len(gran) > 8 or (len(gran) == 8 and gran[7] != "limit_damping"):
                raise SystemExit(f"peer_decks.py: more than one granular pair style: {cmd}")
            if gran[0] == "granular":
                # its models (hertz/material, jkr, mindlin, rolling, twisting, ...) have no
                # classic numbers to map: the Hookean law with the coefficients given
                if hybrid or hooke is None:
                    raise SystemExit(f"peer_decks.py: {cmd}: pair_style granular needs --hooke"
                                     + (", and not under hybrid" if hybrid else ""))
                out += hooke_mapping(hooke)
            else:
                out += mapping(gran[0], gran[1:], meff)
            granular = gran[0] == "granular"
            out.append(f"pair_style hybrid {style}" if hybrid else f"pair_style {style}")
            replaced = True
            continue
        if name == "pair_coeff" and replaced:
            if granular and dropped is not None:
                dropped.append(cmd)
            if hybrid:
                out.append(f"pair_coeff {words[1]} {words[2]} {style} {coeffs}")
            else:
                out.append(f"pair_coeff {words[1]} {words[2]} {coeffs}")
            continue
        if walls and name == "fix" and len(words) > 4 and words[3] in WALL_FIXES:
            out += wall_fix(words, variant, meff_wall or f"2*({meff})", wall_friction,
                            wall_hooke, dropped)
            nwalls += 1
            continue
        if pour is not None and name == "fix" and len(words) > 4 and words[3] == "pour":
            words[4] = str(pour)
            cmd = " ".join(words)
        if name == "neighbor" and variant == "granular-skin":
            out.append(f"neighbor $({skin_factor}*{formula(words[1])}) {' '.join(words[2:])}")
            skin = True
            continue
        if name == "thermo":
            out.append(f"thermo {thermo}")
            continue
        if name == "thermo_style":
            if words[1] != "custom":
                raise SystemExit(f"peer_decks.py: thermo_style {words[1]}: only custom is rewritten")
            out += EXTRA
            out.append(cmd + " " + " ".join(EXTRA_COLUMNS))
            out.append("thermo_modify format float %.15g")
            continue
        if name == "run":
            n = min(int(words[1]), left)
            left -= n
            out.append(f"run {n}" + (" " + " ".join(words[2:]) if len(words) > 2 else ""))
            if left == 0:
                break
            continue
        out.append(cmd)
    if not replaced:
        raise SystemExit("peer_decks.py: the deck has no granular pair_style to replace")
    if walls and not nwalls:
        raise SystemExit("peer_decks.py: --walls, but the deck has no fix wall/gran(/region) in the run")
    if variant == "granular-skin" and not skin:
        raise SystemExit("peer_decks.py: the deck sets no neighbor skin to change")
    return "\n".join(out) + "\n"


def row_diff(a, b, ignore):
    """The largest relative difference over the columns of two thermo rows (dicts)."""
    worst, col = 0.0, None
    for key, x in a.items():
        if key in ignore or key not in b:
            continue
        y = b[key]
        d = abs(x - y) / max(abs(x), abs(y)) if x != y else 0.0
        if d > worst:
            worst, col = d, key
    return worst, col


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("deck")
    ap.add_argument("--workdir", required=True)
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--steps", type=int, default=5000)
    ap.add_argument("--thermo", type=int, default=100)
    ap.add_argument("--meff", default="1")
    ap.add_argument("--skin-factor", type=float, default=1.5)
    ap.add_argument("--rtol", type=float, default=1e-8)
    ap.add_argument("--rtol-ours", type=float, default=1e-6)
    ap.add_argument("--ignore", action="append", default=[])
    ap.add_argument("--var", nargs=2, action="append", default=[])
    ap.add_argument("--walls", action="store_true")
    ap.add_argument("--meff-wall")
    ap.add_argument("--wall-friction", action="store_true")
    ap.add_argument("--hooke", nargs=4, metavar=("KN", "GAMMAN", "XT", "MU"))
    ap.add_argument("--wall-hooke", nargs=4, metavar=("KN", "GAMMAN", "XT", "MU"))
    ap.add_argument("--pour", type=int)
    args = ap.parse_args()

    deck = os.path.abspath(args.deck)
    with open(deck) as f:
        cmds = commands(f.read())
    failures, tables = [], {}
    for variant in VARIANTS:
        work = os.path.join(os.path.abspath(args.workdir), variant)
        os.makedirs(work, exist_ok=True)
        dropped = []
        text = rewrite(cmds, variant, os.path.dirname(deck), args.steps, args.thermo, args.meff,
                       args.skin_factor, args.walls, args.meff_wall, args.wall_friction,
                       args.hooke, args.wall_hooke, args.pour, dropped)
        path = os.path.join(work, "in." + os.path.basename(deck).removeprefix("in.") + "." + variant)
        with open(path, "w") as f:
            f.write(text)
        rc, out = run(path, args.np, args.var, work)
        if rc != 0 or "Total wall time" not in out:
            print(out[-3000:])
            failures.append(f"{variant} failed (exit code {rc}); deck and log in {work}")
        else:
            tables[variant] = by_step(thermo_rows(out))
    if failures:
        return finish(failures)

    ignore = {"Step", "CPU", CONTACTS} | set(args.ignore)
    ref = tables["granular"]
    steps = sorted(ref)
    others = [v for v in VARIANTS if v != "granular"]
    if any(sorted(tables[v]) != steps for v in others):
        return finish(["thermo steps differ: " + ", ".join(f"{v} {len(tables[v])} rows"
                                                           for v in VARIANTS)])
    print(f"{'step':>8} {'contacts':>9}" + "".join(f" {v:>24}" for v in others))
    print(" " * 18 + "   (largest relative difference against granular, and its column)")
    diffs = {v: [] for v in others}
    for step in steps:
        line = f"{step:8d} {ref[step].get(CONTACTS, 0.0):9.4g}"
        for v in others:
            d, col = row_diff(tables[v][step], ref[step], ignore)
            diffs[v].append(d)
            line += f" {d:9.2e} {col or '':>14}"
        print(line)

    def first_beyond(v):
        return next((steps[k] for k, d in enumerate(diffs[v]) if d > args.rtol), None)

    first = {v: first_beyond(v) for v in others}
    yardsticks = [first[v] for v in YARDSTICKS if first[v] is not None]
    chaos = min(yardsticks) if yardsticks else None
    n_before = len([s for s in steps if chaos is None or s < chaos])
    worst = {v: max(diffs[v][:n_before], default=0.0) for v in others}
    touching = [s for s in steps[:n_before] if ref[s].get(CONTACTS, 0.0) > 0]

    def at(step):
        return f"step {step}" if step is not None else f"none within {steps[-1]} steps"

    print(f"beyond {args.rtol:g} first: granular with skin x{args.skin_factor:g} "
          f"{at(first['granular-skin'])}, granular with coefficients + 1 ulp "
          f"{at(first['granular-ulp'])}, "
          f"ours {at(first['ours'])}")
    print(f"chaos: {at(chaos)}; before it {n_before} rows ({len(touching)} with contacts), largest "
          "relative difference " + ", ".join(f"{v} {worst[v]:.3e}" for v in others))
    if worst["ours"] > args.rtol_ours:
        failures.append(f"ours differs from granular by {worst['ours']:.3e} (> {args.rtol_ours:g}) "
                        f"before the chaos step ({at(chaos)}); first beyond {args.rtol:g} at "
                        f"{at(first['ours'])}")
    if not touching:
        failures.append("no atoms in contact before the chaos step: the comparison shows nothing")
    summary = {"deck": os.path.basename(deck), "np": args.np, "steps": steps[-1],
               "thermo_rows": len(steps), "rtol": args.rtol, "rtol_ours": args.rtol_ours,
               "chaos_step": chaos,
               "first_beyond": first, "rows_compared": n_before,
               "rows_with_contacts": len(touching), "worst_before_chaos": worst,
               "worst_all_rows": {v: max(diffs[v]) for v in others},
               "atoms_end": ref[steps[-1]].get("Atoms"),
               "walls": ("ours, " + ("with" if args.wall_friction else "without") + " friction")
               if args.walls else "the deck's",
               "granular_models_replaced": dropped}
    with open(os.path.join(args.workdir, "summary.json"), "w") as f:
        json.dump(summary, f, indent=1)
    return finish(failures)


if __name__ == "__main__":
    sys.exit(main())
