// Stability and accuracy of the time integration: with the spring and the attraction only (no
// dashpot, no friction) the force is conservative and velocity Verlet conserves the energy to
// an error bounded by C dt^2.  The bound is measured at three steps and must shrink by 4 at
// each halving of dt.
#include "reference_model.h"

#include "fix.h"
#include "variable.h"

using namespace grancoh_test;

namespace {

constexpr double KN = 5e6, RANGE = 0.05, MASS = 1.0;
// the undamped contact period of two discs of mass MASS: 2 pi sqrt(m_eff / kn)
const double PERIOD = 2.0 * M_PI * std::sqrt(0.5 * MASS / KN);

struct ElasticRun {
  double max_error;     // max |E(t) - E(0)| over every step, relative to the initial kinetic energy
  double pairs_min, pairs_max;    // active pairs seen over the run (must stay the bonds)
  double max_gap;       // largest gap delta of an active pair over the run (attraction side)
  double max_overlap;   // largest overlap over the run
  int natoms;
};

// A periodic 2D triangular lattice of touching discs (every neighbour pair bonded at delta = 0)
// with random velocities: the bonds stretch into the attraction and compress into overlap, but
// none reaches the cutoff, so the force is the linear spring -kn delta throughout and smooth.
ElasticRun elastic_run(double dt, double temp, const std::string &dim = "2")
{
  Lammps L;
  const int nx = 6, ny = 4;    // unit cells of 2 discs: 48 discs
  const double h = std::sqrt(3.0);
  L.cmds({"units lj", "atom_style sphere", "atom_modify map array", "dimension " + dim,
          "boundary p p p", "comm_modify vel yes",
          "lattice custom " + num(2.0 / (4 * h)) + " a1 2 0 0 a2 0 " + num(2 * h) +
              " 0 a3 0 0 1 basis 0 0 0 basis 0.5 0.5 0",
          "region box block 0 " + num(2.0 * nx) + " 0 " + num(2 * h * ny) + " -0.5 0.5 units box",
          "create_box 1 box", "create_atoms 1 box", "set group all diameter 2.0",
          "set group all mass " + num(MASS), "velocity all create " + num(temp) + " 8765 loop geom",
          "pair_style gran/hooke/cohesive",
          "pair_coeff * * kn " + num(KN) + " range " + num(RANGE),
          "compute pp all pair gran/hooke/cohesive", "compute pe all pe", "compute ke all ke",
          "variable etot equal c_pe+c_ke", "variable npairs equal c_pp[1]",
          "variable maxov equal c_pp[3]",
          "fix 1 all nve/sphere disc", "fix 2 all enforce2d", "timestep " + num(dt),
          "thermo_style custom step c_pe c_ke c_pp[1] c_pp[2] c_pp[3]", "thermo 0", "run 0 post no"});
  const double e0 = L.lmp->input->variable->compute_equal("v_etot");
  const double ke0 = L.scalar("ke");
  const long nsteps = std::lround(20 * PERIOD / dt);    // twenty contact periods
  L.cmds({"fix ev all vector 1 v_etot v_npairs v_maxov", "run " + std::to_string(nsteps) + " post no"});
  ElasticRun out{0.0, 1e300, 0.0, 0.0, 0.0, static_cast<int>(L.lmp->atom->natoms)};
  auto *fix = L.lmp->modify->get_fix_by_id("ev");
  for (long k = 0; k < nsteps; k++) {
    out.max_error = std::max(out.max_error, std::abs(fix->compute_array(k, 0) - e0) / ke0);
    out.pairs_min = std::min(out.pairs_min, fix->compute_array(k, 1));
    out.pairs_max = std::max(out.pairs_max, fix->compute_array(k, 1));
    out.max_overlap = std::max(out.max_overlap, fix->compute_array(k, 2));
  }
  return out;
}

TEST(Elastic, EnergyErrorShrinksWithDtSquared)
{
  const double temp = 400.0;    // rms speed 20: bonds swing by about 0.02 of the 0.05 range
  const double dts[3] = {PERIOD / 20, PERIOD / 40, PERIOD / 80};
  double err[3];
  for (int k = 0; k < 3; k++) {
    const ElasticRun r = elastic_run(dts[k], temp);
    err[k] = r.max_error;
    // the premise: every bond stays inside the range and no other pair comes in
    EXPECT_EQ(r.pairs_min, 3.0 * r.natoms) << "a bond broke or a new pair formed at dt " << dts[k];
    EXPECT_EQ(r.pairs_max, 3.0 * r.natoms) << "a bond broke or a new pair formed at dt " << dts[k];
    EXPECT_LT(r.max_overlap, RANGE) << "bonds swing too far for the test";
    EXPECT_GT(r.max_overlap, 0.2 * RANGE) << "bonds hardly move: the test would be weak";
    // the bound, measured: max |dE| / KE0 = C (dt / period)^2 with C about 14: the
    // lattice's fastest mode is faster than the two-disc period (48 discs)
    const double c = err[k] / std::pow(dts[k] / PERIOD, 2);
    EXPECT_LT(c, 20.0) << "energy error " << err[k] << " at dt " << dts[k];
    std::printf("[ elastic  ] dt = period/%.0f: max |dE|/KE0 = %.4e, C = %.3f, max overlap %.4f\n",
                PERIOD / dts[k], err[k], c, r.max_overlap);
  }
  for (int k = 0; k < 2; k++) {
    const double ratio = err[k] / err[k + 1];
    std::printf("[ elastic  ] error ratio dt/(dt/2) = %.3f\n", ratio);
    EXPECT_NEAR(ratio, 4.0, 0.4) << "halving dt from " << dts[k];
  }
}

}    // namespace
