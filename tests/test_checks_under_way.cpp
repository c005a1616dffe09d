// What changes once a run is under way is held to the checks pair_coeff makes: coefficients
// set by fix adapt keep pair_coeff's bounds; the contact period and the relaxation times are
// checked again after every change and when particles arrive (fix pour, fix deposit), with
// LAMMPS's unit conversion in every unit system; single() (pair_write) refuses to read atoms
// that are not there.  Also the two slips no other test caught: a type pair's cutoff from one
// type's radius, and the threshold below which two atoms coincide.
#include "lammps_fixture.h"

#include "neighbor.h"

#include <cstdlib>
#include <regex>

using namespace grancoh_test;

namespace {

int count_of(const std::string &text, const std::string &what)
{
  int n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) n++;
  return n;
}

// two discs of radius 0.5 and mass 1, overlapping by 0.01, types 1 and 2, in 2d
void two_discs(Lammps &L, const std::string &newton = "on")
{
  two_particles(L, 2, 0.5, 0.5, {0, 0, 0}, {0.99, 0, 0}, newton, 2);
  L.cmds({"set atom 2 type 2", "fix 1 all nve/sphere disc", "timestep 1e-4"});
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
    two_discs(L);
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
  two_discs(L);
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
  two_discs(L);
  L.cmds({"pair_coeff 1 1 kn 1e4 gammas 5 mu 0.5", "pair_coeff 2 2 kn 1e4 gammas 5 mu 0.5",
          "variable v equal -0.1", "fix ad all adapt 1 pair gran/hooke/cohesive mu 2 2 v_v"});
  const std::string msg = L.error_of("run 2 post no");
  EXPECT_NE(msg.find("mu of types 2 2 is -0.1"), std::string::npos) << msg;
}

TEST(AdaptBounds, AllowedValuesRunOn)
{
  // 0 switches a term off, as in pair_coeff: no error
  Lammps L;
  two_discs(L);
  L.cmds({"pair_coeff * * kn 1e4 gamman 10 range 0.02 gammas 5 mu 0.5", "variable z equal 0",
          "fix ad all adapt 1 pair gran/hooke/cohesive gamman * * v_z",
          "fix ad2 all adapt 1 pair gran/hooke/cohesive range * * v_z"});
  EXPECT_EQ(L.error_of("run 3 post no"), "");
}

TEST(AdaptBounds, RestartFileWithAValueOutOfBounds)
{
  // a restart file whose gamman was changed on disk to a negative value: read_restart takes
  // it, the next run refuses it
  const std::string file = testing::TempDir() + "negative.restart";
  const double gamman = 12.345678901234567;
  {
    Lammps L;
    two_discs(L);
    L.cmds({"pair_coeff * * kn 1e4 gamman " + num(gamman), "run 0 post no", "write_restart " + file});
  }
  std::string bytes = read_file(file);
  const std::string was(reinterpret_cast<const char *>(&gamman), sizeof gamman);
  const double negative = -gamman;
  const std::string now(reinterpret_cast<const char *>(&negative), sizeof negative);
  size_t at = 0;
  int hits = 0;
  while ((at = bytes.find(was, at)) != std::string::npos) bytes.replace(at, was.size(), now), hits++;
  ASSERT_GT(hits, 0) << "gamman is stored in the file";
  std::ofstream(file, std::ios::binary) << bytes;
  Lammps L;
  L.cmds({"read_restart " + file, "comm_modify vel yes"});
  const std::string msg = L.error_of("run 0 post no");
  EXPECT_NE(msg.find("gamman of types 1 1 is -12.345678901234567"), std::string::npos) << msg;
}

// a restart file of the style as written, and its settings' head (tag, layout, coefficients)
std::string tagged_restart(const std::string &file)
{
  Lammps L;
  two_discs(L);
  L.cmds({"pair_coeff * * kn 1e4 gamman 7.5", "run 0 post no", "write_restart " + file});
  return read_file(file);
}

std::string head_of(int layout, int ncoeffs)
{
  const int head[3] = {0x484f4347, layout, ncoeffs};
  return std::string(reinterpret_cast<const char *>(head), sizeof head);
}

void write_bytes(const std::string &file, const std::string &bytes)
{
  std::ofstream(file, std::ios::binary) << bytes;
}

TEST(RestartLayout, AnotherLayoutIsAnError)
{
  const std::string file = testing::TempDir() + "layout.restart";
  std::string bytes = tagged_restart(file);
  const size_t at = bytes.find(head_of(2, 5));
  ASSERT_NE(at, std::string::npos) << "the head is in the file";
  for (const auto &other : {head_of(3, 5), head_of(2, 6)}) {
    write_bytes(file, bytes.substr(0, at) + other + bytes.substr(at + other.size()));
    Lammps L;
    const std::string msg = L.error_of("read_restart " + file);
    EXPECT_NE(msg.find("the restart file has layout"), std::string::npos) << msg;
  }
}

TEST(RestartLayout, UntaggedFilesOfTheFirstLayoutAreRead)
{
  // a file of version 0.1: the same settings and coefficients without the head
  const std::string file = testing::TempDir() + "untagged.restart";
  const std::string bytes = tagged_restart(file);
  const size_t at = bytes.find(head_of(2, 5));
  ASSERT_NE(at, std::string::npos);
  write_bytes(file, bytes.substr(0, at) + bytes.substr(at + 12));
  Lammps L;
  L.cmds({"read_restart " + file, "comm_modify vel yes", "run 0 post no"});
  int dim = 0;
  auto **gamman = (double **) L.lmp->force->pair->extract("gamman", dim);
  EXPECT_EQ(gamman[1][2], 7.5);
  EXPECT_NEAR(L.force(2)[0], 1e4 * 0.01, 1e-9);
}

/* ---------------------------------------------------------------------- */
// the contact period checked again when kn changes and when particles arrive

// the log of a run of two discs at dt 1e-3 whose keyword (of every type pair) fix adapt sets
// to the equal-style formula on every step
std::string adapted_log(const std::string &coeffs, const std::string &keyword,
                        const std::string &formula, int steps)
{
  Lammps L;
  two_discs(L);
  L.cmds({"pair_coeff * * " + coeffs, "timestep 1e-3", "variable v equal " + formula,
          "fix ad all adapt 1 pair gran/hooke/cohesive " + keyword + " * * v_v"});
  return logged(L, keyword + "_ramp", {"run " + std::to_string(steps) + " post no"});
}

TEST(PeriodRechecked, FixAdaptRaisingKnWarnsOnceAtTheStepItCrosses)
{
  // m_eff = 0.5, dt = 1e-3: dt exceeds 0.1 of 2 pi sqrt(0.5 / kn) once kn > 0.5 (2 pi / 0.01)^2
  // = 197392.1; kn = 1e4 (1 + step) rises past it between steps 18 and 19, and stays above
  const std::string text = adapted_log("kn 1e4", "kn", "1e4*(1+step)", 40);
  EXPECT_EQ(count_of(text, "of the shortest contact period"), 1) << text;
  EXPECT_NE(text.find("(types 1 1, kn 200000, lightest mass 1) at step 19;"), std::string::npos) << text;
}

TEST(PeriodRechecked, WarnsAgainAfterDroppingBelow)
{
  // kn above the bound for steps 0..9, below for 10..19, above again from 20
  const std::string text =
      adapted_log("kn 3e5", "kn", "(step<10||step>=20)*3e5+(step>=10&&step<20)*1e5", 30);
  EXPECT_EQ(count_of(text, "of the shortest contact period"), 2) << text;
  EXPECT_NE(text.find("at step 20;"), std::string::npos) << text;
}

TEST(PeriodRechecked, RelaxationTimeOfAnAdaptedDashpot)
{
  // m_eff / gamman = 0.5 / gamman < dt = 1e-3 once gamman > 500
  const std::string text = adapted_log("kn 1e3 gamman 100", "gamman", "100*(1+step)", 10);
  EXPECT_EQ(count_of(text, "relaxation time m_eff/gamman"), 1) << text;
  EXPECT_NE(text.find("the dashpot is integrated unstably (step 5)"), std::string::npos) << text;
}

// an empty box, dt 0.2 of the contact period of what is inserted (radius 0.5, density 1:
// m = pi/6, m_eff = pi/12, kn 2000: period 2 pi sqrt(pi / 24000) = 0.07189)
void empty_box(Lammps &L)
{
  L.cmds({"units lj", "atom_style sphere", "boundary p p fm", "comm_modify vel yes",
          "region reg block -3 3 -3 3 0 30 units box", "create_box 1 reg", "neighbor 0.2 bin",
          "neigh_modify delay 0", "pair_style gran/hooke/cohesive", "pair_coeff * * kn 2000",
          "timestep 0.0144", "fix 1 all nve/sphere", "fix 2 all gravity 1.0 vector 0 0 -1"});
}

TEST(PeriodRechecked, ParticlesPouredIntoAnEmptyBox)
{
  Lammps L;
  empty_box(L);
  L.cmds({"region slab block -2.5 2.5 -2.5 2.5 10 29 units box",
          "fix ins all pour 20 1 4767548 vol 0.3 10 diam one 1.0 region slab"});
  const std::string text = logged(L, "pour", {"run 5 post no"});
  EXPECT_NE(text.find("timestep 0.0144 is 0.2 of the shortest contact period 0.07189"), std::string::npos)
      << text;
  EXPECT_NE(text.find("at step 1;"), std::string::npos) << "when they arrive: " << text;
}

TEST(PeriodRechecked, ParticlesDepositedIntoAnEmptyBox)
{
  Lammps L;
  empty_box(L);
  L.cmds({"region spot block -1 1 -1 1 8 9 units box",
          "fix ins all deposit 5 1 2 12345 region spot vz -1 -1 near 1.0 attempt 100"});
  const std::string text = logged(L, "deposit", {"run 5 post no"});
  EXPECT_NE(text.find("timestep 0.0144 is 0.2 of the shortest contact period 0.07189"), std::string::npos)
      << text;
  EXPECT_EQ(count_of(text, "of the shortest contact period"), 1) << text;
}

// the walls too: nothing in the box when the run starts, the period of what fix deposit
// inserts against the wall (m = pi/6, infinite wall mass: m_eff = m, kn 2000: period
// 2 pi sqrt(pi / 12000) = 0.1017) checked when it arrives, once
TEST(PeriodRechecked, WallsCheckParticlesDepositedIntoAnEmptyBox)
{
  for (const std::string wall : {"wall/gran/cohesive kn 2000 zplane 0 NULL",
                                 "wall/gran/cohesive/region kn 2000 region floor"}) {
    Lammps L;
    L.cmds({"units lj", "atom_style sphere", "boundary p p fm", "comm_modify vel yes",
            "region reg block -3 3 -3 3 0 30 units box", "create_box 1 reg",
            "region floor block INF INF INF INF 0 INF side in units box", "timestep 0.0144",
            "fix 1 all nve/sphere", "fix 2 all gravity 1.0 vector 0 0 -1", "fix wall all " + wall,
            "region spot block -1 1 -1 1 8 9 units box",
            "fix ins all deposit 5 1 2 12345 region spot vz -1 -1 near 1.0 attempt 100"});
    const std::string text = logged(L, "wall_deposit", {"run 5 post no"});
    EXPECT_NE(text.find("timestep 0.0144 is 0.142 of the wall contact's period 0.1017"),
              std::string::npos)
        << wall << "\n" << text;
    EXPECT_EQ(count_of(text, "of the wall contact's period"), 1) << wall << "\n" << text;
  }
}

/* ---------------------------------------------------------------------- */
// the walls report what their contacts find as the pair style does: an overlap beyond
// overlap/warn once per run, at a check point, from any rank

TEST(WallFindings, OverlapBeyondOverlapWarnWarnsOncePerRun)
{
  for (const std::string style : {"wall/gran/cohesive", "wall/gran/cohesive/region"})
    for (const double bound : {0.25, 0.35}) {
      Lammps L;
      // a disc of radius 1 held 0.3 into the wall at y = -5
      L.cmds({"units lj", "atom_style sphere", "dimension 2", "boundary p f p",
              "region box block -10 10 -5 5 -0.5 0.5 units box", "create_box 1 box",
              "create_atoms 1 single 0 -4.3 0 units box", "set atom * diameter 2.0",
              "set atom * mass 1.0", "region floor block INF INF -5 INF INF INF side in units box",
              "fix wall all " + style + " kn 1e3" +
                  (style == "wall/gran/cohesive" ? " yplane -5 NULL" : " region floor") +
                  (bound == 0.25 ? "" : " overlap/warn " + num(bound)),
              "fix hold all setforce 0 0 0", "timestep 1e-3", "thermo 5"});
      const std::string text = logged(L, "wall_overlap", {"run 20 post no", "run 20 post no"});
      const std::string what = "overlap 0.3 of atom 1 with the wall exceeds overlap/warn 0.25 of "
                               "its radius 1 at step 0";
      if (bound == 0.25) {
        EXPECT_NE(text.find("Fix " + style + " wall: " + what), std::string::npos) << text;
        EXPECT_EQ(count_of(text, "with the wall exceeds overlap/warn"), 2)
            << "once in each run: " << text;
        EXPECT_NE(text.find("at step 20 near"), std::string::npos) << "the second run: " << text;
      } else {
        EXPECT_EQ(text.find("exceeds overlap/warn"), std::string::npos) << text;
      }
    }
}

/* ---------------------------------------------------------------------- */
// every LAMMPS unit system: the period and the relaxation time against the analytic ones

struct UnitSystem {
  std::string name;
  double mass, kn, gamma;    // in the system's units
  double period, relax;      // 2 pi sqrt(m_eff / kn) and m_eff / gamma, in its time unit
};

// the analytic times, from SI: m_eff = mass / 2 for two equal particles
UnitSystem unit_system(const std::string &name)
{
  const double NA = 6.02214076e23, EV = 1.602176634e-19, KCAL = 4184.0, AMU = 1.66053906660e-27;
  const double HARTREE = 4.3597447222071e-18, BOHR = 5.29177210903e-11;
  struct Scale {
    double kg, n_per_m, kg_per_s, s;    // one unit of mass, kn, gamma and time in SI
  };
  Scale s{1, 1, 1, 1};    // lj, si, cgs, micro, nano: consistent units
  if (name == "real") s = {1e-3 / NA, KCAL / NA / 1e-20, KCAL / NA / 1e-10 * 1e-15 / 1e-10, 1e-15};
  if (name == "metal") s = {1e-3 / NA, EV / 1e-20, EV / 1e-10 * 1e-12 / 1e-10, 1e-12};
  if (name == "electron") s = {AMU, HARTREE / (BOHR * BOHR), HARTREE / BOHR * 1e-15 / BOHR, 1e-15};
  UnitSystem u{name, 2.0, 50.0, 4.0, 0.0, 0.0};
  const double meff = 0.5 * u.mass * s.kg;
  u.period = 2.0 * M_PI * std::sqrt(meff / (u.kn * s.n_per_m)) / s.s;
  u.relax = meff / (u.gamma * s.kg_per_s) / s.s;
  return u;
}

std::string logged_in_units(const UnitSystem &u, double dt, const std::string &tag)
{
  Lammps L;
  L.cmds({"units " + u.name, "atom_style sphere", "atom_modify map array", "boundary f f f",
          "comm_modify vel yes", "region box block -10 10 -10 10 -10 10", "create_box 1 box",
          "create_atoms 1 single 0 0 0 units box", "create_atoms 1 single 5 0 0 units box",
          "set atom * diameter 2.0", "set atom * mass " + num(u.mass), "neighbor 0.5 bin",
          "pair_style gran/hooke/cohesive", "pair_coeff * * kn " + num(u.kn) + " gamman " + num(u.gamma),
          "timestep " + num(dt)});
  return logged(L, u.name + tag, {"run 0 post no"});
}

double number_after(const std::string &text, const std::string &before)
{
  const size_t at = text.find(before);
  if (at == std::string::npos) return -1.0;
  return std::atof(text.c_str() + at + before.size());
}

TEST(Units, PeriodAndRelaxationTimeInEveryUnitSystem)
{
  for (const std::string name : {"lj", "real", "metal", "si", "cgs", "electron", "micro", "nano"}) {
    const UnitSystem u = unit_system(name);
    // the period: 0.101 of it warns (with the period), 0.099 does not
    const std::string above = logged_in_units(u, 0.101 * u.period, "_above");
    const double period = number_after(above, "of the shortest contact period ");
    EXPECT_NEAR(period / u.period, 1.0, 1e-3) << name << ": " << above;
    const std::string below = logged_in_units(u, 0.099 * u.period, "_below");
    EXPECT_EQ(below.find("of the shortest contact period"), std::string::npos) << name << ": " << below;
    // the dashpot's relaxation time: 1.01 of it warns, 0.99 does not
    const std::string slow = logged_in_units(u, 1.01 * u.relax, "_relax_above");
    const double relax = number_after(slow, "relaxation time m_eff/gamman = ");
    EXPECT_NEAR(relax / u.relax, 1.0, 1e-3) << name << ": " << slow;
    const std::string fast = logged_in_units(u, 0.99 * u.relax, "_relax_below");
    EXPECT_EQ(fast.find("relaxation time"), std::string::npos) << name << ": " << fast;
  }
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

TEST(Slips, CoincidentBelowOneInTenToTheTenOfTheRadiiOnly)
{
  // 1e-12 (R_i + R_j) apart: coincident; 1e-8 apart: a defined normal and the full spring
  for (double d : {1e-12, 1e-8}) {
    Lammps L;
    two_particles(L, 3, 0.5, 0.5, {0, 0, 0}, {d, 0, 0});
    L.cmd("pair_coeff * * kn 1e3");
    const std::string msg = L.error_of("run 0 post no");
    if (d < 1e-10) {
      EXPECT_NE(msg.find("atoms 1 and 2 coincide"), std::string::npos) << d << ": " << msg;
    } else {
      EXPECT_EQ(msg, "") << d;
      EXPECT_NEAR(L.force(2)[0], 1e3 * (1.0 - d), 1e-6) << d;
    }
  }
}

}    // namespace
