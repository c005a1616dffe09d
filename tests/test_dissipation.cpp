// The power dissipated at each atom, as fix pair reads it (fix ID all pair N
// gran/hooke/cohesive dissipation 1): three columns, the dashpot, the shear friction and their
// sum, half of each pair's power to each partner.  Against a pair-by-pair reference and a
// two-body case worked by hand; summed over the atoms against the global vector (compute
// pair) on one process and on 2 ranks (test_dissipation_np2), newton on and off, 2D and 3D;
// zero for terms that do not dissipate; special bonds; the /omp style against the plain one; the values of a step fix pair did not trigger refused;
// under pair_style hybrid one instance by its name, two by gran/hooke/cohesive:N (LAMMPS 4 Jul
// 2026; 4 Feb 2025's fix pair refuses it) or as the plain and the /omp style, and the manual's
// examples of it run as it says.
#include "reference_model.h"

#include "comm.h"
#include "fix.h"

#include <functional>
#include <map>
#include <regex>
#include <tuple>

using namespace grancoh_test;

namespace {

const Coeffs ALL_TERMS{5e3, 20.0, 0.05, 30.0, 0.5};

using Power = std::array<double, 3>;    // dashpot, friction, their sum

// what a pair dissipates, from the force law of the manual page: gamman v_n^2 and |F_t| |v_t|
Power reference_power(const Body &a, const Body &b, const Coeffs &c)
{
  const Vec rij = a.x - b.x;
  const double r = norm(rij);
  const Vec n = (1.0 / r) * rij;
  const double delta = r - (a.radius + b.radius);
  if (!(delta < c.range)) return {0, 0, 0};
  const Vec dv = a.v - b.v;
  const double vn = dot(dv, n);
  const double fn = -c.kn * delta - c.gamman * vn;
  const Vec vt = dv - vn * n - cross(a.radius * a.w + b.radius * b.w, n);
  const double dash = c.gamman * vn * vn;
  const double fric = c.gammas > 0 && c.mu > 0
      ? std::min(c.gammas * norm(vt), c.mu * std::abs(fn)) * norm(vt)
      : 0.0;
  return {dash, fric, dash + fric};
}

// the values of fix `id` of every atom by tag - 1, gathered from every rank
std::vector<Power> per_atom(Lammps &L, const std::string &id)
{
  auto *fix = L.lmp->modify->get_fix_by_id(id);
  EXPECT_NE(fix, nullptr);
  EXPECT_EQ(fix->size_peratom_cols, 3);
  const int natoms = static_cast<int>(L.lmp->atom->natoms);
  std::vector<double> flat(3 * natoms, 0.0);
  for (int i = 0; i < L.lmp->atom->nlocal; i++)
    for (int k = 0; k < 3; k++) flat[3 * (L.lmp->atom->tag[i] - 1) + k] = fix->array_atom[i][k];
  MPI_Allreduce(MPI_IN_PLACE, flat.data(), 3 * natoms, MPI_DOUBLE, MPI_SUM, L.lmp->world);
  std::vector<Power> out(natoms);
  for (int t = 0; t < natoms; t++) out[t] = {flat[3 * t], flat[3 * t + 1], flat[3 * t + 2]};
  return out;
}

Power total(const std::vector<Power> &p)
{
  Power s{0, 0, 0};
  for (const auto &a : p)
    for (int k = 0; k < 3; k++) s[k] += a[k];
  return s;
}

// the dashpot and friction power of the global vector (an energy step)
std::array<double, 2> global_power(Lammps &L)
{
  auto *pp = L.lmp->modify->get_compute_by_id("pp");
  pp->compute_vector();
  return {pp->vector[3], pp->vector[4]};
}

// the deck the cluster tests share: every term, fix pair every `every` steps, the global
// vector on the same steps
void dissipating_cluster(Lammps &L, int every)
{
  L.cmds({"pair_style gran/hooke/cohesive", ALL_TERMS.pair_coeff(),
          "compute pp all pair gran/hooke/cohesive",
          "fix diss all pair " + std::to_string(every) + " gran/hooke/cohesive dissipation 1",
          "thermo_style custom step pe c_pp[4] c_pp[5]", "thermo_modify norm no",
          "thermo " + std::to_string(every)});
}

void expect_power(const Power &got, const Power &want, double tol, const std::string &what)
{
  const char *col[] = {"dashpot", "friction", "sum"};
  for (int k = 0; k < 3; k++) EXPECT_NEAR(got[k], want[k], tol) << what << ": " << col[k];
}

/* ---------------------------------------------------------------------- */

class TwoBody : public ::testing::TestWithParam<std::tuple<int, std::string>> {
 protected:
  int dim() const { return std::get<0>(GetParam()); }
  const std::string &newton() const { return std::get<1>(GetParam()); }

  // disc 1 at the origin with velocity v, disc 2 at rest at (1.9, 0, 0): overlap 0.1
  std::pair<Power, Power> run(const Vec &v, const std::string &coeffs)
  {
    Lammps L;
    two_particles(L, dim(), 1.0, 1.0, {0, 0, 0}, {1.9, 0, 0}, newton());
    set_motion(L, 1, v, {0, 0, 0});
    L.cmds({coeffs, "fix diss all pair 1 gran/hooke/cohesive dissipation 1", "run 0 post no"});
    const auto p = per_atom(L, "diss");
    return {p[0], p[1]};
  }
};

// approaching at 1: v_n = -1, the dashpot dissipates gamman v_n^2 = 10, 5 at each disc
TEST_P(TwoBody, DashpotPowerHalfToEach)
{
  const auto p = run({1, 0, 0}, "pair_coeff * * kn 1000 gamman 10");
  expect_power(p.first, {5, 0, 5}, 1e-12, "disc 1");
  expect_power(p.second, {5, 0, 5}, 1e-12, "disc 2");
}

// sliding at 0.1 while approaching: F_n = 100 + 10, viscous friction gammas |v_t| = 5 below
// mu F_n = 55 dissipates 5 * 0.1; sliding at 10 the cap 55 dissipates 55 * 10
TEST_P(TwoBody, FrictionPowerViscousAndCapped)
{
  const std::string coeffs = "pair_coeff * * kn 1000 gamman 10 gammas 50 mu 0.5";
  auto p = run({1, 0.1, 0}, coeffs);
  expect_power(p.first, {5, 0.25, 5.25}, 1e-12, "viscous, disc 1");
  expect_power(p.second, {5, 0.25, 5.25}, 1e-12, "viscous, disc 2");
  p = run({1, 10, 0}, coeffs);
  expect_power(p.first, {5, 275, 280}, 1e-10, "capped, disc 1");
  expect_power(p.second, {5, 275, 280}, 1e-10, "capped, disc 2");
}

// terms that dissipate nothing give zeros, and a term that is off its zero column
TEST_P(TwoBody, ZeroWithoutDashpotAndFriction)
{
  auto p = run({1, 0.5, 0}, "pair_coeff * * kn 1000 range 0.05");
  expect_power(p.first, {0, 0, 0}, 0, "spring and attraction, disc 1");
  expect_power(p.second, {0, 0, 0}, 0, "spring and attraction, disc 2");
  p = run({1, 0.5, 0}, "pair_coeff * * kn 1000 gammas 50 mu 0.5");
  EXPECT_EQ(p.first[0], 0.0) << "no dashpot";
  EXPECT_GT(p.first[1], 0.0) << "friction";
  p = run({1, 0.5, 0}, "pair_coeff * * kn 1000 gamman 10");
  EXPECT_GT(p.first[0], 0.0) << "dashpot";
  EXPECT_EQ(p.first[1], 0.0) << "no friction";
}

INSTANTIATE_TEST_SUITE_P(DimNewton, TwoBody,
                         ::testing::Combine(::testing::Values(2, 3), ::testing::Values("on", "off")),
                         [](const auto &info) {
                           return std::to_string(std::get<0>(info.param)) + "d_newton_" +
                               std::get<1>(info.param);
                         });

/* ---------------------------------------------------------------------- */

class Cluster : public ::testing::TestWithParam<std::tuple<int, std::string>> {
 protected:
  int dim() const { return std::get<0>(GetParam()); }
  const std::string &newton() const { return std::get<1>(GetParam()); }
};

// every atom's share against the pairs of the reference, and the sums against the global vector
TEST_P(Cluster, EachAtomAsTheReference)
{
  Lammps L;
  const auto bodies = random_cluster(L, dim(), dim() == 2 ? 10 : 5, 7, false, newton());
  dissipating_cluster(L, 1);
  L.cmd("run 0 post no");
  std::vector<Power> want(bodies.size(), Power{0, 0, 0});
  for (size_t a = 0; a < bodies.size(); a++)
    for (size_t b = a + 1; b < bodies.size(); b++) {
      const Power p = reference_power(bodies[a], bodies[b], ALL_TERMS);
      for (int k = 0; k < 3; k++) {
        want[a][k] += 0.5 * p[k];
        want[b][k] += 0.5 * p[k];
      }
    }
  const auto got = per_atom(L, "diss");
  ASSERT_EQ(got.size(), want.size());
  const Power sum = total(want);
  ASSERT_GT(sum[0], 1.0) << "the cluster must dissipate in the dashpot";
  ASSERT_GT(sum[1], 1.0) << "and in friction";
  for (size_t t = 0; t < got.size(); t++)
    expect_power(got[t], want[t], 1e-12 * (sum[2] + 1.0), "atom " + std::to_string(t + 1));
  const auto global = global_power(L);
  const Power mine = total(got);
  EXPECT_NEAR(mine[0], global[0], 1e-12 * global[0]);
  EXPECT_NEAR(mine[1], global[1], 1e-12 * global[1]);
}

// after plain steps (the packed lanes with friction, no tally), on the step fix pair asks for
TEST_P(Cluster, SumIsTheGlobalPowerAfterSteps)
{
  Lammps L;
  random_cluster(L, dim(), dim() == 2 ? 12 : 6, 3, true, newton());
  dissipating_cluster(L, 7);
  L.cmds({"fix 1 all nve/sphere", "timestep 1e-4", "run 7 post no"});
  const Power mine = total(per_atom(L, "diss"));
  const auto global = global_power(L);
  ASSERT_GT(global[0], 1.0);
  ASSERT_GT(global[1], 1.0);
  EXPECT_NEAR(mine[0], global[0], 1e-12 * global[0]);
  EXPECT_NEAR(mine[1], global[1], 1e-12 * global[1]);
  EXPECT_NEAR(mine[2], global[0] + global[1], 1e-12 * (global[0] + global[1]));
}

INSTANTIATE_TEST_SUITE_P(DimNewton, Cluster,
                         ::testing::Combine(::testing::Values(2, 3), ::testing::Values("on", "off")),
                         [](const auto &info) {
                           return std::to_string(std::get<0>(info.param)) + "d_newton_" +
                               std::get<1>(info.param);
                         });

/* ---------------------------------------------------------------------- */

// fix pair without its trigger: the style has not tallied that step, and says so
TEST(Trigger, StaleValuesAreAnError)
{
  Lammps L;
  two_particles(L, 3, 1.0, 1.0, {0, 0, 0}, {1.9, 0, 0});
  set_motion(L, 1, {1, 0, 0}, {0, 0, 0});
  L.cmds({"pair_coeff * * kn 1000 gamman 10",
          "fix diss all pair 1 gran/hooke/cohesive dissipation 0"});
  EXPECT_NE(L.error_of("run 0 post no").find("Pair gran/hooke/cohesive: per-atom dissipation "
                                             "was not computed on step 0"),
            std::string::npos);
}

// the values stay those of the last step fix pair asked for: here step 10 of 15, the same
// numbers as a run that stops at step 10
TEST(Trigger, ValuesOfTheTriggeredStep)
{
  auto at = [](int steps) {
    Lammps L;
    random_cluster(L, 2, 8, 5, true);
    dissipating_cluster(L, 10);
    L.cmds({"fix 1 all nve/sphere", "timestep 1e-4", "run " + std::to_string(steps) + " post no"});
    return per_atom(L, "diss");
  };
  const auto ten = at(10), fifteen = at(15);
  ASSERT_GT(total(ten)[2], 1.0);
  for (size_t t = 0; t < ten.size(); t++)
    for (int k = 0; k < 3; k++) EXPECT_EQ(fifteen[t][k], ten[t][k]) << "atom " << t + 1;
}

/* ---------------------------------------------------------------------- */
// special bonds scale a bonded pair's power by its lj factor, as its force (needs MOLECULE)

TEST(SpecialBonds, ScaleTheBondedPairsPower)
{
  auto chain = [](const std::string &special) {
    Lammps L;
    if (!L.lmp->atom->avec_map->count("bond")) return std::vector<Power>();
    // atoms 1-2 bonded and overlapping, 2-3 overlapping, 1-3 apart
    L.cmds({"units lj", "atom_style hybrid sphere bond", "atom_modify map array",
            "boundary f f f", "comm_modify vel yes", "region box block -10 10 -10 10 -10 10",
            "create_box 1 box bond/types 1 extra/bond/per/atom 2 extra/special/per/atom 4"});
    for (const char *x : {"0 0 0", "1.9 0.1 0", "3.7 -0.2 0.1"})
      L.cmd(std::string("create_atoms 1 single ") + x + " units box");
    L.cmds({"set atom * diameter 2.0", "set atom * mass 1.0", "bond_style zero", "bond_coeff 1",
            special, "create_bonds single/bond 1 1 2"});
    set_motion(L, 1, {0.5, 0.2, -0.1}, {0.3, -0.2, 2.0});
    set_motion(L, 2, {-0.4, 0.1, 0.0}, {0.0, 0.5, -1.0});
    set_motion(L, 3, {0.0, -0.3, 0.2}, {1.0, 0.0, 0.0});
    L.cmds({"pair_style gran/hooke/cohesive", "pair_coeff * * kn 1e3 gamman 10 gammas 30 mu 0.5",
            "fix diss all pair 1 gran/hooke/cohesive dissipation 1", "run 0 post no"});
    return per_atom(L, "diss");
  };
  const auto full = chain("special_bonds lj 1 1 1");
  if (full.empty()) GTEST_SKIP() << "no atom style bond (LAMMPS without MOLECULE)";
  const auto half = chain("special_bonds lj 0.5 1 1");
  ASSERT_GT(full[0][0], 0.0);
  ASSERT_GT(full[0][1], 0.0);
  expect_power(half[0], {0.5 * full[0][0], 0.5 * full[0][1], 0.5 * full[0][2]},
               1e-14 * full[0][2], "atom 1: the bonded pair alone");
  expect_power(half[2], full[2], 1e-14 * full[2][2], "atom 3: no bonded pair");
  // atom 2: half of the bonded pair's share and all of the other
  for (int k = 0; k < 3; k++)
    EXPECT_NEAR(half[1][k], full[1][k] - 0.5 * full[0][k], 1e-14 * full[1][2]) << "atom 2 " << k;
  const auto off = chain("special_bonds lj 0 1 1");
  expect_power(off[0], {0, 0, 0}, 0, "atom 1: the bonded pair switched off");
}

/* ---------------------------------------------------------------------- */
// 2 ranks against one process (test_dissipation_np2): every atom's values by tag, newton on
// and off, 2D and 3D

TEST(Ranks, EachAtomAsInOneProcess)
{
  int nprocs = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &nprocs);
  for (int dim : {2, 3}) {
    auto values_of = [&](MPI_Comm comm, const std::string &newton) {
      Lammps L(comm);
      if (comm != MPI_COMM_SELF && nprocs == 2) L.cmd("processors 2 1 1");
      random_cluster(L, dim, dim == 2 ? 12 : 6, 9, true, newton);
      dissipating_cluster(L, 5);
      L.cmds({"fix 1 all nve/sphere", "timestep 1e-4", "run 5 post no"});
      const auto global = global_power(L);
      const auto p = per_atom(L, "diss");
      EXPECT_EQ(L.lmp->comm->nprocs, comm == MPI_COMM_SELF ? 1 : nprocs);
      const Power mine = total(p);
      EXPECT_NEAR(mine[0], global[0], 1e-12 * global[0]) << dim << "D newton " << newton;
      EXPECT_NEAR(mine[1], global[1], 1e-12 * global[1]) << dim << "D newton " << newton;
      return p;
    };
    const auto one = values_of(MPI_COMM_SELF, "on");
    const double scale = total(one)[2];
    ASSERT_GT(scale, 1.0);
    for (const std::string newton : {"on", "off"}) {
      const auto all = values_of(MPI_COMM_WORLD, newton);
      ASSERT_EQ(all.size(), one.size());
      for (size_t t = 0; t < one.size(); t++)
        expect_power(all[t], one[t], 1e-10 * scale,
                     std::to_string(dim) + "D newton " + newton + " on " +
                         std::to_string(nprocs) + " ranks, atom " + std::to_string(t + 1));
    }
  }
}

/* ---------------------------------------------------------------------- */
// gran/hooke/cohesive/omp against the plain style: 1, 2 and 4 threads, 2D and 3D, newton on
// and off, at setup and after plain steps (skipped where the plugin has no /omp style)

TEST(Omp, EachAtomAsThePlainStyle)
{
  {
    Lammps L;
    if (!L.lmp->force->pair_map->count("gran/hooke/cohesive/omp"))
      GTEST_SKIP() << "no gran/hooke/cohesive/omp (LAMMPS without OPENMP)";
  }
  for (int dim : {2, 3})
    for (const std::string newton : {"on", "off"})
      for (int steps : {0, 3}) {
        auto values_of = [&](int threads) {
          Lammps L;
          if (threads > 0) L.cmds({"package omp " + std::to_string(threads), "suffix omp"});
          random_cluster(L, dim, dim == 2 ? 27 : 9, 11, true, newton);
          dissipating_cluster(L, steps ? steps : 1);
          L.cmds({"fix 1 all nve/sphere", "timestep 1e-4",
                  "run " + std::to_string(steps) + " post no"});
          EXPECT_EQ(std::string(L.lmp->force->pair_style),
                    threads > 0 ? "gran/hooke/cohesive/omp" : "gran/hooke/cohesive");
          return per_atom(L, "diss");
        };
        const auto plain = values_of(0);
        const double scale = total(plain)[2];
        ASSERT_GT(scale, 1.0);
        for (int threads : {1, 2, 4}) {
          const auto omp = values_of(threads);
          ASSERT_EQ(omp.size(), plain.size());
          for (size_t t = 0; t < plain.size(); t++)
            expect_power(omp[t], plain[t], 1e-12 * scale,
                         std::to_string(dim) + "D newton " + newton + ", " +
                             std::to_string(threads) + " threads, " + std::to_string(steps) +
                             " steps, atom " + std::to_string(t + 1));
        }
      }
}

/* ---------------------------------------------------------------------- */
// pair_style hybrid: each instance tallies the pairs of its own type pairs; fix pair reads one
// instance.  One instance is found by its name; two instances of one style by fix pair's
// "gran/hooke/cohesive:N", which LAMMPS 4 Feb 2025 refuses at every run (its fix pair cuts ":N"
// off its copy of the name when the fix is defined and looks the bare name up again at init,
// where both instances match), and 4 Jul 2026 takes; the plain and the /omp style as the two
// instances work in both.  Which versions refuse is the manual's statement: a version between
// the two may do either, and is checked for what it does.

const int VERSION_REFUSES = 20250204, VERSION_TAKES = 20260704;
const std::string NOT_FOUND = "Pair style gran/hooke/cohesive for fix pair not found";

// two types in turn, 64 discs in 2D or 64 spheres in 3D (even rows: a neighbour across a row is of
// the same type), none periodic (run 0: the bodies as made)
std::vector<Body> two_type_cluster(Lammps &L, int dim)
{
  return random_cluster(L, dim, dim == 2 ? 8 : 4, 13, false, "on", 2);
}

// each atom's share of the pairs whose coefficients coeffs_of(type i, type j) gives (nullptr:
// a pair of another sub-style), atom types 1 and 2 in turn as random_cluster() makes them
std::vector<Power> reference_shares(const std::vector<Body> &bodies,
                                    const std::function<const Coeffs *(int, int)> &coeffs_of)
{
  std::vector<Power> want(bodies.size(), Power{0, 0, 0});
  for (size_t a = 0; a < bodies.size(); a++)
    for (size_t b = a + 1; b < bodies.size(); b++) {
      const Coeffs *c = coeffs_of(1 + a % 2, 1 + b % 2);
      if (!c) continue;
      const Power p = reference_power(bodies[a], bodies[b], *c);
      for (int k = 0; k < 3; k++) {
        want[a][k] += 0.5 * p[k];
        want[b][k] += 0.5 * p[k];
      }
    }
  return want;
}

// the global dissipation (entries 4 and 5) of compute `id`, tallied at run 0's setup
std::array<double, 2> global_power_of(Lammps &L, const std::string &id)
{
  auto *c = L.lmp->modify->get_compute_by_id(id);
  EXPECT_NE(c, nullptr) << id;
  if (!c) return {0, 0};
  c->compute_vector();
  return {c->vector[3], c->vector[4]};
}

void expect_shares(const std::vector<Power> &got, const std::vector<Power> &want, const std::string &what)
{
  ASSERT_EQ(got.size(), want.size()) << what;
  const double scale = total(want)[2];
  ASSERT_GT(total(want)[0], 1.0) << what << ": the pairs must dissipate in the dashpot";
  ASSERT_GT(total(want)[1], 1.0) << what << ": and in friction";
  for (size_t t = 0; t < got.size(); t++)
    expect_power(got[t], want[t], 1e-12 * (scale + 1.0), what + ", atom " + std::to_string(t + 1));
}

int lammps_version()
{
  Lammps L;
  return L.lmp->num_ver;
}

bool has_omp_style()
{
  Lammps L;
  return L.lmp->force->pair_map->count("gran/hooke/cohesive/omp") > 0;
}

const Coeffs HYBRID_A{5e3, 20.0, 0.0, 30.0, 0.5}, HYBRID_B{4e3, 35.0, 0.05, 20.0, 0.4};

// the two instances: type pair 1 1 by the first, 1 2 and 2 2 by the second (a cutoff of its own)
void two_instances(Lammps &L, const std::string &first, const std::string &second)
{
  L.cmds({"pair_style hybrid " + first + " " + second + " cutoff 3.0",
          HYBRID_A.pair_coeff("1 1 " + first + (first == second ? " 1" : "")),
          HYBRID_B.pair_coeff("1 2 " + second + (first == second ? " 2" : "")),
          HYBRID_B.pair_coeff("2 2 " + second + (first == second ? " 2" : ""))});
}

const Coeffs *first_instance(int ti, int tj) { return ti == 1 && tj == 1 ? &HYBRID_A : nullptr; }
const Coeffs *second_instance(int ti, int tj) { return ti == 1 && tj == 1 ? nullptr : &HYBRID_B; }

// one instance beside another sub-style: fix pair by the bare name, the pairs of the instance only
TEST(Hybrid, OneInstanceByItsName)
{
  for (int dim : {2, 3}) {
    Lammps L;
    const auto bodies = two_type_cluster(L, dim);
    L.cmds({"pair_style hybrid gran/hooke/cohesive zero 3.0",
            HYBRID_A.pair_coeff("1 1 gran/hooke/cohesive"), "pair_coeff 1 2 zero",
            "pair_coeff 2 2 zero", "compute pp all pair gran/hooke/cohesive",
            "fix diss all pair 1 gran/hooke/cohesive dissipation 1",
            "thermo_style custom step pe c_pp[4] c_pp[5]", "thermo 1"});
    ASSERT_EQ(L.error_of("run 0 post no"), "");
    const auto got = per_atom(L, "diss");
    expect_shares(got, reference_shares(bodies, first_instance), std::to_string(dim) + "D");
    const auto global = global_power(L);
    EXPECT_NEAR(total(got)[0], global[0], 1e-12 * global[0]);
    EXPECT_NEAR(total(got)[1], global[1], 1e-12 * global[1]);
  }
}

// two instances of one style: gran/hooke/cohesive:1 and :2
TEST(Hybrid, TwoInstancesByNumber)
{
  const int version = lammps_version();
  for (int dim : {2, 3}) {
    Lammps L;
    const auto bodies = two_type_cluster(L, dim);
    two_instances(L, "gran/hooke/cohesive", "gran/hooke/cohesive");
    L.cmds({"compute pp1 all pair gran/hooke/cohesive 1", "compute pp2 all pair gran/hooke/cohesive 2",
            "fix d1 all pair 1 gran/hooke/cohesive:1 dissipation 1",
            "fix d2 all pair 1 gran/hooke/cohesive:2 dissipation 1",
            "thermo_style custom step pe c_pp1[4] c_pp1[5] c_pp2[4] c_pp2[5]", "thermo 1"});
    const std::string err = L.error_of("run 0 post no");
    if (version <= VERSION_REFUSES) {
      EXPECT_NE(err.find(NOT_FOUND), std::string::npos)
          << "LAMMPS " << version << " was expected to refuse gran/hooke/cohesive:N (the manual "
          << "says so), and said: '" << err << "'";
      continue;
    }
    if (version < VERSION_TAKES && !err.empty())
      GTEST_SKIP() << "LAMMPS " << version << " (not one the manual names) refuses it: " << err;
    ASSERT_EQ(err, "") << "LAMMPS " << version;
    const auto one = per_atom(L, "d1"), two = per_atom(L, "d2");
    expect_shares(one, reference_shares(bodies, first_instance), std::to_string(dim) + "D, :1");
    expect_shares(two, reference_shares(bodies, second_instance), std::to_string(dim) + "D, :2");
    for (const auto &[id, mine] : {std::pair{"pp1", &one}, std::pair{"pp2", &two}}) {
      const auto global = global_power_of(L, id);
      EXPECT_NEAR(total(*mine)[0], global[0], 1e-12 * global[0]) << id;
      EXPECT_NEAR(total(*mine)[1], global[1], 1e-12 * global[1]) << id;
    }
  }
}

// what every version gives for two instances: the global vector of each (compute pair ... N)
TEST(Hybrid, TwoInstancesGlobalVectorByNumber)
{
  for (int dim : {2, 3}) {
    Lammps L;
    const auto bodies = two_type_cluster(L, dim);
    two_instances(L, "gran/hooke/cohesive", "gran/hooke/cohesive");
    L.cmds({"compute pp1 all pair gran/hooke/cohesive 1", "compute pp2 all pair gran/hooke/cohesive 2",
            "thermo_style custom step pe c_pp1[4] c_pp1[5] c_pp2[4] c_pp2[5]", "thermo 1",
            "run 0 post no"});
    for (const auto &[id, of] : {std::pair{"pp1", &first_instance}, std::pair{"pp2", &second_instance}}) {
      const Power want = total(reference_shares(bodies, of));
      ASSERT_GT(want[0], 1.0) << id;
      ASSERT_GT(want[1], 1.0) << id;
      const auto global = global_power_of(L, id);
      EXPECT_NEAR(global[0], want[0], 1e-12 * want[0]) << dim << "D " << id;
      EXPECT_NEAR(global[1], want[1], 1e-12 * want[1]) << dim << "D " << id;
    }
  }
}

// two instances as the plain and the /omp style: each by its own name, in every version
TEST(Hybrid, TwoInstancesPlainAndOmp)
{
  if (!has_omp_style()) GTEST_SKIP() << "no gran/hooke/cohesive/omp (LAMMPS without OPENMP)";
  for (int dim : {2, 3})
    for (int threads : {1, 2}) {
      Lammps L;
      L.cmd("package omp " + std::to_string(threads));    // before the box
      const auto bodies = two_type_cluster(L, dim);
      two_instances(L, "gran/hooke/cohesive", "gran/hooke/cohesive/omp");
      L.cmds({"compute pp1 all pair gran/hooke/cohesive",
              "compute pp2 all pair gran/hooke/cohesive/omp",
              "fix d1 all pair 1 gran/hooke/cohesive dissipation 1",
              "fix d2 all pair 1 gran/hooke/cohesive/omp dissipation 1",
              "thermo_style custom step pe c_pp1[4] c_pp1[5] c_pp2[4] c_pp2[5]", "thermo 1"});
      ASSERT_EQ(L.error_of("run 0 post no"), "");
          const std::string what = std::to_string(dim) + "D, " + std::to_string(threads) + " threads";
      const auto one = per_atom(L, "d1"), two = per_atom(L, "d2");
      expect_shares(one, reference_shares(bodies, first_instance), what + ", plain");
      expect_shares(two, reference_shares(bodies, second_instance), what + ", /omp");
      for (const auto &[id, mine] : {std::pair{"pp1", &one}, std::pair{"pp2", &two}}) {
        const auto global = global_power_of(L, id);
        EXPECT_NEAR(total(*mine)[0], global[0], 1e-12 * global[0]) << what << " " << id;
        EXPECT_NEAR(total(*mine)[1], global[1], 1e-12 * global[1]) << what << " " << id;
      }
    }
}

// with the suffix on (-sf omp, suffix omp) fix pair looks for NAME/omp first: the plain name
// finds the /omp instance, and both fixes read the second instance, silently
TEST(Hybrid, SuffixOmpTurnsThePlainNameToTheOmpInstance)
{
  if (!has_omp_style()) GTEST_SKIP() << "no gran/hooke/cohesive/omp (LAMMPS without OPENMP)";
  Lammps L;
  L.cmds({"package omp 1", "suffix omp"});
  const auto bodies = two_type_cluster(L, 2);
  two_instances(L, "gran/hooke/cohesive", "gran/hooke/cohesive/omp");
  L.cmds({"fix d1 all pair 1 gran/hooke/cohesive dissipation 1",
          "fix d2 all pair 1 gran/hooke/cohesive/omp dissipation 1", "run 0 post no"});
  const auto one = per_atom(L, "d1"), two = per_atom(L, "d2");
  const auto second = reference_shares(bodies, second_instance);
  expect_shares(one, second, "the plain name under suffix omp");
  expect_shares(two, second, "the /omp name");
}

// The manual's examples of two instances (the LAMMPS code blocks of
// doc/pair_gran_hooke_cohesive.rst with "pair_style hybrid" and a fix pair) run on a cluster of
// two types as the manual says: a block naming an instance by number is refused by 4 Feb 2025
// with fix pair's message, a block with the /omp style needs OPENMP; every other runs, each
// fix pair's per-atom sums are the global dissipation of its instance, and an atom variable of
// the block (the total per atom) sums to the fixes' totals.
std::vector<std::vector<std::string>> manual_hybrid_blocks()
{
  std::string here = __FILE__;
  const std::string manual = here.substr(0, here.rfind('/')) + "/../doc/pair_gran_hooke_cohesive.rst";
  std::istringstream text(read_file(manual));
  EXPECT_FALSE(text.str().empty()) << "cannot read " << manual;
  std::vector<std::vector<std::string>> blocks;
  std::vector<std::string> block;
  bool in_block = false;
  std::string line;
  auto flush = [&]() {
    bool hybrid = false, fixpair = false;
    for (const auto &l : block) {
      hybrid = hybrid || l.rfind("pair_style hybrid", 0) == 0;
      fixpair = fixpair || std::regex_search(l, std::regex("^fix \\S+ \\S+ pair "));
    }
    if (hybrid && fixpair) blocks.push_back(block);
    block.clear();
  };
  while (std::getline(text, line)) {
    if (line.rfind(".. code-block:: LAMMPS", 0) == 0) {
      in_block = true;
      continue;
    }
    if (!in_block) continue;
    if (line.empty()) {
      if (!block.empty()) {
        flush();
        in_block = false;
      }
      continue;
    }
    if (line.rfind("   ", 0) != 0) {
      flush();
      in_block = false;
      continue;
    }
    block.push_back(line.substr(3));
  }
  if (in_block) flush();
  return blocks;
}

TEST(Hybrid, TheManualsExamplesRunAsItSays)
{
  const auto blocks = manual_hybrid_blocks();
  bool by_number = false, by_omp = false;
  for (const auto &block : blocks)
    for (const auto &l : block) {
      by_number = by_number || std::regex_search(l, std::regex("^fix .* pair \\S+ gran/hooke/cohesive:[0-9]"));
      by_omp = by_omp || std::regex_search(l, std::regex("^fix .* pair \\S+ gran/hooke/cohesive/omp "));
    }
  ASSERT_TRUE(by_number) << "the manual shows no fix pair of gran/hooke/cohesive:N under hybrid";
  ASSERT_TRUE(by_omp) << "the manual shows no two instances as the plain and the /omp style";
  const int version = lammps_version();
  const bool omp = has_omp_style();
  for (const auto &block : blocks) {
    std::string shown;
    for (const auto &l : block) shown += "\n  " + l;
    SCOPED_TRACE("the manual's block:" + shown);
    const bool numbered = std::regex_search(shown, std::regex("pair \\S+ gran/hooke/cohesive:[0-9]"));
    if (shown.find("/omp") != std::string::npos && !omp) continue;    // needs OPENMP, as it says
    Lammps L;
    for (const auto &l : block) {    // package: before the box, as LAMMPS wants it
      if (l.rfind("package ", 0) == 0) {
        ASSERT_EQ(L.error_of(l), "") << "the line '" << l << "'";
      }
    }
    two_type_cluster(L, 2);
    // the fixes of the block, and a compute pair of the instance each reads
    std::vector<std::pair<std::string, std::string>> fixes;    // fix id, compute id
    std::string heat;
    std::vector<std::string> computes;
    const std::regex fix_re("^fix (\\S+) \\S+ pair \\S+ (gran/hooke/cohesive(/omp)?)(:([0-9]+))? dissipation 1");
    const std::regex heat_re("^variable (\\S+) atom ");
    for (const auto &l : block) {
      std::smatch m;
      if (std::regex_search(l, m, fix_re)) {
        const std::string cid = "c_of_" + m[1].str();
        computes.push_back("compute " + cid + " all pair " + m[2].str() + " " + m[5].str());
        fixes.push_back({m[1].str(), cid});
      } else if (std::regex_search(l, m, heat_re)) {
        heat = m[1].str();
      }
    }
    ASSERT_FALSE(fixes.empty());
    std::string columns;
    for (const auto &f : fixes) columns += " c_" + f.second + "[4] c_" + f.second + "[5]";
    std::string error;
    for (const auto &l : block) {
      if (l.rfind("package ", 0) == 0) continue;
      error = L.error_of(l);
      ASSERT_EQ(error, "") << "the line '" << l << "'";
    }
    for (const auto &c : computes) L.cmd(c);
    if (!heat.empty()) L.cmd("compute heatsum all reduce sum v_" + heat);
    L.cmds({"thermo_style custom step pe" + columns + (heat.empty() ? "" : " c_heatsum"), "thermo 1"});
    error = L.error_of("run 0 post no");
    if (numbered && version <= VERSION_REFUSES) {
      EXPECT_NE(error.find(NOT_FOUND), std::string::npos)
          << "the manual says LAMMPS " << version << " refuses this with '" << NOT_FOUND
          << "'; it said '" << error << "'";
      continue;
    }
    if (numbered && version < VERSION_TAKES && !error.empty()) continue;    // a version between
    ASSERT_EQ(error, "") << "LAMMPS " << version;
    double all = 0.0;
    for (const auto &[fix, compute] : fixes) {
      const Power mine = total(per_atom(L, fix));
      const auto global = global_power_of(L, compute);
      EXPECT_GT(mine[2], 1.0) << fix;
      EXPECT_NEAR(mine[0], global[0], 1e-12 * global[0]) << fix;
      EXPECT_NEAR(mine[1], global[1], 1e-12 * global[1]) << fix;
      EXPECT_NEAR(mine[2], mine[0] + mine[1], 1e-12 * mine[2]) << fix;
      all += mine[2];
    }
    if (!heat.empty()) {
      auto *c = L.lmp->modify->get_compute_by_id("heatsum");
      EXPECT_NEAR(c->compute_scalar(), all, 1e-12 * all) << "the block's variable " << heat;
    }
  }
}

}    // namespace
