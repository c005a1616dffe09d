// The bookkeeping around the force law, each case as the user scenario a slip would hurt: the
// mixing of every keyword, pairs at exactly delta = range and exactly touching, ghost pairs
// under newton off and `newton off on`, the global vector across ranks, each warning just
// above and just below its threshold, restart and data files to the last digit, cutoffs of
// very unequal radii, single() with each combination of terms, and coefficient sets that
// differ in one keyword only.  tools/mutate (doc/testing.md) found these gaps.
#include "reference_model.h"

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

int count_of(const std::string &text, const std::string &what)
{
  int n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) n++;
  return n;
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
// Warnings, each just above and just below its threshold

TEST(Warnings, TimestepJustAboveAndJustBelowTheLimit)
{
  // type 1 holds masses 1 and 5, type 2 mass 3; the stiff 1 2 pair has the shortest period,
  // from m_eff = 1 * 3 / (1 + 3) of the lightest particles of each type
  Lammps L;
  two_particles(L, 3, 1.0, 1.0, {0, 0, 0}, {5, 0, 0}, "on", 2);
  L.cmds({"create_atoms 2 single 0 5 0 units box", "set atom 3 diameter 2.0", "set atom 2 mass 5.0",
          "set atom 3 mass 3.0", "pair_coeff 1 1 kn 1e3", "pair_coeff 2 2 kn 1e3", "pair_coeff 1 2 kn 1e5"});
  const double period = 2 * M_PI * std::sqrt(0.75 / 1e5);
  const std::string above = logged(L, "dt_above", {"timestep " + num(0.101 * period), "run 0 post no"});
  EXPECT_NE(above.find("is 0.101 of the shortest contact period"), std::string::npos) << above;
  EXPECT_NE(above.find("(types 1 2, kn 100000, lightest mass 1)"), std::string::npos) << above;
  const std::string below = logged(L, "dt_below", {"timestep " + num(0.099 * period), "run 0 post no"});
  EXPECT_EQ(below.find("WARNING: Pair gran/hooke/cohesive: timestep"), std::string::npos) << below;
}

TEST(Warnings, RelaxationTimesJustAboveAndJustBelow)
{
  struct Case {
    std::string coeff, name, term;
  };
  for (const Case &c : {Case{"gamman 100", "gamman", "dashpot"}, Case{"gammas 100 mu 0.5", "gammas", "shear friction"}}) {
    Lammps L;    // m_eff = 0.5: relaxation time 0.005
    two_particles(L, 3, 1.0, 1.0, {0, 0, 0}, {5, 0, 0});
    L.cmd("pair_coeff * * kn 1 " + c.coeff);
    const std::string above = logged(L, c.name + "_above", {"timestep 0.00505", "run 0 post no"});
    EXPECT_NE(above.find("exceeds the relaxation time m_eff/" + c.name + " = 0.005 of types 1 1: the " +
                         c.term + " is integrated unstably"),
              std::string::npos)
        << above;
    const std::string below = logged(L, c.name + "_below", {"timestep 0.00495", "run 0 post no"});
    EXPECT_EQ(below.find("relaxation time"), std::string::npos) << below;
  }
}

TEST(Warnings, OverlapJustBeyondTheLimitOnAPackedStep)
{
  // atoms 1 2 overlap by exactly overlap/warn (R_i + R_j) = 0.5: quiet; atoms 3 4 overlap by
  // 0.49 at step 0 and, atom 4 moved by fix move, 0.51 at step 1, a packed step
  Lammps L;
  two_particles(L, 3, 1.0, 1.0, {0, 0, 0}, {1.5, 0, 0});
  L.cmds({"create_atoms 1 single 0 5 0 units box", "create_atoms 1 single 1.51 5 0 units box",
          "set atom 3*4 diameter 2.0", "set atom 3*4 mass 1.0", "group moved id 4",
          "fix m moved move linear -20 0 0", "timestep 0.001"});
  set_motion(L, 1, {0, 0.5, 0}, {0, 0, 0});
  L.cmd("pair_coeff * * kn 1e3 gammas 10 mu 0.5");
  const std::string text = logged(L, "overlap_limit", {"thermo_style custom step", "run 1 post no"});
  EXPECT_EQ(count_of(text, "exceeds overlap/warn"), 1) << text;
  EXPECT_NE(text.find("overlap 0.51 of atoms 3 and 4 exceeds overlap/warn 0.25"), std::string::npos) << text;
  EXPECT_NE(text.find("at step 1"), std::string::npos) << text;
}

TEST(Warnings, DeepOverlapWarnsOnceEachRun)
{
  Lammps L;    // rebuilt every step: a check point at each
  two_particles(L, 3, 1.0, 1.0, {0, 0, 0}, {1.2, 0, 0});
  L.cmds({"pair_coeff * * kn 1e3", "neigh_modify every 1 delay 0 check no"});
  const std::string first = logged(L, "once_1", {"run 3 post no"});
  EXPECT_EQ(count_of(first, "exceeds overlap/warn"), 1) << first;
  const std::string second = logged(L, "once_2", {"run 2 post no"});
  EXPECT_EQ(count_of(second, "exceeds overlap/warn"), 1) << "a new run warns again: " << second;
}

TEST(Errors, AtomsMeetingExactlyOnAPackedStep)
{
  Lammps L;    // 0.002 - 2 * 0.001 is exactly 0: the atoms coincide at step 1
  two_particles(L, 3, 1.0, 1.0, {0, 0, 0}, {0.002, 0, 0});
  L.cmds({"group moved id 2", "fix m moved move linear -2 0 0", "timestep 0.001",
          "pair_coeff * * kn 1e3 gammas 10 mu 0.5", "thermo_style custom step"});
  const std::string msg = L.error_of("run 1 post no");
  EXPECT_NE(msg.find("coincide at step 1"), std::string::npos) << msg;
}

/* ---------------------------------------------------------------------- */
// Restart and data files carry every setting to the last digit

const std::vector<std::string> MANY_DIGITS = {
    "pair_coeff 1 1 kn 1234.5678901234567 gamman 0.12345678901234567 range 0.012345678901234567 "
    "gammas 23.456789012345678 mu 0.34567890123456789",
    "pair_coeff 2 2 kn 2345.6789012345678 gamman 0.23456789012345678 range 0.023456789012345678 "
    "gammas 34.567890123456789 mu 0.45678901234567891",
    "pair_coeff 1 2 kn 3456.7890123456789 gamman 0.34567890123456789 range 0.034567890123456789 "
    "gammas 45.678901234567891 mu 0.56789012345678912"};

std::vector<double> all_coeffs(Lammps &L)
{
  std::vector<double> out;
  for (const char *key : {"kn", "gamman", "range", "gammas", "mu"}) {
    int dim = 0;
    auto **c = static_cast<double **>(L.lmp->force->pair->extract(key, dim));
    for (int i = 1; i <= 2; i++)
      for (int j = 1; j <= 2; j++) out.push_back(c[i][j]);
  }
  return out;
}

// atoms 1 (type 1) and 2 (type 2) overlapping by 0.15 (R_i + R_j)
void two_types(Lammps &L)
{
  two_particles(L, 3, 1.0, 1.0, {0, 0, 0}, {1.7, 0, 0}, "on", 2);
  L.cmd("set atom 2 type 2");
}

TEST(Files, RestartKeepsEverySettingToTheLastDigit)
{
  const std::string file = testing::TempDir() + "full_precision.restart";
  const double warn = 0.12345678901234568, cutoff = 4.3210987654321;
  std::vector<double> before;
  {
    Lammps L;
    two_types(L);
    L.cmd("pair_style gran/hooke/cohesive overlap/warn " + num(warn) + " cutoff " + num(cutoff));
    L.cmds(MANY_DIGITS);
    const std::string text = logged(L, "restart_before", {"run 0 post no"});
    ASSERT_NE(text.find("exceeds overlap/warn " + num(warn).substr(0, 8)), std::string::npos) << text;
    EXPECT_EQ(L.lmp->force->pair->cutforce, cutoff);
    before = all_coeffs(L);
    L.cmd("write_restart " + file);
  }
  Lammps L;
  L.cmds({"read_restart " + file, "comm_modify vel yes"});
  const std::string text = logged(L, "restart_after", {"run 0 post no"});
  EXPECT_NE(text.find("exceeds overlap/warn " + num(warn).substr(0, 8)), std::string::npos)
      << "overlap/warn from the file: " << text;
  EXPECT_EQ(L.lmp->force->pair->cutforce, cutoff) << "cutoff from the file";
  const std::vector<double> after = all_coeffs(L);
  for (size_t k = 0; k < before.size(); k++) EXPECT_EQ(after[k], before[k]) << "coefficient " << k;
  std::remove(file.c_str());
}

TEST(Files, DataFileKeepsEveryCoefficientToTheLastDigit)
{
  for (const std::string mode : {"ii", "ij"}) {
    const std::string file = testing::TempDir() + "full_precision_" + mode + ".data";
    std::vector<double> before;
    {
      Lammps L;
      two_types(L);
      L.cmds({MANY_DIGITS[0], MANY_DIGITS[1]});
      if (mode == "ij") L.cmd(MANY_DIGITS[2]);    // pair ii would lose a pair set by hand
      L.cmds({"run 0 post no", "write_data " + file + " pair " + mode});
      before = all_coeffs(L);
    }
    Lammps L;
    L.cmds({"units lj", "atom_style sphere", "atom_modify map array", "boundary f f f",
            "comm_modify vel yes", "pair_style gran/hooke/cohesive", "read_data " + file, "run 0 post no"});
    const std::vector<double> after = all_coeffs(L);
    for (size_t k = 0; k < before.size(); k++) EXPECT_EQ(after[k], before[k]) << "pair " << mode << " coefficient " << k;
    std::remove(file.c_str());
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

}    // namespace
