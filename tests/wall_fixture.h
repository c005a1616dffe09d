// What the wall tests share (test_wall.cpp, test_wall_region.cpp): the coefficient sets, the
// coefficients as keywords and as LAMMPS's granular wall model, the state of every atom gathered
// by tag from every rank, and differences of per-atom vectors.
#ifndef GRANCOH_TEST_WALL_FIXTURE_H
#define GRANCOH_TEST_WALL_FIXTURE_H

#include "reference_model.h"

#include "fix.h"
#include "info.h"

#include <algorithm>
#include <cstdio>

namespace grancoh_test {

const Coeffs MODEL{5e6, 1e3, 0.0, 30.0, 0.5};
const Coeffs CAPPED{5e6, 1e3, 0.0, 3e5, 0.5};    // most sliding contacts on mu |F_n|
const Coeffs NOFRICTION{5e6, 1e3, 0.0, 0.0, 0.0};

inline std::string coeffs_of(const Coeffs &c)
{
  return "kn " + num(c.kn) + " gamman " + num(c.gamman) + " range " + num(c.range) + " gammas " +
      num(c.gammas) + " mu " + num(c.mu);
}

// LAMMPS's granular wall model with the same law at range 0 (its tangential damping is xt times
// the normal one: with gamman 0 there is no friction to map, and none is asked for)
inline std::string granular_model(const Coeffs &c)
{
  const double xt = c.gamman > 0 ? c.gammas / c.gamman : 0.0;
  return "granular hooke " + num(c.kn) + " " + num(c.gamman) +
      " damping velocity tangential linear_nohistory " + num(xt) + " " + num(c.mu);
}

// a per-atom array of any rank, by tag, on every rank
inline std::vector<std::vector<double>> gathered(Lammps &L, double **a, int ncols)
{
  const int n = static_cast<int>(L.lmp->atom->natoms);
  std::vector<double> buf(static_cast<size_t>(n) * ncols, 0.0);
  for (int i = 0; i < L.lmp->atom->nlocal; i++) {
    const int tag = static_cast<int>(L.lmp->atom->tag[i]);
    for (int k = 0; k < ncols; k++) buf[(tag - 1) * ncols + k] = a[i][k];
  }
  MPI_Allreduce(MPI_IN_PLACE, buf.data(), n * ncols, MPI_DOUBLE, MPI_SUM, L.lmp->world);
  std::vector<std::vector<double>> rows(n);
  for (int t = 0; t < n; t++) rows[t].assign(buf.begin() + t * ncols, buf.begin() + (t + 1) * ncols);
  return rows;
}
inline std::vector<Vec> gathered3(Lammps &L, double **a)
{
  std::vector<Vec> out;
  for (const auto &r : gathered(L, a, 3)) out.push_back({r[0], r[1], r[2]});
  return out;
}

struct Snap {
  std::vector<Vec> f, t, x, v, w;
  std::vector<double> vec;                  // the fix's global vector (ours only)
  std::vector<std::vector<double>> rows;    // the fix's per-atom array (with contacts)
};

inline Snap snap(Lammps &L, bool vector)
{
  Snap s;
  auto *atom = L.lmp->atom;
  s.f = gathered3(L, atom->f);
  s.t = gathered3(L, atom->torque);
  s.x = gathered3(L, atom->x);
  s.v = gathered3(L, atom->v);
  s.w = gathered3(L, atom->omega);
  auto *fix = L.lmp->modify->get_fix_by_id("wall");
  if (!fix) return s;
  if (vector)
    for (int k = 0; k < fix->size_vector; k++) s.vec.push_back(fix->compute_vector(k));
  if (fix->peratom_flag) s.rows = gathered(L, fix->array_atom, fix->size_peratom_cols);
  return s;
}

struct Diff {
  double max_abs = 0, scale = 0, max_rel = 0;
  double rel() const { return scale > 0 ? max_abs / scale : 0.0; }
};
// largest |a_i - b_i| over the atoms picked, against the largest |a_i|; per-atom relative over
// the atoms above 1e-3 of it
inline Diff diff(const std::vector<Vec> &a, const std::vector<Vec> &b, const std::vector<bool> &pick = {})
{
  Diff d;
  for (size_t i = 0; i < a.size(); i++)
    if (pick.empty() || pick[i]) d.scale = std::max(d.scale, norm(a[i]));
  for (size_t i = 0; i < a.size(); i++) {
    if (!pick.empty() && !pick[i]) continue;
    const double e = norm(a[i] - b[i]);
    d.max_abs = std::max(d.max_abs, e);
    if (norm(a[i]) > 1e-3 * d.scale) d.max_rel = std::max(d.max_rel, e / norm(a[i]));
  }
  return d;
}

inline void report(const std::string &what, const Diff &d)
{
  printf("[measured] %-70s max |diff| %.3e (scale %.4g: %.3e) per-atom %.3e\n", what.c_str(),
         d.max_abs, d.scale, d.rel(), d.max_rel);
  fflush(stdout);
}

#define NEEDS_GRANULAR()                                                                           \
  if (!LAMMPS_NS::Info::has_package("GRANULAR"))                                                   \
  GTEST_SKIP() << "needs LAMMPS's GRANULAR package"

}    // namespace grancoh_test

#endif
