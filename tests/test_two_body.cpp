// Two-body cases of the force law, each term on its own, in 2D and 3D, newton on and off.
#include "reference_model.h"

#include <random>
#include <tuple>

using namespace grancoh_test;

namespace {

struct Outcome {
  Vec f1, f2, t1, t2;
  double pe;
};

class TwoBody : public ::testing::TestWithParam<std::tuple<int, std::string>> {
 protected:
  int dim() const { return std::get<0>(GetParam()); }
  const std::string &newton() const { return std::get<1>(GetParam()); }

  // x2 is placed along +x from x1 = 0 unless given; returns forces on both atoms
  Outcome run(const Body &a, const Body &b, const Coeffs &c)
  {
    Lammps L;
    two_particles(L, dim(), a.radius, b.radius, a.x, b.x, newton());
    set_motion(L, 1, a.v, a.w);
    set_motion(L, 2, b.v, b.w);
    L.cmd(c.pair_coeff());
    L.cmd("compute pe all pe");
    L.cmd("thermo_style custom step c_pe");
    L.cmd("run 0 post no");
    return {L.force(1), L.force(2), L.torque(1), L.torque(2), L.scalar("pe")};
  }

  static Body at(double x, double y = 0.0, double z = 0.0) { return {{x, y, z}, {0, 0, 0}, {0, 0, 0}, 1.0}; }
};

void expect_vec(const Vec &got, const Vec &want, double tol, const char *what)
{
  for (int k = 0; k < 3; k++) EXPECT_NEAR(got[k], want[k], tol) << what << " component " << k;
}

TEST_P(TwoBody, OverlapSpringPushesApart)
{
  Coeffs c;
  c.kn = 1000;
  const auto o = run(at(0), at(1.9), c);
  expect_vec(o.f1, {-100, 0, 0}, 1e-9, "f1");
  expect_vec(o.f2, {100, 0, 0}, 1e-9, "f2");
  EXPECT_NEAR(o.pe, 0.5 * 1000 * 0.01, 1e-9);
  expect_vec(o.t1, {0, 0, 0}, 0, "no torque without friction");
}

TEST_P(TwoBody, AttractionZonePullsTogether)
{
  Coeffs c;
  c.kn = 1000;
  c.range = 0.05;
  const auto o = run(at(0), at(2.02), c);
  expect_vec(o.f1, {20, 0, 0}, 1e-9, "f1 toward atom 2");
  expect_vec(o.f2, {-20, 0, 0}, 1e-9, "f2 toward atom 1");
  EXPECT_NEAR(o.pe, 0.5 * 1000 * (0.02 * 0.02 - 0.05 * 0.05), 1e-9);
}

TEST_P(TwoBody, JustInsideAndBeyondRange)
{
  Coeffs c;
  c.kn = 1000;
  c.range = 0.05;
  const auto in = run(at(0), at(2.0499), c);
  EXPECT_NEAR(in.f1[0], 1000 * 0.0499, 1e-9);
  EXPECT_NEAR(in.pe, 0.5 * 1000 * (0.0499 * 0.0499 - 0.0025), 1e-9);
  const auto out = run(at(0), at(2.0501), c);
  expect_vec(out.f1, {0, 0, 0}, 0, "beyond range");
  EXPECT_EQ(out.pe, 0.0);
  c.range = 0.0;    // without attraction, a positive gap is no contact at all
  const auto gap = run(at(0), at(2.01), c);
  expect_vec(gap.f1, {0, 0, 0}, 0, "gap without attraction");
}

TEST_P(TwoBody, DashpotOpposesApproachAndSeparation)
{
  Coeffs c;
  c.kn = 1000;
  c.gamman = 10;
  Body a = at(0), b = at(1.9);
  a.v = {1, 0, 0};    // approaching: v_n = -1, the dashpot adds to the push
  EXPECT_NEAR(run(a, b, c).f1[0], -110, 1e-9);
  a.v = {-1, 0, 0};    // separating: the dashpot holds back
  EXPECT_NEAR(run(a, b, c).f1[0], -90, 1e-9);
  a.v = {1, 0, 0};    // in the attraction zone it still opposes the approach: less pull
  c.range = 0.05;
  b = at(2.02);
  EXPECT_NEAR(run(a, b, c).f1[0], 20 - 10, 1e-9);
}

TEST_P(TwoBody, SlidingBelowAndAtTheCoulombCap)
{
  Coeffs c;
  c.kn = 1000;
  c.gammas = 50;
  c.mu = 0.5;
  Body a = at(0), b = at(1.9);
  a.v = {0, 0.1, 0};    // gammas |v_t| = 5 < mu F_n = 50: viscous
  auto o = run(a, b, c);
  expect_vec(o.f1, {-100, -5, 0}, 1e-9, "viscous shear");
  expect_vec(o.f2, {100, 5, 0}, 1e-9, "viscous shear on j");
  // lever R + delta/2 = 0.95: torque r x F on both
  expect_vec(o.t1, {0, 0, -0.95 * 5}, 1e-9, "torque on i");
  expect_vec(o.t2, {0, 0, -0.95 * 5}, 1e-9, "torque on j");
  a.v = {0, 10, 0};    // gammas |v_t| = 500 > 50: capped at mu |F_n|
  o = run(a, b, c);
  expect_vec(o.f1, {-100, -50, 0}, 1e-9, "capped shear");
}

TEST_P(TwoBody, SpinDrivesFrictionAndRollingDoesNot)
{
  Coeffs c;
  c.kn = 1000;
  c.gammas = 50;
  c.mu = 0.5;
  Body a = at(0), b = at(1.9);
  a.w = {0, 0, 0.1};    // contact point of i moves +y at 0.1
  auto o = run(a, b, c);
  expect_vec(o.f1, {-100, -5, 0}, 1e-9, "spin slides the contact");
  a.w = {0, 0, 0.1};    // counter-rotating gears: no slip, no friction
  b.w = {0, 0, -0.1};
  o = run(a, b, c);
  expect_vec(o.f1, {-100, 0, 0}, 1e-12, "rolling without slip");
  expect_vec(o.t1, {0, 0, 0}, 1e-12, "no torque when rolling");
}

TEST_P(TwoBody, RandomPairsMatchTheReference)
{
  std::mt19937 gen(12345 + dim());
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Coeffs c{5e3, 20.0, 0.05, 30.0, 0.5};
  for (int trial = 0; trial < 12; trial++) {
    Body a, b;
    a.radius = 1.0 + 0.3 * u(gen);
    b.radius = 1.0 + 0.3 * u(gen);
    Vec n{u(gen), u(gen), dim() == 3 ? u(gen) : 0.0};
    n = (1.0 / norm(n)) * n;
    const double r = a.radius + b.radius + 0.06 * u(gen) - 0.01;    // overlaps and gaps
    a.x = {0.1, -0.2, 0.0};
    b.x = a.x - r * n;
    auto rnd = [&](double s, bool planar) { return Vec{s * u(gen), s * u(gen), planar ? 0.0 : s * u(gen)}; };
    a.v = rnd(1.0, dim() == 2);
    b.v = rnd(1.0, dim() == 2);
    a.w = dim() == 2 ? Vec{0, 0, u(gen)} : rnd(1.0, false);
    b.w = dim() == 2 ? Vec{0, 0, u(gen)} : rnd(1.0, false);
    const auto want = reference_pair(a, b, c);
    const auto o = run(a, b, c);
    const double scale = norm(want.force_i) + 1.0;
    expect_vec(o.f1, want.force_i, 1e-12 * scale, "force i");
    expect_vec(o.f2, -1.0 * want.force_i, 1e-12 * scale, "force j");
    expect_vec(o.t1, want.torque_i, 1e-12 * scale, "torque i");
    expect_vec(o.t2, want.torque_j, 1e-12 * scale, "torque j");
    EXPECT_NEAR(o.pe, want.energy, 1e-10 * (std::abs(want.energy) + 1.0));
  }
}

// A size-based neighbor list pads the contact distance by the skin alone; the style's list
// must reach range beyond contact even with a skin far smaller than range.
TEST_P(TwoBody, AttractionBeyondTheSkinIsFound)
{
  Lammps L;
  two_particles(L, dim(), 1.0, 1.0, {0, 0, 0}, {2.04, 0, 0}, newton());
  L.cmds({"pair_coeff * * kn 1000 range 0.05", "neighbor 0.001 bin", "run 0 post no"});
  EXPECT_NEAR(L.force(1)[0], 1000 * 0.04, 1e-9);
}

// Two discs closing in from far beyond range + skin with a small skin and rebuilds on demand
// move exactly as with a skin so large that the pair is always listed.
TEST_P(TwoBody, ApproachFromBeyondTheSkinMatchesAnAlwaysListedPair)
{
  auto final_state = [&](const std::string &neigh) {
    Lammps L;
    two_particles(L, dim(), 1.0, 1.0, {0, 0, 0}, {2.5, 0, 0}, newton());
    set_motion(L, 1, {2.0, 0, 0}, {0, 0, 0});
    L.cmds({"pair_coeff * * kn 1000 range 0.05", neigh,
            "fix 1 all nve/sphere" + std::string(dim() == 2 ? " disc" : ""), "timestep 0.001",
            "run 400 post no"});
    return std::make_pair(L.position(1), L.lmp->atom->v[L.local_index(1)][0]);
  };
  const auto every = final_state("neighbor 1.0 bin");
  const auto checked = final_state("neighbor 0.01 bin");
  EXPECT_LT(every.second, 1.5) << "the discs must have met and exchanged momentum";
  EXPECT_DOUBLE_EQ(every.first[0], checked.first[0]);
  EXPECT_DOUBLE_EQ(every.second, checked.second);
}

INSTANTIATE_TEST_SUITE_P(DimNewton, TwoBody,
                         ::testing::Combine(::testing::Values(2, 3), ::testing::Values("on", "off")),
                         [](const auto &info) {
                           return std::to_string(std::get<0>(info.param)) + "d_newton_" +
                               std::get<1>(info.param);
                         });

}    // namespace
