// Cross-checks of gran/hooke/cohesive against LAMMPS's own granular styles (doc/crosscheck.md):
//  - range 0 against `pair_style granular` (hooke, damping velocity, tangential
//    linear_nohistory gammas/gamman mu): the same force law, so per-atom forces and torques
//    agree to round-off at step 0 and trajectories agree to round-off over 1000 steps;
//  - against `pair_style gran/hooke`: exact where its mass-scaled dashpot maps onto ours
//    (equal masses), with the torque lever R_i against R_i + delta/2 accounted for pair by
//    pair; measured where the mapping is not exact (masses from a density);
//  - range > 0 on the same scenes: the attraction must change the answer, and the change
//    is exactly the force of the pairs in the attraction zone.
// Two scenes: a dense, sheared, polydisperse 3D packing (periodic) and a 2D triangular-lattice
// shear cell (periodic in x, frozen wall row, driven top row), both with random velocities
// and angular velocities.  The measured numbers are printed ("[measured] ...").
#include "reference_model.h"

#include <cstdio>
#include <functional>

using namespace grancoh_test;

namespace {

// ---------------------------------------------------------------- the scenes

struct Scene {
  int dim = 3;
  std::vector<Body> bodies;
  Vec lo{0, 0, 0}, hi{0, 0, 0};
  bool periodic[3] = {true, true, true};
  int nwall = 0;          // tags 1..nwall: the frozen wall row (2D cell)
  int ntop = 0;           // the last ntop tags: the driven top row (2D cell)
  double vfr = 0;         // top row velocity
  double fload = 0;       // downward force per top particle
  int natoms() const { return static_cast<int>(bodies.size()); }
};

// n^3 particles on a jittered simple cubic lattice of spacing 1.9, radii 0.9 to 1.1 (so most
// neighbour pairs overlap, by up to ~0.4, and some sit in a gap below 0.05), random
// velocities in [-1, 1] on top of a shear profile vx = gdot (z - L/2), random spins.
Scene packing3d(unsigned seed, int n = 7, double gdot = 2.0)
{
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Scene s;
  s.dim = 3;
  const double a = 1.9, len = n * a;
  s.hi = {len, len, len};
  for (int k = 0; k < n; k++)
    for (int j = 0; j < n; j++)
      for (int i = 0; i < n; i++) {
        Body b;
        b.x = {(i + 0.5) * a + 0.05 * u(gen), (j + 0.5) * a + 0.05 * u(gen), (k + 0.5) * a + 0.05 * u(gen)};
        b.radius = 1.0 + 0.1 * u(gen);
        b.v = {u(gen) + gdot * (b.x[2] - 0.5 * len), u(gen), u(gen)};
        b.w = {u(gen), u(gen), u(gen)};
        s.bodies.push_back(b);
      }
  return s;
}

// The paper's shear cell, small: rows of ncol unit discs in a triangular lattice
// of spacing 2 (touching), jittered by +-0.004 so pairs overlap or sit in the attraction zone;
// periodic in x; row 0 is the frozen wall (at rest), the top row moves at vfr and is pushed
// down by fload; the others have random velocities and spins.
Scene cell2d(unsigned seed, int ncol = 16, int nrow = 10)
{
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Scene s;
  s.dim = 2;
  const double a = 2.0, h = a * std::sqrt(3.0) / 2.0;
  s.lo = {0, -3, -0.5};
  s.hi = {ncol * a, (nrow - 1) * h + 6, 0.5};
  s.periodic[1] = false;
  s.nwall = s.ntop = ncol;
  s.vfr = 5.0;
  s.fload = 1e4 * a;    // p = 1e4 times the length a top disc covers
  for (int row = 0; row < nrow; row++)
    for (int i = 0; i < ncol; i++) {
      Body b;
      const double jit = (row == 0) ? 0.0 : 0.004;
      b.x = {(i + 0.25 + 0.5 * (row % 2)) * a + jit * u(gen), row * h + jit * u(gen), 0.0};
      b.radius = 1.0;
      if (row == 0) {
        b.v = b.w = {0, 0, 0};
      } else {
        b.v = {u(gen) + (row == nrow - 1 ? s.vfr : 0.0), u(gen), 0.0};
        b.w = {0.0, 0.0, u(gen)};
      }
      s.bodies.push_back(b);
    }
  return s;
}

enum class Masses { Density, Equal };

// the scene in a fresh LAMMPS: box, atoms, masses (density 1 or all 1), groups
void build(Lammps &L, const Scene &s, Masses masses)
{
  std::string bnd = "boundary";
  for (int k = 0; k < 3; k++) bnd += s.periodic[k] ? " p" : " f";
  L.cmds({"units lj", "atom_style sphere", "atom_modify map array",
          "dimension " + std::to_string(s.dim), bnd, "newton on", "comm_modify vel yes",
          "region box block " + num(s.lo[0]) + " " + num(s.hi[0]) + " " + num(s.lo[1]) + " " +
              num(s.hi[1]) + " " + num(s.lo[2]) + " " + num(s.hi[2]),
          "create_box 1 box"});
  for (const auto &b : s.bodies)
    L.cmd("create_atoms 1 single " + num(b.x[0]) + " " + num(b.x[1]) + " " + num(b.x[2]) + " units box");
  ASSERT_EQ(static_cast<int>(L.lmp->atom->natoms), s.natoms());
  for (int tag = 1; tag <= s.natoms(); tag++) {
    const Body &b = s.bodies[tag - 1];
    L.cmd("set atom " + std::to_string(tag) + " diameter " + num(2 * b.radius));
    set_motion(L, tag, b.v, b.w);
  }
  // 2D: discs, m = pi R^2 (density/disc), to go with the disc inertia of fix nve/sphere disc
  L.cmd(masses == Masses::Equal ? "set atom * mass 1.0"
                                : (s.dim == 2 ? "set atom * density/disc 1.0" : "set atom * density 1.0"));
  if (s.nwall > 0) {
    L.cmd("group wall id 1:" + std::to_string(s.nwall));
    L.cmd("group top id " + std::to_string(s.natoms() - s.ntop + 1) + ":" + std::to_string(s.natoms()));
  } else {
    L.cmd("group wall empty");
    L.cmd("group top empty");
  }
  L.cmd("group mobile subtract all wall");
}

// the motion: the wall is not integrated; the top row keeps its x velocity and feels fload
void integrate(Lammps &L, const Scene &s)
{
  L.cmd(s.dim == 2 ? "fix nve mobile nve/sphere disc" : "fix nve mobile nve/sphere");
  if (s.ntop > 0) L.cmds({"fix drive top setforce 0.0 NULL 0.0", "fix load top addforce 0.0 " + num(-s.fload) + " 0.0"});
  if (s.dim == 2) L.cmd("fix 2d all enforce2d");
  L.cmds({"timestep 1e-4", "neighbor 0.3 bin", "neigh_modify delay 0 every 1 check yes"});
}

// ---------------------------------------------------------------- the styles

// ours
std::vector<std::string> cohesive(const Coeffs &c)
{
  return {"pair_style gran/hooke/cohesive", c.pair_coeff()};
}

// pair granular: the same law when range is 0 (its tangential damping is xt times gamman)
std::vector<std::string> granular(const Coeffs &c)
{
  return {"pair_style granular", "pair_coeff * * hooke " + num(c.kn) + " " + num(c.gamman) +
                                     " damping velocity tangential linear_nohistory " +
                                     num(c.gammas / c.gamman) + " " + num(c.mu)};
}

// pair gran/hooke: its dashpots are meff * gamma, so ours maps onto gamma = ours / meff; exact
// when every pair has the same meff.  kt (NULL) is unused without history; dampflag 1.
std::vector<std::string> gran_hooke(const Coeffs &c, double meff)
{
  const bool shear = c.gammas > 0 && c.mu > 0;
  return {"pair_style gran/hooke " + num(c.kn) + " NULL " + num(c.gamman / meff) + " " +
              num(shear ? c.gammas / meff : 0.0) + " " + num(shear ? c.mu : 0.0) + (shear ? " 1" : " 0"),
          "pair_coeff * *"};
}

// ---------------------------------------------------------------- comparisons

struct Snap {
  std::vector<Vec> f, t, x, v;
};

Snap snap(Lammps &L, int natoms)
{
  Snap s;
  for (int tag = 1; tag <= natoms; tag++) {
    s.f.push_back(L.force(tag));
    s.t.push_back(L.torque(tag));
    s.x.push_back(L.position(tag));
    s.v.push_back(L.vec_of(L.lmp->atom->v, tag));
  }
  return s;
}

// state of a scene after `steps` steps (0: the forces of step 0) under the given pair style
Snap run_scene(const Scene &s, Masses m, const std::vector<std::string> &pair, int steps,
               const std::function<void(Lammps &)> &after = nullptr,
               const std::vector<std::string> &extra = {})
{
  Lammps L;
  build(L, s, m);
  L.cmds(pair);
  L.cmds(extra);
  if (steps > 0) integrate(L, s);
  L.cmd("run " + std::to_string(steps) + " post no");
  Snap out = snap(L, s.natoms());
  if (after) after(L);
  return out;
}

// largest |a_i - b_i| against the largest |a_i|; and the largest per-atom relative difference
// |a_i - b_i| / |a_i| over atoms whose |a_i| is above 1e-3 of the largest
struct Diff {
  double max_abs = 0, scale = 0, max_rel = 0;
  double rel() const { return scale > 0 ? max_abs / scale : 0.0; }
};

Diff diff(const std::vector<Vec> &a, const std::vector<Vec> &b)
{
  Diff d;
  for (const auto &x : a) d.scale = std::max(d.scale, norm(x));
  for (size_t i = 0; i < a.size(); i++) {
    const double e = norm(a[i] - b[i]);
    d.max_abs = std::max(d.max_abs, e);
    if (norm(a[i]) > 1e-3 * d.scale) d.max_rel = std::max(d.max_rel, e / norm(a[i]));
  }
  return d;
}

void report(const std::string &what, const Diff &d)
{
  printf("[measured] %-60s max |diff| %.3e  (scale %.4g: %.3e)  per-atom relative %.3e\n",
         what.c_str(), d.max_abs, d.scale, d.rel(), d.max_rel);
  fflush(stdout);
}

// the vector r_i - r_j, minimum image in the periodic directions
Vec separation(const Scene &s, const Vec &xi, const Vec &xj)
{
  Vec d = xi - xj;
  for (int k = 0; k < 3; k++)
    if (s.periodic[k] && !(s.dim == 2 && k == 2)) {
      const double len = s.hi[k] - s.lo[k];
      d[k] -= len * std::round(d[k] / len);
    }
  return d;
}

// count the pairs of the scene: overlapping, in the gap 0 <= delta < range
struct PairCount {
  int overlap = 0, zone = 0;
};
PairCount count_pairs(const Scene &s, double range)
{
  PairCount pc;
  for (int i = 0; i < s.natoms(); i++)
    for (int j = i + 1; j < s.natoms(); j++) {
      const double delta = norm(separation(s, s.bodies[i].x, s.bodies[j].x)) - s.bodies[i].radius - s.bodies[j].radius;
      if (delta < 0) pc.overlap++;
      else if (delta < range) pc.zone++;
    }
  return pc;
}

const Coeffs MODEL_COEFFS{5e6, 1e3, 0.0, 30.0, 0.5};
// a large gammas puts most sliding contacts on the Coulomb cap mu |F_n|
const Coeffs CAPPED_COEFFS{5e6, 1e3, 0.0, 3e5, 0.5};

Scene scene_of(int dim) { return dim == 2 ? cell2d(2024) : packing3d(1998); }
std::string name_of(int dim) { return dim == 2 ? "2D cell" : "3D packing"; }

class Crosscheck : public ::testing::TestWithParam<int> {};

// ---------------------------------------------------------------- pair granular, range 0

TEST_P(Crosscheck, StepZeroForcesAndTorquesMatchGranular)
{
  const int dim = GetParam();
  const Scene s = scene_of(dim);
  const PairCount pc = count_pairs(s, 0.05);
  ASSERT_GT(pc.overlap, s.natoms()) << "the scene must be dense";
  for (const Coeffs &c : {MODEL_COEFFS, CAPPED_COEFFS}) {
    const std::string label = name_of(dim) + (c.gammas > 1e3 ? ", gammas 3e5 (capped)" : ", MODEL coeffs");
    int capped = 0, viscous = 0;
    const Snap a = run_scene(s, Masses::Density, cohesive(c), 0, [&](Lammps &L) {
      // which friction branch each contact takes: |F_t| = mu |F_n| (capped) or gammas |v_t|
      L.cmds({"compute pl all pair/local p1 p2 p3 p4 p5", "run 0 post no"});
      auto *pl = L.lmp->modify->get_compute_by_id("pl");
      pl->compute_local();
      for (int row = 0; row < pl->size_local_rows; row++) {
        const double *q = pl->array_local[row];
        const double ft = norm(Vec{q[1], q[2], q[3]});
        if (ft == 0) continue;
        if (std::abs(ft - c.mu * std::abs(q[0])) <= 1e-12 * ft) capped++;
        else viscous++;
      }
    });
    const Snap b = run_scene(s, Masses::Density, granular(c), 0);
    const Diff df = diff(a.f, b.f), dt = diff(a.t, b.t);
    report(label + ": force, ours vs granular", df);
    report(label + ": torque, ours vs granular", dt);
    printf("[measured] %s: %d contacts on the Coulomb cap, %d viscous\n", label.c_str(), capped, viscous);
    ASSERT_GT(df.scale, 1e3);
    ASSERT_GT(dt.scale, 1.0) << "friction must act";
    ASSERT_GT(capped + viscous, s.natoms());
    if (c.gammas > 1e3) EXPECT_GT(capped, (capped + viscous) / 2) << "most contacts should be capped";
    else EXPECT_GT(viscous, (capped + viscous) / 2);
    EXPECT_LE(df.max_rel, 1e-12);
    EXPECT_LE(dt.max_rel, 1e-12);
    EXPECT_LE(df.rel(), 1e-12);
    EXPECT_LE(dt.rel(), 1e-12);
  }
}

TEST_P(Crosscheck, TrajectoriesMatchGranular)
{
  const int dim = GetParam();
  const Scene s = scene_of(dim);
  const int steps = 1000;
  const Snap start = run_scene(s, Masses::Density, cohesive(MODEL_COEFFS), 0);
  const Snap a = run_scene(s, Masses::Density, cohesive(MODEL_COEFFS), steps);
  const Snap b = run_scene(s, Masses::Density, granular(MODEL_COEFFS), steps);
  // the yardstick of round-off: ours against ours with newton off, which sums every force
  // in another order
  const Snap c = run_scene(s, Masses::Density, cohesive(MODEL_COEFFS), steps, nullptr, {"newton off on"});
  auto xdiff = [&](const Snap &p, const Snap &q) {
    double e = 0;
    for (int i = 0; i < s.natoms(); i++) e = std::max(e, norm(separation(s, p.x[i], q.x[i])));
    return e;
  };
  double travel = xdiff(a, start), vscale = 0;
  for (const auto &v : a.v) vscale = std::max(vscale, norm(v));
  const double xerr = xdiff(a, b), xbase = xdiff(a, c);
  const double verr = diff(a.v, b.v).max_abs, vbase = diff(a.v, c.v).max_abs;
  printf("[measured] %s, 1000 steps: largest displacement %.4g, largest velocity %.4g\n",
         name_of(dim).c_str(), travel, vscale);
  printf("[measured] %s, 1000 steps: positions ours vs granular %.3e, ours newton on vs off %.3e\n",
         name_of(dim).c_str(), xerr, xbase);
  printf("[measured] %s, 1000 steps: velocities ours vs granular %.3e, ours newton on vs off %.3e\n",
         name_of(dim).c_str(), verr, vbase);
  fflush(stdout);
  EXPECT_GT(travel, 1e-2) << "the atoms must move";
  // positions are O(10): what is left is round-off amplified by 1000 steps of stiff contacts,
  // of the size the same style shows when only the order of its sums changes
  EXPECT_LE(xerr, 1e-9);
  EXPECT_LE(verr, 1e-7 * vscale);
}

// ---------------------------------------------------------------- pair gran/hooke

// With equal masses m every pair has meff = m/2, and gran/hooke's meff*gamma maps exactly.
// Without friction the forces agree to round-off and no torque acts.
TEST_P(Crosscheck, GranHookeExactWithoutFriction)
{
  const int dim = GetParam();
  const Scene s = scene_of(dim);
  const Coeffs c{5e6, 1e3, 0.0, 0.0, 0.0};
  const Snap a = run_scene(s, Masses::Equal, cohesive(c), 0);
  const Snap b = run_scene(s, Masses::Equal, gran_hooke(c, 0.5), 0);
  const Diff df = diff(a.f, b.f);
  report(name_of(dim) + ", equal masses, no friction: force, ours vs gran/hooke", df);
  ASSERT_GT(df.scale, 1e3);
  EXPECT_LE(df.max_rel, 1e-12);
  for (int i = 0; i < s.natoms(); i++) {
    EXPECT_EQ(norm(a.t[i]), 0.0);
    EXPECT_EQ(norm(b.t[i]), 0.0);
  }
  // and over 1000 steps
  const Snap ra = run_scene(s, Masses::Equal, cohesive(c), 1000);
  const Snap rb = run_scene(s, Masses::Equal, gran_hooke(c, 0.5), 1000);
  const Snap rc = run_scene(s, Masses::Equal, cohesive(c), 1000, nullptr, {"newton off on"});
  double xerr = 0, xbase = 0;
  for (int i = 0; i < s.natoms(); i++) {
    xerr = std::max(xerr, norm(separation(s, ra.x[i], rb.x[i])));
    xbase = std::max(xbase, norm(separation(s, ra.x[i], rc.x[i])));
  }
  printf("[measured] %s, equal masses, no friction: positions after 1000 steps, ours vs gran/hooke "
         "%.3e, ours newton on vs off %.3e\n", name_of(dim).c_str(), xerr, xbase);
  EXPECT_LE(xerr, 1e-8);
}

// With equal masses and friction the forces still agree to round-off; the torques differ by
// the lever only: ours is -(R_i + delta/2) n x F_t, gran/hooke's -R_i n x F_t, so
// T_ours - T_hooke = sum over the atom's contacts of -(delta/2) n x F_t, which the test rebuilds
// pair by pair from compute pair/local.
TEST_P(Crosscheck, GranHookeEqualMassesTorqueDiffersByTheLever)
{
  const int dim = GetParam();
  const Scene s = scene_of(dim);
  const Coeffs c = MODEL_COEFFS;
  std::vector<Vec> lever(s.natoms(), Vec{0, 0, 0});
  const Snap a = run_scene(s, Masses::Equal, cohesive(c), 0, [&](Lammps &L) {
    for (const auto &[ti, tj, q] : pair_local(L, "p2 p3 p4 p5")) {
      // n from i to j's image; pair/local's dx would point from the lower to the higher id
      const Vec del = separation(s, L.position(ti), L.position(tj));
      const Vec n = (1.0 / norm(del)) * del;
      const Vec ft{q[0], q[1], q[2]};
      const Vec dt = (-0.5 * q[3]) * cross(n, ft);
      lever[ti - 1] = lever[ti - 1] + dt;
      lever[tj - 1] = lever[tj - 1] + dt;
    }
  });
  const Snap b = run_scene(s, Masses::Equal, gran_hooke(c, 0.5), 0);
  const Diff df = diff(a.f, b.f), dt = diff(a.t, b.t);
  report(name_of(dim) + ", equal masses: force, ours vs gran/hooke", df);
  report(name_of(dim) + ", equal masses: torque, ours vs gran/hooke", dt);
  EXPECT_LE(df.max_rel, 1e-12);
  ASSERT_GT(dt.scale, 1.0);
  EXPECT_GT(dt.rel(), 1e-4) << "the levers differ: the torques must too";
  std::vector<Vec> corrected;
  for (int i = 0; i < s.natoms(); i++) corrected.push_back(b.t[i] + lever[i]);
  const Diff dc = diff(a.t, corrected);
  report(name_of(dim) + ", equal masses: torque, ours vs gran/hooke + lever term", dc);
  EXPECT_LE(dc.rel(), 1e-12);

  // over 1000 steps the lever difference shows up in the trajectory
  const Snap ra = run_scene(s, Masses::Equal, cohesive(c), 1000);
  const Snap rb = run_scene(s, Masses::Equal, gran_hooke(c, 0.5), 1000);
  double xerr = 0;
  for (int i = 0; i < s.natoms(); i++) xerr = std::max(xerr, norm(separation(s, ra.x[i], rb.x[i])));
  printf("[measured] %s, equal masses, friction on: positions after 1000 steps differ by %.3e\n",
         name_of(dim).c_str(), xerr);
  EXPECT_GT(xerr, 1e-9);
}

// Where the mapping is not exact. 3D: masses from a density (m ~ R^3, R in 0.9..1.1), so meff
// differs from pair to pair; gran/hooke is mapped with the meff of two unit-radius particles.
// 2D cell: equal discs, but the wall held by fix freeze, for which gran/hooke takes meff = m of
// the mobile disc (twice m/2) on the wall contacts.  The differences are measured and must appear.
TEST_P(Crosscheck, GranHookeWhereTheMappingIsNotExact)
{
  const int dim = GetParam();
  const Scene s = scene_of(dim);
  const Coeffs c = MODEL_COEFFS;
  const Masses m = dim == 2 ? Masses::Equal : Masses::Density;
  const double meff = dim == 2 ? 0.5 : 0.5 * 4.0 * M_PI / 3.0;
  const std::vector<std::string> extra = dim == 2 ? std::vector<std::string>{"fix freeze wall freeze"}
                                                  : std::vector<std::string>{};
  const std::string label = name_of(dim) + (dim == 2 ? ", wall by fix freeze" : ", density masses");
  const Snap a = run_scene(s, m, cohesive(c), 0, nullptr, extra);
  const Snap b = run_scene(s, m, gran_hooke(c, meff), 0, nullptr, extra);
  const Diff df = diff(a.f, b.f), dt = diff(a.t, b.t);
  report(label + ": force, ours vs gran/hooke", df);
  report(label + ": torque, ours vs gran/hooke", dt);
  const Snap ra = run_scene(s, m, cohesive(c), 1000, nullptr, extra);
  const Snap rb = run_scene(s, m, gran_hooke(c, meff), 1000, nullptr, extra);
  double xerr = 0;
  for (int i = 0; i < s.natoms(); i++) xerr = std::max(xerr, norm(separation(s, ra.x[i], rb.x[i])));
  printf("[measured] %s: positions after 1000 steps, ours vs gran/hooke, differ by %.3e\n",
         label.c_str(), xerr);
  EXPECT_GT(df.max_rel, 1e-4) << "the dashpots must differ";
  EXPECT_GT(dt.rel(), 1e-4);
  EXPECT_GT(xerr, 1e-6);
}

// ---------------------------------------------------------------- the attraction, range > 0

// On the same scene, range 0.05 against range 0: the difference must be large, and it must be
// exactly the force of the pairs in the gap 0 <= delta < range, by the plain reference law.
TEST_P(Crosscheck, AttractionChangesTheAnswer)
{
  const int dim = GetParam();
  const Scene s = scene_of(dim);
  Coeffs c = MODEL_COEFFS;
  c.range = 0.05;
  const PairCount pc = count_pairs(s, c.range);
  printf("[measured] %s: %d overlapping pairs, %d in the attraction zone\n", name_of(dim).c_str(),
         pc.overlap, pc.zone);
  ASSERT_GT(pc.zone, s.natoms() / 8) << "the scene must have pairs in the attraction zone";

  const Snap with = run_scene(s, Masses::Density, cohesive(c), 0);
  const Snap without = run_scene(s, Masses::Density, granular(MODEL_COEFFS), 0);
  std::vector<Vec> df(s.natoms()), dtq(s.natoms());
  for (int i = 0; i < s.natoms(); i++) {
    df[i] = with.f[i] - without.f[i];
    dtq[i] = with.t[i] - without.t[i];
  }
  // the reference: the zone pairs alone
  std::vector<Vec> ref_f(s.natoms(), Vec{0, 0, 0}), ref_t(s.natoms(), Vec{0, 0, 0});
  for (int i = 0; i < s.natoms(); i++)
    for (int j = i + 1; j < s.natoms(); j++) {
      Body bi = s.bodies[i], bj = s.bodies[j];
      bj.x = bi.x - separation(s, bi.x, bj.x);
      const double delta = norm(bi.x - bj.x) - bi.radius - bj.radius;
      if (delta < 0 || delta >= c.range) continue;
      const PairResult p = reference_pair(bi, bj, c);
      ASSERT_TRUE(p.active);
      ref_f[i] = ref_f[i] + p.force_i;
      ref_f[j] = ref_f[j] - p.force_i;
      ref_t[i] = ref_t[i] + p.torque_i;
      ref_t[j] = ref_t[j] + p.torque_j;
    }
  const Diff change = diff(df, std::vector<Vec>(s.natoms(), Vec{0, 0, 0}));
  report(name_of(dim) + ": force change range 0.05 vs range 0 (|change|)", change);
  EXPECT_GT(change.max_abs, 0.1 * c.kn * c.range) << "the attraction must change the forces";
  double scale = 0;
  for (const auto &f : with.f) scale = std::max(scale, norm(f));
  const Diff zf = diff(df, ref_f), zt = diff(dtq, ref_t);
  report(name_of(dim) + ": force change vs zone pairs by the reference law", zf);
  report(name_of(dim) + ": torque change vs zone pairs by the reference law", zt);
  EXPECT_LE(zf.max_abs, 1e-10 * scale);
  EXPECT_LE(zt.rel(), 1e-9);

  // and the trajectories part
  const Snap ra = run_scene(s, Masses::Density, cohesive(c), 1000);
  const Snap rb = run_scene(s, Masses::Density, cohesive(MODEL_COEFFS), 1000);
  double xerr = 0;
  for (int i = 0; i < s.natoms(); i++) xerr = std::max(xerr, norm(separation(s, ra.x[i], rb.x[i])));
  printf("[measured] %s: positions after 1000 steps, range 0.05 vs range 0, differ by %.3e\n",
         name_of(dim).c_str(), xerr);
  EXPECT_GT(xerr, 1e-3);
}

INSTANTIATE_TEST_SUITE_P(Scene, Crosscheck, ::testing::Values(3, 2),
                         [](const auto &info) { return info.param == 2 ? std::string("cell2d") : std::string("packing3d"); });

}    // namespace
