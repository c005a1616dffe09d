// What a run reports: the warnings and errors the style finds once a run is under way, each
// just above and just below its threshold, from any rank, once per run.  The timestep against
// the contact period and the relaxation times, checked again after every change (fix adapt)
// and when particles arrive (fix pour, fix deposit), with LAMMPS's unit conversion in every
// unit system; deep overlaps; coincident atoms; the walls' reports through the same code.  A
// new warning or run-time error goes here (its deck-level twin, -screen none on 2 ranks:
// tests/decks/rank1_messages.in, wall_rank1_messages.in).
#include "reference_model.h"

#include "neighbor.h"

#include <cstdlib>
#include <regex>

using namespace grancoh_test;

namespace {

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

TEST(Style, CoincidentParticlesAreReported)
{
  Lammps L;
  two_particles(L, 3, 1.0, 1.0, {1, 1, 1}, {1, 1, 1});
  L.cmd("pair_coeff * * kn 1e3");
  const std::string msg = L.error_of("run 0 post no");
  EXPECT_NE(msg.find("atoms 1 and 2 coincide"), std::string::npos) << msg;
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

/* ---------------------------------------------------------------------- */
// the contact period checked again when kn changes and when particles arrive

// the log of a run of two discs at dt 1e-3 whose keyword (of every type pair) fix adapt sets
// to the equal-style formula on every step
std::string adapted_log(const std::string &coeffs, const std::string &keyword,
                        const std::string &formula, int steps)
{
  Lammps L;
  two_discs_2d(L);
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

}    // namespace
