// The power dissipated at each atom, as fix pair reads it (fix ID all pair N
// gran/hooke/cohesive dissipation 1): three columns, the dashpot, the shear friction and their
// sum, half of each pair's power to each partner.  Against a pair-by-pair reference and a
// two-body case worked by hand; summed over the atoms against the global vector (compute
// pair) on one process and on 2 ranks (test_dissipation_np2), newton on and off, 2D and 3D;
// zero for terms that do not dissipate; special bonds; the /omp style against the plain one; the values of a step fix pair did not trigger refused.
#include "reference_model.h"

#include "comm.h"
#include "fix.h"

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

}    // namespace
