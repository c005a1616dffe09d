// Special bonds: the contact of a bonded pair is scaled by its special_lj factor and switched
// off by 0, as pair_style granular does (needs LAMMPS's MOLECULE package for bonds).
#include "reference_model.h"

using namespace grancoh_test;

namespace {

// atoms at the given places, the first nbonds + 1 a chain of bonds
const std::vector<std::string> THREE = {"0 0 0", "1.9 0.1 0", "3.7 -0.2 0.1"};

void bonded_chain(Lammps &L, const std::string &special, const std::string &style = "cohesive",
                  const std::vector<std::string> &places = THREE, int nbonds = 1)
{
  L.cmds({"units lj", "atom_style hybrid sphere bond", "atom_modify map array", "dimension 3",
          "boundary f f f", "comm_modify vel yes",
          "region box block -10 10 -10 10 -10 10",
          "create_box 1 box bond/types 1 extra/bond/per/atom 2 extra/special/per/atom 4"});
  for (const std::string &x : places) L.cmd("create_atoms 1 single " + x + " units box");
  L.cmds({"set atom * diameter 2.0", "set atom * mass 1.0", "bond_style zero", "bond_coeff 1", special});
  for (int k = 1; k <= nbonds; k++)
    L.cmd("create_bonds single/bond 1 " + std::to_string(k) + " " + std::to_string(k + 1));
  set_motion(L, 1, {0.5, 0.2, -0.1}, {0.3, -0.2, 2.0});
  set_motion(L, 2, {-0.4, 0.1, 0.0}, {0.0, 0.5, -1.0});
  set_motion(L, 3, {0.0, -0.3, 0.2}, {1.0, 0.0, 0.0});
  if (style == "cohesive")
    L.cmds({"pair_style gran/hooke/cohesive", "pair_coeff * * kn 1e3 gamman 10 gammas 30 mu 0.5"});
  else
    L.cmds({"pair_style granular",
            "pair_coeff * * hooke 1e3 10 damping velocity tangential linear_nohistory 3 0.5"});
  L.cmds({"fix 1 all nve/sphere", "timestep 1e-4", "thermo_style custom step", "run 0 post no"});
}

// forces and torques of the three atoms (one LAMMPS instance at a time: a plugin is loaded
// once per process)
struct Chain {
  std::vector<Vec> f, t;
};

Chain chain_with(const std::string &special, const std::string &style = "cohesive",
                 const std::vector<std::string> &places = THREE, int nbonds = 1)
{
  Lammps L;
  bonded_chain(L, special, style, places, nbonds);
  Chain c;
  for (int tag = 1; tag <= static_cast<int>(places.size()); tag++) {
    c.f.push_back(L.force(tag));
    c.t.push_back(L.torque(tag));
  }
  return c;
}

void expect_near(const Vec &a, const Vec &b, double rtol, const std::string &what)
{
  for (int d = 0; d < 3; d++) EXPECT_NEAR(a[d], b[d], rtol * (1 + std::fabs(b[d]))) << what << " " << d;
}

TEST(SpecialBonds, ScaleOrExcludeTheBondedPair)
{
  // atoms 1-2 bonded and touching, 2-3 touching, 1-3 apart; factor 1: the unscaled contacts
  const Chain none = chain_with("special_bonds lj 1 1 1 coul 1 1 1");
  ASSERT_GT(norm(none.f[0]), 10.0);
  struct Case {
    std::string special;
    double factor;
  };
  for (const Case &c : {Case{"special_bonds lj 0 1 1 coul 1 1 1", 0.0},
                        Case{"special_bonds lj 0.5 1 1 coul 1 1 1", 0.5},
                        Case{"special_bonds lj 0.25 1 1", 0.25}}) {
    const Chain ours = chain_with(c.special), granular = chain_with(c.special, "granular");
    // atom 1 touches only 2: its force and torque are the bonded pair's, scaled
    expect_near(ours.f[0], c.factor * none.f[0], 1e-12, c.special + ": force on 1");
    expect_near(ours.t[0], c.factor * none.t[0], 1e-12, c.special + ": torque on 1");
    // atom 3 touches only 2, not bonded: unchanged
    expect_near(ours.f[2], none.f[2], 1e-12, c.special + ": force on 3");
    expect_near(ours.t[2], none.t[2], 1e-12, c.special + ": torque on 3");
    // and pair granular does the same
    for (int k = 0; k < 3; k++) {
      expect_near(ours.f[k], granular.f[k], 1e-10, c.special + ": against granular, force on " + std::to_string(k + 1));
      expect_near(ours.t[k], granular.t[k], 1e-10, c.special + ": against granular, torque on " + std::to_string(k + 1));
    }
  }
}

// a bent chain 1-2-3-4 whose ends touch: the 1-4 factor alone scales the contact of atoms 1, 4
TEST(SpecialBonds, OneFourFactorAlone)
{
  const std::vector<std::string> square = {"0 0 0", "1.9 0 0", "1.9 1.9 0", "0 1.9 0"};
  const Chain full = chain_with("special_bonds lj 1 1 1 coul 1 1 1", "cohesive", square, 3);
  const Chain off = chain_with("special_bonds lj 1 1 0 coul 1 1 1", "cohesive", square, 3);
  const Chain half = chain_with("special_bonds lj 1 1 0.5 coul 1 1 1", "cohesive", square, 3);
  ASSERT_GT(norm(full.f[0] - off.f[0]), 10.0) << "atoms 1 and 4 in contact";
  expect_near(half.f[0], off.f[0] + 0.5 * (full.f[0] - off.f[0]), 1e-12, "force on 1");
  expect_near(half.t[0], off.t[0] + 0.5 * (full.t[0] - off.t[0]), 1e-12, "torque on 1");
}

// special bonds lj 0 with coul 1 keep the bonded pair in the lists: compute pair/local reports it
// as no contact at all (no force, no delta), as it is for the force loop
TEST(SpecialBonds, PairLocalShowsNoContactForASwitchedOffPair)
{
  Lammps L;
  bonded_chain(L, "special_bonds lj 0 1 1 coul 1 1 1");
  int bonded = 0, other = 0;
  for (const auto &row : pair_local(L, "p1 p5")) {
    if (row.ti + row.tj == 3) {    // atoms 1 and 2
      bonded++;
      EXPECT_EQ(row.q[0], 0.0) << "normal force";
      EXPECT_EQ(row.q[1], 0.0) << "delta";
    } else if (row.ti + row.tj == 5) {    // atoms 2 and 3
      other++;
      EXPECT_LT(row.q[1], 0.0) << "the unbonded pair overlaps";
    }
  }
  EXPECT_EQ(bonded, 1) << "the bonded pair is in the list";
  EXPECT_EQ(other, 1);
}

}    // namespace
