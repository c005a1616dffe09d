// Input checks: each mistake a user makes in pair_style, pair_coeff, pair_modify and fix adapt
// is a LAMMPS error naming the keyword and the value, and what the style needs of the atom
// style and of comm_modify is said.  A new input check goes here (the walls' own: test_wall,
// test_wall_region; special bonds: test_special_bonds).
#include "reference_model.h"

#include "neighbor.h"

#include <regex>

using namespace grancoh_test;

namespace {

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

// fix nve/disc (the plugin's, for -sf omp to find nve/disc/omp) integrates discs: 3D is refused,
// and the disc keyword it implies is refused rather than repeated silently
TEST(BadInput, DiscIntegrator)
{
  {
    Lammps L;
    pair_setup(L);    // a 3d box
    const std::string msg = L.error_of("fix 1 all nve/disc");
    EXPECT_NE(msg.find("Fix nve/disc needs a 2d simulation"), std::string::npos) << msg;
  }
  {
    Lammps L;
    two_discs_2d(L);
    const std::string msg = L.error_of("fix 3 all nve/disc disc");
    EXPECT_NE(msg.find("Fix nve/disc: the disc keyword is implied"), std::string::npos) << msg;
    EXPECT_EQ(L.error_of("fix 3 all nve/disc"), "");
  }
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

/* ---------------------------------------------------------------------- */
// input a user gets wrong, and pair_modify settings

void two_discs(Lammps &L) { two_particles(L, 3, 1.0, 1.0, {0, 0, 0}, {1.9, 0, 0}); }

TEST(Input, RepeatedKeywordsAreErrors)
{
  Lammps L;
  two_discs(L);
  EXPECT_NE(L.error_of("pair_coeff * * kn 5e6 kn 1e6").find("pair_coeff keyword kn given twice"),
            std::string::npos);
  EXPECT_NE(L.error_of("pair_style gran/hooke/cohesive overlap/warn 0.3 overlap/warn 0.2")
                .find("pair_style keyword overlap/warn given twice"),
            std::string::npos);
  EXPECT_NE(L.error_of("pair_style gran/hooke/cohesive cutoff 3 cutoff 4")
                .find("pair_style keyword cutoff given twice"),
            std::string::npos);
  EXPECT_NE(L.error_of("pair_style gran/hooke/cohesive cutoff -1").find("cutoff must be >= 0, got -1"),
            std::string::npos);
}

TEST(Input, ReissuedPairStyleStartsFromTheDefaults)
{
  // an overlap of 0.6 is 0.3 of R_i + R_j: quiet with overlap/warn 0.5, warned with the default
  Lammps L;
  two_particles(L, 3, 1.0, 1.0, {0, 0, 0}, {1.4, 0, 0});
  L.cmds({"pair_style gran/hooke/cohesive overlap/warn 0.5", "pair_coeff * * kn 1e3"});
  EXPECT_EQ(logged(L, "quiet", {"run 0 post no"}).find("exceeds overlap/warn"), std::string::npos);
  L.cmd("pair_style gran/hooke/cohesive");
  const std::string text = logged(L, "warned", {"run 0 post no"});
  EXPECT_NE(text.find("overlap 0.6 of atoms 1 and 2 exceeds overlap/warn 0.25"), std::string::npos)
      << text;
}

TEST(Input, PairModifySettings)
{
  {
    Lammps L;    // arithmetic mixing of a pair that needs mixing
    two_particles(L, 3, 1.0, 1.0, {0, 0, 0}, {1.9, 0, 0}, "on", 2);
    L.cmds({"pair_coeff 1 1 kn 1e3", "pair_coeff 2 2 kn 2e3", "pair_modify mix arithmetic"});
    EXPECT_NE(L.error_of("run 0 post no")
                  .find("pair_modify mix arithmetic is not supported (only geometric): set types 1 2"),
              std::string::npos);
  }
  {
    Lammps L;    // with every pair set, no mixing happens: allowed
    two_particles(L, 3, 1.0, 1.0, {0, 0, 0}, {1.9, 0, 0}, "on", 2);
    L.cmds({"pair_coeff * * kn 1e3", "pair_modify mix arithmetic"});
    EXPECT_EQ(L.error_of("run 0 post no"), "");
  }
  {
    Lammps L;
    two_discs(L);
    L.cmds({"pair_coeff * * kn 1e3", "pair_modify tail yes"});
    EXPECT_NE(L.error_of("run 0 post no").find("pair_modify tail yes is not supported"),
              std::string::npos);
  }
  {
    Lammps L;    // shift: a warning, and the energy unchanged (already zero at the cutoff)
    two_discs(L);
    L.cmds({"pair_coeff * * kn 1e3 range 0.05", "pair_modify shift yes",
            "thermo_style custom step pe", "thermo_modify norm no"});
    const std::string text = logged(L, "shift", {"run 0 post no"});
    EXPECT_NE(text.find("pair_modify shift yes changes nothing"), std::string::npos) << text;
    EXPECT_NEAR(L.pe(), 0.5 * 1e3 * (0.01 - 0.0025), 1e-9);
  }
}

TEST(Input, RangeBeyondTheBox)
{
  Lammps L;
  L.cmds({"units lj", "atom_style sphere", "boundary p p p", "region box block 0 6 0 6 0 6",
          "create_box 1 box", "create_atoms 1 single 1 1 1", "pair_style gran/hooke/cohesive",
          "pair_coeff * * kn 1e3 range 7"});
  const std::string msg = L.error_of("run 0 post no");
  EXPECT_NE(msg.find("range 7 of types 1 1 is not shorter than the box (6)"), std::string::npos) << msg;
}

TEST(Input, ShearFrictionFasterThanTheTimestep)
{
  // m_eff / gammas = 0.5 / 1e4 = 5e-5 < dt = 1e-4: warned; gammas 1e3 (5e-4): quiet
  for (double gammas : {1e4, 1e3}) {
    Lammps L;
    two_discs(L);
    L.cmds({"pair_coeff * * kn 1e3 gammas " + num(gammas) + " mu 0.5", "timestep 1e-4"});
    const std::string text = logged(L, "gammas" + num(gammas), {"run 0 post no"});
    const bool warned = text.find("exceeds the relaxation time m_eff/gammas = 5e-05 of types 1 1: "
                                  "the shear friction is integrated unstably") != std::string::npos;
    EXPECT_EQ(warned, gammas > 5e3) << text;
  }
}

/* ---------------------------------------------------------------------- */
// fix adapt: pair_coeff's bounds, for every keyword, also when a ramp crosses zero

TEST(AdaptBounds, EveryKeywordKeepsPairCoeffsBound)
{
  struct Case {
    std::string key, value, printed, bound;
  };
  for (const Case &c : {Case{"kn", "-1e4", "-10000", "> 0"}, Case{"kn", "0", "0", "> 0"},
                        Case{"gamman", "-5", "-5", ">= 0"}, Case{"range", "-0.01", "-0.01", ">= 0"},
                        Case{"gammas", "-3", "-3", ">= 0"}, Case{"mu", "-0.5", "-0.5", ">= 0"}}) {
    Lammps L;
    two_discs_2d(L);
    L.cmds({"pair_coeff * * kn 1e4 gamman 10 range 0.02 gammas 5 mu 0.5", "variable v equal " + c.value,
            "fix ad all adapt 1 pair gran/hooke/cohesive " + c.key + " 1 2 v_v"});
    const std::string msg = L.error_of("run 3 post no");
    EXPECT_NE(msg.find(c.key + " of types 1 2 is " + c.printed + " at step 0"), std::string::npos)
        << c.key << " " << c.value << ": " << msg;
    EXPECT_NE(msg.find("it must be " + c.bound), std::string::npos) << msg;
  }
}

TEST(AdaptBounds, RampCrossingZeroStopsAtTheStepItCrosses)
{
  // gamman = 10 - step: negative from step 11 on, an anti-dashpot for one type pair only
  Lammps L;
  two_discs_2d(L);
  L.cmds({"pair_coeff 1 1 kn 1e4 gamman 10", "pair_coeff 2 2 kn 1e4 gamman 10",
          "pair_coeff 1 2 kn 1e4 gamman 10", "variable v equal 10-step",
          "fix ad all adapt 1 pair gran/hooke/cohesive gamman 1 2 v_v"});
  const std::string msg = L.error_of("run 50 post no");
  EXPECT_NE(msg.find("gamman of types 1 2 is -1 at step 11"), std::string::npos) << msg;
  EXPECT_EQ(L.lmp->update->ntimestep, 11) << "stopped at once";
}

TEST(AdaptBounds, MixedPairNamesTheTypeItMixesFrom)
{
  // 1 2 is never set: mixed from 1 1 and 2 2, where fix adapt put a negative mu
  Lammps L;
  two_discs_2d(L);
  L.cmds({"pair_coeff 1 1 kn 1e4 gammas 5 mu 0.5", "pair_coeff 2 2 kn 1e4 gammas 5 mu 0.5",
          "variable v equal -0.1", "fix ad all adapt 1 pair gran/hooke/cohesive mu 2 2 v_v"});
  const std::string msg = L.error_of("run 2 post no");
  EXPECT_NE(msg.find("mu of types 2 2 is -0.1"), std::string::npos) << msg;
}

TEST(AdaptBounds, AllowedValuesRunOn)
{
  // 0 switches a term off, as in pair_coeff: no error
  Lammps L;
  two_discs_2d(L);
  L.cmds({"pair_coeff * * kn 1e4 gamman 10 range 0.02 gammas 5 mu 0.5", "variable z equal 0",
          "fix ad all adapt 1 pair gran/hooke/cohesive gamman * * v_z",
          "fix ad2 all adapt 1 pair gran/hooke/cohesive range * * v_z"});
  EXPECT_EQ(L.error_of("run 3 post no"), "");
}

}    // namespace
