// The force law of doc/pair_gran_hooke_cohesive.rst written out plainly, pair by pair: the reference the
// plugin's optimised kernel is checked against.
#ifndef GRANCOH_TEST_REFERENCE_MODEL_H
#define GRANCOH_TEST_REFERENCE_MODEL_H

#include "lammps_fixture.h"

#include <algorithm>
#include <random>

namespace grancoh_test {

struct Coeffs {
  double kn = 0, gamman = 0, range = 0, gammas = 0, mu = 0;
  std::string pair_coeff(const std::string &types = "* *") const
  {
    return "pair_coeff " + types + " kn " + num(kn) + " gamman " + num(gamman) + " range " +
        num(range) + " gammas " + num(gammas) + " mu " + num(mu);
  }
};

struct Body {
  Vec x, v, w;
  double radius;
};

struct PairResult {
  bool active = false;
  Vec force_i{0, 0, 0}, torque_i{0, 0, 0}, torque_j{0, 0, 0};
  double energy = 0;
};

inline PairResult reference_pair(const Body &a, const Body &b, const Coeffs &c)
{
  PairResult out;
  const Vec rij = a.x - b.x;
  const double r = norm(rij);
  const Vec n = (1.0 / r) * rij;
  const double delta = r - (a.radius + b.radius);
  if (!(delta < c.range)) return out;
  out.active = true;
  const Vec dv = a.v - b.v;
  const double vn = dot(dv, n);
  const double fn = -c.kn * delta - c.gamman * vn;
  const Vec vt = dv - vn * n - cross(a.radius * a.w + b.radius * b.w, n);
  Vec ft{0, 0, 0};
  const double vtm = norm(vt);
  if (vtm > 0) ft = (-std::min(c.gammas * vtm, c.mu * std::abs(fn)) / vtm) * vt;
  out.force_i = fn * n + ft;
  out.torque_i = (-(a.radius + delta / 2)) * cross(n, ft);
  out.torque_j = (-(b.radius + delta / 2)) * cross(n, ft);
  out.energy = 0.5 * c.kn * delta * delta - 0.5 * c.kn * c.range * c.range;
  return out;
}

// set position-independent state of atom `tag` in LAMMPS
inline void set_motion(Lammps &L, int tag, const Vec &v, const Vec &w)
{
  const auto s = num;
  L.cmd("set atom " + std::to_string(tag) + " vx " + s(v[0]) + " vy " + s(v[1]) + " vz " + s(v[2]) +
        " omega " + s(w[0]) + " " + s(w[1]) + " " + s(w[2]));
}

// compute pair/local with the given keywords after `run 0`: each row with the ids of its pair
struct LocalPair {
  int ti, tj;
  const double *q;
};
inline std::vector<LocalPair> pair_local(Lammps &L, const std::string &keywords)
{
  L.cmds({"compute pl all pair/local " + keywords, "compute ids all property/local patom1 patom2",
          "run 0 post no"});
  auto *pl = L.lmp->modify->get_compute_by_id("pl");
  auto *ids = L.lmp->modify->get_compute_by_id("ids");
  pl->compute_local();
  ids->compute_local();
  EXPECT_EQ(pl->size_local_rows, ids->size_local_rows);
  std::vector<LocalPair> rows;
  for (int row = 0; row < pl->size_local_rows; row++)
    rows.push_back({static_cast<int>(ids->array_local[row][0]),
                    static_cast<int>(ids->array_local[row][1]), pl->array_local[row]});
  return rows;
}

// A jittered, polydisperse, overlapping cluster of n^dim particles with random velocities and
// spins (mass 1, radius 0.85 to 1.15, spacing 1.9), of types 1 to ntypes in turn. Returns the
// bodies as created.
inline std::vector<Body> random_cluster(Lammps &L, int dim, int n, unsigned seed, bool periodic,
                                        const std::string &newton = "on", int ntypes = 1)
{
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double a = 1.9, len = n * a;
  const std::string pz = dim == 2 ? "p" : (periodic ? "p" : "f");
  const std::string pxy = periodic ? "p p " : "f f ";
  L.cmds({"units lj", "atom_style sphere", "atom_modify map array", "dimension " + std::to_string(dim), "boundary " + pxy + pz,
          "newton " + newton, "comm_modify vel yes",
          "region box block 0 " + num(len) + " 0 " + num(len) + " " +
              (dim == 2 ? std::string("-0.5 0.5") : "0 " + num(len)),
          "create_box " + std::to_string(ntypes) + " box"});
  std::vector<Body> bodies;
  const int nz = dim == 2 ? 1 : n;
  for (int k = 0; k < nz; k++)
    for (int j = 0; j < n; j++)
      for (int i = 0; i < n; i++) {
        Body b;
        b.x = {(i + 0.5) * a + 0.15 * u(gen), (j + 0.5) * a + 0.15 * u(gen),
               dim == 2 ? 0.0 : (k + 0.5) * a + 0.15 * u(gen)};
        b.radius = 1.0 + 0.15 * u(gen);
        b.v = {u(gen), u(gen), dim == 2 ? 0.0 : u(gen)};
        b.w = {dim == 2 ? 0.0 : u(gen), dim == 2 ? 0.0 : u(gen), u(gen)};
        bodies.push_back(b);
        const int tag = static_cast<int>(bodies.size());
        L.cmd("create_atoms " + std::to_string(1 + (tag - 1) % ntypes) + " single " + num(b.x[0]) + " " + num(b.x[1]) + " " + num(b.x[2]) + " units box");
        L.cmd("set atom " + std::to_string(tag) + " diameter " + num(2 * b.radius));
        set_motion(L, tag, b.v, b.w);
      }
  L.cmd("set atom * mass 1.0");
  return bodies;
}

}    // namespace grancoh_test

#endif
