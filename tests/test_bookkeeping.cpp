// The bookkeeping around the force law, each case as the user scenario a slip would hurt: the
// mixing of every keyword, pairs at exactly delta = range and exactly touching, ghost pairs
// under newton off and `newton off on`, the global vector across ranks and what it counts,
// cutoffs of very unequal radii, single() with each combination of terms (and pair_write),
// coefficient sets that differ in one keyword only, terms that are off touching nothing.
// tools/mutate (doc/testing.md) found most of these gaps.  Input checks: test_input; files:
// test_files; warnings: test_warnings.
#include "reference_model.h"

#include "comm.h"

#include <regex>
#include <tuple>

using namespace grancoh_test;

namespace {

using Stats = std::array<double, 5>;    // compute pair gran/hooke/cohesive: pairs, attraction
                                        // pairs, largest overlap, dashpot and friction power
const Coeffs ALL_TERMS{5e3, 20.0, 0.05, 30.0, 0.5};

// The two force loops: SCALAR, the setup step of `run 0` (an energy step, with the global
// vector); PACKED, step 1 of `run 1` without energy, the packed lanes when friction is on.
enum Path { SCALAR, PACKED };

Stats run_path(Lammps &L, Path path)
{
  if (path == PACKED) {
    L.cmds({"thermo_style custom step", "run 1 post no"});
    return {0, 0, 0, 0, 0};
  }
  L.cmds({"compute pp all pair gran/hooke/cohesive",
          "thermo_style custom step c_pp[1] c_pp[2] c_pp[3] c_pp[4] c_pp[5]", "run 0 post no"});
  auto *pp = L.lmp->modify->get_compute_by_id("pp");
  pp->compute_vector();
  return {pp->vector[0], pp->vector[1], pp->vector[2], pp->vector[3], pp->vector[4]};
}

void expect_vec(const Vec &got, const Vec &want, double tol, const std::string &what)
{
  for (int k = 0; k < 3; k++) EXPECT_NEAR(got[k], want[k], tol) << what << " component " << k;
}

/* ---------------------------------------------------------------------- */
// Two types with every keyword set: the unset 1 2 pair takes the geometric mean of each

TEST(Mixing, EveryKeywordTakesTheGeometricMean)
{
  const Coeffs c11{1e3, 4.0, 0.02, 9.0, 0.16}, c22{4e3, 9.0, 0.08, 16.0, 0.64};
  const Coeffs c12{2e3, 6.0, 0.04, 12.0, 0.32};
  // gap 0.03: inside the mixed range 0.04, outside the smaller of the two
  const Body a{{0, 0, 0}, {0.3, 0.5, -0.2}, {0.4, -1.0, 2.0}, 1.0};
  const Body b{{2.03, 0, 0}, {0, 0, 0}, {0, 0, 0}, 1.0};
  const PairResult want = reference_pair(a, b, c12);
  ASSERT_TRUE(want.active);
  for (const Path path : {SCALAR, PACKED}) {
    Lammps L;
    two_particles(L, 3, a.radius, b.radius, a.x, b.x, "on", 2);
    L.cmd("set atom 2 type 2");
    set_motion(L, 1, a.v, a.w);
    L.cmds({c11.pair_coeff("1 1"), c22.pair_coeff("2 2")});
    run_path(L, path);
    const std::string where = path == PACKED ? "packed" : "scalar";
    expect_vec(L.force(1), want.force_i, 1e-9, where + " force");
    expect_vec(L.torque(1), want.torque_i, 1e-9, where + " torque on 1");
    expect_vec(L.torque(2), want.torque_j, 1e-9, where + " torque on 2");
    const double mixed[] = {c12.kn, c12.gamman, c12.range, c12.gammas, c12.mu};
    const char *keys[] = {"kn", "gamman", "range", "gammas", "mu"};
    for (int k = 0; k < 5; k++) {
      int dim = 0;
      auto **c = static_cast<double **>(L.lmp->force->pair->extract(keys[k], dim));
      EXPECT_DOUBLE_EQ(c[1][2], mixed[k]) << keys[k];
      EXPECT_EQ(c[2][1], c[1][2]) << keys[k] << ": both halves of the pair";
    }
  }
}

/* ---------------------------------------------------------------------- */
// The edges of a contact: delta = range exactly is outside; delta = 0 is a contact, not an
// attraction

TEST(Boundaries, PairAtExactlyTheRangeIsOutside)
{
  for (const Path path : {SCALAR, PACKED}) {
    Lammps L;    // r = 2.5 = R_i + R_j + range, exact in binary
    two_particles(L, 3, 1.0, 1.0, {0, 0, 0}, {2.5, 0, 0});
    set_motion(L, 1, {0, 0.5, 0}, {0, 0, 1});
    L.cmd("pair_coeff * * kn 1e3 gamman 10 range 0.5 gammas 10 mu 0.5");
    const Stats s = run_path(L, path);
    expect_vec(L.force(1), {0, 0, 0}, 0.0, "force");
    expect_vec(L.torque(1), {0, 0, 0}, 0.0, "torque");
    EXPECT_EQ(s[0], 0.0) << "no pair";
  }
}

TEST(Boundaries, PairLocalAtExactlyTheRangeIsOutside)
{
  Lammps L;    // radii 1 and 0.5 at r = 2: delta = 0.5 = range, inside the cutoff 2.5 of the type
  two_particles(L, 3, 1.0, 0.5, {0, 0, 0}, {2.0, 0, 0});
  L.cmd("pair_coeff * * kn 1e3 range 0.5");
  const auto rows = pair_local(L, "eng p1 p5");
  ASSERT_EQ(rows.size(), 1u) << "the pair is within the neighbor cutoff";
  EXPECT_EQ(rows[0].q[0], 0.0) << "energy";
  EXPECT_EQ(rows[0].q[1], 0.0) << "normal force";
  EXPECT_EQ(rows[0].q[2], 0.0) << "no delta reported outside the range";
  expect_vec(L.force(1), {0, 0, 0}, 0.0, "kernel force");
}

TEST(Boundaries, TouchingPairIsAContactWithoutAttraction)
{
  Lammps L;
  two_particles(L, 3, 1.0, 1.0, {0, 0, 0}, {2.0, 0, 0});
  L.cmd("pair_coeff * * kn 1e3 range 0.05");
  const Stats s = run_path(L, SCALAR);
  EXPECT_EQ(s[0], 1.0) << "one pair";
  EXPECT_EQ(s[1], 0.0) << "delta = 0 is not in the attraction zone";
  EXPECT_EQ(s[2], 0.0) << "no overlap";
  expect_vec(L.force(1), {0, 0, 0}, 0.0, "no force at delta = 0");
}

/* ---------------------------------------------------------------------- */
// Ghost pairs: a periodic cluster with every term under newton on, off, and `off on` (pair off,
// bond on: ghost forces are summed back, so the style must not give ghosts any), on both loops

struct State {
  std::vector<Vec> f, t;
  Stats stats;
};

State cluster_state(int dim, const std::string &newton, Path path)
{
  Lammps L;
  const auto bodies = random_cluster(L, dim, dim == 2 ? 6 : 4, 23, true, newton);
  L.cmds({"pair_style gran/hooke/cohesive", ALL_TERMS.pair_coeff()});
  State s;
  s.stats = run_path(L, path);
  for (int tag = 1; tag <= static_cast<int>(bodies.size()); tag++) {
    s.f.push_back(L.force(tag));
    s.t.push_back(L.torque(tag));
  }
  return s;
}

class Ghosts : public ::testing::TestWithParam<std::tuple<int, Path>> {};

TEST_P(Ghosts, NewtonOffAndPairOffBondOnAgreeWithNewtonOn)
{
  const int dim = std::get<0>(GetParam());
  const Path path = std::get<1>(GetParam());
  const State on = cluster_state(dim, "on", path);
  double fscale = 0;
  for (const Vec &f : on.f) fscale += norm(f);
  ASSERT_GT(fscale, 100.0) << "the cluster must be in contact";
  for (const std::string newton : {"off", "off on"}) {
    const State other = cluster_state(dim, newton, path);
    for (size_t i = 0; i < on.f.size(); i++) {
      expect_vec(other.f[i], on.f[i], 1e-12 * fscale, "newton " + newton + " force " + std::to_string(i + 1));
      expect_vec(other.t[i], on.t[i], 1e-12 * fscale, "newton " + newton + " torque " + std::to_string(i + 1));
    }
    if (path == PACKED) continue;
    ASSERT_GT(on.stats[1], 0.0) << "pairs in the attraction zone";
    EXPECT_EQ(other.stats[0], on.stats[0]) << "newton " << newton << ": pairs";
    EXPECT_EQ(other.stats[1], on.stats[1]) << "newton " << newton << ": attraction pairs";
    EXPECT_EQ(other.stats[2], on.stats[2]) << "newton " << newton << ": largest overlap";
    EXPECT_NEAR(other.stats[3], on.stats[3], 1e-12 * on.stats[3]) << "newton " << newton << ": dashpot power";
    EXPECT_NEAR(other.stats[4], on.stats[4], 1e-12 * on.stats[4]) << "newton " << newton << ": friction power";
  }
}

INSTANTIATE_TEST_SUITE_P(DimPath, Ghosts,
                         ::testing::Combine(::testing::Values(2, 3), ::testing::Values(SCALAR, PACKED)),
                         [](const auto &info) {
                           return std::to_string(std::get<0>(info.param)) + "d_" +
                               (std::get<1>(info.param) == PACKED ? "packed" : "scalar");
                         });

// On several ranks (the program runs under mpirun as test_bookkeeping_np2) the global vector is
// that of one process, with newton on and off: shared pairs count once, the largest overlap is
// the largest of all ranks, held once
TEST(Ranks, GlobalVectorAsInOneProcess)
{
  int nprocs = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &nprocs);
  auto stats_of = [&](MPI_Comm comm, const std::string &newton) {
    Lammps L(comm);
    if (comm != MPI_COMM_SELF && nprocs == 2) L.cmd("processors 2 1 1");
    random_cluster(L, 2, 8, 5, true, newton);
    L.cmds({"pair_style gran/hooke/cohesive", ALL_TERMS.pair_coeff()});
    return run_path(L, SCALAR);
  };
  const Stats one = stats_of(MPI_COMM_SELF, "on");
  ASSERT_GT(one[1], 0.0);
  for (const std::string newton : {"on", "off"}) {
    const Stats all = stats_of(MPI_COMM_WORLD, newton);
    EXPECT_EQ(all[0], one[0]) << "newton " << newton << " on " << nprocs << " ranks: pairs";
    EXPECT_EQ(all[1], one[1]) << "newton " << newton << ": attraction pairs";
    EXPECT_EQ(all[2], one[2]) << "newton " << newton << ": largest overlap";
    EXPECT_NEAR(all[3], one[3], 1e-12 * one[3]) << "newton " << newton << ": dashpot power";
    EXPECT_NEAR(all[4], one[4], 1e-12 * one[4]) << "newton " << newton << ": friction power";
  }
}

TEST(Stats, FrictionPowerAtTheCoulombCap)
{
  Lammps L;    // F_n = 100, cap mu F_n = 50 below gammas |v_t| = 1000: power 50 |v_t|
  two_particles(L, 3, 1.0, 1.0, {0, 0, 0}, {1.9, 0, 0});
  set_motion(L, 1, {0, 1.0, 0}, {0, 0, 0});
  L.cmd("pair_coeff * * kn 1e3 gammas 1e3 mu 0.5");
  const Stats s = run_path(L, SCALAR);
  EXPECT_NEAR(s[4], 50.0, 1e-9);
  EXPECT_EQ(s[3], 0.0) << "no dashpot";
}

// gammas without mu, or mu without gammas, is no friction (the style warns): such a run needs no
// ghost velocities and gets the spring's force alone
TEST(Terms, HalfAFrictionNeedsNoGhostVelocities)
{
  for (const std::string half : {"mu 0.5", "gammas 30"}) {
    Lammps L;
    two_particles(L, 3, 1.0, 1.0, {0, 0, 0}, {1.9, 0, 0});
    set_motion(L, 1, {0, 1.0, 0}, {0, 0, 2.0});
    L.cmds({"comm_modify vel no", "pair_coeff * * kn 1e3 " + half});
    EXPECT_EQ(L.error_of("run 0 post no"), "") << half;
    expect_vec(L.force(1), {-100.0, 0, 0}, 1e-12, half);
  }
}

/* ---------------------------------------------------------------------- */
// Cutoffs: the neighbor skin (0.3 in lj units) hides a wrong cutoff when the radii are alike

TEST(Cutoffs, GrainAndFineParticle)
{
  struct Case {
    double x, range, fx;    // fine particle (R = 0.05, type 2) at x from the grain (R = 1)
  };
  for (const Case &c : {Case{1.04, 0.0, -10.0}, Case{1.2, 0.2, 150.0}}) {
    Lammps L;
    two_particles(L, 3, 1.0, 0.05, {0, 0, 0}, {c.x, 0, 0}, "on", 2);
    L.cmds({"set atom 2 type 2", "pair_coeff * * kn 1e3 range " + num(c.range), "run 0 post no"});
    EXPECT_NEAR(L.force(1)[0], c.fx, 1e-9) << "fine particle at " << c.x;
  }
}

TEST(Cutoffs, RangeLongerThanTheSkin)
{
  Lammps L;    // gap 0.9 within range 1: beyond half the range plus the skin
  two_particles(L, 3, 1.0, 1.0, {0, 0, 0}, {2.9, 0, 0});
  L.cmds({"pair_coeff * * kn 1e3 range 1.0", "run 0 post no"});
  EXPECT_NEAR(L.force(1)[0], 900.0, 1e-9);
}

TEST(Cutoffs, KeywordOnlyRaisesTheCutoff)
{
  Lammps L;    // pair_style cutoff below R_i + R_j + range: the contact still counts
  two_particles(L, 3, 1.0, 1.0, {0, 0, 0}, {1.9, 0, 0});
  L.cmds({"pair_style gran/hooke/cohesive cutoff 1.0", "pair_coeff * * kn 1e3 range 0.05", "run 0 post no"});
  EXPECT_NEAR(L.force(1)[0], -100.0, 1e-9);
  EXPECT_DOUBLE_EQ(L.lmp->force->pair->cutforce, 2.05);
}

/* ---------------------------------------------------------------------- */
// single() (compute pair/local) and the kernel with each combination of terms, in 3D, for a
// pair of unequal radii in contact and, with a range, in the attraction zone

TEST(Single, EveryCombinationOfTerms)
{
  const Vec u = (1.0 / std::sqrt(1.05)) * Vec{1.0, 0.2, 0.1};
  for (int terms = 0; terms < 8; terms++) {
    const bool dashpot = terms & 1, attract = terms & 2, friction = terms & 4;
    const Coeffs c{1e3, dashpot ? 15.0 : 0.0, attract ? 0.05 : 0.0, friction ? 40.0 : 0.0,
                   friction ? 0.4 : 0.0};
    std::vector<double> distances = {1.75};
    if (attract) distances.push_back(1.83);
    for (const double d : distances) {
      const Body a{{0, 0, 0}, {0.3, 0.5, -0.2}, {0.4, -1.0, 2.0}, 1.0};
      const Body b{d * u, {-0.1, 0.2, 0.3}, {0.5, 0.7, -0.3}, 0.8};
      const std::string what = "terms " + std::to_string(terms) + " at " + num(d);
      Lammps L;
      two_particles(L, 3, a.radius, b.radius, a.x, b.x);
      set_motion(L, 1, a.v, a.w);
      set_motion(L, 2, b.v, b.w);
      L.cmd(c.pair_coeff());
      const auto rows = pair_local(L, "eng p1 p2 p3 p4 p5");
      ASSERT_EQ(rows.size(), 1u) << what;
      const bool one_first = rows[0].ti == 1;
      const Body &bi = one_first ? a : b, &bj = one_first ? b : a;
      const PairResult want = reference_pair(bi, bj, c);
      const Vec rij = bi.x - bj.x;
      const Vec n = (1.0 / norm(rij)) * rij;
      const double fn = dot(want.force_i, n);
      const Vec ft = want.force_i - fn * n;
      const double *q = rows[0].q;
      EXPECT_NEAR(q[0], want.energy, 1e-9) << what << " energy";
      EXPECT_NEAR(q[1], fn, 1e-9) << what << " normal force";
      for (int k = 0; k < 3; k++) EXPECT_NEAR(q[2 + k], ft[k], 1e-9) << what << " shear force " << k;
      EXPECT_NEAR(q[5], norm(rij) - 1.8, 1e-12) << what << " delta";
      const PairResult kernel = reference_pair(a, b, c);
      expect_vec(L.force(1), kernel.force_i, 1e-9, what + " kernel force");
      expect_vec(L.torque(1), kernel.torque_i, 1e-9, what + " kernel torque");
    }
  }
}

/* ---------------------------------------------------------------------- */
// Two types that differ in one keyword only: the packed lanes may broadcast one coefficient
// set only when every type pair has it

TEST(Broadcast, TypesThatDifferInOneKeyword)
{
  const Coeffs base{5e3, 20.0, 0.2, 30.0, 0.5};
  for (int key = 0; key < 5; key++) {
    Coeffs other = base;
    double *field[] = {&other.kn, &other.gamman, &other.range, &other.gammas, &other.mu};
    *field[key] *= 0.4;
    std::vector<Vec> f[2], t[2];
    for (const Path path : {PACKED, SCALAR}) {
      Lammps L;
      const auto bodies = random_cluster(L, 2, 6, 31, false, "on", 2);
      L.cmds({"pair_style gran/hooke/cohesive", base.pair_coeff("1 1"), other.pair_coeff("2 2")});
      if (path == PACKED)
        run_path(L, PACKED);
      else    // step 1 with energy: the scalar loop on the same positions
        L.cmds({"compute pe all pe", "thermo_style custom step c_pe", "run 1 post no"});
      for (int tag = 1; tag <= static_cast<int>(bodies.size()); tag++) {
        f[path].push_back(L.force(tag));
        t[path].push_back(L.torque(tag));
      }
    }
    for (size_t i = 0; i < f[0].size(); i++)
      for (int k = 0; k < 3; k++) {
        EXPECT_EQ(f[PACKED][i][k], f[SCALAR][i][k]) << "keyword " << key << " force " << i + 1;
        EXPECT_EQ(t[PACKED][i][k], t[SCALAR][i][k]) << "keyword " << key << " torque " << i + 1;
      }
  }
}

/* ---------------------------------------------------------------------- */
// the style's other bookkeeping: the global vector, group/group, mixing, terms off

TEST(Style, FrictionOffTouchesNoTorque)
{
  Lammps L;
  pair_setup(L);
  set_motion(L, 1, {0, 1, 0}, {0, 0, 3});
  L.cmds({"pair_coeff * * kn 1e3 gamman 10 range 0.05 gammas 30", "run 0 post no"});    // mu absent
  EXPECT_EQ(L.torque(1)[2], 0.0);
  EXPECT_EQ(L.force(1)[1], 0.0);
}

TEST(Style, GlobalVectorCountsPairsZonesOverlapAndPower)
{
  Lammps L;
  two_particles(L, 3, 1.0, 1.0, {0, 0, 0}, {1.9, 0, 0});
  L.cmds({"create_atoms 1 single -2.03 0 0 units box", "set atom 3 diameter 2.0", "set atom 3 mass 1.0"});
  set_motion(L, 1, {0.5, 0.2, 0}, {0, 0, 0});    // v_n = -0.5 against atom 2, v_t = 0.2
  const Coeffs c{1e3, 10.0, 0.05, 30.0, 0.5};
  L.cmds({c.pair_coeff(), "compute pp all pair gran/hooke/cohesive",
          "thermo_style custom step c_pp[1] c_pp[2] c_pp[3] c_pp[4] c_pp[5]", "run 0 post no"});
  auto *pp = L.lmp->modify->get_compute_by_id("pp");
  pp->compute_vector();
  const double *v = pp->vector;
  EXPECT_EQ(v[0], 2.0) << "pairs 1-2 (overlap) and 1-3 (attraction)";
  EXPECT_EQ(v[1], 1.0) << "one pair in the attraction zone";
  EXPECT_NEAR(v[2], 0.1, 1e-12) << "largest overlap";
  // dashpot: gamman v_n^2 for both pairs; pair 1-3 has v_n = +0.5 too (atom 1 moves away from 3)
  EXPECT_NEAR(v[3], 10.0 * 0.25 * 2, 1e-9);
  // friction: |F_t| |v_t| with F_t = gammas |v_t| below the cap, for both pairs
  EXPECT_NEAR(v[4], 2 * 30.0 * 0.2 * 0.2, 1e-9);
}

TEST(Style, GroupGroupSeesTheNormalForces)
{
  Lammps L;
  two_particles(L, 3, 1.0, 1.0, {0, 0, 0}, {1.9, 0, 0});
  L.cmds({"create_atoms 1 single -1.2 1.6 0 units box", "set atom 3 diameter 2.0", "set atom 3 mass 1.0"});
  set_motion(L, 1, {0.5, 0.2, 0}, {0, 0, 0});
  L.cmds({"pair_coeff * * kn 1e3 gamman 10 range 0.05", "group a id 1", "group b id 2 3",
          "compute gg a group/group b", "compute pe all pe", "thermo_style custom step c_gg c_pe",
          "run 0 post no"});
  auto *gg = L.lmp->modify->get_compute_by_id("gg");
  const double energy = gg->compute_scalar();
  gg->compute_vector();
  const Vec f1 = L.force(1);
  ASSERT_GT(norm(f1), 10.0);
  for (int k = 0; k < 3; k++) EXPECT_NEAR(gg->vector[k], f1[k], 1e-9) << k;
  EXPECT_NEAR(energy, L.scalar("pe"), 1e-9);    // every pair involves atom 1
}

TEST(Style, UnsetPairsMixGeometrically)
{
  Lammps L;
  L.cmds({"units lj", "atom_style sphere", "atom_modify map array", "boundary f f f", "comm_modify vel yes",
          "region box block -5 5 -5 5 -5 5", "create_box 2 box", "create_atoms 1 single 0 0 0 units box",
          "create_atoms 2 single 1.9 0 0 units box", "set atom * diameter 2.0", "set atom * mass 1.0",
          "pair_style gran/hooke/cohesive", "pair_coeff 1 1 kn 1e3 range 0.05",
          "pair_coeff 2 2 kn 4e3 gamman 7", "run 0 post no"});
  int dim = 0;
  auto **kn = static_cast<double **>(L.lmp->force->pair->extract("kn", dim));
  auto **gn = static_cast<double **>(L.lmp->force->pair->extract("gamman", dim));
  auto **rg = static_cast<double **>(L.lmp->force->pair->extract("range", dim));
  EXPECT_DOUBLE_EQ(kn[1][2], 2e3);
  EXPECT_EQ(gn[1][2], 0.0) << "a term off for one type is off for the pair";
  EXPECT_EQ(rg[1][2], 0.0);
  EXPECT_NEAR(L.force(1)[0], -2e3 * 0.1, 1e-9);
}

/* ---------------------------------------------------------------------- */
// pair_write evaluates single() for the first two atoms

TEST(PairWrite, NeedsTwoAtoms)
{
  Lammps L;
  L.cmds({"units lj", "atom_style sphere", "boundary f f f", "region box block -10 10 -10 10 -10 10",
          "create_box 1 box", "create_atoms 1 single 0 0 0 units box", "pair_style gran/hooke/cohesive",
          "pair_coeff * * kn 1e3 range 0.1", "run 0 post no"});
  const std::string msg =
      L.error_of("pair_write 1 1 10 r 0.5 1.05 " + testing::TempDir() + "one.table GRANCOH");
  EXPECT_NE(msg.find("single() needs atoms 0 and 1, this rank has 1"), std::string::npos) << msg;
}

TEST(PairWrite, TwoAtomsGiveTheSpringAndTheAttraction)
{
  Lammps L;
  two_particles(L, 3, 0.5, 0.5, {0, 0, 0}, {3, 0, 0});
  L.cmds({"pair_coeff * * kn 1e3 range 0.1", "run 0 post no"});
  const std::string file = testing::TempDir() + "two.table";
  std::remove(file.c_str());    // pair_write appends
  L.cmd("pair_write 1 1 3 r 0.9 1.05 " + file + " GRANCOH");
  // r = 0.9 and 0.975: overlaps 0.1 and 0.025 push apart with kn overlap; r = 1.05: a gap
  // 0.05 within the range pulls with kn gap
  const std::string text = read_file(file);
  std::regex row(R"(\n\s*(\d)\s+(\S+)\s+(\S+)\s+(\S+))");
  std::vector<double> force;
  for (std::sregex_iterator it(text.begin(), text.end(), row), end; it != end; ++it)
    force.push_back(std::atof((*it)[4].str().c_str()));
  ASSERT_EQ(force.size(), 3u) << text;
  EXPECT_NEAR(force[0], 100.0, 1e-9) << text;
  EXPECT_NEAR(force[1], 25.0, 1e-9) << text;
  EXPECT_NEAR(force[2], -50.0, 1e-9) << text;
}

/* ---------------------------------------------------------------------- */
// the two slips: cutoff of a type pair from both radii, the coincident-atom threshold

TEST(Slips, CutoffOfATypePairCoversBothRadii)
{
  // the smaller particle has the lower type: 0.3 + 1.0 apart minus 0.05 is a contact, which a
  // cutoff of twice type 1's radius (0.6 + skin 0.1) would never list
  Lammps L;
  two_particles(L, 3, 0.3, 1.0, {0, 0, 0}, {1.25, 0, 0}, "on", 2);
  L.cmds({"set atom 2 type 2", "neighbor 0.1 bin", "pair_coeff * * kn 1e3", "run 0 post no"});
  EXPECT_DOUBLE_EQ(std::sqrt(L.lmp->force->pair->cutsq[1][2]), 1.3);
  EXPECT_NEAR(L.force(1)[0], -50.0, 1e-9);
  EXPECT_NEAR(L.force(2)[0], 50.0, 1e-9);
}

}    // namespace
