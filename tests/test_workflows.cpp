// The style in the LAMMPS workflows users combine it with: particles inserted into an empty box
// (fix pour, fix deposit), fix adapt of every coefficient, growing particles, neighbor multi
// with collections, pair_style hybrid.  (Special bonds: test_special_bonds; fix pair and
// hybrid with two instances: test_dissipation.)
#include "reference_model.h"

#include "error.h"
#include "neighbor.h"

#include <regex>

using namespace grancoh_test;

namespace {

/* ---------------------------------------------------------------------- */
// An empty box filled by fix pour or fix deposit: the cutoff covers the particles to come

void empty_box(Lammps &L)
{
  L.cmds({"units lj", "atom_style sphere", "boundary p p fm", "comm_modify vel yes",
          "region reg block -3 3 -3 3 0 30 units box", "create_box 1 reg", "neighbor 0.2 bin",
          "neigh_modify delay 0", "pair_style gran/hooke/cohesive",
          "pair_coeff * * kn 2000 gamman 50 gammas 25 mu 0.5", "timestep 0.001",
          "fix 1 all nve/sphere", "fix 2 all gravity 1.0 vector 0 0 -1",
          "fix floor all wall/gran hooke 2000.0 NULL 50.0 NULL 0.5 0 zplane 0.0 NULL",
          "compute pp all pair gran/hooke/cohesive", "thermo_modify norm no"});
}

// after the particles settled on the floor, in contact with each other, none deeply overlapping
void expect_settled_pile(Lammps &L, int natoms)
{
  EXPECT_EQ(L.lmp->atom->natoms, natoms);
  auto *pp = L.lmp->modify->get_compute_by_id("pp");
  pp->compute_vector();
  EXPECT_GT(pp->vector[0], natoms / 2.0) << "contacts in the pile";
  EXPECT_LT(pp->vector[2], 0.05) << "largest overlap: the particles hold each other up";
}

TEST(Inserted, FixPourIntoEmptyBox)
{
  Lammps L;
  empty_box(L);
  L.cmds({"region slab block -2.5 2.5 -2.5 2.5 10 29 units box",
          "fix ins all pour 120 1 4767548 vol 0.3 10 diam range 0.8 1.2 region slab", "run 0 post no"});
  EXPECT_DOUBLE_EQ(L.lmp->force->pair->cutforce, 1.2) << "two of the largest poured radius";
  L.cmd("run 12000 post no");
  expect_settled_pile(L, 120);
}

TEST(Inserted, FixDepositIntoEmptyBox)
{
  Lammps L;
  empty_box(L);
  // one particle (radius 0.5) every 200 steps onto the same small spot: they must stack
  L.cmds({"region spot block -1 1 -1 1 8 9 units box",
          "fix ins all deposit 40 1 200 12345 region spot vz -1 -1 near 1.0 attempt 100",
          "run 0 post no"});
  EXPECT_DOUBLE_EQ(L.lmp->force->pair->cutforce, 1.0);
  L.cmd("run 14000 post no");
  expect_settled_pile(L, 40);
}

/* ---------------------------------------------------------------------- */
// fix adapt of a coefficient equals setting the same value with pair_coeff, on plain steps
// (the packed kernel) and on energy steps, for one type pair and for all

// two spheres of two types, 1 moving and spinning against 2 (overlapping it or gap12 away),
// and a third (type 1) overlapping 1
void adapt_scene(Lammps &L, double gap12, const std::string &style_args)
{
  two_particles(L, 3, 1.0, 1.0, {0, 0, 0}, {2.0 + gap12, 0.3, 0}, "on", 2);
  L.cmds({"create_atoms 1 single -1.95 0.2 0.1 units box", "set atom 3 diameter 2.0",
          "set atom 3 mass 1.0", "set atom 2 type 2", "neighbor 0.1 bin",
          "pair_style gran/hooke/cohesive " + style_args, "timestep 1e-4",
          "fix 1 all nve/sphere", "thermo_style custom step", "thermo 1000"});
  set_motion(L, 1, {0.5, 0.2, -0.1}, {0.3, -0.2, 2.0});
  set_motion(L, 2, {-0.4, 0.1, 0.0}, {0.0, 0.5, -1.0});
  set_motion(L, 3, {0.0, -0.3, 0.2}, {1.0, 0.0, 0.0});
}

struct State {
  std::vector<Vec> f, t;
};

State state_of(Lammps &L)
{
  State s;
  for (int tag = 1; tag <= 3; tag++) {
    s.f.push_back(L.force(tag));
    s.t.push_back(L.torque(tag));
  }
  return s;
}

void expect_same(const State &a, const State &b, const std::string &what)
{
  for (int k = 0; k < 3; k++)
    for (int d = 0; d < 3; d++) {
      EXPECT_NEAR(a.f[k][d], b.f[k][d], 1e-9 * (1 + std::fabs(b.f[k][d])))
          << what << ": force " << d << " of atom " << k + 1;
      EXPECT_NEAR(a.t[k][d], b.t[k][d], 1e-9 * (1 + std::fabs(b.t[k][d])))
          << what << ": torque " << d << " of atom " << k + 1;
    }
}

const Coeffs BASE{1e3, 10.0, 0.0, 0.0, 0.0};

// coefficients with one keyword set to value
Coeffs with(Coeffs c, const std::string &key, double value)
{
  if (key == "kn") c.kn = value;
  if (key == "gamman") c.gamman = value;
  if (key == "range") c.range = value;
  if (key == "gammas") c.gammas = value;
  if (key == "mu") c.mu = value;
  return c;
}

// forces after `steps` steps (step 1: a plain step; energy on steps 0 and 2 with thermo 2)
State adapted(const std::string &key, const std::string &pair, const Coeffs &base, double value,
              int steps, const std::string &style_args = "", double gap12 = -0.05)
{
  Lammps L;
  adapt_scene(L, gap12, style_args);
  L.cmds({base.pair_coeff(), "variable v equal " + num(value),
          "fix ad all adapt 1 pair gran/hooke/cohesive " + key + " " + pair + " v_v reset no"});
  if (steps == 2) L.cmds({"thermo_style custom step pe", "thermo 2"});
  L.cmd("run " + std::to_string(steps) + " post no");
  return state_of(L);
}

State direct(const Coeffs &c12, const Coeffs &others, int steps, const std::string &style_args = "",
             double gap12 = -0.05)
{
  Lammps L;
  adapt_scene(L, gap12, style_args);
  L.cmds({others.pair_coeff(), c12.pair_coeff("1 2")});
  if (steps == 2) L.cmds({"thermo_style custom step pe", "thermo 2"});
  L.cmd("run " + std::to_string(steps) + " post no");
  return state_of(L);
}

TEST(FixAdapt, EveryKeywordOfOnePairEqualsPairCoeff)
{
  // each keyword switched on (from 0) or changed, friction on so that plain steps take the
  // packed kernel: gammas and mu adapt with the other one set
  struct Case {
    std::string key;
    Coeffs base;
    double value;
  };
  const Coeffs fric{1e3, 10.0, 0.0, 30.0, 0.5};
  const std::vector<Case> cases = {{"kn", fric, 2e3},          {"gamman", with(fric, "gamman", 0), 25.0},
                                   {"gamman", fric, 25.0},     {"gammas", with(fric, "gammas", 0), 40.0},
                                   {"gammas", fric, 5.0},      {"mu", with(fric, "mu", 0), 0.3},
                                   {"mu", fric, 0.01},         {"kn", BASE, 3e3}};
  for (const auto &c : cases)
    for (int steps : {1, 2}) {
      const std::string what = c.key + " -> " + num(c.value) + " in " + std::to_string(steps) + " steps";
      expect_same(adapted(c.key, "1 2", c.base, c.value, steps),
                  direct(with(c.base, c.key, c.value), c.base, steps), what);
    }
}

TEST(FixAdapt, AllPairsEqualPairCoeff)
{
  const Coeffs fric{1e3, 10.0, 0.0, 30.0, 0.5};
  for (const std::string key : {"kn", "gamman", "gammas", "mu"})
    for (int steps : {1, 2}) {
      const Coeffs target = with(fric, key, key == "kn" ? 2.5e3 : key == "mu" ? 0.2 : 7.0);
      const double value = key == "kn" ? 2.5e3 : key == "mu" ? 0.2 : 7.0;
      expect_same(adapted(key, "* *", fric, value, steps), direct(target, target, steps),
                  key + " of * *");
    }
}

TEST(FixAdapt, RangeSwitchedOnWithinTheCutoff)
{
  // pair 1 2 is 0.3 apart, beyond the skin (0.1): range 0 -> 0.4 reaches it, as pair_coeff does,
  // when pair_style cutoff sized the neighbor lists for it
  const Coeffs fric{1e3, 10.0, 0.0, 30.0, 0.5};
  for (int steps : {1, 2}) {
    const State a = adapted("range", "1 2", fric, 0.4, steps, "cutoff 2.5", 0.3);
    const State d = direct(with(fric, "range", 0.4), fric, steps, "cutoff 2.5", 0.3);
    expect_same(a, d, "range 0.4 of 1 2");
    EXPECT_GT(std::fabs(d.f[1][0]), 100.0) << "the attraction pulls atom 2";
  }
  for (int steps : {1, 2})
    expect_same(adapted("range", "* *", fric, 0.4, steps, "cutoff 2.5", 0.3),
                direct(with(fric, "range", 0.4), with(fric, "range", 0.4), steps, "cutoff 2.5", 0.3),
                "range 0.4 of * *");
}

TEST(FixAdapt, RangeBeyondTheCutoffIsAnError)
{
  Lammps L;
  adapt_scene(L, 0.3, "");
  L.cmds({Coeffs{1e3, 10.0, 0.0, 30.0, 0.5}.pair_coeff(), "variable v equal 0.4",
          "fix ad all adapt 1 pair gran/hooke/cohesive range 1 2 v_v"});
  const std::string msg = L.error_of("run 1 post no");
  EXPECT_NE(msg.find("range 0.4 of types 1 2 (set by fix adapt) reaches beyond the cutoff 2"),
            std::string::npos)
      << msg;
  EXPECT_NE(msg.find("cutoff 2.4 or more"), std::string::npos) << msg;
}

TEST(FixAdapt, EnergyOfAnAdaptedRange)
{
  // pe = kn (gap^2 - range^2) / 2 of the pairs within range, with the adapted range
  const Coeffs spring{1e3, 0.0, 0.0, 0.0, 0.0};
  Lammps L;
  adapt_scene(L, 0.3, "cutoff 2.5");
  L.cmds({spring.pair_coeff(), "variable v equal 0.4",
          "fix ad all adapt 1 pair gran/hooke/cohesive range * * v_v reset no",
          "thermo_style custom step pe", "thermo_modify norm no", "run 0 post no"});
  double expect = 0.0;
  for (auto [a, b] : {std::pair<int, int>{1, 2}, {1, 3}, {2, 3}}) {
    const double gap = norm(L.position(a) - L.position(b)) - 2.0;
    if (gap < 0.4) expect += 0.5 * 1e3 * (gap * gap - 0.16);
  }
  EXPECT_NEAR(L.pe(), expect, 1e-9 * std::fabs(expect));
}

/* ---------------------------------------------------------------------- */
// particles that grow past what the cutoff covers stop the run with a clear error

// three spheres of diameter 2 in a row, 0.3 apart, growing by rate per step (fix adapt)
std::string grow(const std::string &style_args, double rate)
{
  Lammps L;
  L.cmds({"units lj", "atom_style sphere 1", "atom_modify map array", "boundary f f f",
          "comm_modify vel yes", "region box block -10 10 -10 10 -10 10", "create_box 1 box",
          "create_atoms 1 single -2.3 0 0 units box", "create_atoms 1 single 0 0 0 units box",
          "create_atoms 1 single 2.3 0 0 units box", "set atom * diameter 2.0",
          "set atom * mass 1.0", "pair_style gran/hooke/cohesive " + style_args,
          "pair_coeff * * kn 1e3 gamman 10", "fix 1 all nve/sphere", "timestep 1e-3",
          "variable d equal 2.0+step*" + num(rate), "fix grow all adapt 1 atom diameter v_d",
          "thermo_style custom step", "thermo 100"});
  return L.error_of("run 100 post no");
}

TEST(Growth, BeyondTheCutoffIsAnError)
{
  // the error comes at the first check point after the growth: step 100 (the thermo step) in
  // LAMMPS 4 Feb 2025, step 1 in 4 Jul 2026; the radius it names must be that of its step
  const std::string msg = grow("", 0.002);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(
      msg, m, std::regex("atom 1 of type 1 has grown to radius ([0-9.]+) at step ([0-9]+)")))
      << msg;
  const int step = std::stoi(m[2]);
  EXPECT_GE(step, 1);
  EXPECT_LE(step, 100);
  EXPECT_NEAR(std::stod(m[1]), 1.0 + 0.001 * step, 1e-6) << msg;
  EXPECT_NE(msg.find("beyond the largest radius 1 the neighbor cutoff of its type was sized for"),
            std::string::npos)
      << msg;
}

TEST(Growth, WithinACutoffGivenByPairStyle)
{
  // cutoff 3: each radius may grow by 0.5; after 100 steps the diameters are 2.4, in contact
  EXPECT_EQ(grow("cutoff 3.0", 0.004), "");
}

TEST(Growth, EachAtomHalfTheSlack)
{
  // cutoff 3: two atoms growing by 0.5 each still meet within it; at radius 1.6 (diameter
  // 3.2 after 100 steps) two such atoms could be 3.2 apart and out of the lists
  const std::string msg = grow("cutoff 3.0", 0.012);
  EXPECT_NE(msg.find("beyond the largest radius 1.5 the neighbor cutoff"), std::string::npos) << msg;
}

TEST(Growth, CutoffSurvivesARestart)
{
  const std::string file = testing::TempDir() + "cutoff_restart.bin";
  {
    Lammps L;
    two_particles(L, 3, 1.0, 1.0, {0, 0, 0}, {1.9, 0, 0});
    L.cmds({"pair_style gran/hooke/cohesive cutoff 3.25 overlap/warn 0.4", "pair_coeff * * kn 1e3",
            "run 0 post no", "write_restart " + file});
    EXPECT_DOUBLE_EQ(L.lmp->force->pair->cutforce, 3.25);
  }
  Lammps L;
  L.cmds({"read_restart " + file, "run 0 post no"});
  EXPECT_DOUBLE_EQ(L.lmp->force->pair->cutforce, 3.25);
  std::remove(file.c_str());
}

/* ---------------------------------------------------------------------- */
// neighbor multi with collections finds every pair neighbor bin finds

void polydisperse_packing(Lammps &L, const std::vector<std::string> &neighbor_lines)
{
  L.cmds({"units lj", "atom_style sphere", "atom_modify map array", "boundary p p p",
          "comm_modify vel yes", "lattice sc " + num(1.0 / (2.02 * 2.02 * 2.02)),
          "region box block 0 5 0 5 0 5",
          "create_box 2 box", "create_atoms 1 box", "set type 1 type/fraction 2 0.4 4711",
          "set type 1 diameter 2.0", "set type 2 diameter 1.2", "set type * mass 1.0",
          "displace_atoms all random 0.03 0.03 0.03 8123 units box"});
  L.cmds(neighbor_lines);
  L.cmds({"pair_style gran/hooke/cohesive",
          "pair_coeff * * kn 1e3 gamman 10 range 0.05 gammas 30 mu 0.5",
          "velocity all create 1.0 4928 dist gaussian", "compute pp all pair gran/hooke/cohesive",
          "fix 1 all nve/sphere", "timestep 1e-4", "thermo_style custom step pe c_pp[1]",
          "run 0 post no"});
}

// the pair count and every force and torque (one LAMMPS instance at a time: a plugin is
// loaded once per process)
struct Packing {
  double pairs;
  std::vector<Vec> f, t;
};

Packing packing_with(const std::vector<std::string> &neighbor_lines)
{
  Lammps L;
  polydisperse_packing(L, neighbor_lines);
  Packing p{L.pvector()[0], {}, {}};
  for (int tag = 1; tag <= (int) L.lmp->atom->natoms; tag++) {
    p.f.push_back(L.force(tag));
    p.t.push_back(L.torque(tag));
  }
  return p;
}

TEST(NeighborMulti, CollectionsFindEveryPair)
{
  const Packing bin = packing_with({"neighbor 0.3 bin"});
  ASSERT_GT(bin.pairs, 100.0);
  for (const std::string coll : {"neigh_modify collection/interval 2 1.6 2.2",
                                  "neigh_modify collection/type 2 1 2"}) {
    const Packing multi = packing_with({"neighbor 0.3 multi", coll});
    EXPECT_EQ(multi.pairs, bin.pairs) << coll;
    for (size_t k = 0; k < bin.f.size(); k++)
      for (int d = 0; d < 3; d++) {
        EXPECT_NEAR(multi.f[k][d], bin.f[k][d], 1e-9 * (1 + std::fabs(bin.f[k][d]))) << coll;
        EXPECT_NEAR(multi.t[k][d], bin.t[k][d], 1e-9 * (1 + std::fabs(bin.t[k][d]))) << coll;
      }
  }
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

}    // namespace
