// Many-body checks: momentum and angular momentum balance, newton on against off, the energy
// against finite differences of positions, single() against the kernel.
#include "reference_model.h"

#include "neighbor.h"

using namespace grancoh_test;

namespace {

const Coeffs ALL_TERMS{5e3, 20.0, 0.05, 30.0, 0.5};

std::string thermo_pe(Lammps &L)
{
  L.cmd("compute pe all pe");
  L.cmd("thermo_style custom step c_pe");
  return "pe";
}

class Cluster : public ::testing::TestWithParam<int> {};

TEST_P(Cluster, MomentumAndAngularMomentumBalance)
{
  const int dim = GetParam();
  Lammps L;
  const auto bodies = random_cluster(L, dim, dim == 2 ? 6 : 4, 7, false);
  L.cmds({"pair_style gran/hooke/cohesive", ALL_TERMS.pair_coeff(), "run 0 post no"});
  Vec fsum{0, 0, 0}, lsum{0, 0, 0};
  double fscale = 0;
  for (int tag = 1; tag <= static_cast<int>(bodies.size()); tag++) {
    const Vec f = L.force(tag);
    fsum = fsum + f;
    fscale += norm(f);
    // the contact point is shared: total torque about the origin balances
    lsum = lsum + cross(L.position(tag), f) + L.torque(tag);
  }
  ASSERT_GT(fscale, 100.0) << "the cluster must be in contact";
  for (int k = 0; k < 3; k++) {
    EXPECT_NEAR(fsum[k], 0.0, 1e-12 * fscale) << "force sum " << k;
    EXPECT_NEAR(lsum[k], 0.0, 1e-11 * fscale * 10) << "angular momentum balance " << k;
  }
}

TEST_P(Cluster, NewtonOnAndOffAgree)
{
  const int dim = GetParam();
  std::vector<Vec> f[2], t[2];
  double pe[2], press[2];
  for (int pass = 0; pass < 2; pass++) {
    Lammps L;
    const auto bodies = random_cluster(L, dim, 5, 11, true, pass == 0 ? "on" : "off");
    L.cmds({"pair_style gran/hooke/cohesive", ALL_TERMS.pair_coeff()});
    thermo_pe(L);
    L.cmds({"compute press all pressure NULL pair", "thermo_style custom step c_pe c_press",
            "run 0 post no"});
    for (int tag = 1; tag <= static_cast<int>(bodies.size()); tag++) {
      f[pass].push_back(L.force(tag));
      t[pass].push_back(L.torque(tag));
    }
    pe[pass] = L.scalar("pe");
    press[pass] = L.scalar("press");
  }
  for (size_t i = 0; i < f[0].size(); i++)
    for (int k = 0; k < 3; k++) {
      EXPECT_NEAR(f[0][i][k], f[1][i][k], 1e-10) << "force " << i;
      EXPECT_NEAR(t[0][i][k], t[1][i][k], 1e-10) << "torque " << i;
    }
  EXPECT_NEAR(pe[0], pe[1], 1e-10 * std::abs(pe[0]));
  EXPECT_NEAR(press[0], press[1], 1e-10 * std::abs(press[0]));
  EXPECT_NE(pe[0], 0.0);
}

TEST_P(Cluster, ForceIsMinusTheEnergyGradient)
{
  const int dim = GetParam();
  Lammps L;
  const auto bodies = random_cluster(L, dim, 4, 3, true);
  Coeffs c = ALL_TERMS;    // velocities zeroed below: only the spring acts
  L.cmds({"pair_style gran/hooke/cohesive", c.pair_coeff(), "velocity all set 0 0 0",
          "set atom * omega 0 0 0"});
  thermo_pe(L);
  L.cmd("run 0 post no");
  const int natoms = static_cast<int>(bodies.size());
  std::vector<Vec> force(natoms + 1);
  for (int tag = 1; tag <= natoms; tag++) force[tag] = L.force(tag);
  const double h = 1e-6;
  int checked = 0;
  for (int tag = 1; tag <= natoms; tag += 3) {
    const Vec &f = force[tag];
    const Vec x0 = L.position(tag);
    for (int k = 0; k < dim; k++) {
      double e[2];
      for (int s = 0; s < 2; s++) {
        Vec x = x0;
        x[k] += (s == 0 ? h : -h);
        L.cmd("set atom " + std::to_string(tag) + " x " + num(x[0]) + " y " + num(x[1]) + " z " + num(x[2]));
        L.cmd("run 0 post no");
        e[s] = L.scalar("pe");
      }
      L.cmd("set atom " + std::to_string(tag) + " x " + num(x0[0]) + " y " + num(x0[1]) + " z " + num(x0[2]));
      const double fd = -(e[0] - e[1]) / (2 * h);
      EXPECT_NEAR(f[k], fd, 1e-5 * (std::abs(f[k]) + 1.0)) << "atom " << tag << " dir " << k;
      checked++;
    }
  }
  EXPECT_GT(checked, 4);
}

TEST_P(Cluster, SingleMatchesTheKernel)
{
  const int dim = GetParam();
  Lammps L;
  const auto bodies = random_cluster(L, dim, 4, 5, false);
  L.cmds({"pair_style gran/hooke/cohesive", ALL_TERMS.pair_coeff()});
  thermo_pe(L);
  const auto rows = pair_local(L, "eng fx fy fz p1 p2 p3 p4 p5");
  ASSERT_GT(rows.size(), 5u);
  std::vector<Vec> f(bodies.size() + 1, Vec{0, 0, 0});
  double eng = 0;
  for (const auto &[ti, tj, q] : rows) {
    const Vec fnormal{q[1], q[2], q[3]};
    const Vec n = (1.0 / norm(L.position(ti) - L.position(tj))) * (L.position(ti) - L.position(tj));
    // fx fy fz is the normal force p1 n; p2..p4 the shear force
    for (int k = 0; k < 3; k++) EXPECT_NEAR(fnormal[k], q[4] * n[k], 1e-9 * (std::abs(q[4]) + 1));
    const Vec fij = fnormal + Vec{q[5], q[6], q[7]};
    f[ti] = f[ti] + fij;
    f[tj] = f[tj] - fij;
    eng += q[0];
  }
  for (int tag = 1; tag <= static_cast<int>(bodies.size()); tag++)
    for (int k = 0; k < 3; k++) EXPECT_NEAR(f[tag][k], L.force(tag)[k], 1e-9) << "atom " << tag;
  EXPECT_NEAR(eng, L.scalar("pe"), 1e-9 * std::abs(eng));
}

// The global virial is the pair sum of r_ij (x) F_ij, tangential forces included, and the
// per-atom stress adds up to it.
TEST_P(Cluster, VirialAndStressAtomMatchThePairSum)
{
  const int dim = GetParam();
  Lammps L;
  const auto bodies = random_cluster(L, dim, 4, 9, false);
  L.cmds({"pair_style gran/hooke/cohesive", ALL_TERMS.pair_coeff(), "compute sa all stress/atom NULL pair",
          "compute sasum all reduce sum c_sa[1] c_sa[2] c_sa[3] c_sa[4] c_sa[5] c_sa[6]",
          "compute press all pressure NULL pair", "thermo_style custom step c_press c_sasum[1]",
          "run 0 post no"});
  double want[6] = {0, 0, 0, 0, 0, 0};
  for (size_t i = 0; i < bodies.size(); i++)
    for (size_t j = i + 1; j < bodies.size(); j++) {
      const auto pr = reference_pair(bodies[i], bodies[j], ALL_TERMS);
      if (!pr.active) continue;
      const Vec r = bodies[i].x - bodies[j].x;
      const Vec &f = pr.force_i;
      const double w[6] = {r[0] * f[0], r[1] * f[1], r[2] * f[2], r[0] * f[1], r[0] * f[2], r[1] * f[2]};
      for (int k = 0; k < 6; k++) want[k] += w[k];
    }
  L.scalar("press");    // tallies the virial of this step
  auto *sasum = L.lmp->modify->get_compute_by_id("sasum");
  sasum->compute_vector();
  const double *virial = L.lmp->force->pair->virial;
  const double scale = std::abs(want[0]) + std::abs(want[1]) + 1.0;
  ASSERT_GT(scale, 10.0);
  for (int k = 0; k < 6; k++) {
    EXPECT_NEAR(virial[k], want[k], 1e-9 * scale) << "virial " << k;
    EXPECT_NEAR(-sasum->vector[k], want[k], 1e-9 * scale) << "stress/atom sum " << k;
  }
}

// Steps that tally energy run the scalar loop, the others the packed one: a run that tallies
// energy on every step must follow the same trajectory, bit for bit, as one that never does.
TEST_P(Cluster, EnergyStepsAndPlainStepsFollowTheSameTrajectory)
{
  const int dim = GetParam();
  for (const Coeffs &c : {ALL_TERMS, Coeffs{5e3, 0, 0.05, 0, 0}, Coeffs{5e3, 20.0, 0, 30.0, 0.5}}) {
    std::vector<Vec> x[2], w[2];
    for (int pass = 0; pass < 2; pass++) {
      Lammps L;
      const auto bodies = random_cluster(L, dim, 5, 21, true);
      L.cmds({"pair_style gran/hooke/cohesive", c.pair_coeff(), "compute pe all pe",
              "thermo_style custom step c_pe", pass == 0 ? "thermo 1" : "thermo 0",
              "fix 1 all nve/sphere" + std::string(dim == 2 ? " disc" : ""), "timestep 0.001"});
      if (dim == 2) L.cmd("fix 2 all enforce2d");
      L.cmd("run 150 post no");
      for (int tag = 1; tag <= static_cast<int>(bodies.size()); tag++) {
        x[pass].push_back(L.position(tag));
        w[pass].push_back(L.vec_of(L.lmp->atom->omega, tag));
      }
    }
    for (size_t i = 0; i < x[0].size(); i++)
      for (int k = 0; k < 3; k++) {
        EXPECT_EQ(x[0][i][k], x[1][i][k]) << "atom " << i + 1 << " kn " << c.kn << " mu " << c.mu;
        EXPECT_EQ(w[0][i][k], w[1][i][k]) << "atom " << i + 1;
      }
  }
}

INSTANTIATE_TEST_SUITE_P(Dim, Cluster, ::testing::Values(2, 3),
                         [](const auto &info) { return std::to_string(info.param) + "d"; });

}    // namespace

namespace {

// The 2D (planar) kernel leaves out z, v_z, w_x, w_y: on a planar configuration it must give the
// forces and torques of the 3D kernel bit for bit, on energy steps (scalar loop) and plain steps
// (packed).  Step 1 without an integrator: the setup step (step 0) always tallies energy.
TEST(Planar, TwoDimensionalKernelMatchesTheThreeDimensionalOne)
{
  for (const Coeffs &c : {ALL_TERMS, Coeffs{5e3, 0, 0, 0, 0}, Coeffs{5e3, 20.0, 0, 30.0, 0.5}})
    for (const bool energy : {false, true}) {
      std::vector<Body> bodies;
      std::vector<Vec> f[2], t[2];
      for (int pass = 0; pass < 2; pass++) {
        Lammps L;
        if (pass == 0) {
          bodies = random_cluster(L, 2, 6, 31, false);
        } else {    // the same discs as spheres at z = 0 in a 3D box
          L.cmds({"units lj", "atom_style sphere", "atom_modify map array", "dimension 3",
                  "boundary f f f", "newton on", "comm_modify vel yes",
                  "region box block 0 11.4 0 11.4 -0.5 0.5", "create_box 1 box"});
          for (size_t k = 0; k < bodies.size(); k++) {
            const Body &b = bodies[k];
            const int tag = static_cast<int>(k + 1);
            L.cmd("create_atoms 1 single " + num(b.x[0]) + " " + num(b.x[1]) + " 0 units box");
            L.cmd("set atom " + std::to_string(tag) + " diameter " + num(2 * b.radius));
            set_motion(L, tag, b.v, b.w);
          }
          L.cmd("set atom * mass 1.0");
        }
        L.cmds({"pair_style gran/hooke/cohesive", c.pair_coeff(), "compute pe all pe",
                energy ? "thermo_style custom step c_pe" : "thermo_style custom step",
                "run 1 post no"});    // no integrator: step 1 has the same configuration
        for (int tag = 1; tag <= static_cast<int>(bodies.size()); tag++) {
          f[pass].push_back(L.force(tag));
          t[pass].push_back(L.torque(tag));
        }
      }
      double fscale = 0;
      for (size_t i = 0; i < f[0].size(); i++) {
        fscale += norm(f[0][i]);
        for (int k = 0; k < 3; k++) {
          EXPECT_EQ(f[0][i][k], f[1][i][k]) << "force " << i + 1 << " " << k << " mu " << c.mu
                                            << (energy ? " energy step" : " plain step");
          EXPECT_EQ(t[0][i][k], t[1][i][k]) << "torque " << i + 1 << " " << k << " mu " << c.mu;
        }
      }
      ASSERT_GT(fscale, 100.0) << "the cluster must be in contact";
    }
}

}    // namespace

namespace {

// Two types with different coefficients (the packed kernel looks them up per pair, instead of
// broadcasting one set): plain steps (packed) give the forces of energy steps (scalar) bit for bit.
TEST(MixedTypes, PackedAndScalarKernelsAgree)
{
  for (const int dim : {2, 3}) {
    std::vector<Vec> f[2], t[2];
    size_t natoms = 0;
    for (int pass = 0; pass < 2; pass++) {
      std::vector<Body> bodies;
      {
        Lammps scratch;    // only for the positions and motions
        bodies = random_cluster(scratch, dim, dim == 2 ? 6 : 4, 41, false);
      }
      natoms = bodies.size();
      Lammps L;
      const double len = (dim == 2 ? 6 : 4) * 1.9;
      L.cmds({"units lj", "atom_style sphere", "atom_modify map array", "dimension " + std::to_string(dim),
              dim == 2 ? "boundary f f p" : "boundary f f f", "newton on", "comm_modify vel yes",
              "region box block 0 " + num(len) + " 0 " + num(len) + " " +
                  (dim == 2 ? std::string("-0.5 0.5") : "0 " + num(len)),
              "create_box 2 box"});
      for (size_t k = 0; k < bodies.size(); k++) {
        const Body &b = bodies[k];
        const int tag = static_cast<int>(k + 1);
        L.cmd("create_atoms " + std::to_string(1 + k % 2) + " single " + num(b.x[0]) + " " +
              num(b.x[1]) + " " + num(b.x[2]) + " units box");
        L.cmd("set atom " + std::to_string(tag) + " diameter " + num(2 * b.radius));
        set_motion(L, tag, b.v, b.w);
      }
      L.cmds({"set atom * mass 1.0", "pair_style gran/hooke/cohesive",
              "pair_coeff 1 1 kn 5e3 gamman 20 range 0.05 gammas 30 mu 0.5",
              "pair_coeff 2 2 kn 8e3 gamman 5 range 0.02 gammas 10 mu 0.3", "compute pe all pe",
              pass == 0 ? "thermo_style custom step" : "thermo_style custom step c_pe",
              "run 1 post no"});    // step 1 (the setup step always tallies energy)
      for (int tag = 1; tag <= static_cast<int>(natoms); tag++) {
        f[pass].push_back(L.force(tag));
        t[pass].push_back(L.torque(tag));
      }
    }
    double fscale = 0;
    for (size_t i = 0; i < natoms; i++) {
      fscale += norm(f[0][i]);
      for (int k = 0; k < 3; k++) {
        EXPECT_EQ(f[0][i][k], f[1][i][k]) << dim << "d force " << i + 1 << " " << k;
        EXPECT_EQ(t[0][i][k], t[1][i][k]) << dim << "d torque " << i + 1 << " " << k;
      }
    }
    ASSERT_GT(fscale, 100.0) << "the cluster must be in contact";
  }
}

}    // namespace
