// fix wall/gran/cohesive/region (doc/fix_wall_gran_cohesive_region.rst): the surfaces of a LAMMPS
// region met with the pair style's contact law, the region's surface point as partner of radius 0
// moving with the region.
//  - range 0 against LAMMPS's `fix wall/gran/region granular hooke KN GAMMAN damping velocity
//    tangential linear_nohistory GAMMAS/GAMMAN MU`: block, sphere, cylinder and cone regions,
//    side in and side out, 2D and 3D, still, moving (`move v_x NULL NULL`) and rotating
//    (`rotate`): forces to round-off at every atom, torques of the atoms with one contact to
//    round-off once the lever is accounted for (fix wall/gran/region turns its friction about
//    R_i, this fix about the middle of the overlap, R_i + gap/2); trajectories to round-off over
//    500 steps with the particles colliding with each other and with the region, with spins
//    held (fix nve) or without friction (fix nve/sphere);
//  - the attraction by hand: a sphere at gap g < range from a block face is pulled with kn g,
//    from range on nothing acts (inside and outside a block, inside a sphere); in a corner of a
//    block three contacts (two at an edge, two in a 2D corner), each kn g_k; outside an edge
//    one, along the diagonal; a moving and a rotating region against the law by hand with every
//    term (the wall velocity by differences over one step, as LAMMPS's regions give it);
//  - bad input, each an error naming keyword and value;
//  - restart: a moving region continues as the uninterrupted run; 2 MPI ranks give what one
//    process gives (Ranks.*, run under mpirun by ctest as test_wall_region_np2).
// The measured numbers are printed ("[measured] ...").
#include "wall_fixture.h"

#include "comm.h"
#include "fix.h"
#include "info.h"

#include <cstdio>
#include <functional>
#include <tuple>

using namespace grancoh_test;

namespace {

// ---------------------------------------------------------------- regions and scenes

struct Surface {
  Vec p, n;    // a point of the surface; the unit normal towards the side the atoms are on
};
using Sampler = std::function<Surface(std::mt19937 &)>;

double uniform(std::mt19937 &gen, double a, double b)
{
  return std::uniform_real_distribution<double>(a, b)(gen);
}
Vec unit(const Vec &a)
{
  return (1.0 / norm(a)) * a;
}

// a block lo..hi (2D: the xy faces only); atoms inside (in) or outside, `margin` from the edges
Sampler block_faces(Vec lo, Vec hi, int dim, bool in, double margin)
{
  return [=](std::mt19937 &gen) {
    const int face = static_cast<int>(uniform(gen, 0, 2 * dim - 1e-9));
    const int k = face / 2;
    Surface s;
    // margin < 0: next to an edge along each other axis with chance 0.6, at 0.97 +- 0.04 from
    // the face there (two or three contacts when the atom's radius reaches it)
    for (int q = 0; q < dim; q++) {
      if (margin < 0 && uniform(gen, 0, 1) < 0.6) {
        const double off = 0.97 + uniform(gen, -0.04, 0.04);
        s.p[q] = uniform(gen, 0, 1) < 0.5 ? lo[q] + off : hi[q] - off;
      } else {
        s.p[q] = uniform(gen, lo[q] + std::abs(margin), hi[q] - std::abs(margin));
      }
    }
    if (dim == 2) s.p[2] = 0.0;
    s.p[k] = face % 2 ? hi[k] : lo[k];
    s.n = {0, 0, 0};
    s.n[k] = (face % 2 ? -1.0 : 1.0) * (in ? 1.0 : -1.0);
    return s;
  };
}

// a sphere (2D: the circle in z = 0) of radius rs about c
Sampler sphere_surface(Vec c, double rs, int dim, bool in)
{
  return [=](std::mt19937 &gen) {
    Vec u;
    do {
      u = {uniform(gen, -1, 1), uniform(gen, -1, 1), dim == 2 ? 0.0 : uniform(gen, -1, 1)};
    } while (norm(u) > 1 || norm(u) < 0.1);
    u = unit(u);
    return Surface{c + rs * u, (in ? -1.0 : 1.0) * u};
  };
}

// a cone (a cylinder for rlo == rhi) about the z axis from radius rlo at lo to rhi at hi, with
// its caps in 3D (2D: the lateral surface only, INF bounds); `margin` from the rims
Sampler cone_z(double rlo, double rhi, double lo, double hi, int dim, bool in, double margin)
{
  return [=](std::mt19937 &gen) {
    const double slope = dim == 2 ? 0.0 : (rhi - rlo) / (hi - lo);
    const double th = uniform(gen, 0, 2 * M_PI);
    const double c = std::cos(th), sn = std::sin(th), sign = in ? -1.0 : 1.0;
    Surface s;
    // margin < 0: next to a rim with chance 0.6, at 0.97 +- 0.04 from the other surface there
    const bool rim = margin < 0 && uniform(gen, 0, 1) < 0.6;
    const double off = 0.97 + uniform(gen, -0.04, 0.04);
    if (dim == 3 && uniform(gen, 0, 1) < 0.3) {    // a cap
      const bool top = uniform(gen, 0, 1) < 0.5;
      const double rho = rim ? (top ? rhi : rlo) - off
                             : std::sqrt(uniform(gen, 0, 1)) * ((top ? rhi : rlo) - std::abs(margin));
      s.p = {rho * c, rho * sn, top ? hi : lo};
      s.n = {0, 0, (top ? 1.0 : -1.0) * sign};
      return s;
    }
    const double z = dim == 2 ? 0.0
        : rim               ? (uniform(gen, 0, 1) < 0.5 ? lo + off : hi - off)
                            : uniform(gen, lo + std::abs(margin), hi - std::abs(margin));
    const double r = dim == 2 ? rlo : rlo + (z - lo) * slope;
    s.p = {r * c, r * sn, z};
    s.n = sign * unit(Vec{c, sn, -slope});
    return s;
  };
}

// 2D: a cone along x (c1 = c2 = 0) in the xy plane: the lines y = +-r(x) and the caps x = lo, hi
Sampler cone_x_2d(double rlo, double rhi, double lo, double hi, bool in, double margin)
{
  return [=](std::mt19937 &gen) {
    const double slope = (rhi - rlo) / (hi - lo), sign = in ? -1.0 : 1.0;
    Surface s;
    if (uniform(gen, 0, 1) < 0.25) {
      const bool top = uniform(gen, 0, 1) < 0.5;
      const double r = (top ? rhi : rlo) - margin;
      s.p = {top ? hi : lo, uniform(gen, -r, r), 0.0};
      s.n = {(top ? 1.0 : -1.0) * sign, 0, 0};
      return s;
    }
    const double x = uniform(gen, lo + margin, hi - margin), side = uniform(gen, 0, 1) < 0.5 ? 1.0 : -1.0;
    s.p = {x, side * (rlo + (x - lo) * slope), 0.0};
    s.n = sign * unit(Vec{-slope, side, 0.0});
    return s;
  };
}

struct Scene {
  int dim = 3;
  std::vector<Body> bodies;
  int natoms() const { return static_cast<int>(bodies.size()); }
};

// how a scene is laid out: gaps to the surface in (-jit, jit), radii 1 +- spread, random
// velocities in +- vrand plus `toward` the wall, random spins in +- 2; atoms overlap each other
// by less than `clear`
struct Layout {
  double jit, spread, vrand, toward, clear;
};
const Layout LOOSE{0.04, 0.1, 1.0, 0.5, 0.02};
const Layout CALM{0.004, 0.002, 0.3, 0.3, 0.002};

Scene scene(int dim, const Sampler &surface, unsigned seed, int n, const Layout &lay = LOOSE)
{
  std::mt19937 gen(seed);
  Scene s;
  s.dim = dim;
  for (int attempt = 0; attempt < 200 * n && s.natoms() < n; attempt++) {
    const Surface at = surface(gen);
    Body b;
    b.radius = 1.0 + uniform(gen, -lay.spread, lay.spread);
    b.x = at.p + (b.radius + uniform(gen, -lay.jit, lay.jit)) * at.n;
    bool clear = true;
    for (const Body &o : s.bodies) clear = clear && norm(o.x - b.x) > o.radius + b.radius - lay.clear;
    if (!clear) continue;
    b.v = {uniform(gen, -lay.vrand, lay.vrand), uniform(gen, -lay.vrand, lay.vrand),
           dim == 2 ? 0.0 : uniform(gen, -lay.vrand, lay.vrand)};
    b.v = b.v - lay.toward * at.n;
    if (dim == 2) b.v[2] = 0.0;
    b.w = {dim == 2 ? 0.0 : uniform(gen, -2, 2), dim == 2 ? 0.0 : uniform(gen, -2, 2), uniform(gen, -2, 2)};
    s.bodies.push_back(b);
  }
  return s;
}

// the scene in a LAMMPS instance: a box of +-12 (2D: z periodic, +-0.5), density 1 (discs in
// 2D); `before`: commands before the box is made (processors)
void build(Lammps &L, const Scene &s, const std::vector<std::string> &before = {})
{
  L.cmds({"units lj", "atom_style sphere", "atom_modify map array", "dimension " + std::to_string(s.dim),
          s.dim == 2 ? "boundary f f p" : "boundary f f f", "newton on", "comm_modify vel yes"});
  L.cmds(before);
  L.cmds({std::string("region box block -12 12 -12 12 ") + (s.dim == 2 ? "-0.5 0.5" : "-12 12"),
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

std::string ours(const Coeffs &c, const std::string &tail = "region w")
{
  return "fix wall all wall/gran/cohesive/region " + coeffs_of(c) + " " + tail;
}
// LAMMPS's granular region wall with the same law at range 0
std::string theirs(const Coeffs &c, const std::string &tail = "region w")
{
  return "fix wall all wall/gran/region " + granular_model(c) + " " + tail;
}

// ---------------------------------------------------------------- (a) the regions

struct RegionCase {
  std::string name;
  int dim;
  std::string region;    // after "region w"
  Sampler surface;
  int natoms;
  std::vector<std::string> vars;    // variables the region's motion uses
};

// (gtest prints a case by its name)
void PrintTo(const RegionCase &rc, std::ostream *os)
{
  *os << rc.name;
}

const std::vector<std::string> MOVE_VARS = {"variable mx equal 0.01*sin(2*PI*time/0.02)"};
const std::vector<std::string> SPIN_VARS = {"variable th equal 1.5*time"};

std::vector<RegionCase> region_cases()
{
  const double m = 1.5;    // atoms this far from the rims (one contact each, mostly)
  return {
      {"3D block in", 3, "block -6 6 -5 5 -4 4 side in units box", block_faces({-6, -5, -4}, {6, 5, 4}, 3, true, m), 60, {}},
      {"3D block out", 3, "block -3 3 -3 3 -3 3 side out units box", block_faces({-3, -3, -3}, {3, 3, 3}, 3, false, 0.5), 50, {}},
      {"3D sphere in", 3, "sphere 0 0 0 7 side in units box", sphere_surface({0, 0, 0}, 7, 3, true), 60, {}},
      {"3D sphere out", 3, "sphere 0.5 0 0 3 side out units box", sphere_surface({0.5, 0, 0}, 3, 3, false), 40, {}},
      {"3D cylinder in", 3, "cylinder z 0 0 6 -5 5 side in units box", cone_z(6, 6, -5, 5, 3, true, m), 60, {}},
      {"3D cylinder out", 3, "cylinder z 0 0 3 -4 4 side out units box", cone_z(3, 3, -4, 4, 3, false, 0.5), 50, {}},
      {"3D cone in", 3, "cone z 0 0 4 7 -5 5 side in units box", cone_z(4, 7, -5, 5, 3, true, m), 60, {}},
      {"3D cone out", 3, "cone z 0 0 2 4 -4 4 side out units box", cone_z(2, 4, -4, 4, 3, false, 0.5), 50, {}},
      // atoms at the edges and corners: two or three contacts each
      {"3D block in edges", 3, "block -6 6 -5 5 -4 4 side in units box", block_faces({-6, -5, -4}, {6, 5, 4}, 3, true, -1.5), 50, {}},
      {"3D cylinder in rims", 3, "cylinder z 0 0 6 -5 5 side in units box", cone_z(6, 6, -5, 5, 3, true, -1.5), 50, {}},
      {"3D block in moving", 3, "block -6 6 -5 5 -4 4 side in units box move v_mx NULL NULL",
       block_faces({-6, -5, -4}, {6, 5, 4}, 3, true, m), 60, MOVE_VARS},
      {"3D cylinder in rotating", 3, "cylinder z 0 0 6 -5 5 side in units box rotate v_th 0 0 0 0 0 1",
       cone_z(6, 6, -5, 5, 3, true, m), 60, SPIN_VARS},
      {"3D block in rotating oblique", 3, "block -6 6 -5 5 -4 4 side in units box rotate v_th 0.5 -0.3 0.2 1 1 2",
       block_faces({-6, -5, -4}, {6, 5, 4}, 3, true, m), 60, SPIN_VARS},
      {"2D block in", 2, "block -8 8 -6 6 INF INF side in units box", block_faces({-8, -6, 0}, {8, 6, 0}, 2, true, m), 16, {}},
      {"2D block out", 2, "block -3 3 -3 3 INF INF side out units box", block_faces({-3, -3, 0}, {3, 3, 0}, 2, false, 0.5), 9, {}},
      {"2D sphere in", 2, "sphere 0 0 0 7 side in units box", sphere_surface({0, 0, 0}, 7, 2, true), 14, {}},
      {"2D cylinder out", 2, "cylinder z 0 0 3 INF INF side out units box", cone_z(3, 3, 0, 0, 2, false, 0), 10, {}},
      {"2D cone x in", 2, "cone x 0 0 3 6 -8 8 side in units box", cone_x_2d(3, 6, -8, 8, true, m), 18, {}},
      {"2D block in corners", 2, "block -8 8 -6 6 INF INF side in units box", block_faces({-8, -6, 0}, {8, 6, 0}, 2, true, -1.5), 16, {}},
      {"2D block in moving", 2, "block -8 8 -6 6 INF INF side in units box move v_mx NULL NULL",
       block_faces({-8, -6, 0}, {8, 6, 0}, 2, true, m), 16, MOVE_VARS},
      {"2D block in rotating", 2, "block -8 8 -6 6 INF INF side in units box rotate v_th 0.5 0.3 0 0 0 1",
       block_faces({-8, -6, 0}, {8, 6, 0}, 2, true, m), 16, SPIN_VARS},
  };
}

std::string label_of(const std::string &name)
{
  std::string n = name;
  for (auto &ch : n)
    if (!isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return n;
}

class Regions : public ::testing::TestWithParam<RegionCase> {};

// the forces and torques of the region wall alone (no pair style, atoms held), at step 0 and
// after 30 steps (the moving and rotating regions have moved and have a velocity)
TEST_P(Regions, ForcesMatchWallGranRegionGranular)
{
  NEEDS_GRANULAR();
  const RegionCase rc = GetParam();
  const Scene s = scene(rc.dim, rc.surface, 101 + rc.natoms + rc.dim, rc.natoms);
  ASSERT_GE(s.natoms(), rc.natoms * 3 / 4) << "the scene must be filled";
  const bool moves = !rc.vars.empty();
  for (const int steps : moves ? std::vector<int>{0, 30} : std::vector<int>{0}) {
    for (const Coeffs &c : {MODEL, CAPPED, NOFRICTION}) {
      const std::string label = rc.name + ", step " + std::to_string(steps) + ", gammas " + num(c.gammas);
      auto run = [&](const std::string &fix) {
        Lammps L;
        build(L, s);
        L.cmds(rc.vars);
        L.cmds({"region w " + rc.region, fix + " contacts", "timestep 1e-4",
                "run " + std::to_string(steps) + " post no"});
        return snap(L, fix.find("cohesive") != std::string::npos);
      };
      const Snap a = run(ours(c)), b = run(theirs(c));
      // our per-atom count of contacts; LAMMPS's contact point (of the one contact) for the gap
      std::vector<bool> single(s.natoms());
      std::vector<Vec> relevered(s.natoms());
      int ncontacts = 0, nsingle = 0, nmany = 0;
      for (int i = 0; i < s.natoms(); i++) {
        const int k = static_cast<int>(a.rows[i][0]);
        ncontacts += k;
        single[i] = k == 1;
        nsingle += k == 1;
        nmany += k > 1;
        EXPECT_EQ(b.rows[i][0], k > 0 ? 1.0 : 0.0) << label << ", atom " << i + 1;
        const double radius = s.bodies[i].radius;
        const Vec point{b.rows[i][4], b.rows[i][5], b.rows[i][6]};
        const double gap = norm(a.x[i] - point) - radius;
        relevered[i] = ((radius + 0.5 * gap) / radius) * b.t[i];
      }
      const Diff df = diff(a.f, b.f), dt = diff(a.t, relevered, single);
      report(label + ": force", df);
      if (c.gammas > 0) report(label + ": torque (one contact, lever R_i+gap/2)", dt);
      printf("[measured] %s: %d atoms, %d contacts, %d atoms with one, %d with several\n",
             label.c_str(), s.natoms(), ncontacts, nsingle, nmany);
      EXPECT_EQ(a.vec[6], ncontacts) << label;
      ASSERT_GT(nsingle, s.natoms() / 8) << label;
      if (rc.name.find("edges") != std::string::npos || rc.name.find("rims") != std::string::npos ||
          rc.name.find("corners") != std::string::npos) {
        ASSERT_GE(nmany, rc.dim == 2 ? 1 : 3) << label << ": the scene must have atoms with several contacts";
      }
      ASSERT_GT(df.scale, 1e3) << label;
      EXPECT_LE(df.max_rel, 1e-12) << label;
      EXPECT_LE(dt.max_rel, 1e-12) << label;
      if (c.gammas > 0) {
        ASSERT_GT(dt.scale, 1.0) << label << ": friction must act";
        EXPECT_GT(diff(a.t, b.t, single).rel(), 1e-4) << label << ": the lever must matter";
      } else {
        for (const auto &t : a.t) EXPECT_EQ(norm(t), 0.0) << label;
      }
    }
  }
  if (moves) {
    // the motion must matter: the same atoms by the region held still feel other forces
    auto run = [&](bool still) {
      Lammps L;
      build(L, s);
      L.cmds(rc.vars);
      std::string region = rc.region;
      if (still) region = region.substr(0, region.find(" move")).substr(0, region.find(" rotate"));
      L.cmds({"region w " + region, ours(MODEL), "timestep 1e-4", "run 30 post no"});
      return snap(L, true);
    };
    const Snap moving = run(false), still = run(true);
    const Diff d = diff(moving.f, still.f);
    report(rc.name + ": forces moving against held still", d);
    EXPECT_GT(d.rel(), 1e-4) << rc.name;
  }
}

INSTANTIATE_TEST_SUITE_P(Wall, Regions, ::testing::ValuesIn(region_cases()),
                         [](const auto &info) { return label_of(info.param.name); });

// ---------------------------------------------------------------- (a) trajectories

class Trajectories : public ::testing::TestWithParam<RegionCase> {};

// the particles collide with each other (our pair with range 0 against pair granular) and
// with the region; 500 steps of 1e-4
TEST_P(Trajectories, MatchWallGranRegionGranular)
{
  NEEDS_GRANULAR();
  const RegionCase rc = GetParam();
  const Scene s = scene(rc.dim, rc.surface, 7 + rc.dim, rc.natoms, CALM);
  const int steps = 500;
  auto run = [&](const Coeffs &c, bool cohesive, const std::string &integrator,
                 const std::vector<std::string> &extra = {}) {
    Lammps L;
    build(L, s);
    if (cohesive) L.cmds({"pair_style gran/hooke/cohesive", "pair_coeff * * " + coeffs_of(c)});
    else
      L.cmds({"pair_style granular", "pair_coeff * * hooke " + num(c.kn) + " " + num(c.gamman) +
                                         " damping velocity tangential linear_nohistory " +
                                         num(c.gamman > 0 ? c.gammas / c.gamman : 0.0) + " " + num(c.mu)});
    L.cmds(rc.vars);
    L.cmds({"region w " + rc.region, cohesive ? ours(c) : theirs(c)});
    L.cmds(extra);
    L.cmd(integrator + (rc.dim == 2 && integrator == "fix nve all nve/sphere" ? " disc" : ""));
    if (rc.dim == 2) L.cmd("fix 2d all enforce2d");
    L.cmds({"timestep 1e-4", "neighbor 0.3 bin", "neigh_modify delay 0 every 1 check yes"});
    double touched = 0;
    for (int done = 0; done < steps; done += 20) {
      L.cmd("run 20 post no");
      if (cohesive) touched += L.lmp->modify->get_fix_by_id("wall")->compute_vector(6);
    }
    Snap sn = snap(L, cohesive);
    if (cohesive) sn.vec[6] = touched;
    return sn;
  };
  struct Variant {
    std::string label, integrator;
    Coeffs c;
  };
  for (const Variant &var : {Variant{"fix nve (spins held), friction", "fix nve all nve", MODEL},
                             Variant{"fix nve/sphere, no friction", "fix nve all nve/sphere", NOFRICTION}}) {
    const std::string label = rc.name + ", " + var.label;
    const Snap a = run(var.c, true, var.integrator), b = run(var.c, false, var.integrator);
    const Snap base = run(var.c, true, var.integrator, {"newton off on"});
    double travel = 0, vscale = 0, xerr = 0, xbase = 0;
    for (int i = 0; i < s.natoms(); i++) {
      travel = std::max(travel, norm(a.x[i] - s.bodies[i].x));
      vscale = std::max(vscale, norm(a.v[i]));
      xerr = std::max(xerr, norm(a.x[i] - b.x[i]));
      xbase = std::max(xbase, norm(a.x[i] - base.x[i]));
    }
    const double verr = diff(a.v, b.v).max_abs;
    printf("[measured] %s, %d steps: %d atoms, wall contacts %g (summed every 20 steps), largest "
           "displacement %.3g, velocity %.3g\n",
           label.c_str(), steps, s.natoms(), a.vec[6], travel, vscale);
    printf("[measured] %s: positions vs wall/gran/region %.3e (ours newton on vs off %.3e), "
           "velocities %.3e\n",
           label.c_str(), xerr, xbase, verr);
    fflush(stdout);
    EXPECT_GT(travel, 5e-3) << label;
    EXPECT_GT(a.vec[6], 0) << label << ": the region must hold contacts";
    EXPECT_LE(xerr, 1e-9) << label;
    EXPECT_LE(verr, 1e-7 * vscale) << label;
  }
}

INSTANTIATE_TEST_SUITE_P(Wall, Trajectories,
                         ::testing::ValuesIn([] {
                           std::vector<RegionCase> picked;
                           for (const auto &rc : region_cases())
                             if (rc.name == "3D block in" || rc.name == "3D sphere out" ||
                                 rc.name == "3D cone in" || rc.name == "3D block in moving" ||
                                 rc.name == "3D cylinder in rotating" || rc.name == "2D cone x in" ||
                                 rc.name == "2D block in rotating" || rc.name == "2D block in moving")
                               picked.push_back(rc);
                           return picked;
                         }()),
                         [](const auto &info) { return label_of(info.param.name); });

// ---------------------------------------------------------------- (b) the attraction by hand

// one sphere of radius 1 and mass 1, at rest, in a box of +-10
void one_sphere(Lammps &L, int dim, const Vec &x)
{
  L.cmds({"units lj", "atom_style sphere", "atom_modify map array", "dimension " + std::to_string(dim),
          dim == 2 ? "boundary f f p" : "boundary f f f", "comm_modify vel yes",
          dim == 2 ? "region box block -10 10 -10 10 -0.5 0.5" : "region box block -10 10 -10 10 -10 10",
          "create_box 1 box",
          "create_atoms 1 single " + num(x[0]) + " " + num(x[1]) + " " + num(x[2]) + " units box",
          "set atom 1 diameter 2.0", "set atom 1 mass 1.0"});
}

double vec_of(Lammps &L, int k)
{
  return L.lmp->modify->get_fix_by_id("wall")->compute_vector(k);
}

const Coeffs ATTRACT{1e3, 10.0, 0.05, 3.0, 0.5};

struct Placement {
  std::string label, region;
  int dim;
  Vec at;        // where the sphere sits for gap 0
  Vec normal;    // from the surface to the sphere
};
std::vector<Placement> placements()
{
  return {{"block in, xlo face", "block -5 5 -5 5 -5 5 side in units box", 3, {-4.0, 0.3, -0.2}, {1, 0, 0}},
          {"block in, zhi face", "block -5 5 -5 5 -5 5 side in units box", 3, {0.2, 0.1, 4.0}, {0, 0, -1}},
          {"block out, xhi face", "block -5 5 -5 5 -5 5 side out units box", 3, {6.0, 0.3, -0.2}, {1, 0, 0}},
          {"block out, ylo face", "block -3 3 -3 3 -3 3 side out units box", 3, {0.5, -4.0, 1.0}, {0, -1, 0}},
          {"sphere in", "sphere 0 0 0 7 side in units box", 3, {3.6, 4.8, 0.0}, {-0.6, -0.8, 0}},
          {"sphere out", "sphere 1 0 0 3 side out units box", 3, {1.0, 0.0, 4.0}, {0, 0, 1}},
          {"cylinder in", "cylinder z 0 0 6 -5 5 side in units box", 3, {3.0, -4.0, 0.5}, {-0.6, 0.8, 0}},
          {"2D block in, yhi face", "block -5 5 -5 5 INF INF side in units box", 2, {0.5, 4.0, 0.0}, {0, -1, 0}},
          {"2D sphere out", "sphere 0 0 0 3 side out units box", 2, {-3.2, 2.4, 0.0}, {-0.8, 0.6, 0}}};
}

// a sphere at rest at gap g below range is pulled to the surface with kn g: Region::surface()
// is asked for the contacts within R + range
TEST(Attraction, PulledWithKnGap)
{
  const Coeffs &c = ATTRACT;
  for (const Placement &p : placements())
    for (const double g : {0.03, 0.001, 0.049, -0.02}) {
      Lammps L;
      one_sphere(L, p.dim, p.at + g * p.normal);
      L.cmds({"region w " + p.region, ours(c, "region w contacts"), "run 0 post no"});
      const std::string where = p.label + ", gap " + num(g);
      const Vec want = (-c.kn * g) * p.normal;
      const Vec got = L.force(1);
      EXPECT_LE(norm(got - want), 1e-9 * norm(want)) << where;
      for (int k = 0; k < 3; k++) EXPECT_NEAR(vec_of(L, k), -want[k], 1e-9 * norm(want)) << where;
      EXPECT_NEAR(vec_of(L, 3), 0.5 * c.kn * (g * g - c.range * c.range), 1e-9) << where;
      EXPECT_EQ(vec_of(L, 6), 1.0) << where;
      EXPECT_EQ(vec_of(L, 7), g > 0 ? 1.0 : 0.0) << where;
      EXPECT_EQ(norm(L.torque(1)), 0.0) << where;
      const double *row = L.lmp->modify->get_fix_by_id("wall")->array_atom[L.local_index(1)];
      EXPECT_EQ(row[0], 1.0) << where;
      EXPECT_NEAR(row[8], g, 1e-12) << where;
      const Vec point = p.at - 1.0 * p.normal;
      for (int k = 0; k < 3; k++) EXPECT_NEAR(row[4 + k], point[k], 1e-12) << where;
    }
}

// at the range and beyond nothing acts; just inside it the pull is kn range
TEST(Attraction, NothingFromTheRangeOn)
{
  const Coeffs &c = ATTRACT;
  for (const Placement &p : placements()) {
    for (const double g : {0.05 * (1 + 1e-9), 0.051, 0.1, 1.5}) {
      Lammps L;
      one_sphere(L, p.dim, p.at + g * p.normal);
      L.cmds({"region w " + p.region, ours(c), "run 0 post no"});
      EXPECT_EQ(norm(L.force(1)), 0.0) << p.label << ", gap " << g;
      for (int k = 0; k < 8; k++) EXPECT_EQ(vec_of(L, k), 0.0) << p.label << ", gap " << g;
    }
    Lammps L;
    const double g = 0.05 * (1 - 1e-9);
    one_sphere(L, p.dim, p.at + g * p.normal);
    L.cmds({"region w " + p.region, ours(c), "run 0 post no"});
    EXPECT_NEAR(dot(L.force(1), p.normal), -c.kn * c.range, 1e-6) << p.label << ": the pull-off force";
  }
}

// several surfaces of one region: each is a contact with its own gap
TEST(Attraction, EdgesAndCornersAreSeveralContacts)
{
  const Coeffs &c = ATTRACT;
  struct Corner {
    std::string label, region;
    int dim;
    Vec x;
    std::vector<std::pair<double, Vec>> contacts;    // gap and normal of each
  };
  const double g1 = 0.01, g2 = 0.03, g3 = 0.045;
  const std::vector<Corner> corners = {
      {"block in, corner (3 faces)", "block -5 5 -5 5 -5 5 side in units box", 3,
       {-4 + g1, 4 - g2, -4 + g3}, {{g1, {1, 0, 0}}, {g2, {0, -1, 0}}, {g3, {0, 0, 1}}}},
      {"block in, corner with one face overlapped", "block -5 5 -5 5 -5 5 side in units box", 3,
       {4 + 0.02, 4 - g2, -4 + g3}, {{-0.02, {-1, 0, 0}}, {g2, {0, -1, 0}}, {g3, {0, 0, 1}}}},
      {"block in, edge (2 faces, the third beyond range)", "block -5 5 -5 5 -5 5 side in units box", 3,
       {-4 + g1, 4 - g2, -4 + 0.2}, {{g1, {1, 0, 0}}, {g2, {0, -1, 0}}}},
      {"2D block in, corner (2 faces)", "block -5 5 -5 5 INF INF side in units box", 2,
       {4 - g3, -4 + g1, 0}, {{g3, {-1, 0, 0}}, {g1, {0, 1, 0}}}},
      {"block out, edge (the nearest point: one contact)", "block -5 5 -5 5 -5 5 side out units box", 3,
       {5 + (1 + g2) * std::sqrt(0.5), 5 + (1 + g2) * std::sqrt(0.5), 1.0},
       {{g2, {std::sqrt(0.5), std::sqrt(0.5), 0}}}},
      {"cylinder in, rim (side and cap)", "cylinder z 0 0 6 -5 5 side in units box", 3,
       {0.0, 5 - g1, 4 - g2}, {{g1, {0, -1, 0}}, {g2, {0, 0, -1}}}},
  };
  for (const Corner &k : corners) {
    Lammps L;
    one_sphere(L, k.dim, k.x);
    L.cmds({"region w " + k.region, ours(c, "region w contacts"), "run 0 post no"});
    Vec want{0, 0, 0};
    double energy = 0, attract = 0;
    for (const auto &[g, n] : k.contacts) {
      want = want + (-c.kn * g) * n;
      energy += 0.5 * c.kn * (g * g - c.range * c.range);
      attract += g > 0;
    }
    const Vec got = L.force(1);
    printf("[measured] %s: %zu contacts, force (%.6g %.6g %.6g), |diff| %.3e\n", k.label.c_str(),
           k.contacts.size(), got[0], got[1], got[2], norm(got - want));
    EXPECT_LE(norm(got - want), 1e-9 * norm(want)) << k.label;
    EXPECT_EQ(vec_of(L, 6), static_cast<double>(k.contacts.size())) << k.label;
    EXPECT_EQ(vec_of(L, 7), attract) << k.label;
    EXPECT_NEAR(vec_of(L, 3), energy, 1e-9) << k.label;
    const double *row = L.lmp->modify->get_fix_by_id("wall")->array_atom[L.local_index(1)];
    EXPECT_EQ(row[0], static_cast<double>(k.contacts.size())) << k.label;
    for (int q = 0; q < 3; q++) EXPECT_NEAR(row[1 + q], want[q], 1e-9 * norm(want)) << k.label;
    double nearest = 1e9;
    for (const auto &[g, n] : k.contacts) nearest = std::min(nearest, g);
    EXPECT_NEAR(row[8], nearest, 1e-12) << k.label << ": the gap of the nearest contact";
  }
}

// a moving and a rotating region with every term, against the law by hand: the wall point moves
// with the region's velocity by differences over one step (as LAMMPS's regions give it)
TEST(Law, MovingAndRotatingRegions)
{
  const Coeffs c{1e3, 10.0, 0.05, 3.0, 0.5};
  const double dt = 1e-3;
  const int steps = 17;
  auto time_of = [&](int step) { return step * dt; };
  struct Case {
    std::string label, region;
    std::vector<std::string> vars;
    std::function<Body(const Body &)> wall;    // the wall partner of a sphere at this step
  };
  // block -5 5 ... moving along x by 0.2 sin(2 pi t / 0.05); the sphere near its xlo face
  auto mx = [&](double t) { return 0.2 * std::sin(2 * M_PI * t / 0.05); };
  // cylinder radius 6 about z through (1, 0.5) rotating by theta = 2 t + 3 t^2 (so the angular
  // velocity by differences is not the derivative)
  auto th = [&](double t) { return 2 * t + 3 * t * t; };
  const std::vector<Case> cases = {
      {"block moving along x", "block -5 5 -5 5 -5 5 side in units box move v_mx NULL NULL",
       {"variable mx equal 0.2*sin(2*PI*time/0.05)"},
       [&](const Body &b) {
         Body w;
         w.radius = 0;
         w.x = {-5 + mx(time_of(steps)), b.x[1], b.x[2]};
         w.v = {(mx(time_of(steps)) - mx(time_of(steps - 1))) / dt, 0, 0};
         w.w = {0, 0, 0};
         return w;
       }},
      {"cylinder rotating about z", "cylinder z 1 0.5 6 -5 5 side in units box rotate v_th 1 0.5 0 0 0 1",
       {"variable th equal 2*time+3*time*time"},
       [&](const Body &b) {
         Body w;
         w.radius = 0;
         const Vec axis{1, 0.5, b.x[2]};
         const Vec radial = unit(b.x - axis);
         w.x = axis + 6.0 * radial;
         const double om = (th(time_of(steps)) - th(time_of(steps - 1))) / dt;
         w.v = cross(Vec{0, 0, om}, w.x - axis);
         w.w = {0, 0, 0};
         return w;
       }},
  };
  for (const Case &k : cases)
    for (const double g : {0.02, -0.01}) {
      Lammps L;
      // a sphere near the wall at the last step, moving and spinning (held there: no integrator)
      Body b;
      b.radius = 1.0;
      if (k.label.find("block") != std::string::npos) b.x = {-5 + mx(time_of(steps)) + 1 + g, 0.4, -0.3};
      else b.x = Vec{1, 0.5, 0.7} + (6.0 - 1.0 - g) * unit(Vec{0.6, -0.8, 0});
      b.v = {0.3, -0.2, 0.1};
      b.w = {0.5, 1.0, -2.0};
      one_sphere(L, 3, b.x);
      set_motion(L, 1, b.v, b.w);
      L.cmds(k.vars);
      L.cmds({"region w " + k.region, ours(c, "region w contacts"), "timestep " + num(dt),
              "run " + std::to_string(steps) + " post no"});
      const Body w = k.wall(b);
      const PairResult r = reference_pair(b, w, c);
      ASSERT_TRUE(r.active);
      const std::string where = k.label + ", gap " + num(g);
      EXPECT_LE(norm(L.force(1) - r.force_i), 1e-9 * norm(r.force_i)) << where;
      EXPECT_LE(norm(L.torque(1) - r.torque_i), 1e-9 * norm(r.torque_i) + 1e-12) << where;
      EXPECT_GT(norm(r.torque_i), 0.0) << where;
      // the region's motion must matter
      Body still = w;
      still.v = {0, 0, 0};
      EXPECT_GT(norm(reference_pair(b, still, c).force_i - r.force_i), 1e-3 * norm(r.force_i)) << where;
      const double *row = L.lmp->modify->get_fix_by_id("wall")->array_atom[L.local_index(1)];
      const Vec n = unit(b.x - w.x);
      const Vec dv = b.v - w.v;
      const double vn = dot(dv, n);
      EXPECT_NEAR(row[9], c.gamman * vn * vn, 1e-9 * std::max(1.0, c.gamman * vn * vn)) << where;
      printf("[measured] %s: force (%.6g %.6g %.6g), wall velocity (%.4g %.4g %.4g), |diff| %.3e\n",
             where.c_str(), r.force_i[0], r.force_i[1], r.force_i[2], w.v[0], w.v[1], w.v[2],
             norm(L.force(1) - r.force_i));
    }
}

// ---------------------------------------------------------------- (c) bad input

TEST(Errors, NameKeywordAndValue)
{
  struct Bad {
    std::string args, expect;
    int dim = 3;
  };
  const std::vector<Bad> cases = {
      {"kn 1e3 region nowhere", "region nowhere does not exist"},
      {"kn 1e3", "needs the keyword region and a region ID"},
      {"kn 1e3 region", "region needs a region ID"},
      {"region w", "requires keyword kn"},
      {"gamman 10 region w", "requires keyword kn"},
      {"kn -1 region w", "kn must be > 0, got -1"},
      {"kn 1e3 gamman -2 region w", "gamman must be >= 0, got -2"},
      {"kn 1e3 range -0.1 region w", "range must be >= 0, got -0.1"},
      {"kn 1e3 mu nan gammas 1 region w", "mu value nan is not a number"},
      {"kn 1e3 kn 2 region w", "keyword kn given twice"},
      {"kn 1e3 zplane 0 NULL", "unknown keyword zplane (expected kn, gamman, range, gammas or mu, then region ID)"},
      {"kn 1e3 region w gamman 3", "coefficient gamman must come before the keyword region"},
      {"kn 1e3 region w wiggle z 0.1 1", "keyword wiggle is for fix wall/gran/cohesive: move or rotate region w"},
      {"kn 1e3 region w shear x 1", "keyword shear is for fix wall/gran/cohesive"},
      {"kn 1e3 region w region v", "one region per fix: region v after region w"},
      {"kn 1e3 region w spin", "unknown keyword spin (expected contacts or overlap/warn)"},
      {"kn 1e3 region w overlap/warn 0", "overlap/warn must be > 0, got 0"},
      {"kn 1e3 region w overlap/warn", "overlap/warn needs a value"},
  };
  for (const Bad &bad : cases) {
    Lammps L;
    one_sphere(L, bad.dim, {0, 0, 0});
    L.cmds({"region w block -5 5 -5 5 -5 5 units box", "region v sphere 0 0 0 4 units box"});
    const std::string e = L.error_of("fix wall all wall/gran/cohesive/region " + bad.args);
    EXPECT_NE(e.find(bad.expect), std::string::npos) << bad.args << "\n  gave: " << e;
    EXPECT_NE(e.find("wall/gran/cohesive/region"), std::string::npos) << bad.args << "\n  gave: " << e;
  }
  // in 2d a surface facing along z (the z faces of a block with finite z bounds) is an error
  {
    Lammps L;
    one_sphere(L, 2, {0, 0, 0});
    L.cmds({"region w block -5 5 -5 5 -0.5 0.5 units box", ours(ATTRACT)});
    const std::string e = L.error_of("run 0 post no");
    EXPECT_NE(e.find("in 2d, atom 1 meets a surface of region w facing along z"), std::string::npos) << e;
  }
  // a region deleted after the fix was defined
  {
    Lammps L;
    one_sphere(L, 3, {0, 0, 0});
    L.cmds({"region w block -5 5 -5 5 -5 5 units box", ours(ATTRACT), "region w delete"});
    const std::string e = L.error_of("run 0 post no");
    EXPECT_NE(e.find("region w does not exist"), std::string::npos) << e;
  }
  // atoms without a radius
  {
    Lammps L;
    L.cmds({"units lj", "atom_style atomic", "region box block 0 1 0 1 0 1", "create_box 1 box"});
    EXPECT_NE(L.error_of("fix wall all wall/gran/cohesive/region kn 1 region box").find("requires atom attribute radius"),
              std::string::npos);
  }
  // a region defined again between runs: a warning, its motion starts anew
  {
    Lammps L;
    one_sphere(L, 3, {0, 0, 0});
    L.cmds({"region w block -5 5 -5 5 -5 5 units box", ours(ATTRACT), "run 0 post no", "region w delete",
            "region w sphere 0 0 0 6 units box"});
    const std::string log = logged(L, "redefined", {"run 0 post no"});
    EXPECT_NE(log.find("region w was defined again since the last run"), std::string::npos) << log;
  }
}

// ---------------------------------------------------------------- restart

// the motion of a region in the restart file: a run continued from it sees the wall move as the
// uninterrupted one does (its velocity by differences at the first step included) and ends where
// that one ends
TEST(Restart, MovingRegionContinues)
{
  const Scene s = scene(3, block_faces({-6, -5, -4}, {6, 5, 4}, 3, true, 1.5), 31, 40, CALM);
  const std::string file = testing::TempDir() + "wall_region.restart";
  const Coeffs c{5e6, 1e3, 0.05, 30.0, 0.5};
  const std::vector<std::string> region = {
      "variable mx equal 0.01*sin(2*PI*time/0.013)", "variable th equal 0.5*time",
      "region w block -6 6 -5 5 -4 4 side in units box move v_mx NULL NULL rotate v_th 0 0 0 0 1 1"};
  auto setup = [&](Lammps &L, const std::string &fixid) {
    L.cmds(region);
    L.cmds({ours(c).replace(4, 4, fixid), "fix nve all nve/sphere", "timestep 1e-4", "neighbor 0.3 bin",
            "neigh_modify delay 0 every 1 check yes"});
  };
  Snap whole, resumed;
  {
    Lammps L;
    build(L, s);
    L.cmds({"pair_style gran/hooke/cohesive", "pair_coeff * * " + coeffs_of(c)});
    setup(L, "wall");
    L.cmds({"run 300 post no", "write_restart " + file, "run 300 post no"});
    whole = snap(L, true);
  }
  {
    Lammps L;
    L.cmds({"read_restart " + file, "comm_modify vel yes"});
    setup(L, "wall");
    L.cmd("run 300 post no");
    resumed = snap(L, true);
  }
  double xerr = 0;
  for (int i = 0; i < s.natoms(); i++) xerr = std::max(xerr, norm(whole.x[i] - resumed.x[i]));
  printf("[measured] moving and rotating region, 300 + 300 steps against a restart after 300: "
         "positions %.3e, wall contacts %g\n",
         xerr, whole.vec[6]);
  EXPECT_GT(whole.vec[6], 0);
  EXPECT_LE(xerr, 1e-10);
  for (int k = 0; k < 8; k++)
    EXPECT_NEAR(whole.vec[k], resumed.vec[k], 1e-8 * std::max(1.0, std::abs(whole.vec[k]))) << k;
  // a fix of another ID takes nothing from the file: the region's velocity at the first step is
  // its displacement over one step from the start (as LAMMPS's regions do), and the run ends
  // elsewhere
  {
    Lammps L;
    L.cmds({"read_restart " + file, "comm_modify vel yes"});
    setup(L, "afresh");
    L.cmd("run 300 post no");
    auto *fix = L.lmp->modify->get_fix_by_id("afresh");
    ASSERT_NE(fix, nullptr);
    const Snap afresh = snap(L, false);
    double xafresh = 0;
    for (int i = 0; i < s.natoms(); i++) xafresh = std::max(xafresh, norm(whole.x[i] - afresh.x[i]));
    printf("[measured] the same with the region's motion started anew: positions %.3e\n", xafresh);
    EXPECT_GT(xafresh, 1e3 * xerr + 1e-9);
  }
}

// ---------------------------------------------------------------- (d) MPI ranks

// 2 ranks (the box split across the region) against one process: spheres with attraction and
// friction in a rotating drum, discs in a moving 2D box
TEST(Ranks, SameAsOneProcess)
{
  int nprocs = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &nprocs);
  const Coeffs c{5e6, 1e3, 0.05, 30.0, 0.5};
  struct Case {
    std::string name;
    Scene s;
    std::vector<std::string> region;
    std::string processors;
  };
  const Scene drum = scene(3, cone_z(6, 6, -5, 5, 3, true, 1.5), 41, 60, CALM);
  const Scene box = scene(2, block_faces({-8, -6, 0}, {8, 6, 0}, 2, true, 1.5), 43, 16, CALM);
  for (const Case &cs :
       {Case{"3D rotating drum", drum,
             {"variable th equal 1.5*time", "region w cylinder z 0 0 6 -5 5 side in units box rotate v_th 0 0 0 0 0 1"},
             "processors 2 1 1"},
        Case{"2D moving box", box,
             {"variable mx equal 0.01*sin(2*PI*time/0.02)", "region w block -8 8 -6 6 INF INF side in units box move v_mx NULL NULL"},
             "processors 1 2 1"}}) {
    auto state = [&](MPI_Comm comm) {
      Lammps L(comm);
      build(L, cs.s, comm == MPI_COMM_SELF || nprocs != 2 ? std::vector<std::string>{} : std::vector<std::string>{cs.processors});
      L.cmds({"pair_style gran/hooke/cohesive", "pair_coeff * * " + coeffs_of(c)});
      L.cmds(cs.region);
      L.cmds({ours(c, "region w contacts"), cs.s.dim == 2 ? "fix nve all nve/sphere disc" : "fix nve all nve/sphere",
              "timestep 1e-4", "neighbor 0.3 bin", "neigh_modify delay 0 every 1 check yes"});
      if (cs.s.dim == 2) L.cmd("fix 2d all enforce2d");
      L.cmd("run 400 post no");
      Snap sn = snap(L, true);
      int most = L.lmp->atom->nlocal;
      MPI_Allreduce(MPI_IN_PLACE, &most, 1, MPI_INT, MPI_MAX, L.lmp->world);
      return std::make_tuple(sn, L.lmp->comm->nprocs, most);
    };
    const auto [one, np1, n1] = state(MPI_COMM_SELF);
    const auto [all, npn, nn] = state(MPI_COMM_WORLD);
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
    for (size_t i = 0; i < one.rows.size(); i++)
      for (size_t k = 0; k < one.rows[i].size(); k++) {
        cerr = std::max(cerr, std::abs(one.rows[i][k] - all.rows[i][k]));
        cscale = std::max(cscale, std::abs(one.rows[i][k]));
      }
    EXPECT_LE(cerr, 1e-8 * cscale) << cs.name << ": per-atom contacts";
  }
}

}    // namespace
