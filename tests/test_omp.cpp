// gran/hooke/cohesive/omp against the plain style: forces, torques, energy, virial and the
// global vector with 1, 2 and 4 threads, 2D and 3D, newton on and off, on an energy step (the
// scalar loop) and after plain steps (the packed lanes); 729 particles, so that every thread
// takes a block of many rows.  And the plugin's threaded fixes for 2D decks, nve/disc/omp and
// enforce2d/omp, against fix nve/sphere disc and fix enforce2d.  Needs LAMMPS's OPENMP package.
#include "reference_model.h"

#include "comm.h"
#include "fix.h"

using namespace grancoh_test;

namespace {

const Coeffs ALL_TERMS{5e3, 20.0, 0.05, 30.0, 0.5};

struct Snapshot {
  std::vector<Vec> f, t, x;
  double pe, press;
  std::vector<double> stats;
  int phased = -1;    // the /omp style's blocks ran in two phases into atom->f (1) or not (0)
};

// the cluster after a step with energy (run 0), or after steps without (run 3); threads 0:
// the plain style
Snapshot snapshot(int dim, const std::string &newton, int threads, bool plain_steps, int n = 0)
{
  Lammps L;
  if (threads > 0) L.cmds({"package omp " + std::to_string(threads), "suffix omp"});
  const auto bodies = random_cluster(L, dim, n ? n : (dim == 2 ? 27 : 9), 11, true, newton, 2);
  L.cmds({"pair_style gran/hooke/cohesive", ALL_TERMS.pair_coeff(),
          "pair_coeff 1 2 kn 4e3 gamman 15 range 0.04 gammas 25 mu 0.4",
          "compute pp all pair gran/hooke/cohesive", "fix 1 all nve/sphere",
          std::string(dim == 2 ? "fix 2 all enforce2d" : "fix 2 all nve/sphere"), "timestep 1e-4",
          "thermo_style custom step pe press c_pp[1] c_pp[2] c_pp[3] c_pp[4] c_pp[5]",
          "thermo_modify norm no"});
  if (dim == 3) L.cmd("unfix 2");
  if (plain_steps) L.cmds({"thermo_style custom step", "run 3 post no"});
  else L.cmd("run 0 post no");
  EXPECT_EQ(std::string(L.lmp->force->pair_style),
            threads > 0 ? "gran/hooke/cohesive/omp" : "gran/hooke/cohesive");
  Snapshot s{{}, {}, {}, 0.0, 0.0, {}};
  if (threads > 0) {
    int kind = -1;
    s.phased = *(int *) L.lmp->force->pair->extract("omp_phased", kind);
  }
  for (int tag = 1; tag <= (int) bodies.size(); tag++) {
    s.f.push_back(L.force(tag));
    s.t.push_back(L.torque(tag));
    s.x.push_back(L.position(tag));
  }
  if (!plain_steps) {
    s.pe = L.pe();
    s.press = L.scalar("thermo_press");
    auto *pp = L.lmp->modify->get_compute_by_id("pp");
    pp->compute_vector();
    s.stats.assign(pp->vector, pp->vector + 5);
  }
  return s;
}

void expect_close(const Vec &a, const Vec &b, double scale, const std::string &what)
{
  for (int d = 0; d < 3; d++) EXPECT_NEAR(a[d], b[d], 1e-12 * scale) << what << " " << d;
}

// the largest force and torque of a snapshot: the scales of the round-off
struct Scales {
  double f = 0.0, t = 0.0;
};

Scales scales_of(const Snapshot &s)
{
  Scales sc;
  for (size_t k = 0; k < s.f.size(); k++) {
    sc.f = std::max(sc.f, norm(s.f[k]));
    sc.t = std::max(sc.t, norm(s.t[k]));
  }
  return sc;
}

// forces, torques and positions of the threaded run equal the plain one's to round-off
void expect_motion_close(const Snapshot &omp, const Snapshot &plain, const Scales &sc,
                         const std::string &what)
{
  ASSERT_EQ(omp.f.size(), plain.f.size()) << what;
  for (size_t k = 0; k < plain.f.size(); k++) {
    expect_close(omp.f[k], plain.f[k], sc.f, what + ": force on " + std::to_string(k + 1));
    expect_close(omp.t[k], plain.t[k], sc.t, what + ": torque on " + std::to_string(k + 1));
    expect_close(omp.x[k], plain.x[k], 1.0, what + ": position of " + std::to_string(k + 1));
  }
}

struct Case {
  int dim;
  std::string newton;
};

class Threads : public ::testing::TestWithParam<Case> {};

TEST_P(Threads, EqualThePlainStyle)
{
  const Case c = GetParam();
  for (bool plain_steps : {false, true}) {
    const Snapshot plain = snapshot(c.dim, c.newton, 0, plain_steps);
    const Scales sc = scales_of(plain);
    ASSERT_GT(sc.f, 10.0) << "the cluster must be in contact";
    ASSERT_GT(sc.t, 1.0) << "and in friction";
    for (int threads : {1, 2, 4}) {
      const std::string what = std::to_string(c.dim) + "D newton " + c.newton + ", " +
          std::to_string(threads) + " threads" + (plain_steps ? ", plain steps" : ", energy step");
      const Snapshot omp = snapshot(c.dim, c.newton, threads, plain_steps);
      // 729 particles: the blocks of 2 threads are apart, so the threads add into atom->f
      if (threads == 2) {
        EXPECT_EQ(omp.phased, 1) << what;
      }
      expect_motion_close(omp, plain, sc, what);
      if (threads == 2) {    // the rows are dealt statically: a second run is bit for bit equal
        const Snapshot again = snapshot(c.dim, c.newton, threads, plain_steps);
        for (size_t k = 0; k < omp.f.size(); k++)
          for (int d = 0; d < 3; d++) {
            EXPECT_EQ(again.f[k][d], omp.f[k][d]) << what << ": rerun, force on " << k + 1;
            EXPECT_EQ(again.t[k][d], omp.t[k][d]) << what << ": rerun, torque on " << k + 1;
          }
      }
      if (!plain_steps) {
        EXPECT_NEAR(omp.pe, plain.pe, 1e-12 * std::fabs(plain.pe)) << what;
        EXPECT_NEAR(omp.press, plain.press, 1e-12 * std::fabs(plain.press)) << what;
        for (int k = 0; k < 5; k++)
          EXPECT_NEAR(omp.stats[k], plain.stats[k], 1e-12 * std::fabs(plain.stats[k]))
              << what << ": global vector " << k + 1;
        EXPECT_GT(plain.stats[1], 0.0) << "pairs in the attraction zone";
      }
    }
  }
}

// Blocks too thin to be apart (8 blocks of 16 discs: a pair's atoms can be in blocks 0 and 2):
// each thread computes into its own arrays, which fix omp adds up, and the results are the
// plain style's all the same
TEST(ThreadBlocks, ThatTouchComputeIntoTheThreadsArrays)
{
  for (bool plain_steps : {false, true}) {
    const Snapshot plain = snapshot(2, "on", 0, plain_steps, 11);
    const Snapshot omp = snapshot(2, "on", 4, plain_steps, 11);
    EXPECT_EQ(omp.phased, 0);
    const Scales sc = scales_of(plain);
    ASSERT_GT(sc.f, 10.0) << "the cluster must be in contact";
    expect_motion_close(omp, plain, sc, plain_steps ? "plain steps" : "energy step");
    if (!plain_steps) {
      EXPECT_NEAR(omp.press, plain.press, 1e-12 * std::fabs(plain.press));
    }
  }
}

// The discs after 20 steps, with the forces of the plain pair style: `plain` integrates with
// fix nve/sphere disc and fix enforce2d, otherwise with fix nve/disc and fix enforce2d under
// `suffix omp` and 2 threads.  Every disc starts with velocity in z and spin about x and y, which
// enforce2d must remove.
struct Discs {
  std::vector<Vec> x, v, w;
  std::string integrator, enforcer;
};

Discs run_discs(bool plain)
{
  Lammps L;
  if (!plain) L.cmd("package omp 2");
  const auto bodies = random_cluster(L, 2, 27, 5, true);
  L.cmds({"pair_style gran/hooke/cohesive", ALL_TERMS.pair_coeff(), "set atom * vz 0.3",
          "set atom * omega 0.2 -0.1 0.5"});
  L.cmds(plain ? std::vector<std::string>{"fix 1 all nve/sphere disc", "fix 2 all enforce2d"}
               : std::vector<std::string>{"suffix omp", "fix 1 all nve/disc", "fix 2 all enforce2d",
                                          "suffix off"});
  L.cmds({"timestep 1e-4", "run 20 post no"});
  Discs d;
  d.integrator = L.lmp->modify->get_fix_by_id("1")->style;
  d.enforcer = L.lmp->modify->get_fix_by_id("2")->style;
  for (int tag = 1; tag <= (int) bodies.size(); tag++) {
    d.x.push_back(L.position(tag));
    d.v.push_back(L.vec_of(L.lmp->atom->v, tag));
    d.w.push_back(L.vec_of(L.lmp->atom->omega, tag));
  }
  return d;
}

TEST(DiscFixes, ThreadedIntegratorAndEnforce2dEqualLammpsOwn)
{
  const Discs plain = run_discs(true), omp = run_discs(false);
  EXPECT_EQ(omp.integrator, "nve/disc/omp") << "-sf omp finds the threaded integrator";
  EXPECT_EQ(omp.enforcer, "enforce2d/omp");
  ASSERT_EQ(omp.x.size(), plain.x.size());
  double moved = 0.0;
  for (size_t k = 0; k < plain.x.size(); k++) {
    for (int d = 0; d < 3; d++) {
      // the same operations on the same numbers: equal to the last bit
      EXPECT_EQ(omp.x[k][d], plain.x[k][d]) << "position of " << k + 1 << ", " << d;
      EXPECT_EQ(omp.v[k][d], plain.v[k][d]) << "velocity of " << k + 1 << ", " << d;
      EXPECT_EQ(omp.w[k][d], plain.w[k][d]) << "spin of " << k + 1 << ", " << d;
    }
    EXPECT_EQ(omp.v[k][2], 0.0) << "enforce2d/omp zeroes vz of " << k + 1;
    EXPECT_EQ(omp.w[k][0], 0.0) << "and the spin about x of " << k + 1;
    EXPECT_EQ(omp.w[k][1], 0.0) << "and about y of " << k + 1;
    moved = std::max(moved, std::fabs(plain.w[k][2] - 0.5));
  }
  EXPECT_GT(moved, 1e-3) << "the torques must turn the discs: the disc inertia is tested";
}

INSTANTIATE_TEST_SUITE_P(DimensionsAndNewton, Threads,
                         ::testing::Values(Case{2, "on"}, Case{2, "off"}, Case{3, "on"},
                                           Case{3, "off"}),
                         [](const auto &info) {
                           return std::to_string(info.param.dim) + "D_newton_" + info.param.newton;
                         });

}    // namespace
