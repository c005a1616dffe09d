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


def coefficient_variables(prefix, kn, gn, xt, xmu):
    """The equal-style variables prefix_kn, _gn, _xt, _gs (= xt gn) and _mu the rewritten deck
    gives both sides' coefficients from."""
    return [f"variable {prefix}_kn equal {kn}",
            f"variable {prefix}_gn equal {gn}",
            f"variable {prefix}_xt equal {xt}",
            f"variable {prefix}_gs equal v_{prefix}_xt*v_{prefix}_gn",
            f"variable {prefix}_mu equal {xmu}"]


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
    return coefficient_variables(prefix, formula(kn), f"{gn}*({meff})", xt, formula(xmu))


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
    return coefficient_variables(prefix, kn, gn, xt, xmu)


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


class Rewrite:
    """One variant's rewrite of a deck, command by command (rewrite() below): the commands
    so far in out, and what the deck has shown of itself (its pair style, walls, skin)."""

    def __init__(self, variant, deckdir, steps, thermo, meff, skin_factor, walls, meff_wall,
                 wall_friction, hooke, wall_hooke, pour, dropped):
        self.variant, self.deckdir, self.thermo, self.meff = variant, deckdir, thermo, meff
        self.skin_factor, self.walls, self.meff_wall = skin_factor, walls, meff_wall
        self.wall_friction, self.hooke, self.wall_hooke = wall_friction, hooke, wall_hooke
        self.pour, self.dropped = pour, dropped
        self.style, coeffs = STYLES["ours" if variant == "ours" else "granular"]
        self.coeffs = coeffs.format(**(ULP if variant == "granular-ulp" else EXACT))
        self.out = ["plugin load grancohesiveplugin.so"] if variant == "ours" else []
        self.hybrid = self.granular = self.replaced = self.skin = False
        self.left, self.nwalls = steps, 0

    def add(self, cmd):
        """Rewrite one command into out; False once the runs have all their steps."""
        words = cmd.split()
        name = words[0]
        if name in DROP:
            return True
        if name in FILE_ARG and len(words) > FILE_ARG[name]:
            self.out.append(self.deck_file(words, FILE_ARG[name]))
        elif name == "pair_style":
            self.pair_style(words, cmd)
        elif name == "pair_coeff" and self.replaced:
            self.pair_coeff(words, cmd)
        elif self.walls and name == "fix" and len(words) > 4 and words[3] in WALL_FIXES:
            self.out += wall_fix(words, self.variant, self.meff_wall or f"2*({self.meff})",
                                 self.wall_friction, self.wall_hooke, self.dropped)
            self.nwalls += 1
        elif self.pour is not None and name == "fix" and len(words) > 4 and words[3] == "pour":
            words[4] = str(self.pour)
            self.out.append(" ".join(words))
        elif name == "neighbor" and self.variant == "granular-skin":
            self.out.append(f"neighbor $({self.skin_factor}*{formula(words[1])}) "
                            f"{' '.join(words[2:])}")
            self.skin = True
        elif name == "thermo":
            self.out.append(f"thermo {self.thermo}")
        elif name == "thermo_style":
            self.thermo_style(words, cmd)
        elif name == "run":
            return self.run(words)
        else:
            self.out.append(cmd)
        return True

    def deck_file(self, words, at):
        """The command with its file argument (words[at]) in the deck's folder, if there."""
        path = os.path.join(self.deckdir, words[at])
        if os.path.exists(path):
            words[at] = path
        return " ".join(words)

    def pair_style(self, words, cmd):
        """The deck's granular pair style (also as hybrid's one sub-style) replaced: the
        mapped coefficients' variables, and the variant's pair style."""
        self.hybrid = words[1] == "hybrid"
        gran = words[2:] if self.hybrid else words[1:]
        # six arguments and limit_damping: anything more is another sub-style of hybrid
        if len(gran) > 8 or (len(gran) == 8 and gran[7] != "limit_damping"):
            raise SystemExit(f"peer_decks.py: more than one granular pair style: {cmd}")
        if gran[0] == "granular":
            # its models (hertz/material, jkr, mindlin, rolling, twisting, ...) have no
            # classic numbers to map: the Hookean law with the coefficients given
            if self.hybrid or self.hooke is None:
                raise SystemExit(f"peer_decks.py: {cmd}: pair_style granular needs --hooke"
                                 + (", and not under hybrid" if self.hybrid else ""))
            self.out += hooke_mapping(self.hooke)
        else:
            self.out += mapping(gran[0], gran[1:], self.meff)
        self.granular = gran[0] == "granular"
        self.out.append(f"pair_style hybrid {self.style}" if self.hybrid
                        else f"pair_style {self.style}")
        self.replaced = True

    def pair_coeff(self, words, cmd):
        """A pair_coeff line of the replaced style, with the variant's coefficients (the
        granular models it had go to dropped)."""
        if self.granular and self.dropped is not None:
            self.dropped.append(cmd)
        if self.hybrid:
            self.out.append(f"pair_coeff {words[1]} {words[2]} {self.style} {self.coeffs}")
        else:
            self.out.append(f"pair_coeff {words[1]} {words[2]} {self.coeffs}")

    def thermo_style(self, words, cmd):
        """The deck's thermo_style custom with the driver's columns, and 15 digits."""
        if words[1] != "custom":
            raise SystemExit(f"peer_decks.py: thermo_style {words[1]}: only custom is rewritten")
        self.out += EXTRA
        self.out.append(cmd + " " + " ".join(EXTRA_COLUMNS))
        self.out.append("thermo_modify format float %.15g")

    def run(self, words):
        """A run cut to the steps left; False when none are left."""
        n = min(int(words[1]), self.left)
        self.left -= n
        self.out.append(f"run {n}" + (" " + " ".join(words[2:]) if len(words) > 2 else ""))
        return self.left != 0

    def check_replaced(self):
        """The deck had what this variant replaces: a granular pair style, with --walls a
        wall fix, for granular-skin a neighbor skin."""
        if not self.replaced:
            raise SystemExit("peer_decks.py: the deck has no granular pair_style to replace")
        if self.walls and not self.nwalls:
            raise SystemExit("peer_decks.py: --walls, but the deck has no fix wall/gran(/region) in the run")
        if self.variant == "granular-skin" and not self.skin:
            raise SystemExit("peer_decks.py: the deck sets no neighbor skin to change")


def rewrite(cmds, variant, deckdir, steps, thermo, meff, skin_factor, walls=False,
            meff_wall=None, wall_friction=False, hooke=None, wall_hooke=None, pour=None,
            dropped=None):
    """The deck's commands for one variant (ours, granular, granular-skin, granular-ulp);
    with walls, its fix wall/gran and wall/gran/region lines too.  A pair_style granular
    takes the Hookean coefficients hooke (KN, GAMMAN, XT, MU formulas), its walls with
    granular models wall_hooke; each fix pour inserts pour particles (None: the deck's
    number).  The granular models left out are listed in dropped."""
    deck = Rewrite(variant, deckdir, steps, thermo, meff, skin_factor, walls, meff_wall,
                   wall_friction, hooke, wall_hooke, pour, dropped)
    for cmd in cmds:
        if not deck.add(cmd):
            break
    deck.check_replaced()
    return "\n".join(deck.out) + "\n"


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


def parse_args():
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
    return ap.parse_args()


def run_variant(args, deck, cmds, variant):
    """The deck rewritten for one variant and run in its own folder: the exit code, the
    output, the folder and the granular models left out."""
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
    return rc, out, work, dropped


def run_variants(args, deck, cmds):
    """Every variant run to its end: the failures, each variant's thermo rows by step, and
    the granular models left out (of the last variant's deck)."""
    failures, tables = [], {}
    for variant in VARIANTS:
        rc, out, work, dropped = run_variant(args, deck, cmds, variant)
        if rc != 0 or "Total wall time" not in out:
            print(out[-3000:])
            failures.append(f"{variant} failed (exit code {rc}); deck and log in {work}")
        else:
            tables[variant] = by_step(thermo_rows(out))
    return failures, tables, dropped


def print_differences(tables, steps, others, ignore):
    """Each row's largest relative difference against granular, for every other variant:
    printed as a table (with granular's contacts), returned as a list per variant."""
    ref = tables["granular"]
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
    return diffs


def before_chaos(ref, steps, diffs, rtol):
    """The chaos step (the yardsticks' first row beyond rtol) and the rows before it: each
    variant's first row beyond rtol, the number of rows before chaos, each variant's
    largest difference on them, and those of them with contacts."""
    first = {v: next((steps[k] for k, d in enumerate(diffs[v]) if d > rtol), None)
             for v in diffs}
    yardsticks = [first[v] for v in YARDSTICKS if first[v] is not None]
    chaos = min(yardsticks) if yardsticks else None
    n_before = len([s for s in steps if chaos is None or s < chaos])
    worst = {v: max(diffs[v][:n_before], default=0.0) for v in diffs}
    touching = [s for s in steps[:n_before] if ref[s].get(CONTACTS, 0.0) > 0]
    return first, chaos, n_before, worst, touching


def step_text(step, steps):
    return f"step {step}" if step is not None else f"none within {steps[-1]} steps"


def check_ours(args, steps, first, chaos, n_before, worst, touching):
    """Print where each variant leaves rtol and what was compared before the chaos step;
    the failures: ours beyond rtol_ours before it, or no contacts in those rows."""
    def at(step):
        return step_text(step, steps)

    print(f"beyond {args.rtol:g} first: granular with skin x{args.skin_factor:g} "
          f"{at(first['granular-skin'])}, granular with coefficients + 1 ulp "
          f"{at(first['granular-ulp'])}, "
          f"ours {at(first['ours'])}")
    print(f"chaos: {at(chaos)}; before it {n_before} rows ({len(touching)} with contacts), largest "
          "relative difference " + ", ".join(f"{v} {worst[v]:.3e}" for v in worst))
    failures = []
    if worst["ours"] > args.rtol_ours:
        failures.append(f"ours differs from granular by {worst['ours']:.3e} (> {args.rtol_ours:g}) "
                        f"before the chaos step ({at(chaos)}); first beyond {args.rtol:g} at "
                        f"{at(first['ours'])}")
    if not touching:
        failures.append("no atoms in contact before the chaos step: the comparison shows nothing")
    return failures


def write_summary(args, deck, ref, steps, diffs, dropped, first, chaos, n_before, worst, touching):
    summary = {"deck": os.path.basename(deck), "np": args.np, "steps": steps[-1],
               "thermo_rows": len(steps), "rtol": args.rtol, "rtol_ours": args.rtol_ours,
               "chaos_step": chaos,
               "first_beyond": first, "rows_compared": n_before,
               "rows_with_contacts": len(touching), "worst_before_chaos": worst,
               "worst_all_rows": {v: max(diffs[v]) for v in diffs},
               "atoms_end": ref[steps[-1]].get("Atoms"),
               "walls": ("ours, " + ("with" if args.wall_friction else "without") + " friction")
               if args.walls else "the deck's",
               "granular_models_replaced": dropped}
    with open(os.path.join(args.workdir, "summary.json"), "w") as f:
        json.dump(summary, f, indent=1)


def main():
    args = parse_args()
    deck = os.path.abspath(args.deck)
    with open(deck) as f:
        cmds = commands(f.read())
    failures, tables, dropped = run_variants(args, deck, cmds)
    if failures:
        return finish(failures)

    ignore = {"Step", "CPU", CONTACTS} | set(args.ignore)
    ref = tables["granular"]
    steps = sorted(ref)
    others = [v for v in VARIANTS if v != "granular"]
    if any(sorted(tables[v]) != steps for v in others):
        return finish(["thermo steps differ: " + ", ".join(f"{v} {len(tables[v])} rows"
                                                           for v in VARIANTS)])
    diffs = print_differences(tables, steps, others, ignore)
    found = before_chaos(ref, steps, diffs, args.rtol)
    failures = check_ours(args, steps, *found)
    write_summary(args, deck, ref, steps, diffs, dropped, *found)
    return finish(failures)


if __name__ == "__main__":
    sys.exit(main())
