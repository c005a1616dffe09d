// fix wall/gran/cohesive (doc/fix_wall_gran_cohesive.rst): the pair style's contact law with the
// wall as partner of radius 0 and infinite mass.
//  - range 0 against LAMMPS's `fix wall/gran granular hooke KN GAMMAN damping velocity
//    tangential linear_nohistory GAMMAS/GAMMAN MU`: forces to round-off on planes (x, y, z; 2D
//    and 3D; one or two walls) and on a z cylinder; torques to round-off once the lever is
//    accounted for (fix wall/gran turns its friction about R_i, this fix about the middle of the
//    overlap, R_i + gap/2, as the pair style does); trajectories to round-off over 500 steps with
//    particles colliding with each other and with still, sheared and wiggled walls, with spins
//    held (fix nve) or without friction (fix nve/sphere), and measured with both;
//  - the attraction against the law by hand: kn gap inside range, nothing from range on, the
//    pull-off force kn range (a sphere held by 0.9 of it stays, by 1.1 of it leaves); every
//    wall and wall motion against the plain reference law, with the global vector (force on
//    the wall, energy, dissipated power, contacts) and the per-atom contacts array;
//  - bad input, each an error naming keyword and value;
//  - restart: a wiggled wall continues in phase; 2 MPI ranks give what one process gives
//    (Ranks.*, run under mpirun by ctest as test_wall_np2).
// The measured numbers are printed ("[measured] ...").
#include "wall_fixture.h"

#include "comm.h"
#include "domain.h"
#include "fix.h"
#include "info.h"

#include <cstdio>
#include <functional>
#include <tuple>

using namespace grancoh_test;

namespace {

// ---------------------------------------------------------------- scenes

struct Scene {
  int dim = 3;
  Vec lo{0, 0, 0}, hi{0, 0, 0};
  bool periodic[3] = {true, true, true};
  std::vector<Body> bodies;
  int natoms() const { return static_cast<int>(bodies.size()); }
};

// how a scene is laid out: the gaps of the layer at the wall in (-jit, jit), radii 1 +- spread,
// lattice spacing a jittered by +- shake, random velocities in +- vrand plus `toward` the wall,
// random spins in +- 2
struct Layout {
  double jit, spread, a, shake, vrand, toward;
};
// at rest the overlaps give forces of 1e5: for the forces of one step
const Layout LOOSE{0.04, 0.1, 1.9, 0.05, 1.0, 0.5};
// overlaps of a few 1e-3, as in a packing under load: for trajectories
const Layout CALM{0.004, 0.002, 2.0, 0.002, 0.3, 0.3};

// Layers of spheres at both walls of a box bounded along `axis` by planes at 0 and height,
// periodic along the others (n spheres a side); the layer next to a wall touches it, the next
// layers touch or overlap it and each other, and the innermost layers of the two walls touch
// (the stacks hold each other against the walls).
Scene planes(int dim, int axis, unsigned seed, int n, int layers, const Layout &lay = LOOSE)
{
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Scene s;
  s.dim = dim;
  const double a = lay.a, len = n * a, height = 2 * (1.0 + (layers - 1) * a) + a;
  int other[2], nother = 0;
  for (int k = 0; k < dim; k++)
    if (k != axis) other[nother++] = k;
  for (int k = 0; k < 3; k++) {
    s.lo[k] = 0.0;
    s.hi[k] = len;
  }
  s.hi[axis] = height;
  s.periodic[axis] = false;
  if (dim == 2) {
    s.lo[2] = -0.5;
    s.hi[2] = 0.5;
  }
  const int n2 = dim == 2 ? 1 : n;
  for (int side = 0; side < 2; side++)
    for (int layer = 0; layer < layers; layer++)
      for (int q = 0; q < n2; q++)
        for (int p = 0; p < n; p++) {
          Body b;
          b.radius = 1.0 + lay.spread * u(gen);
          const double off = layer == 0 ? b.radius + lay.jit * u(gen) : 1.0 + layer * a + lay.shake * u(gen);
          b.x = {0, 0, 0};
          b.x[axis] = side == 0 ? off : height - off;
          b.x[other[0]] = (p + 0.5) * a + lay.shake * u(gen);
          if (dim == 3) b.x[other[1]] = (q + 0.5) * a + lay.shake * u(gen);
          b.v = {lay.vrand * u(gen), lay.vrand * u(gen), dim == 2 ? 0.0 : lay.vrand * u(gen)};
          b.v[axis] += side == 0 ? -lay.toward : lay.toward;
          b.w = {dim == 2 ? 0.0 : 2 * u(gen), dim == 2 ? 0.0 : 2 * u(gen), 2 * u(gen)};
          s.bodies.push_back(b);
        }
  return s;
}

// Rings of spheres inside a z cylinder of radius rc about the z axis: the outer ring touches
// the wall, the inner rings (spacing a) touch or overlap it; in 3D `nz` such rings along z
// (periodic, spacing 2).  `toward` points outwards.
Scene cylinder(int dim, unsigned seed, double rc, int rings, int nz = 3, const Layout &lay = LOOSE)
{
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Scene s;
  s.dim = dim;
  s.lo = {-rc - 1.0, -rc - 1.0, dim == 2 ? -0.5 : 0.0};
  s.hi = {rc + 1.0, rc + 1.0, dim == 2 ? 0.5 : 2.0 * nz};
  s.periodic[0] = s.periodic[1] = false;
  for (int k = 0; k < (dim == 2 ? 1 : nz); k++)
    for (int ring = 0; ring < rings; ring++) {
      const double d = rc - 1.0 - ring * lay.a;
      const int around = static_cast<int>(2 * M_PI * d / 2.2);
      for (int m = 0; m < around; m++) {
        Body b;
        b.radius = 1.0 + lay.spread * u(gen);
        const double dist = ring == 0 ? rc - b.radius - lay.jit * u(gen) : d + lay.shake * u(gen);
        const double th = 2 * M_PI * (m + 0.5 * (ring % 2) + 2 * lay.shake * u(gen)) / around;
        b.x = {dist * std::cos(th), dist * std::sin(th),
               dim == 2 ? 0.0 : 2.0 * k + 1.0 + lay.shake * u(gen)};
        b.v = {lay.vrand * u(gen) + lay.toward * std::cos(th),
               lay.vrand * u(gen) + lay.toward * std::sin(th), dim == 2 ? 0.0 : lay.vrand * u(gen)};
        b.w = {dim == 2 ? 0.0 : 2 * u(gen), dim == 2 ? 0.0 : 2 * u(gen), 2 * u(gen)};
        s.bodies.push_back(b);
      }
    }
  return s;
}

// the scene in a LAMMPS instance: box, atoms, density 1 (discs in 2D); `before`: commands
// before the box is made (processors)
void build(Lammps &L, const Scene &s, const std::vector<std::string> &before = {})
{
  std::string bnd = "boundary";
  for (int k = 0; k < 3; k++) bnd += s.periodic[k] ? " p" : " f";
  L.cmds({"units lj", "atom_style sphere", "atom_modify map array",
          "dimension " + std::to_string(s.dim), bnd, "newton on", "comm_modify vel yes"});
  L.cmds(before);
  L.cmds({"region box block " + num(s.lo[0]) + " " + num(s.hi[0]) + " " + num(s.lo[1]) + " " +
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
  L.cmd(s.dim == 2 ? "set atom * density/disc 1.0" : "set atom * density 1.0");
}

// ---------------------------------------------------------------- the fixes

std::string ours(const Coeffs &c, const std::string &wall)
{
  return "fix wall all wall/gran/cohesive " + coeffs_of(c) + " " + wall;
}

// LAMMPS's granular wall with the same law at range 0
std::string theirs(const Coeffs &c, const std::string &wall, const std::string &style = "wall/gran")
{
  return "fix wall all " + style + " " + granular_model(c) + " " + wall;
}

const Coeffs SPRING{5e6, 0.0, 0.0, 0.0, 0.0};    // gamman 0: damping velocity with 0

// ---------------------------------------------------------------- state

// the nearest point of a wall to x (planes: the nearer of lo and hi, as fix wall/gran picks)
struct Wall {
  int style = 2;    // 0, 1, 2: x, y, z plane; 3: z cylinder
  double lo = -1e20, hi = 1e20, rc = 0;
  Vec vel{0, 0, 0};    // velocity of the wall (a spinning cylinder: per point, below)
  double spin = 0;     // a zcylinder sheared along x or y: surface speed, clockwise
  Vec point(const Vec &x) const
  {
    Vec p = x;
    if (style == 3) {
      const double d = std::sqrt(x[0] * x[0] + x[1] * x[1]);
      p[0] = x[0] * rc / d;
      p[1] = x[1] * rc / d;
    } else {
      p[style] = (x[style] - lo < hi - x[style]) ? lo : hi;
    }
    return p;
  }
  Vec velocity(const Vec &x) const
  {
    if (style == 3 && spin != 0) {
      const double d = std::sqrt(x[0] * x[0] + x[1] * x[1]);
      return {spin * x[1] / d, -spin * x[0] / d, 0.0};
    }
    return vel;
  }
  double gap(const Body &b) const { return norm(b.x - point(b.x)) - b.radius; }
};

// the reference law with the wall as body j: radius 0 at the nearest point, the wall's velocity,
// no spin; with the dissipated powers
struct WallResult : PairResult {
  double gap = 0, pdash = 0, pfric = 0;
  Vec point{0, 0, 0};
};
WallResult reference_wall(const Body &a, const Wall &wall, const Coeffs &c)
{
  Body w;
  w.x = wall.point(a.x);
  w.v = wall.velocity(a.x);
  w.w = {0, 0, 0};
  w.radius = 0.0;
  WallResult out;
  static_cast<PairResult &>(out) = reference_pair(a, w, c);
  out.point = w.x;
  const Vec n = (1.0 / norm(a.x - w.x)) * (a.x - w.x);
  out.gap = norm(a.x - w.x) - a.radius;
  if (!out.active) return out;
  const Vec dv = a.v - w.v;
  const double vn = dot(dv, n);
  const Vec vt = dv - vn * n - cross(a.radius * a.w, n);
  const Vec ft = out.force_i - dot(out.force_i, n) * n;
  out.pdash = c.gamman * vn * vn;
  out.pfric = norm(ft) * norm(vt);
  return out;
}

// the bodies as LAMMPS holds them now
std::vector<Body> bodies_of(Lammps &L, const Scene &s)
{
  std::vector<Body> out = s.bodies;
  const auto x = gathered3(L, L.lmp->atom->x), v = gathered3(L, L.lmp->atom->v),
             w = gathered3(L, L.lmp->atom->omega);
  for (int i = 0; i < s.natoms(); i++) {
    out[i].x = x[i];
    out[i].v = v[i];
    out[i].w = w[i];
  }
  return out;
}

// the forces and torques of the wall alone at step 0 (no pair style)
Snap step_zero(const Scene &s, const std::string &fix, bool vector = false,
               const std::vector<std::string> &extra = {})
{
  Lammps L;
  build(L, s);
  L.cmds(extra);
  L.cmd(fix);
  L.cmd("run 0 post no");
  return snap(L, vector);
}

// the torque of fix wall/gran (lever R_i) turned to the lever R_i + gap/2
std::vector<Vec> relevered(const Scene &s, const Wall &wall, const std::vector<Vec> &t)
{
  std::vector<Vec> out;
  for (int i = 0; i < s.natoms(); i++) {
    const Body &b = s.bodies[i];
    out.push_back(((b.radius + 0.5 * wall.gap(b)) / b.radius) * t[i]);
  }
  return out;
}

// how the atoms touch the wall: in contact, on the Coulomb cap, viscous (reference law)
struct Branches {
  int contacts = 0, capped = 0, viscous = 0;
};
Branches branches(const Scene &s, const Wall &wall, const Coeffs &c)
{
  Branches br;
  for (const auto &b : s.bodies) {
    const WallResult r = reference_wall(b, wall, c);
    if (!r.active) continue;
    br.contacts++;
    const Vec n = (1.0 / norm(b.x - r.point)) * (b.x - r.point);
    const double fn = dot(r.force_i, n);
    const double ft = norm(r.force_i - fn * n);
    if (ft == 0) continue;
    if (std::abs(ft - c.mu * std::abs(fn)) <= 1e-12 * ft) br.capped++;
    else br.viscous++;
  }
  return br;
}

const char *const AXIS = "xyz";

// the comparisons with fix wall/gran need the GRANULAR package
// ---------------------------------------------------------------- (a) step 0, planes

struct PlaneCase {
  int dim, axis;
};
class Planes : public ::testing::TestWithParam<PlaneCase> {};

TEST_P(Planes, StepZeroMatchesWallGranGranular)
{
  NEEDS_GRANULAR();
  const auto [dim, axis] = GetParam();
  const Scene s = planes(dim, axis, 2025 + axis, dim == 2 ? 24 : 6, 1);
  const double height = s.hi[axis];
  const std::string plane = std::string(1, AXIS[axis]) + "plane";
  for (const std::string which : {"both", "lo", "hi"}) {
    Wall wall;
    wall.style = axis;
    if (which != "hi") wall.lo = 0.0;
    if (which != "lo") wall.hi = height;
    const std::string args = plane + " " + (which != "hi" ? "0" : "NULL") + " " +
        (which != "lo" ? num(height) : std::string("NULL"));
    for (const Coeffs &c : {MODEL, CAPPED, NOFRICTION, SPRING}) {
      const std::string label = std::to_string(dim) + "D " + args + ", gammas " + num(c.gammas) +
          ", gamman " + num(c.gamman);
      const Branches br = branches(s, wall, c);
      const Snap a = step_zero(s, ours(c, args), true);
      const Snap b = step_zero(s, theirs(c, args));
      const Diff df = diff(a.f, b.f), dt = diff(a.t, relevered(s, wall, b.t));
      report(label + ": force", df);
      if (c.gammas > 0) report(label + ": torque (lever R_i+gap/2)", dt);
      ASSERT_GT(br.contacts, s.natoms() / (which == "both" ? 4 : 8)) << label;
      EXPECT_EQ(a.vec[6], br.contacts) << label;
      ASSERT_GT(df.scale, 1e3) << label;
      EXPECT_LE(df.max_rel, 1e-12) << label;
      EXPECT_LE(dt.max_rel, 1e-12) << label;
      if (c.gammas > 0) {
        printf("[measured] %s: %d contacts, %d on the Coulomb cap, %d viscous\n", label.c_str(),
               br.contacts, br.capped, br.viscous);
        ASSERT_GT(dt.scale, 1.0) << label << ": friction must act";
        // and the lever matters: fix wall/gran's own torques are not ours
        EXPECT_GT(diff(a.t, b.t).rel(), 1e-4) << label;
        if (c.gammas > 1e3) EXPECT_GT(br.capped, br.contacts / 2) << label;
        else EXPECT_GT(br.viscous, br.contacts / 2) << label;
      } else {
        for (const auto &t : a.t) EXPECT_EQ(norm(t), 0.0) << label;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Wall, Planes,
                         ::testing::Values(PlaneCase{3, 2}, PlaneCase{3, 0}, PlaneCase{3, 1},
                                           PlaneCase{2, 1}, PlaneCase{2, 0}),
                         [](const auto &info) {
                           return std::to_string(info.param.dim) + "d_" +
                               std::string(1, AXIS[info.param.axis]) + "plane";
                         });

// ---------------------------------------------------------------- (a) step 0, z cylinder

class Cylinder : public ::testing::TestWithParam<int> {};

// against fix wall/gran zcylinder where LAMMPS has it (removed in 2026: skipped there), and
// against fix wall/gran/region with a cylinder region (whose geometry is computed another way:
// round-off of the distance to the wall, relative to the overlap)
TEST_P(Cylinder, StepZeroMatchesWallGranGranular)
{
  NEEDS_GRANULAR();
  const int dim = GetParam();
  const double rc = 8.0;
  const Scene s = cylinder(dim, 77 + dim, rc, 1);
  Wall wall;
  wall.style = 3;
  wall.rc = rc;
  const std::string args = "zcylinder " + num(rc);
  const std::string region = "region cyl cylinder z 0 0 " + num(rc) + " INF INF side in";
  bool have_zcylinder = true;
  for (const Coeffs &c : {MODEL, CAPPED, NOFRICTION}) {
    const std::string label = std::to_string(dim) + "D zcylinder, gammas " + num(c.gammas);
    const Branches br = branches(s, wall, c);
    ASSERT_GT(br.contacts, s.natoms() / 4);
    const Snap a = step_zero(s, ours(c, args), true);
    EXPECT_EQ(a.vec[6], br.contacts) << label;
    {
      Lammps L;
      build(L, s);
      const std::string e = L.error_of(theirs(c, args));
      if (e.find("zcylinder") != std::string::npos) have_zcylinder = false;
      else ASSERT_EQ(e, "");
    }
    if (have_zcylinder) {
      const Snap b = step_zero(s, theirs(c, args));
      const Diff df = diff(a.f, b.f), dt = diff(a.t, relevered(s, wall, b.t));
      report(label + ": force vs wall/gran zcylinder", df);
      if (c.gammas > 0) report(label + ": torque vs wall/gran zcylinder", dt);
      ASSERT_GT(df.scale, 1e3);
      EXPECT_LE(df.max_rel, 1e-12) << label;
      EXPECT_LE(dt.max_rel, 1e-12) << label;
    }
    const Snap r = step_zero(s, theirs(c, "region cyl", "wall/gran/region"), false, {region});
    const Diff df = diff(a.f, r.f), dt = diff(a.t, relevered(s, wall, r.t));
    report(label + ": force vs wall/gran/region cylinder", df);
    if (c.gammas > 0) report(label + ": torque vs wall/gran/region cylinder", dt);
    ASSERT_GT(df.scale, 1e3);
    EXPECT_LE(df.max_rel, 1e-10) << label;
    EXPECT_LE(dt.max_rel, 1e-10) << label;
    if (c.gammas > 0) {
      EXPECT_GT(dt.scale, 1.0);
    }
  }
  if (!have_zcylinder)
    printf("[measured] this LAMMPS has no fix wall/gran zcylinder: compared with wall/gran/region only\n");
}

INSTANTIATE_TEST_SUITE_P(Wall, Cylinder, ::testing::Values(3, 2),
                         [](const auto &info) { return std::to_string(info.param) + "d"; });

// ---------------------------------------------------------------- (a) trajectories

struct TrajCase {
  std::string name;
  int dim;
  int axis;            // 0..2: planes along it; 3: z cylinder
  std::string args;    // wallstyle and motion, with HEIGHT for the upper plane
};

std::string with_height(std::string args, double height)
{
  const auto at = args.find("HEIGHT");
  if (at != std::string::npos) args.replace(at, 6, num(height));
  return args;
}

class Trajectories : public ::testing::TestWithParam<TrajCase> {};

// the particles collide with each other (our pair with range 0 against pair granular, the same
// law) and with the wall; 500 steps of 1e-4
TEST_P(Trajectories, MatchWallGranGranular)
{
  NEEDS_GRANULAR();
  const TrajCase tc = GetParam();
  const bool cyl = tc.axis == 3;
  Layout ring = CALM;
  ring.a = 1.995;    // so that the rings touch where their discs line up
  const Scene s = cyl ? cylinder(tc.dim, 5 + tc.dim, 8.0, 2, 3, ring) : planes(tc.dim, tc.axis, 11 + tc.axis, tc.dim == 2 ? 16 : 5, 2, CALM);
  const std::string args = with_height(tc.args, s.hi[cyl ? 0 : tc.axis]);
  const int steps = 500;

  // who: OURS, WALLGRAN (fix wall/gran) or REGION (fix wall/gran/region with a cylinder region:
  // for the still cylinder, also where fix wall/gran has no zcylinder)
  enum { OURS, WALLGRAN, REGION };
  const bool still_cylinder = cyl && args == "zcylinder 8";
  auto run = [&](const Coeffs &c, int who, const std::string &integrator,
                 const std::vector<std::string> &extra = {}) {
    Lammps L;
    build(L, s);
    const bool cohesive = who == OURS;
    if (cohesive) L.cmds({"pair_style gran/hooke/cohesive", "pair_coeff * * " + coeffs_of(c)});
    else
      L.cmds({"pair_style granular", "pair_coeff * * hooke " + num(c.kn) + " " + num(c.gamman) +
                                         " damping velocity tangential linear_nohistory " +
                                         num(c.gamman > 0 ? c.gammas / c.gamman : 0.0) + " " + num(c.mu)});
    if (who == REGION) L.cmd("region cyl cylinder z 0 0 8 INF INF side in");
    std::string e = L.error_of(who == OURS       ? ours(c, args)
                                   : who == REGION ? theirs(c, "region cyl", "wall/gran/region")
                                                   : theirs(c, args));
    if (!e.empty()) return std::make_pair(Snap{}, e);
    L.cmds(extra);
    L.cmd(integrator + (tc.dim == 2 && integrator == "fix nve all nve/sphere" ? " disc" : ""));
    if (tc.dim == 2) L.cmd("fix 2d all enforce2d");
    L.cmds({"timestep 1e-4", "neighbor 0.3 bin", "neigh_modify delay 0 every 1 check yes"});
    // in chunks (which changes nothing): the wall contacts at the end of each are summed (ours)
    double touched = 0;
    for (int done = 0; done < steps; done += 20) {
      L.cmd("run 20 post no");
      if (cohesive) touched += L.lmp->modify->get_fix_by_id("wall")->compute_vector(6);
    }
    Snap sn = snap(L, cohesive);
    if (cohesive) sn.vec[6] = touched;
    return std::make_pair(sn, e);
  };

  struct Variant {
    std::string label, integrator;
    Coeffs c;
    bool roundoff;
  };
  for (const Variant &var : {Variant{"fix nve (spins held), friction", "fix nve all nve", MODEL, true},
                             Variant{"fix nve/sphere, no friction", "fix nve all nve/sphere", NOFRICTION, true},
                             Variant{"fix nve/sphere, friction", "fix nve all nve/sphere", MODEL, false}}) {
    const std::string label = tc.name + ", " + var.label;
    const auto [a, ea] = run(var.c, OURS, var.integrator);
    ASSERT_EQ(ea, "") << label;
    auto [b, eb] = run(var.c, WALLGRAN, var.integrator);
    std::string against = "wall/gran";
    if (!eb.empty() && eb.find("zcylinder") != std::string::npos) {
      if (!still_cylinder) {
        printf("[measured] %s: this LAMMPS has no fix wall/gran zcylinder, skipped\n", label.c_str());
        GTEST_SKIP() << "fix wall/gran zcylinder is not in this LAMMPS (a moving one has no region equivalent here)";
      }
      std::tie(b, eb) = run(var.c, REGION, var.integrator);
      against = "wall/gran/region";
    } else if (still_cylinder) {
      // and the cylinder region gives the same
      const auto [r, er] = run(var.c, REGION, var.integrator);
      ASSERT_EQ(er, "") << label;
      double e = 0;
      for (int i = 0; i < s.natoms(); i++) e = std::max(e, norm(r.x[i] - b.x[i]));
      printf("[measured] %s: positions wall/gran zcylinder vs wall/gran/region cylinder %.3e\n",
             label.c_str(), e);
      EXPECT_LE(e, 1e-9) << label;
    }
    ASSERT_EQ(eb, "") << label;
    // the yardstick of round-off: ours with newton off (every pair sum in another order)
    const auto [base, ec] = run(var.c, OURS, var.integrator, {"newton off on"});
    ASSERT_EQ(ec, "");
    double travel = 0, vscale = 0;
    for (int i = 0; i < s.natoms(); i++) {
      travel = std::max(travel, norm(a.x[i] - s.bodies[i].x));
      vscale = std::max(vscale, norm(a.v[i]));
    }
    auto xdiff = [&](const Snap &p, const Snap &q) {
      double e = 0;
      for (int i = 0; i < s.natoms(); i++) {
        Vec d = p.x[i] - q.x[i];
        for (int k = 0; k < 3; k++)
          if (s.periodic[k] && !(s.dim == 2 && k == 2)) {
            const double len = s.hi[k] - s.lo[k];
            d[k] -= len * std::round(d[k] / len);
          }
        e = std::max(e, norm(d));
      }
      return e;
    };
    const double xerr = xdiff(a, b), xbase = xdiff(a, base);
    const double verr = diff(a.v, b.v).max_abs, werr = diff(a.w, b.w).max_abs;
    printf("[measured] %s, %d steps: wall contacts %g (summed every 20 steps), largest displacement %.3g, velocity %.3g\n",
           label.c_str(), steps, a.vec[6], travel, vscale);
    printf("[measured] %s: positions vs %s %.3e (ours newton on vs off %.3e), velocities "
           "%.3e, spins %.3e\n",
           label.c_str(), against.c_str(), xerr, xbase, verr, werr);
    fflush(stdout);
    EXPECT_GT(travel, 5e-3) << label;
    EXPECT_GT(a.vec[6], 0) << label << ": the wall must hold contacts";
    if (var.roundoff) {
      EXPECT_LE(xerr, 1e-9) << label;
      EXPECT_LE(verr, 1e-7 * vscale) << label;
    } else {
      // the torque lever (R_i + gap/2 against R_i) turns the spins apart: by far more than
      // round-off, by little against the spins themselves
      EXPECT_GT(werr, 1e3 * diff(a.w, base.w).max_abs + 1e-12) << label;
      EXPECT_LE(xerr, 1e-2) << label;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Wall, Trajectories,
    ::testing::Values(TrajCase{"3D zplane", 3, 2, "zplane 0 HEIGHT"},
                      TrajCase{"3D zplane shear x", 3, 2, "zplane 0 HEIGHT shear x 0.5"},
                      TrajCase{"3D zplane wiggle z", 3, 2, "zplane 0 HEIGHT wiggle z 0.005 0.01"},
                      TrajCase{"3D zplane lo wiggle y", 3, 2, "zplane 0 NULL wiggle y 0.02 0.02"},
                      TrajCase{"3D xplane shear z", 3, 0, "xplane 0 HEIGHT shear z -1.0"},
                      TrajCase{"2D yplane shear x", 2, 1, "yplane 0 HEIGHT shear x 0.5"},
                      TrajCase{"2D xplane wiggle x", 2, 0, "xplane 0 HEIGHT wiggle x 0.005 0.01"},
                      TrajCase{"3D zcylinder", 3, 3, "zcylinder 8"},
                      TrajCase{"3D zcylinder shear z", 3, 3, "zcylinder 8 shear z 0.5"},
                      TrajCase{"3D zcylinder wiggle z", 3, 3, "zcylinder 8 wiggle z 0.01 0.01"},
                      TrajCase{"2D zcylinder", 2, 3, "zcylinder 8"}),
    [](const auto &info) {
      std::string n = info.param.name;
      for (auto &ch : n)
        if (!isalnum(static_cast<unsigned char>(ch))) ch = '_';
      return n;
    });

// ---------------------------------------------------------------- (b) the attraction by hand

// one sphere of radius 1 and mass 1, at rest, in a box bounded along the wall's normal
void one_sphere(Lammps &L, int dim, const Vec &x, const std::string &boundary)
{
  L.cmds({"units lj", "atom_style sphere", "atom_modify map array", "dimension " + std::to_string(dim),
          "boundary " + boundary, "comm_modify vel yes",
          dim == 2 ? "region box block -10 10 -10 10 -0.5 0.5" : "region box block -10 10 -10 10 -10 10",
          "create_box 1 box",
          "create_atoms 1 single " + num(x[0]) + " " + num(x[1]) + " " + num(x[2]) + " units box",
          "set atom 1 diameter 2.0", "set atom 1 mass 1.0"});
}

double vec_of(Lammps &L, int k)
{
  return L.lmp->modify->get_fix_by_id("wall")->compute_vector(k);
}

struct Placement {
  std::string label, wall, boundary;
  int dim;
  Vec at;       // where the sphere sits for gap 0
  Vec normal;   // from the wall to the sphere
};
// each wall at gap 0 from a sphere of radius 1
std::vector<Placement> placements()
{
  return {{"zplane lo", "zplane -4 NULL", "p p f", 3, {0.3, -0.2, -3.0}, {0, 0, 1}},
          {"zplane hi", "zplane NULL 6", "p p f", 3, {0.3, -0.2, 5.0}, {0, 0, -1}},
          {"xplane lo", "xplane -9 9", "f p p", 3, {-8.0, 1.0, 2.0}, {1, 0, 0}},
          {"yplane hi 2D", "yplane -9 7.5", "p f p", 2, {1.0, 6.5, 0.0}, {0, -1, 0}},
          {"zcylinder 3D", "zcylinder 7", "f f p", 3, {6.0 * 0.6, 6.0 * 0.8, 1.0}, {-0.6, -0.8, 0}},
          {"zcylinder 2D", "zcylinder 7", "f f p", 2, {-6.0 * 0.8, 6.0 * 0.6, 0.0}, {0.8, -0.6, 0}}};
}

// a sphere at rest at gap g below range is pulled to the wall with kn g; the wall feels the
// opposite; energy 1/2 kn (g^2 - range^2); one contact, in the attraction zone
TEST(Attraction, PulledWithKnGap)
{
  const Coeffs c{1e3, 10.0, 0.05, 3.0, 0.5};
  for (const Placement &p : placements())
    for (const double g : {0.03, 0.001, 0.049}) {
      Lammps L;
      one_sphere(L, p.dim, p.at + g * p.normal, p.boundary);
      L.cmds({ours(c, p.wall), "run 0 post no"});
      const std::string where = p.label + ", gap " + num(g);
      const Vec want = (-c.kn * g) * p.normal;
      const Vec got = L.force(1);
      EXPECT_LE(norm(got - want), 1e-9 * norm(want)) << where;
      for (int k = 0; k < 3; k++) EXPECT_NEAR(vec_of(L, k), -want[k], 1e-9 * norm(want)) << where;
      EXPECT_NEAR(vec_of(L, 3), 0.5 * c.kn * (g * g - c.range * c.range), 1e-9) << where;
      EXPECT_EQ(vec_of(L, 4), 0.0) << where;
      EXPECT_EQ(vec_of(L, 5), 0.0) << where;
      EXPECT_EQ(vec_of(L, 6), 1.0) << where;
      EXPECT_EQ(vec_of(L, 7), 1.0) << where;
      EXPECT_EQ(norm(L.torque(1)), 0.0) << where;
    }
}

// at the range and beyond nothing acts; just inside it the pull is the pull-off force kn range
TEST(Attraction, NothingFromTheRangeOnAndKnRangeJustInside)
{
  const Coeffs c{1e3, 10.0, 0.05, 3.0, 0.5};
  for (const Placement &p : placements()) {
    for (const double g : {0.05 * (1 + 1e-9), 0.051, 0.1, 3.0}) {
      Lammps L;
      one_sphere(L, p.dim, p.at + g * p.normal, p.boundary);
      L.cmds({ours(c, p.wall), "run 0 post no"});
      EXPECT_EQ(norm(L.force(1)), 0.0) << p.label << ", gap " << g;
      for (int k = 0; k < 8; k++) EXPECT_EQ(vec_of(L, k), 0.0) << p.label << ", gap " << g;
    }
    Lammps L;
    const double g = 0.05 * (1 - 1e-9);
    one_sphere(L, p.dim, p.at + g * p.normal, p.boundary);
    L.cmds({ours(c, p.wall), "run 0 post no"});
    EXPECT_NEAR(dot(L.force(1), p.normal), -c.kn * c.range, 1e-6) << p.label << ": the pull-off force";
  }
}

// the pull-off force, dynamically: a sphere touching a zplane is pulled away by a force ramped
// up over 5000 steps (slowly against its contact period).  Held at 0.9 kn range it settles at
// gap F/kn and stays; ramped to 1.1 kn range it leaves when the pull reaches kn range
TEST(Attraction, PullOffForceIsKnRange)
{
  const Coeffs c{1e3, 10.0, 0.05, 0.0, 0.0};
  for (const double share : {0.9, 1.1}) {
    Lammps L;
    one_sphere(L, 3, {0, 0, -9.0}, "p p f");
    const double fmax = share * c.kn * c.range;
    L.cmds({ours(c, "zplane -10 NULL"), "variable pull equal " + num(fmax) + "*((step<5000)*step/5000.0+(step>=5000))",
            "fix pull all addforce 0 0 v_pull", "fix nve all nve", "timestep 1e-3"});
    double left_at = -1;    // the pull when the contact broke
    for (int chunk = 0; chunk < 1000 && left_at < 0; chunk++) {
      L.cmd("run 10 post no");
      if (vec_of(L, 6) == 0.0) left_at = fmax * std::min(1.0, L.lmp->update->ntimestep / 5000.0);
    }
    const double gap = L.position(1)[2] - (-10.0) - 1.0;
    printf("[measured] pulled up to %.2f kn range: gap %.6g after %ld steps, contact broken at a "
           "pull of %.4g (kn range = %g)\n",
           share, gap, static_cast<long>(L.lmp->update->ntimestep), left_at, c.kn * c.range);
    if (share < 1) {
      EXPECT_LT(left_at, 0) << "the attraction must hold";
      EXPECT_NEAR(gap, fmax / c.kn, 1e-6);
      EXPECT_NEAR(vec_of(L, 2), fmax, 1e-3) << "the sphere pulls the wall with the pull";
    } else {
      ASSERT_GT(left_at, 0) << "the sphere must have left";
      EXPECT_NEAR(left_at, c.kn * c.range, 0.01 * c.kn * c.range);
      L.cmd("run 200 post no");
      EXPECT_GT(L.position(1)[2] - (-10.0) - 1.0, 0.5) << "and go on";
    }
  }
}

// every wall and wall motion with the attraction on, against the reference law: forces,
// torques, the global vector and the per-atom contacts array
struct LawCase {
  std::string name;
  int dim, axis;    // axis 3: z cylinder of radius 8
  std::string args;
  int steps;        // run this long with the atoms held (the wiggle moves on)
};
class Law : public ::testing::TestWithParam<LawCase> {};

TEST_P(Law, EveryContactIsTheReferenceLaw)
{
  const LawCase lc = GetParam();
  const bool cyl = lc.axis == 3;
  const Coeffs c{5e6, 1e3, 0.05, 300.0, 0.5};
  // gaps in (-0.1, 0.1): overlaps, the attraction zone and beyond
  Layout wide = LOOSE;
  wide.jit = 0.1;
  const Scene s = cyl ? cylinder(lc.dim, 3 + lc.dim, 8.0, 1, 3, wide) : planes(lc.dim, lc.axis, 9, lc.dim == 2 ? 24 : 6, 1, wide);
  const double height = s.hi[cyl ? 0 : lc.axis];
  const std::string args = with_height(lc.args, height);

  Lammps L;
  build(L, s);
  L.cmds({ours(c, args + " contacts"), "timestep 1e-4", "run " + std::to_string(lc.steps) + " post no"});
  const std::vector<Body> now = bodies_of(L, s);    // held: no integrator

  // the wall where the fix has it at this step
  Wall wall;
  wall.style = cyl ? 3 : lc.axis;
  wall.rc = 8.0;
  wall.lo = 0.0;
  wall.hi = args.find("NULL") != std::string::npos ? 1e20 : height;
  std::istringstream words(args);
  std::vector<std::string> w;
  for (std::string t; words >> t;) w.push_back(t);
  for (size_t k = 0; k < w.size(); k++) {
    if (w[k] == "shear") {
      const int ax = w[k + 1][0] - 'x';
      const double vs = std::stod(w[k + 2]);
      if (cyl && ax != 2) wall.spin = vs;
      else wall.vel[ax] = vs;
    } else if (w[k] == "wiggle") {
      const int ax = w[k + 1][0] - 'x';
      const double amp = std::stod(w[k + 2]), period = std::stod(w[k + 3]);
      const double om = 2 * M_PI / period, phase = om * lc.steps * 1e-4;
      if (ax == wall.style) {
        wall.lo += amp - amp * std::cos(phase);
        if (wall.hi < 1e19) wall.hi += amp - amp * std::cos(phase);
      }
      wall.vel[ax] = amp * om * std::sin(phase);
    }
  }

  const auto f = gathered3(L, L.lmp->atom->f), t = gathered3(L, L.lmp->atom->torque);
  auto *fix = L.lmp->modify->get_fix_by_id("wall");
  const auto contacts = gathered(L, fix->array_atom, fix->size_peratom_cols);
  ASSERT_EQ(fix->size_peratom_cols, 11);
  Vec fwall{0, 0, 0};
  double energy = 0, pdash = 0, pfric = 0, ncontact = 0, nattract = 0, fscale = 0;
  std::vector<Vec> want_f, want_t;
  for (int i = 0; i < s.natoms(); i++) {
    const WallResult r = reference_wall(now[i], wall, c);
    want_f.push_back(r.force_i);
    want_t.push_back(r.torque_i);
    fscale = std::max(fscale, norm(r.force_i));
    const auto &row = contacts[i];
    const std::string who = lc.name + ", atom " + std::to_string(i + 1);
    EXPECT_EQ(row[0], r.active ? 1.0 : 0.0) << who;
    if (!r.active) {
      for (double q : row) EXPECT_EQ(q, 0.0) << who;
      continue;
    }
    fwall = fwall - r.force_i;
    energy += r.energy;
    pdash += r.pdash;
    pfric += r.pfric;
    ncontact += 1;
    if (r.gap > 0) nattract += 1;
    const double tol = 1e-10 * std::max(1.0, norm(r.force_i));
    for (int k = 0; k < 3; k++) {
      EXPECT_NEAR(row[1 + k], r.force_i[k], tol) << who << " contacts force " << k;
      EXPECT_NEAR(row[4 + k], r.point[k], 1e-12 * 10) << who << " contact point " << k;
    }
    EXPECT_EQ(row[7], now[i].radius) << who;
    EXPECT_NEAR(row[8], r.gap, 1e-13) << who;
    EXPECT_NEAR(row[9], r.pdash, 1e-10 * std::max(1.0, r.pdash)) << who;
    EXPECT_NEAR(row[10], r.pfric, 1e-10 * std::max(1.0, r.pfric)) << who;
  }
  const Diff df = diff(want_f, f), dt = diff(want_t, t);
  report(lc.name + ": force vs reference law", df);
  report(lc.name + ": torque vs reference law", dt);
  printf("[measured] %s: %g contacts, %g in the attraction zone\n", lc.name.c_str(), ncontact, nattract);
  ASSERT_GT(nattract, 3) << "the scene must have atoms in the attraction zone";
  ASSERT_GT(ncontact - nattract, 3) << "and atoms in overlap";
  EXPECT_LE(df.max_abs, 1e-10 * fscale);
  EXPECT_LE(dt.max_abs, 1e-10 * std::max(1.0, dt.scale));
  ASSERT_GT(dt.scale, 1.0);
  for (int k = 0; k < 3; k++) EXPECT_NEAR(fix->compute_vector(k), fwall[k], 1e-10 * fscale) << k;
  EXPECT_NEAR(fix->compute_vector(3), energy, 1e-10 * std::abs(energy));
  EXPECT_NEAR(fix->compute_vector(4), pdash, 1e-10 * pdash);
  EXPECT_NEAR(fix->compute_vector(5), pfric, 1e-10 * pfric);
  EXPECT_EQ(fix->compute_vector(6), ncontact);
  EXPECT_EQ(fix->compute_vector(7), nattract);
  EXPECT_EQ(fix->compute_scalar(), fix->compute_vector(3));
  if (lc.args.find("shear") != std::string::npos || lc.args.find("wiggle") != std::string::npos) {
    // the wall's motion must matter: the same atoms by a still wall feel other forces
    Wall still = wall;
    still.vel = {0, 0, 0};
    still.spin = 0;
    std::vector<Vec> f_still;
    for (int i = 0; i < s.natoms(); i++) f_still.push_back(reference_wall(now[i], still, c).force_i);
    EXPECT_GT(diff(want_f, f_still).rel(), 1e-6) << lc.name << ": the motion must change the forces";
  }
}

INSTANTIATE_TEST_SUITE_P(
    Wall, Law,
    ::testing::Values(LawCase{"3D zplane", 3, 2, "zplane 0 HEIGHT", 0},
                      LawCase{"3D zplane lo shear y", 3, 2, "zplane 0 NULL shear y 2.0", 0},
                      LawCase{"3D yplane wiggle y", 3, 1, "yplane 0 HEIGHT wiggle y 0.01 0.008", 37},
                      LawCase{"3D xplane wiggle z", 3, 0, "xplane 0 HEIGHT wiggle z 0.3 0.01", 21},
                      LawCase{"2D xplane shear y", 2, 0, "xplane 0 HEIGHT shear y -1.5", 0},
                      LawCase{"2D yplane wiggle x", 2, 1, "yplane 0 HEIGHT wiggle x 0.3 0.01", 13},
                      LawCase{"3D zcylinder", 3, 3, "zcylinder 8", 0},
                      LawCase{"3D zcylinder spinning", 3, 3, "zcylinder 8 shear x 3.0", 0},
                      LawCase{"3D zcylinder shear z", 3, 3, "zcylinder 8 shear z 2.0", 0},
                      LawCase{"3D zcylinder wiggle z", 3, 3, "zcylinder 8 wiggle z 0.3 0.01", 29},
                      LawCase{"2D zcylinder spinning", 2, 3, "zcylinder 8 shear y -3.0", 0}),
    [](const auto &info) {
      std::string n = info.param.name;
      for (auto &ch : n)
        if (!isalnum(static_cast<unsigned char>(ch))) ch = '_';
      return n;
    });

// fix_modify energy yes puts the wall's energy into the potential energy
TEST(Energy, FixModifyEnergyAddsTheWall)
{
  const Coeffs c{1e3, 10.0, 0.05, 0.0, 0.0};
  Lammps L;
  one_sphere(L, 3, {0, 0, -9.0 + 0.02}, "p p f");
  L.cmds({ours(c, "zplane -10 NULL"), "thermo_modify norm no", "run 0 post no"});
  const double e = 0.5 * c.kn * (0.02 * 0.02 - c.range * c.range);
  EXPECT_NEAR(L.lmp->modify->get_fix_by_id("wall")->compute_scalar(), e, 1e-9);
  EXPECT_EQ(L.pe(), 0.0) << "without fix_modify energy the wall is not in pe";
  L.cmds({"fix_modify wall energy yes", "run 0 post no"});
  EXPECT_NEAR(L.pe(), e, 1e-9);
}

// the timestep against the wall contact of the lightest atom, with the pair style's bounds
TEST(Warnings, TimestepAgainstTheWallContact)
{
  const double period = 2 * M_PI * std::sqrt(1.0 / 1e3);    // mass 1, kn 1e3
  for (const double share : {0.095, 0.105}) {
    Lammps L;
    one_sphere(L, 3, {0, 0, -9.0}, "p p f");
    const std::string log = logged(L, "dt_" + num(share), {ours(Coeffs{1e3, 10.0, 0.05, 0, 0}, "zplane -10 NULL"),
                                   "timestep " + num(share * period), "run 0 post no"});
    const bool warned = log.find("of the wall contact's period 0.1987") != std::string::npos;
    EXPECT_EQ(warned, share > 0.1) << log;
    EXPECT_EQ(log.find("relaxation time"), std::string::npos) << log;
    // once: the next run with the same timestep is quiet
    const std::string again = logged(L, "dt_again_" + num(share), {"run 0 post no"});
    EXPECT_EQ(again.find("wall contact's period"), std::string::npos) << again;
  }
  Lammps L;
  one_sphere(L, 3, {0, 0, -9.0}, "p p f");
  const std::string log = logged(L, "relax", {ours(Coeffs{1e3, 100.0, 0.05, 200.0, 0.5}, "zplane -10 NULL"),
                                              "timestep 0.006", "run 0 post no"});
  EXPECT_NE(log.find("exceeds the relaxation time m/gammas = 0.005"), std::string::npos) << log;
  EXPECT_EQ(log.find("m/gamman"), std::string::npos) << log;
}

// the energy account of a bounce with every term on: the kinetic (translation and rotation)
// plus the wall's energy (fix_modify energy yes) lose what the dissipated power of the global
// vector says, summed over the steps
TEST(Energy, TheDissipatedPowerIsTheEnergyLost)
{
  const Coeffs c{1e3, 5.0, 0.05, 2.0, 0.3};
  const double dt = 1e-5;
  Lammps L;
  one_sphere(L, 3, {0, 0, -9.0 + 0.1}, "p p f");
  set_motion(L, 1, {0.3, 0.0, -1.0}, {0.0, 2.0, 0.0});
  L.cmds({ours(c, "zplane -10 NULL"), "fix_modify wall energy yes", "thermo_modify norm no",
          "fix nve all nve/sphere", "compute ke all ke", "compute rot all erotate/sphere", "timestep " + num(dt),
          "variable diss equal f_wall[5]+f_wall[6]", "fix heat all ave/time 1 1000 1000 v_diss f_wall[6]",
          "run 0 post no"});
  auto energy = [&]() { return L.scalar("ke") + L.scalar("rot") + L.pe(); };
  const double e0 = energy();
  double heat = 0, friction = 0, touched = 0;
  for (int chunk = 0; chunk < 60; chunk++) {
    L.cmd("run 1000 post no");
    heat += L.lmp->modify->get_fix_by_id("heat")->compute_vector(0) * 1000 * dt;
    friction += L.lmp->modify->get_fix_by_id("heat")->compute_vector(1) * 1000 * dt;
    touched += vec_of(L, 6);
  }
  const double e1 = energy();
  printf("[measured] a bounce with every term: energy %.6g -> %.6g, dissipated %.6g (friction "
         "%.4g), balance %.3e of the start\n",
         e0, e1, heat, friction, (e1 - e0 + heat) / e0);
  EXPECT_GT(friction, 0.02 * heat) << "the friction must work too";
  ASSERT_GT(touched, 0);
  EXPECT_GT(heat, 0.05 * e0) << "the dashpot and the friction must work";
  EXPECT_LE(std::abs(e1 - e0 + heat), 2e-3 * e0);    // the sums over steps: O(dt)
}

// ---------------------------------------------------------------- (c) bad input

TEST(Errors, NameKeywordAndValue)
{
  struct Bad {
    std::string args, expect;
    int dim = 3;
    std::string boundary = "p p f";
  };
  const std::vector<Bad> cases = {
      {"kn 1e3 zsphere 0 1", "unknown keyword zsphere"},
      {"gamman 10 zplane 0 NULL", "requires keyword kn"},
      {"zplane 0 NULL", "requires keyword kn"},
      {"kn 1e3", "needs a wallstyle"},
      {"kn -1 zplane 0 NULL", "kn must be > 0, got -1"},
      {"kn 0 zplane 0 NULL", "kn must be > 0, got 0"},
      {"kn 1e3 gamman -2 zplane 0 NULL", "gamman must be >= 0, got -2"},
      {"kn 1e3 range -0.1 zplane 0 NULL", "range must be >= 0, got -0.1"},
      {"kn 1e3 gammas -3 mu 0.5 zplane 0 NULL", "gammas must be >= 0, got -3"},
      {"kn 1e3 gammas 3 mu -0.5 zplane 0 NULL", "mu must be >= 0, got -0.5"},
      {"kn 1e3 gamman inf zplane 0 NULL", "gamman value inf is not a number"},
      {"kn abc zplane 0 NULL", "kn value abc is not a number"},
      {"kn 1e3 kn 2e3 zplane 0 NULL", "keyword kn given twice"},
      {"kn", "kn needs a value"},
      {"kn 1e3 xplane -5 5", "xplane is a wall along x, a periodic dimension"},
      {"kn 1e3 yplane -5 5", "yplane is a wall along y, a periodic dimension"},
      {"kn 1e3 zcylinder 5", "zcylinder needs non-periodic x and y boundaries"},
      {"kn 1e3 zplane -5 5", "zplane is a z wall, and the simulation is 2d", 2, "f f p"},
      {"kn 1e3 zplane NULL NULL", "zplane NULL NULL is no wall"},
      {"kn 1e3 zplane 5 -5", "zplane lo 5 must be below hi -5"},
      {"kn 1e3 zplane 0", "zplane needs lo and hi"},
      {"kn 1e3 zplane zero NULL", "zplane lo value zero is not a number"},
      {"kn 1e3 zcylinder 0", "zcylinder radius must be > 0, got 0", 3, "f f p"},
      {"kn 1e3 zcylinder -4", "zcylinder radius must be > 0, got -4", 3, "f f p"},
      {"kn 1e3 zplane 0 NULL gamman 3", "coefficient gamman must come before the wallstyle zplane"},
      {"kn 1e3 zplane 0 NULL xplane 0 1", "one wallstyle per fix: xplane after zplane"},
      {"kn 1e3 zplane 0 NULL spin z 1", "unknown keyword spin (expected wiggle, shear, contacts or overlap/warn)"},
      {"kn 1e3 zplane 0 NULL overlap/warn -0.1", "overlap/warn must be > 0, got -0.1"},
      {"kn 1e3 zplane 0 NULL overlap/warn x", "overlap/warn value x is not a number"},
      {"kn 1e3 zplane 0 NULL overlap/warn", "overlap/warn needs a value"},
      {"kn 1e3 zplane 0 NULL wiggle z 0.1 0", "wiggle period must be > 0, got 0"},
      {"kn 1e3 zplane 0 NULL wiggle q 0.1 1", "wiggle dimension must be x, y or z, got q"},
      {"kn 1e3 zplane 0 NULL wiggle z 0.1", "wiggle period needs a value"},
      {"kn 1e3 zplane 0 NULL shear z 1", "shear z is normal to the zplane wall"},
      {"kn 1e3 zplane 0 NULL shear x fast", "shear velocity value fast is not a number"},
      {"kn 1e3 zplane 0 NULL shear x 1 wiggle z 0.1 1", "cannot both wiggle and shear"},
      {"kn 1e3 zcylinder 5 wiggle x 0.1 1", "a zcylinder wiggles along z only, not x", 3, "f f p"},
      {"kn 1e3 yplane 0 NULL shear z 1", "shear along z in a 2d simulation", 2, "p f p"},
      {"kn 1e3 zcylinder 5 wiggle z 0.1 1", "wiggle along z in a 2d simulation", 2, "f f p"},
  };
  for (const Bad &bad : cases) {
    Lammps L;
    one_sphere(L, bad.dim, {0, 0, 0}, bad.boundary);
    const std::string e = L.error_of("fix wall all wall/gran/cohesive " + bad.args);
    EXPECT_NE(e.find(bad.expect), std::string::npos) << bad.args << "\n  gave: " << e;
    EXPECT_NE(e.find("wall/gran/cohesive"), std::string::npos) << bad.args << "\n  gave: " << e;
  }
  // atoms without a radius; friction without spins
  {
    Lammps L;
    L.cmds({"units lj", "atom_style atomic", "region box block 0 1 0 1 0 1", "boundary p p f",
            "create_box 1 box"});
    EXPECT_NE(L.error_of("fix wall all wall/gran/cohesive kn 1 zplane 0 NULL").find("requires atom attribute radius"),
              std::string::npos);
  }
  // half a friction warns, as the pair style does
  {
    Lammps L;
    one_sphere(L, 3, {0, 0, 0}, "p p f");
    const std::string log = logged(L, "half_friction", {"fix wall all wall/gran/cohesive kn 1 gammas 3 zplane -5 NULL"});
    EXPECT_NE(log.find("shear friction needs both gammas and mu"), std::string::npos) << log;
  }
}

// ---------------------------------------------------------------- restart

// the time origin of the wiggle is in the restart file: a run continued from it wiggles on in
// phase and ends where the uninterrupted run ends
TEST(Restart, WiggleContinuesInPhase)
{
  const Scene s = planes(3, 2, 31, 4, 2, CALM);
  const std::string file = testing::TempDir() + "wall_wiggle.restart";
  const std::string args = with_height("zplane 0 HEIGHT wiggle z 0.004 0.013", s.hi[2]);
  const Coeffs c{5e6, 1e3, 0.05, 30.0, 0.5};
  auto setup = [&](Lammps &L) {
    L.cmds({ours(c, args), "fix nve all nve/sphere", "timestep 1e-4", "neighbor 0.3 bin",
            "neigh_modify delay 0 every 1 check yes"});
  };
  Snap whole, resumed;
  {
    Lammps L;
    build(L, s);
    L.cmds({"pair_style gran/hooke/cohesive", "pair_coeff * * " + coeffs_of(c)});
    setup(L);
    L.cmds({"run 300 post no", "write_restart " + file, "run 300 post no"});
    whole = snap(L, true);
  }
  {
    Lammps L;
    L.cmds({"read_restart " + file, "comm_modify vel yes"});
    setup(L);
    L.cmd("run 300 post no");
    resumed = snap(L, true);
  }
  double xerr = 0;
  for (int i = 0; i < s.natoms(); i++) xerr = std::max(xerr, norm(whole.x[i] - resumed.x[i]));
  printf("[measured] wiggled wall, 300 + 300 steps against a restart after 300: positions %.3e\n", xerr);
  EXPECT_LE(xerr, 1e-10);
  for (int k = 0; k < 8; k++)
    EXPECT_NEAR(whole.vec[k], resumed.vec[k], 1e-8 * std::max(1.0, std::abs(whole.vec[k]))) << k;
  // a fix of another ID takes nothing from the file: its wall starts its wiggle again, and the
  // run ends elsewhere (the test can tell)
  {
    Lammps L;
    L.cmds({"read_restart " + file, "comm_modify vel yes"});
    L.cmds({ours(c, args).replace(0, 8, "fix afresh"), "fix nve all nve/sphere", "timestep 1e-4",
            "neighbor 0.3 bin", "neigh_modify delay 0 every 1 check yes", "run 300 post no"});
    const Snap afresh = snap(L, false);
    double xafresh = 0;
    for (int i = 0; i < s.natoms(); i++) xafresh = std::max(xafresh, norm(whole.x[i] - afresh.x[i]));
    printf("[measured] the same with the wiggle started again: positions %.3e\n", xafresh);
    EXPECT_GT(xafresh, 1e3 * xerr + 1e-9);
  }
}

// ---------------------------------------------------------------- (d) MPI ranks

// 2 ranks (processors 2 1 1: the box split across the wall) against one process: a bed of
// spheres with attraction and friction on a sheared floor, and discs in a spinning ring
TEST(Ranks, SameAsOneProcess)
{
  int nprocs = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &nprocs);
  const Coeffs c{5e6, 1e3, 0.05, 30.0, 0.5};
  struct Case {
    std::string name;
    Scene s;
    std::string args, processors;
  };
  const Scene bed = planes(3, 2, 41, 6, 2, CALM);
  const Scene ring = cylinder(2, 43, 8.0, 3, 1, CALM);
  for (const Case &cs : {Case{"3D zplane shear x", bed, with_height("zplane 0 HEIGHT shear x 0.5 contacts", bed.hi[2]), "processors 2 1 1"},
                         Case{"2D zcylinder spinning", ring, "zcylinder 8 shear x 2.0 contacts", "processors 1 2 1"}}) {
    auto state = [&](MPI_Comm comm) {
      Lammps L(comm);
      build(L, cs.s, comm == MPI_COMM_SELF || nprocs != 2 ? std::vector<std::string>{} : std::vector<std::string>{cs.processors});
      L.cmds({"pair_style gran/hooke/cohesive", "pair_coeff * * " + coeffs_of(c), ours(c, cs.args),
              cs.s.dim == 2 ? "fix nve all nve/sphere disc" : "fix nve all nve/sphere",
              "timestep 1e-4", "neighbor 0.3 bin", "neigh_modify delay 0 every 1 check yes"});
      if (cs.s.dim == 2) L.cmd("fix 2d all enforce2d");
      L.cmd("run 400 post no");
      Snap sn = snap(L, true);
      auto *fix = L.lmp->modify->get_fix_by_id("wall");
      const auto rows = gathered(L, fix->array_atom, fix->size_peratom_cols);
      int most = L.lmp->atom->nlocal;    // the most atoms any rank holds
      MPI_Allreduce(MPI_IN_PLACE, &most, 1, MPI_INT, MPI_MAX, L.lmp->world);
      return std::make_tuple(sn, rows, L.lmp->comm->nprocs, most);
    };
    const auto [one, rows1, np1, n1] = state(MPI_COMM_SELF);
    const auto [all, rowsn, npn, nn] = state(MPI_COMM_WORLD);
    EXPECT_EQ(np1, 1);
    EXPECT_EQ(npn, nprocs);
    if (nprocs > 1) {
      EXPECT_LT(nn, cs.s.natoms()) << "the atoms must be spread over the ranks";
    }
    double xerr = 0;
    for (int i = 0; i < cs.s.natoms(); i++) xerr = std::max(xerr, norm(one.x[i] - all.x[i]));
    printf("[measured] %s, 400 steps, %d ranks against 1: positions %.3e, wall contacts %g\n",
           cs.name.c_str(), nprocs, xerr, one.vec[6]);
    EXPECT_GT(one.vec[6], 0);
    EXPECT_LE(xerr, 1e-10) << cs.name;
    for (int k = 0; k < 8; k++)
      EXPECT_NEAR(all.vec[k], one.vec[k], 1e-8 * std::max(1.0, std::abs(one.vec[k]))) << cs.name << " vector " << k;
    double cerr = 0, cscale = 0;
    for (size_t i = 0; i < rows1.size(); i++)
      for (size_t k = 0; k < rows1[i].size(); k++) {
        cerr = std::max(cerr, std::abs(rows1[i][k] - rowsn[i][k]));
        cscale = std::max(cscale, std::abs(rows1[i][k]));
      }
    EXPECT_LE(cerr, 1e-8 * cscale) << cs.name << ": per-atom contacts";
  }
}

}    // namespace
