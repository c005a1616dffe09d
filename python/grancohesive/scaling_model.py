"""The scaling model of the 3D shear cell (doc/scaling.md): `tools/scaling model` runs main().

Inputs: the counts CSV of `tools/scaling measure` (1 to 64 ranks, oversubscribed: counts
only), the timed CSV (1 and 2 ranks, CPU times) and, if there, the pack3d CSV (the check
against doc/performance.md's quiet 2-rank run).  Output: the tables (markdown) and figures of
doc/scaling.md.  numpy for the model; matplotlib only for the figures.

time per step on P ranks (the slowest rank sets the pace), n = N / P atoms per rank:

  t(P) = compute(n_max)                                everything but Comm on one rank holding
                                                       n atoms, measured (1-rank runs of cells
                                                       of 720 to 1e6 spheres, interpolated)
       + ghost(n) G                                    packing and unpacking the ghosts (the
                                                       1-rank runs' Comm per self-copied ghost)
       + m alpha + 1.6 ceil(log2 P) alpha              latency: 6 forward + 6 reverse swaps,
                                                       1.6 small allreduces per step
       + (72 + 48) B G_link / beta                     bytes: x, v, omega forward, f, torque back

G: ghosts of the slowest rank, counted on the lattice the deck builds and the grid LAMMPS
picks (the counts of every measured run agree exactly); the surface law G = a n^(2/3) + b
fitted to the measured counts is reported beside it.  G_link: the ghosts that cross the
network: the R ranks of a node share one link, which carries the halo of their block of
sub-domains: R ranks consecutive in LAMMPS's default map cart (z fastest, then y), or a
compact block (`processors * * * grid twolevel R * * *`) as the variant.
On one node (P <= R) the messages go through shared memory: alpha_shm, beta_shm.  Weak
scaling: cubic sub-domains of n atoms, ghosts from the shell law with the rc that fits the
lattice counts of the slowest ranks.
"""
import csv
import math
import os

import numpy as np

# ---- what LAMMPS sends (atom_style sphere, comm_modify vel yes, newton on) -------------------
# atom_vec_sphere.cpp: fields_comm = {} (radvary 0), fields_comm_vel = {omega},
# fields_reverse = {torque}, fields_border_vel = {radius, rmass, omega};
# atom_vec.cpp setup_fields(): size_forward = 3 (x), size_velocity = 3 (v) + 3 (omega),
# size_reverse = 3 (f) + 3 (torque), size_border = 6 (x, tag, type, mask) + 2;
# comm.cpp init(): with ghost_velocity size_forward += size_velocity, size_border += size_velocity
FORWARD_DOUBLES = 3 + 3 + 3        # x, v, omega: 72 bytes per ghost per step
REVERSE_DOUBLES = 3 + 3            # f, torque: 48 bytes per ghost per step
BORDER_DOUBLES = 6 + 2 + 6         # on a rebuild: 112 bytes per ghost
BYTES_PER_GHOST = 8 * (FORWARD_DOUBLES + REVERSE_DOUBLES)   # 120
SWAPS = 12                          # 3D, cutoff < subdomain: 2 swaps per dimension, each way
# allreduces per step: the neighbour check (neigh_modify every 1 check yes, neighbor.cpp) each
# step; the deck's fix ave/time every 10 steps: compute reduce of fwall (2 values, one
# MPI_Allreduce each), vslab and ytop (ave: the sum and the group count): 6 per 10 steps
COLLECTIVES = 1.0 + 0.6

NETWORKS = {   # assumptions, not measurements
    "InfiniBand HDR": {"alpha": 1.5e-6, "beta": 20e9},
    "10 GbE": {"alpha": 20e-6, "beta": 1e9},
}
SHM = {"alpha": 0.5e-6, "beta": 5e9}    # on one node: shared memory (assumption)
RANKS_PER_NODE = 32                     # examples/shearcell/slurm.sh: --ntasks-per-node=32
MAPPING = "cart"                        # the decks set no processors command: LAMMPS's default
# doc/performance.md, "Same physics" table, 3D 32000 spheres, quiet machine (load 0.70): the
# whole loop and Pair, CPU ns per atom-step on 1 rank; on 2 ranks the wall time of the run and
# Pair CPU (time per rank over all N atoms)
QUIET_PACK3D = {"run1": 174.0e-9, "pair1": 142.9e-9, "wall2": 96.8e-9, "pair2": 72.8e-9}
RANKS = [1, 2, 4, 8, 16, 32, 64, 128, 256, 512, 1024]
CELLS = [("47x32", 72192, "slurm.sh default (NT 47, NZ 32)"),
         ("71x64", 327168, "slurm.sh example (NT 71, NZ 64)"),
         ("100x100", 1010000, "1e6 (NT 100, NZ 100)")]
WEAK = [500, 2000, 10000, 50000]


def read(path):
    if not path or not os.path.exists(path):
        return []
    with open(path, newline="") as fh:
        rows = list(csv.DictReader(fh))
    out = []
    for r in rows:
        d = {}
        for k, v in r.items():
            try:
                d[k] = float(v)
            except (TypeError, ValueError):
                d[k] = v
        out.append(d)
    return out


# ---- the lattice of in.shearcell (dim 3, perfect lattice): exact ghost counts -------------
def lattice_counts(nt, nz, grid, rc):
    """per-rank (nlocal, nghost) of the cell NT x NZ on LAMMPS's grid (px, py, pz) with ghost
    cutoff rc, counted on the lattice the deck creates: rows m = 0..NT at y = sqrt(3) m, x =
    2 i + (m odd), z = 2 k; box x [-0.5, 2 NT - 0.5) periodic, y [-sqrt(3)/2, (NT + 1/2)
    sqrt(3)] not periodic (ghosts only across inner faces), z [-1, 2 NZ - 1) periodic."""
    rowh = math.sqrt(3.0)
    x0, lx = -0.5, 2.0 * nt
    y0, ly = -0.5 * rowh, (nt + 1.0) * rowh
    z0, lz = -1.0, 2.0 * nz
    px, py, pz = grid
    rows = np.arange(nt + 1)

    def count_periodic(a, b, off, closed_hi):
        # integers i with a <= 2 i + off < b (or <= b), on the unwrapped periodic lattice
        lo = math.ceil((a - off) / 2.0 - 1e-12)
        hi = (math.floor((b - off) / 2.0 + 1e-12) if closed_hi
              else math.ceil((b - off) / 2.0 - 1e-12) - 1)
        return max(0, hi - lo + 1)

    out = []
    for i in range(px):
        xa, xb = x0 + lx * i / px, x0 + lx * (i + 1) / px
        for j in range(py):
            ya, yb = y0 + ly * j / py, y0 + ly * (j + 1) / py
            yea = ya - rc if j > 0 else ya
            yeb = yb + rc if j < py - 1 else yb
            for k in range(pz):
                za, zb = z0 + lz * k / pz, z0 + lz * (k + 1) / pz
                own_rows = rows[(rows * rowh >= ya) & (rows * rowh < yb)] if j < py - 1 else \
                    rows[(rows * rowh >= ya) & (rows * rowh <= yb)]
                ext_rows = rows[(rows * rowh >= yea - 1e-9) & (rows * rowh <= yeb + 1e-9)]
                czo = count_periodic(za, zb, 0.0, False)
                cze = count_periodic(za - rc, zb + rc, 0.0, True)
                nown = sum(count_periodic(xa, xb, float(m % 2), False) for m in own_rows) * czo
                next_ = sum(count_periodic(xa - rc, xb + rc, float(m % 2), True) for m in ext_rows) * cze
                out.append((nown, next_ - nown))
    return np.array(out, dtype=float)


def box_of(nt, nz):
    return 2.0 * nt, (nt + 1.0) * math.sqrt(3.0), 2.0 * nz


def lammps_grid(p, box):
    """LAMMPS's processor grid for p ranks (procmap.cpp: factor() and best_factors(), the
    smallest sub-domain surface, first found on ties)."""
    ax, ay, az = box
    area = (ax * ay, ax * az, ay * az)
    best, bestsurf = None, 2.0 * sum(area)
    for i in range(1, p + 1):
        if p % i:
            continue
        nyz = p // i
        for j in range(1, nyz + 1):
            if nyz % j:
                continue
            k = nyz // j
            surf = area[0] / i / j + area[1] / i / k + area[2] / j / k
            if surf < bestsurf:
                best, bestsurf = (i, j, k), surf
    return best


def swaps(grid, box, rc):
    """messages of one forward comm on an interior rank (comm_brick.cpp setup(): maxneed)"""
    n = 0
    for d, periodic in zip(range(3), (True, False, True)):
        if grid[d] == 1:
            continue     # a periodic dimension of one rank copies to itself: no message
        need = int(rc * grid[d] / box[d]) + 1
        n += 2 * need
    return n


# ---- ghost laws ---------------------------------------------------------------------------
DENSITY = 1.0 / (4.0 * math.sqrt(3.0))   # spheres per unit volume: 2 per 2 x 2 sqrt(3) x 2 cell


def fit_surface(n, g):
    """G = a n^(2/3) + b, least squares"""
    A = np.vstack([n ** (2.0 / 3.0), np.ones_like(n)]).T
    (a, b), *_ = np.linalg.lstsq(A, g, rcond=None)
    return float(a), float(b)


def shell(n, rc):
    """ghosts of a cubic sub-domain of n atoms with a ghost shell rc thick on all six faces"""
    side = (n / DENSITY) ** (1.0 / 3.0)
    return DENSITY * ((side + 2.0 * rc) ** 3 - side ** 3)


def fit_shell(n, g):
    """the rc of shell() that fits g (least squares in log g, bisection)"""
    lo, hi = 0.1, 20.0
    f = lambda rc: float(np.sum(np.log(shell(n, rc) / g)))
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        if f(mid) > 0:
            hi = mid
        else:
            lo = mid
    return 0.5 * (lo + hi)


class Cell:
    """a shear cell NT x NZ: LAMMPS's grid and the lattice's ghost counts on P ranks, and on
    the P / R nodes of R ranks each (a node's block of ranks as one sub-domain)"""

    def __init__(self, nt, nz, rc=2.35):
        self.nt, self.nz, self.rc = nt, nz, rc
        self.N = atoms_of(nt, nz)
        self.box = box_of(nt, nz)
        self.cache = {}

    def counts(self, P):
        if P not in self.cache:
            grid = lammps_grid(P, self.box)
            self.cache[P] = (grid, lattice_counts(self.nt, self.nz, grid, self.rc))
        return self.cache[P]

    def nlocal_max(self, P):
        return float(self.counts(P)[1][:, 0].max())

    def ghosts_max(self, P):
        return float(self.counts(P)[1][:, 1].max())

    def messages(self, P):
        return 2 * swaps(self.counts(P)[0], self.box, self.rc)

    def link_ghosts(self, P, R, mapping="cart"):
        """ghosts that cross a node's link per rank: the node block's ghosts / R.  mapping
        "cart": LAMMPS's default (map cart: rank = (x Py + y) Pz + z, so a node holds R ranks
        consecutive in z, then y); "twolevel": a compact block (processors grid twolevel)"""
        if mapping == "twolevel":
            return self.ghosts_max(P // R) / R
        key = ("cart", P, R)
        if key not in self.cache:
            grid = self.counts(P)[0]
            b = cart_block(grid, R)
            nodes = tuple(g // k for g, k in zip(grid, b))
            self.cache[key] = float(lattice_counts(self.nt, self.nz, nodes, self.rc)[:, 1].max())
        return self.cache[key] / R


def cart_block(grid, R):
    """the ranks of a node under LAMMPS's default map cart: R consecutive ranks, z fastest"""
    bz = min(grid[2], R)
    by = min(grid[1], max(R // bz, 1))
    bx = min(grid[0], max(R // (bz * by), 1))
    return bx, by, bz


def atoms_of(nt, nz):
    return (nt + 1) * nt * nz


class Cubes:
    """cubic sub-domains of n atoms, ghosts on all six faces (shell law with rc_eff), for
    weak scaling"""

    def __init__(self, n, rc_eff):
        self.n, self.rc = n, rc_eff
        self.N = None

    def nlocal_max(self, P):
        return self.n

    def ghosts_max(self, P):
        return shell(self.n, self.rc)

    def messages(self, P):
        return SWAPS

    def link_ghosts(self, P, R, mapping="cart"):
        if mapping == "twolevel":
            return shell(self.n * R, self.rc) / R
        b = cart_block(lammps_grid(P, (1.0, 1.0, 1.0)), R)
        side = (self.n / DENSITY) ** (1.0 / 3.0)
        vol = 1.0
        for k in b:
            vol *= k * side + 2.0 * self.rc
        return DENSITY * (vol - R * side ** 3) / R


# ---- the model ----------------------------------------------------------------------------
class Serial:
    """the measured 1-rank costs as functions of the atoms per rank n: compute(n), the CPU
    seconds per step of everything but Comm on one rank holding n atoms (so the fixed cost of a
    step, the fixes' and variables' work per rank, is in it), and ghost(n), Comm CPU seconds
    per ghost per step (the periodic self-copies: pack and unpack, no MPI); log-log
    interpolation between the measured cells, straight lines beyond them (compute: t0 + c n
    through the two smallest, and through the two largest, cells)"""

    def __init__(self, points):
        # points: [(N, compute s per step, comm s per ghost-step)], sorted by N
        self.p = sorted(points)
        self.n = np.array([q[0] for q in self.p], dtype=float)
        self.t = np.array([q[1] for q in self.p], dtype=float)
        self.g = np.array([q[2] for q in self.p], dtype=float)

    def compute(self, n):
        if len(self.n) == 1:
            return self.t[0] * n / self.n[0]
        if n <= self.n[0] or n >= self.n[-1]:
            i = (0, 1) if n <= self.n[0] else (-2, -1)
            c = (self.t[i[1]] - self.t[i[0]]) / (self.n[i[1]] - self.n[i[0]])
            return max(self.t[i[0]] + c * (n - self.n[i[0]]), 0.0)
        return float(np.exp(np.interp(np.log(n), np.log(self.n), np.log(self.t))))

    def ghost(self, n):
        return float(np.exp(np.interp(np.log(n), np.log(self.n), np.log(self.g))))

    def fixed(self):
        """the fixed cost per step: t0 of t0 + c n through the two smallest cells"""
        if len(self.n) < 2:
            return 0.0
        c = (self.t[1] - self.t[0]) / (self.n[1] - self.n[0])
        return float(self.t[0] - c * self.n[0])


class Model:
    def __init__(self, serial):
        self.s = serial

    def parts(self, cell, P, net, R=RANKS_PER_NODE, compact=True, scale=(1.0, 1.0), mapping=None):
        """scale: (alpha factor, beta factor) for the sensitivity table; compact False: the
        ranks of a node scattered over the grid, so every ghost crosses the link; mapping:
        "cart" (LAMMPS's default) or "twolevel" (compact node blocks), MAPPING unless given"""
        mapping = mapping or MAPPING
        n = cell.nlocal_max(P)
        G = cell.ghosts_max(P)
        comp = self.s.compute(n)
        pack = self.s.ghost(n) * G
        out = {"compute": comp, "pack": pack, "latency": 0.0, "bytes": 0.0, "G": G, "n": n}
        if P == 1:
            return out
        onnode = P <= R
        link = dict(SHM if onnode else NETWORKS[net])
        if not onnode:
            link["alpha"] *= scale[0]
            link["beta"] *= scale[1]
        out["latency"] = (cell.messages(P) + COLLECTIVES * math.ceil(math.log2(P))) * link["alpha"]
        if onnode:
            out["bytes"] = BYTES_PER_GHOST * G / link["beta"]
        elif compact:   # R ranks share the node's link: the node block's halo, all of it through it
            out["bytes"] = BYTES_PER_GHOST * cell.link_ghosts(P, R, mapping) * R / link["beta"]
        else:
            out["bytes"] = BYTES_PER_GHOST * G * R / link["beta"]
        return out

    def time(self, cell, P, net, R=RANKS_PER_NODE, **kw):
        p = self.parts(cell, P, net, R, **kw)
        return p["compute"] + p["pack"] + p["latency"] + p["bytes"]

    def halo(self, cell, P, net, R=RANKS_PER_NODE, **kw):
        p = self.parts(cell, P, net, R, **kw)
        return p["pack"] + p["latency"] + p["bytes"]

    def crossover_n(self, rc_eff, net, P, R=RANKS_PER_NODE, frac=0.5, **kw):
        """atoms per rank (cubes) below which the halo takes more than frac of the step on P"""
        f = lambda n: (self.halo(Cubes(n, rc_eff), P, net, R, **kw)
                       / self.time(Cubes(n, rc_eff), P, net, R, **kw) - frac)
        lo, hi = 1.0, 1e8
        if f(hi) > 0:
            return float("inf")
        for _ in range(200):
            mid = math.sqrt(lo * hi)
            if f(mid) > 0:
                lo = mid
            else:
                hi = mid
        return hi


def median(xs):
    xs = sorted(xs)
    return xs[len(xs) // 2] if len(xs) % 2 else 0.5 * (xs[len(xs) // 2 - 1] + xs[len(xs) // 2])


def cpu(row, sec):
    """CPU seconds of a section: its wall time x its %CPU (timer full); Other has no %CPU of
    its own: the run's"""
    pct = row[f"{sec}_cpu_pct"]
    if pct != pct:
        pct = row["cpu_pct"]
    t = row[f"{sec}_avg_s"]
    return 0.0 if t != t else t * pct / 100.0


def table(header, rows):
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return "\n".join(out) + "\n"


def fmt_us(t):
    return f"{t * 1e6:.0f}" if t >= 1e-5 else f"{t * 1e6:.1f}"


SECS = ("pair", "neigh", "comm", "output", "modify", "other")


def by_cell(rows):
    cells = {}
    for r in rows:
        cells.setdefault(r["cell"], []).append(r)
    return sorted(cells.items(), key=lambda kv: kv[1][0]["atoms"])


def counts_section(counts):
    """The counts of LAMMPS's output against the lattice's."""
    md = []
    rows = []
    for r in counts:
        nt, nz, P = int(r["NT"]), int(r["NZ"]), int(r["ranks"])
        grid = (int(r["grid_x"]), int(r["grid_y"]), int(r["grid_z"]))
        geo = lattice_counts(nt, nz, grid, r["ghost_cutoff"])
        pred_grid = lammps_grid(P, box_of(nt, nz))
        exact = (abs(geo[:, 1].mean() - r["nghost_ave"]) < 0.5 and geo[:, 1].max() == r["nghost_max"]
                 and geo[:, 1].min() == r["nghost_min"] and geo[:, 0].max() == r["nlocal_max"])
        rows.append([r["cell"], int(r["atoms"]), P, "x".join(map(str, grid))
                     + ("" if pred_grid == grid else f" (rule: {'x'.join(map(str, pred_grid))})"),
                     f"{r['nlocal_ave']:.0f} / {r['nlocal_max']:.0f} / {r['nlocal_min']:.0f}",
                     f"{r['nghost_ave']:.0f} / {r['nghost_max']:.0f} / {r['nghost_min']:.0f}",
                     "same" if exact else
                     f"{geo[:, 1].mean():.0f} / {geo[:, 1].max():.0f} / {geo[:, 1].min():.0f}",
                     f"{r['nghost_ave'] / r['nlocal_ave']:.3f}",
                     f"{r['neighs_ave'] / r['nlocal_ave']:.2f}",
                     int(r["neigh_builds"]), f"{r['mem_max_mb']:.0f}", f"{r['mem_avg_mb'] * P:.0f}"])
    md.append("### Counts (LAMMPS's output), against the lattice\n")
    md.append(table(["cell", "atoms", "ranks", "grid", "Nlocal ave / max / min",
                     "Nghost ave / max / min", "lattice count of ghosts on that grid",
                     "ghosts per local atom", "neighbours per atom (half list)", "list builds",
                     "memory per rank MB (max)", "memory total MB"], rows))
    return md


def surface_section(counts):
    """The surface law G = a n^(2/3) + b fitted to the runs on 2 to 16 ranks (1 rank: a slab,
    ghosts on 4 faces), checked against the larger runs and the lattice at 64 to 1024 ranks,
    and the shell law's rc_eff: (md, (a, b), far, (rc_ave, rc_max))."""
    md = []
    pts = [r for r in counts if 2 <= r["ranks"] <= 16]
    n = np.array([r["nlocal_ave"] for r in pts])
    g = np.array([r["nghost_ave"] for r in pts])
    a, b = fit_surface(n, g)
    res = (a * n ** (2 / 3) + b - g) / g
    chk = [r for r in counts if r["ranks"] > 16]
    nc = np.array([r["nlocal_ave"] for r in chk])
    gc = np.array([r["nghost_ave"] for r in chk])
    resc = (a * nc ** (2 / 3) + b - gc) / gc if len(chk) else np.zeros(1)
    # the lattice on LAMMPS's grid at 64 to 1024 ranks: the interior ranks the runs lack
    far = []
    for cell, N, label in CELLS:
        c = Cell(*(int(v) for v in cell.split("x")))
        for P in (64, 128, 256, 512, 1024):
            far.append((c, P, N / P))
    nf = np.array([x[2] for x in far])
    gf_max = np.array([x[0].ghosts_max(x[1]) for x in far])
    gf_ave = np.array([x[0].counts(x[1])[1][:, 1].mean() for x in far])
    rc_max = fit_shell(nf, gf_max)
    rc_ave = fit_shell(nf, gf_ave)
    resf = (a * nf ** (2 / 3) + b - gf_ave) / gf_ave
    md.append(f"\n### Surface law\n\nFit over the {len(pts)} runs with 2 to 16 ranks "
              f"(n = {n.min():.0f} to {n.max():.0f} atoms per rank): G = {a:.2f} n^(2/3) "
              f"{'+' if b >= 0 else '-'} {abs(b):.0f} (Nghost ave); residuals "
              f"{100 * res.min():+.0f} % to {100 * res.max():+.0f} %, rms "
              f"{100 * math.sqrt(np.mean(res ** 2)):.0f} %.  Against the {len(chk)} measured runs "
              f"on 32 and 64 ranks (n = {nc.min() if len(chk) else 0:.0f} to "
              f"{nc.max() if len(chk) else 0:.0f}): {100 * resc.min():+.0f} % to {100 * resc.max():+.0f} %.  "
              f"Carried to 64-1024 ranks (n = "
              f"{nf.min():.0f} to {nf.max():.0f}) against the lattice count on LAMMPS's grid: "
              f"{100 * resf.min():+.0f} % to {100 * resf.max():+.0f} %.  Shell law (cubic "
              f"sub-domain, ghosts on six faces, density {DENSITY:.4f}) fitted to those lattice "
              f"counts: rc_eff = {rc_ave:.2f} (ave), {rc_max:.2f} (max, the slowest rank).\n")
    return md, (a, b), far, (rc_ave, rc_max)


def far_section(far, ab, rcs):
    """The lattice at 64, 256 and 1024 ranks against the surface fit and the shell law."""
    (a, b), (rc_ave, rc_max) = ab, rcs
    md = []
    rows = []
    for c, P, nn in far:
        if P not in (64, 256, 1024):
            continue
        grid, geo = c.counts(P)
        rows.append([f"{c.nt}x{c.nz}", c.N, P, "x".join(map(str, grid)), f"{nn:.0f}",
                     f"{geo[:, 1].mean():.0f} / {geo[:, 1].max():.0f}",
                     f"{a * nn ** (2 / 3) + b:.0f}", f"{shell(nn, rc_ave):.0f} / {shell(nn, rc_max):.0f}",
                     f"{geo[:, 0].max() / nn:.3f}", c.messages(P),
                     f"{RANKS_PER_NODE * c.link_ghosts(P, RANKS_PER_NODE, 'cart'):.0f} / "
                     f"{c.ghosts_max(P // RANKS_PER_NODE):.0f}"])
    md.append("\n### 64-1024 ranks: the lattice count on LAMMPS's grid, the fit, the shell law\n")
    md.append(table(["cell", "atoms", "ranks", "grid (LAMMPS's rule)", "n = N/P",
                     "lattice ghosts ave / max", "surface fit G", "shell law ave / max",
                     "Nlocal max / ave", "messages per step (fwd + rev)",
                     "ghosts of a 32-rank node block: default / compact"], rows))
    return md


def serial_section(one):
    """The serial cost of the 1-rank timed runs and the model built on it: (md, model)."""
    md = []
    points, prow = [], []
    for cell, rs in by_cell(one):
        N, steps = rs[0]["atoms"], rs[0]["steps"]
        comp = [sum(cpu(r, s) for s in SECS if s != "comm") / steps for r in rs]
        pair = [cpu(r, "pair") / (N * steps) for r in rs]
        mod = [cpu(r, "modify") / (N * steps) for r in rs]
        oth = [cpu(r, "other") / (N * steps) for r in rs]
        cg = [cpu(r, "comm") / (r["nghost_ave"] * steps) for r in rs]
        points.append((N, median(comp), median(cg)))
        prow.append([cell, int(N), len(rs), int(steps), f"{1e9 * median(pair):.0f}",
                     f"{1e9 * median(mod):.0f}", f"{1e9 * median(oth):.0f}",
                     f"{1e9 * median(comp) / N:.0f}",
                     f"{1e9 * min(comp) / N:.0f} - {1e9 * max(comp) / N:.0f}",
                     f"{1e6 * median(comp):.0f}", f"{int(rs[0]['nghost_ave'])}", f"{1e9 * median(cg):.0f}",
                     f"{min(r['cpu_pct'] for r in rs):.0f} - {max(r['cpu_pct'] for r in rs):.0f}",
                     f"{min(r['load1_start'] for r in rs):.1f} - {max(r['load1_start'] for r in rs):.1f}"])
    md.append("\n### Serial cost (1 rank, CPU time = LAMMPS's section times x their %CPU), medians\n")
    md.append(table(["cell", "atoms", "runs", "steps", "Pair ns/atom-step", "Modify", "Other",
                     "all but Comm", "range", "all but Comm, us per step", "ghosts (self-copies)",
                     "Comm ns per ghost-step", "%CPU of the runs", "load average at start"], prow))
    serial = Serial(points)
    model = Model(serial)
    big = max(points)
    md.append(f"\nModel inputs: compute(n) and ghost(n) interpolated between these cells; "
              f"fixed cost per step (t0 of t0 + c n through the two smallest cells) "
              f"{1e6 * serial.fixed():.0f} us; largest cell {1e9 * big[1] / big[0]:.0f} ns per "
              f"atom-step and {1e9 * big[2]:.0f} ns per ghost-step.\n")
    return md, model


def ratio(a, b, unit="x"):
    """a / b as 'N.NNx', or 'n/a' where b is 0 (a tiny run's timer below its resolution)."""
    return f"{a / b:.2f}{unit}" if b else "n/a"


def two_rank_section(one, two, model):
    """The model at 1 and 2 ranks against the timed runs."""
    md = []
    crow = []
    for cell, rs2 in by_cell(two):
        rs1 = [r for r in one if r["cell"] == cell]
        if not rs1:
            continue
        c = Cell(int(rs2[0]["NT"]), int(rs2[0]["NZ"]))
        N, steps = rs2[0]["atoms"], rs2[0]["steps"]
        c1 = median([sum(cpu(r, s) for s in SECS if s != "comm") / steps for r in rs1])
        c2 = median([sum(cpu(r, s) for s in SECS if s != "comm") / steps for r in rs2])
        pair1 = median([cpu(r, "pair") / steps for r in rs1])
        pair2 = median([cpu(r, "pair") / steps for r in rs2])
        comm1 = median([cpu(r, "comm") / steps for r in rs1])
        comm2 = sorted(cpu(r, "comm") / steps for r in rs2)
        wall1 = median([r["loop_wall_s"] / steps for r in rs1])
        wall2 = median([r["loop_wall_s"] / steps for r in rs2])
        p1, p2 = model.parts(c, 1, "InfiniBand HDR"), model.parts(c, 2, "InfiniBand HDR")
        crow.append([cell, int(N), f"{1e3 * pair1:.2f} / {1e3 * pair2:.2f} ({ratio(pair1, pair2)})",
                     f"{1e3 * c1:.2f} / {1e3 * c2:.2f} ({ratio(c1, c2)})",
                     f"{1e3 * p1['compute']:.2f} / {1e3 * p2['compute']:.2f}",
                     f"{1e3 * comm1:.3f} / {1e3 * comm2[0]:.3f} - {1e3 * comm2[-1]:.3f}",
                     f"{1e3 * p1['pack']:.3f} / {1e3 * (p2['pack'] + p2['latency'] + p2['bytes']):.3f}",
                     f"{1e3 * wall1:.1f} / {1e3 * wall2:.1f}",
                     f"{1e3 * model.time(c, 1, 'InfiniBand HDR'):.1f} / {1e3 * model.time(c, 2, 'InfiniBand HDR'):.1f}"])
    if crow:
        md.append("\n### The model at 1 / 2 ranks (one node, shared memory) against the timed runs, ms per step\n")
        md.append(table(["cell", "atoms", "Pair CPU per rank (ratio)",
                         "all but Comm, CPU per rank (ratio)", "model: compute",
                         "Comm CPU (2 ranks: least - most)", "model: pack / halo",
                         "wall", "model: step"], crow))
    return md


def pack3d_section(args):
    """The model against the quiet 1- and 2-rank runs of doc/performance.md."""
    md = []
    pack = read(getattr(args, "pack3d", None))
    p1 = [r for r in pack if r["ranks"] == 1]
    p2 = [r for r in pack if r["ranks"] == 2]
    if p1 and p2:
        N = p1[0]["atoms"]
        G1, G2 = median([r["nghost_ave"] for r in p1]), median([r["nghost_max"] for r in p2])
        cg = median([cpu(r, "comm") / (r["nghost_ave"] * r["steps"]) for r in p1])
        run1, pair1, wall2, pair2 = (QUIET_PACK3D[k] for k in ("run1", "pair1", "wall2", "pair2"))
        comm1 = cg * G1 / N                       # s per atom-step of the 1-rank run
        rest1 = run1 - pair1 - comm1              # Modify, Other, Neigh, Output
        msgs = 2 * swaps((int(p2[0]["grid_x"]), int(p2[0]["grid_y"]), int(p2[0]["grid_z"])),
                         (p2[0]["box_x"], p2[0]["box_y"], p2[0]["box_z"]), p2[0]["ghost_cutoff"])
        lat = (msgs + COLLECTIVES) * SHM["alpha"] / N
        byt = BYTES_PER_GHOST * G2 / SHM["beta"] / N
        model2 = (pair1 + rest1) / 2 + cg * G2 / N + lat + byt
        md.append("\n### The model against the quiet 1- and 2-rank runs of doc/performance.md "
                  "(3D packing, 32,000 spheres)\n")
        md.append(table(["", "1 rank", "2 ranks", "speedup"], [
            ["measured, quiet machine (doc/performance.md), ns per atom-step: run", f"{1e9 * run1:.1f}",
             f"{1e9 * wall2:.1f}", f"{run1 / wall2:.2f}"],
            ["measured, quiet machine: Pair", f"{1e9 * pair1:.1f}", f"{1e9 * pair2:.1f}", ratio(pair1, pair2, "")],
            ["ghosts per rank (max), counted here", f"{G1:.0f}", f"{G2:.0f}", ""],
            ["model: Pair / 2 + rest / 2 + pack + latency + bytes", f"{1e9 * run1:.1f}",
             f"{1e9 * (pair1 + rest1) / 2:.1f} + {1e9 * cg * G2 / N:.1f} + {1e9 * lat:.2f} + {1e9 * byt:.1f} = "
             f"{1e9 * model2:.1f}", f"{run1 / model2:.2f}"]]))
        md.append(f"\n(pack: {1e9 * cg:.0f} ns per ghost-step, from the 1-rank Comm time of the "
                  f"runs in {os.path.basename(args.pack3d)}; {msgs} messages and "
                  f"{COLLECTIVES} allreduces per step at {1e6 * SHM['alpha']:.1f} us, "
                  f"{BYTES_PER_GHOST} B per ghost at {SHM['beta'] / 1e9:.0f} GB/s.)\n")
    return md


def strong_section(model):
    """Strong scaling of the cells (model): (md, curves)."""
    md = []
    curves, srows = {}, []
    for cell, N, label in CELLS:
        c = Cell(*(int(v) for v in cell.split("x")))
        curves[(cell, "HDR twolevel")] = ([model.time(c, P, "InfiniBand HDR", mapping="twolevel") for P in RANKS],
                                          [model.halo(c, P, "InfiniBand HDR", mapping="twolevel") for P in RANKS])
        for net in NETWORKS:
            ts = [model.time(c, P, net) for P in RANKS]
            hs = [model.halo(c, P, net) for P in RANKS]
            curves[(cell, net)] = (ts, hs)
            for P, t, h in zip(RANKS, ts, hs):
                if P in (1, 32, 64, 128, 256, 512, 1024):
                    srows.append([label, net, P, f"{N / P:.0f}", fmt_us(t), f"{ts[0] / t:.0f}",
                                  f"{100 * ts[0] / t / P:.0f}", f"{100 * h / t:.0f}"])
    md.append("\n### Strong scaling (model, 32 ranks per node)\n")
    md.append(table(["cell", "network", "ranks", "atoms per rank", "us per step", "speedup",
                     "efficiency %", "halo share %"], srows))
    return md, curves


def halo_half_section(curves):
    """Where the halo exchange first takes half of the step or more (model)."""
    md = []
    xrows = []
    for cell, N, label in CELLS:
        row = [label]
        for net in list(NETWORKS) + ["HDR twolevel"]:
            ts, hs = curves[(cell, net)]
            share = [h / t for t, h in zip(ts, hs)]
            over = [i for i, f in enumerate(share) if f > 0.5]
            if not over:
                row += ["none up to 1024"]
                continue
            i = over[0]   # between RANKS[i-1] and RANKS[i]: log-linear in P
            f0, f1 = share[i - 1], share[i]
            if RANKS[i - 1] <= RANKS_PER_NODE:
                row += [f"{RANKS[i]} ({100 * f1:.0f} %): as soon as the run leaves one node "
                        f"(32 ranks: {100 * f0:.0f} %)"]
                continue
            pstar = 2.0 ** (math.log2(RANKS[i - 1]) + (0.5 - f0) / (f1 - f0)
                            * (math.log2(RANKS[i]) - math.log2(RANKS[i - 1])))
            row += [f"{RANKS[i]} ({100 * f1:.0f} %); halves at ~{pstar:.0f} ranks, ~{N / pstar:.0f} per rank"]
        xrows.append(row)
    md.append("\n### Where the halo exchange first takes half of the step or more (model)\n")
    md.append(table(["cell"] + [f"{net}: first power of 2 (halo share); interpolated"
                                for net in list(NETWORKS) + ["HDR, compact node blocks (twolevel)"]], xrows))
    return md


def weak_section(model, rc_max):
    """Weak scaling (model): (md, wcurves)."""
    md = []
    wrows, wcurves = [], {}
    for nn in WEAK:
        cube = Cubes(nn, rc_max)
        for net in NETWORKS:
            t1 = model.time(cube, 1, net)
            es = [t1 / model.time(cube, P, net) for P in RANKS]
            wcurves[(nn, net)] = es
            wrows.append([nn, net] + [f"{100 * e:.0f}" for e, P in zip(es, RANKS) if P in (2, 32, 64, 256, 1024)]
                         + [fmt_us(model.time(cube, 1024, net))])
    md.append("\n### Weak scaling (model): efficiency t(1) / t(P) in %, fixed atoms per rank\n")
    md.append(table(["atoms per rank", "network", "2", "32", "64", "256", "1024", "us per step at 1024"], wrows))
    return md, wcurves


def crossover_section(model, rc_max):
    """Atoms per rank below which the halo takes more than a share of the step (model)."""
    md = []
    zrows = []
    for net in NETWORKS:
        for P in (64, 1024):
            zrows.append([net, P] + [f"{model.crossover_n(rc_max, net, P, frac=f):.0f}" for f in (0.5, 0.3)])
    md.append("\n### Atoms per rank below which the halo takes more than a share of the step (model, cubes)\n")
    md.append(table(["network", "ranks", "halo 50 %", "halo 30 %"], zrows))
    return md


def sensitivity_section(model, rc_max):
    """The crossovers and the weak-scaling efficiency at 1024 ranks with other networks,
    placements and node sizes (model)."""
    md = []
    vrows = []
    variants = [("InfiniBand HDR", 32, True, (1, 1), "cart", "as above (LAMMPS's default map cart)"),
                ("InfiniBand HDR", 32, True, (1, 1), "twolevel", "compact node blocks (processors grid twolevel)"),
                ("InfiniBand HDR", 64, True, (1, 1), "cart", "64 ranks per node"),
                ("InfiniBand HDR", 128, True, (1, 1), "cart", "128 ranks per node"),
                ("InfiniBand HDR", 32, False, (1, 1), "cart", "every ghost through the link (worst placement)"),
                ("InfiniBand HDR", 32, True, (3, 1), "cart", "latency x 3 (4.5 us)"),
                ("InfiniBand HDR", 32, True, (1, 0.5), "cart", "bandwidth / 2 (10 GB/s: HDR100, EDR)"),
                ("10 GbE", 32, True, (1, 1), "cart", "as above"),
                ("10 GbE", 32, True, (1, 1), "twolevel", "compact node blocks"),
                ("10 GbE", 8, True, (1, 1), "cart", "8 ranks per node"),
                ("10 GbE", 32, True, (1, 10), "cart", "bandwidth x 10 (100 GbE, TCP latency)")]
    for net, R, compact, sc, mapping, what in variants:
        kw = {"compact": compact, "scale": sc, "mapping": mapping}
        cube = Cubes(2000, rc_max)
        e = model.time(cube, 1, net) / model.time(cube, 1024, net, R, **kw)
        vrows.append([net, what, f"{model.crossover_n(rc_max, net, 1024, R, frac=0.5, **kw):.0f}",
                      f"{model.crossover_n(rc_max, net, 1024, R, frac=0.3, **kw):.0f}",
                      f"{100 * e:.0f}"])
    md.append("\n### Sensitivity (model, cubes, 1024 ranks)\n")
    md.append(table(["network", "variant", "atoms per rank for halo 50 %", "for halo 30 %",
                     "weak-scaling efficiency at 2000 per rank %"], vrows))
    return md


def parts_section(model, rc_max):
    """The parts of a step at 1024 ranks (model)."""
    md = []
    prow = []
    for nn in (500, 2000, 10000):
        for net in NETWORKS:
            p = model.parts(Cubes(nn, rc_max), 1024, net)
            prow.append([nn, net, fmt_us(p["compute"]), fmt_us(p["pack"]), fmt_us(p["latency"]),
                         fmt_us(p["bytes"]), f"{p['G']:.0f}"])
    md.append("\n### The parts of a step at 1024 ranks (model, us)\n")
    md.append(table(["atoms per rank", "network", "compute", "pack/unpack", "latency", "bytes",
                     "ghosts per rank"], prow))
    return md


def main(args):
    counts = read(args.counts)
    timed = read(args.timed)
    if not counts:
        print(f"scaling model: no counts in {args.counts}")
        return 1
    md = counts_section(counts)
    more, ab, far, rcs = surface_section(counts)
    md += more + far_section(far, ab, rcs)
    one = [r for r in timed if r["ranks"] == 1]
    two = [r for r in timed if r["ranks"] == 2]
    if not one:
        print("scaling model: no 1-rank rows in the timed CSV")
        return 1
    more, model = serial_section(one)
    md += more + two_rank_section(one, two, model) + pack3d_section(args)
    more, curves = strong_section(model)
    md += more + halo_half_section(curves)
    rc_max = rcs[1]
    more, wcurves = weak_section(model, rc_max)
    md += more + crossover_section(model, rc_max) + sensitivity_section(model, rc_max)
    md += parts_section(model, rc_max)
    os.makedirs(os.path.dirname(os.path.abspath(args.tables)), exist_ok=True)
    with open(args.tables, "w") as fh:
        fh.write("\n".join(md))
    print("\n".join(md))
    if args.figures:
        figures(args.figures, counts, ab, rcs, far, curves, wcurves)
    return 0

def figures(folder, counts, ab, rcs, far, curves, wcurves):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    os.makedirs(folder, exist_ok=True)
    ghosts_figure(plt, folder, counts, ab, rcs, far)
    for kind in ("strong", "weak"):
        scaling_figure(plt, folder, kind, curves, wcurves)


def ghosts_figure(plt, folder, counts, ab, rcs, far):
    """scaling_ghosts.png: ghosts per rank against atoms per rank, measured, counted and fitted."""
    a, b = ab
    fig, ax = plt.subplots(figsize=(5.5, 3.8), dpi=100)
    for cell, rs in by_cell(counts):
        ax.errorbar([r["nlocal_ave"] for r in rs], [r["nghost_ave"] for r in rs],
                    yerr=[[r["nghost_ave"] - r["nghost_min"] for r in rs],
                          [r["nghost_max"] - r["nghost_ave"] for r in rs]],
                    fmt="o", ms=4, capsize=2,
                    label=f"measured {cell} ({int(rs[0]['atoms'])}), {int(min(r['ranks'] for r in rs))}-"
                          f"{int(max(r['ranks'] for r in rs))} ranks")
    ax.plot([x[2] for x in far], [x[0].ghosts_max(x[1]) for x in far], "kx", ms=5,
            label="lattice count, 64-1024 ranks (max)")
    nn = np.logspace(1.7, 6.1, 100)
    ax.plot(nn, a * nn ** (2 / 3) + b, "k-", lw=1, label=f"surface fit (2-16 ranks) {a:.2f} n^(2/3) + {b:.0f}")
    ax.plot(nn, shell(nn, rcs[1]), "k--", lw=1, label=f"shell law, rc_eff {rcs[1]:.2f}")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("atoms per rank n (Nlocal)")
    ax.set_ylabel("ghosts per rank (Nghost)")
    ax.legend(fontsize=6.5)
    ax.grid(alpha=0.3, which="both")
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "scaling_ghosts.png"))
    plt.close(fig)


def strong_panel(ax, net, curves):
    """The speedup over 1 rank of each cell on network net (and with compact node blocks)."""
    for k, (cell, N, label) in enumerate(CELLS):
        ts, _ = curves[(cell, net)]
        ax.plot(RANKS, [ts[0] / t for t in ts], "o-", ms=3, color=f"C{k}", label=label)
        if net == "InfiniBand HDR":
            ts, _ = curves[(cell, "HDR twolevel")]
            ax.plot(RANKS, [ts[0] / t for t in ts], "--", lw=1, color=f"C{k}",
                    label="  same, compact node blocks" if k == 0 else None)
    ax.plot(RANKS, RANKS, "k:", lw=1, label="ideal")
    ax.set_yscale("log", base=2)


def weak_panel(ax, net, wcurves):
    """The weak-scaling efficiency of each size per rank on network net."""
    for nn in WEAK:
        ax.plot(RANKS, [100 * e for e in wcurves[(nn, net)]], "o-", ms=3, label=f"{nn} atoms per rank")
    ax.set_ylim(0, 105)


def scaling_figure(plt, folder, kind, curves, wcurves):
    """scaling_strong.png or scaling_weak.png: one panel per network (model)."""
    fig, axs = plt.subplots(1, 2, figsize=(9, 3.6), dpi=100, sharey=True)
    for ax, net in zip(axs, NETWORKS):
        if kind == "strong":
            strong_panel(ax, net, curves)
        else:
            weak_panel(ax, net, wcurves)
        ax.axvline(RANKS_PER_NODE, color="gray", lw=0.8, ls="--")
        ax.set_xscale("log", base=2)
        ax.set_title(f"{kind} scaling, {net} (model)", fontsize=9)
        ax.set_xlabel("MPI ranks (32 per node; grey line: one node)")
        ax.grid(alpha=0.3, which="both")
    axs[0].set_ylabel("speedup over 1 rank" if kind == "strong" else "efficiency t(1)/t(P) %")
    axs[0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(folder, f"scaling_{kind}.png"))
    plt.close(fig)
