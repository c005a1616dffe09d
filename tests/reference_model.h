// The force law of MODEL.md section 1 written out plainly, pair by pair: the reference the
// plugin's optimised kernel is checked against.
#ifndef GRANCOH_TEST_REFERENCE_MODEL_H
#define GRANCOH_TEST_REFERENCE_MODEL_H

#include "lammps_fixture.h"

#include <algorithm>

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

}    // namespace grancoh_test

#endif
