// The style as LAMMPS users meet it: bad input, requirements, the global vector, restart and
// data files, coincident particles, terms that are off.
#include "reference_model.h"

#include "comm.h"

#include <cstdio>

using namespace grancoh_test;

namespace {

// two touching discs, ready for a pair_coeff
void pair_setup(Lammps &L, double gap = -0.1)
{
  two_particles(L, 3, 1.0, 1.0, {0, 0, 0}, {2.0 + gap, 0, 0});
}

TEST(BadInput, EachMistakeNamesKeywordAndValue)
{
  struct Case {
    std::string coeff, must_mention;
  };
  const std::vector<Case> cases = {
      {"pair_coeff * * gamman 10", "requires keyword kn"},
      {"pair_coeff * * kn -5", "kn must be > 0, got -5"},
      {"pair_coeff * * kn 0", "kn must be > 0"},
      {"pair_coeff * * kn 1e3 mu -0.5", "mu must be >= 0, got -0.5"},
      {"pair_coeff * * kn abc", "kn value abc is not a number"},
      {"pair_coeff * * kn 1e3 range 1x", "range value 1x is not a number"},
      {"pair_coeff * * kn 1e3 gammax 3", "unknown pair_coeff keyword gammax"},
      {"pair_coeff * * kn 1e3 gammas", "Illegal pair_coeff gammas command: missing argument"},
      {"pair_coeff * * kn 1e3 gamman nan", "gamman value nan is not a number"},
      {"pair_coeff * * kn inf", "kn"},
  };
  for (const auto &c : cases) {
    Lammps L;
    pair_setup(L);
    const std::string msg = L.error_of(c.coeff);
    EXPECT_NE(msg.find(c.must_mention), std::string::npos)
        << c.coeff << " gave: '" << msg << "'";
  }
}

TEST(BadInput, PairStyleSettings)
{
  Lammps L;
  pair_setup(L);
  EXPECT_NE(L.error_of("pair_style gran/hooke/cohesive bogus").find("unknown pair_style keyword bogus"), std::string::npos);
  EXPECT_NE(L.error_of("pair_style gran/hooke/cohesive overlap/warn").find("Illegal pair_style gran/hooke/cohesive overlap/warn command: missing argument"),
            std::string::npos);
  EXPECT_NE(L.error_of("pair_style gran/hooke/cohesive overlap/warn -1").find("overlap/warn must be > 0, got -1"),
            std::string::npos);
}

TEST(Requirements, GhostVelocitiesForVelocityTerms)
{
  {
    Lammps L;
    pair_setup(L);
    L.cmds({"comm_modify vel no", "pair_coeff * * kn 1e3 gamman 5"});
    EXPECT_NE(L.error_of("run 0 post no").find("comm_modify vel yes"), std::string::npos);
  }
  {
    Lammps L;    // the spring alone reads no velocity: no requirement
    pair_setup(L);
    L.cmds({"comm_modify vel no", "pair_coeff * * kn 1e3 range 0.05", "run 0 post no"});
    EXPECT_NEAR(L.force(1)[0], -100.0, 1e-9);
  }
}

TEST(Requirements, PerAtomRadius)
{
  Lammps L;
  L.cmds({"units lj", "atom_style atomic", "region box block 0 4 0 4 0 4", "create_box 1 box",
          "create_atoms 1 single 1 1 1", "mass 1 1.0", "pair_style gran/hooke/cohesive",
          "pair_coeff * * kn 1e3"});
  EXPECT_NE(L.error_of("run 0 post no").find("requires per-atom radius"), std::string::npos);
}

TEST(Style, CoincidentParticlesAreReported)
{
  Lammps L;
  two_particles(L, 3, 1.0, 1.0, {1, 1, 1}, {1, 1, 1});
  L.cmd("pair_coeff * * kn 1e3");
  const std::string msg = L.error_of("run 0 post no");
  EXPECT_NE(msg.find("atoms 1 and 2 coincide"), std::string::npos) << msg;
}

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

TEST(Style, WorksAsAHybridSubStyle)
{
  Lammps L;    // type 2, the last type, is not ours: init must not rely on it
  two_particles(L, 3, 1.0, 1.0, {0, 0, 0}, {1.9, 0, 0}, "on", 2);
  L.cmds({"create_atoms 2 single 0 1.5 0 units box", "set atom 3 diameter 2.0", "set atom 3 mass 1.0",
          "pair_style hybrid gran/hooke/cohesive zero 3.0",
          "pair_coeff 1 1 gran/hooke/cohesive kn 1e3 gamman 10", "pair_coeff 1 2 zero",
          "pair_coeff 2 2 zero", "run 0 post no"});
  EXPECT_NEAR(L.force(1)[0], -100.0, 1e-9);
  EXPECT_NEAR(L.force(1)[1], 0.0, 1e-12) << "the 1-2 pair belongs to pair zero";
}

TEST(Style, RestartCarriesTheCoefficients)
{
  const std::string file = testing::TempDir() + "grancoh_restart.bin";
  const Coeffs c{1e3, 10.0, 0.05, 30.0, 0.5};
  Vec f_before, t_before;
  {
    Lammps L;
    pair_setup(L);
    set_motion(L, 1, {0.3, 0.2, -0.1}, {0.5, 0, 1});
    L.cmds({"pair_style gran/hooke/cohesive overlap/warn 0.3", c.pair_coeff(), "run 0 post no",
            "write_restart " + file});
    f_before = L.force(1);
    t_before = L.torque(1);
  }
  Lammps L;
  L.cmds({"read_restart " + file, "comm_modify vel yes", "run 0 post no"});
  for (int k = 0; k < 3; k++) {
    EXPECT_DOUBLE_EQ(L.force(1)[k], f_before[k]);
    EXPECT_DOUBLE_EQ(L.torque(1)[k], t_before[k]);
  }
  int dim = 0;
  auto **mu = static_cast<double **>(L.lmp->force->pair->extract("mu", dim));
  ASSERT_NE(mu, nullptr);
  EXPECT_EQ(mu[1][1], 0.5);
  std::remove(file.c_str());
}

TEST(Style, DataFileRoundTrip)
{
  const std::string file = testing::TempDir() + "grancoh.data";
  Vec f_before;
  {
    Lammps L;
    two_particles(L, 3, 1.0, 1.0, {0, 0, 0}, {1.95, 0, 0}, "on", 2);
    L.cmds({"create_atoms 1 single 0 2.0 0 units box", "set atom 3 diameter 2.0", "set atom 3 mass 1.0",
            "set atom 3 type 2"});
    // never mixed: 1 2 set explicitly, so write_data must write all pairs
    L.cmds({"pair_coeff 1 1 kn 1e3 gamman 10 range 0.05", "pair_coeff 2 2 kn 4e3",
            "pair_coeff 1 2 kn 2e3 range 0.1", "run 0 post no", "write_data " + file + " pair ij"});
    f_before = L.force(1);
  }
  Lammps L;
  L.cmds({"units lj", "atom_style sphere", "atom_modify map array", "boundary f f f",
          "comm_modify vel yes", "pair_style gran/hooke/cohesive", "read_data " + file, "run 0 post no"});
  for (int k = 0; k < 3; k++) EXPECT_DOUBLE_EQ(L.force(1)[k], f_before[k]);
  int dim = 0;
  auto **range = static_cast<double **>(L.lmp->force->pair->extract("range", dim));
  EXPECT_EQ(range[1][2], 0.1);
  std::remove(file.c_str());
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

}    // namespace
