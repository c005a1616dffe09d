// Drives LAMMPS through its C++ library interface for the plugin's tests.
#ifndef GRANCOH_TEST_LAMMPS_FIXTURE_H
#define GRANCOH_TEST_LAMMPS_FIXTURE_H

#include "atom.h"
#include "exceptions.h"
#include "force.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"
#include "compute.h"
#include "pair.h"
#include "update.h"

#include <gtest/gtest.h>
#include <mpi.h>

#include <array>
#include <cstdio>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#ifndef GRANCOH_PLUGIN
#error "GRANCOH_PLUGIN must name the plugin file"
#endif

namespace grancoh_test {

using Vec = std::array<double, 3>;

inline Vec operator-(const Vec &a, const Vec &b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec operator+(const Vec &a, const Vec &b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec operator*(double s, const Vec &a) { return {s * a[0], s * a[1], s * a[2]}; }
inline double dot(const Vec &a, const Vec &b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline double norm(const Vec &a) { return std::sqrt(dot(a, a)); }
inline Vec cross(const Vec &a, const Vec &b)
{
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// a number as LAMMPS input, to full precision
inline std::string num(double d)
{
  char buf[32];
  snprintf(buf, sizeof(buf), "%.17g", d);
  return buf;
}

// One LAMMPS instance with the plugin loaded; output silenced.
class Lammps {
 public:
  explicit Lammps(MPI_Comm comm = MPI_COMM_WORLD)
  {
    const char *args[] = {"grancoh_test", "-log", "none", "-echo", "none", "-screen", "none", "-nocite"};
    lmp = new LAMMPS_NS::LAMMPS(8, const_cast<char **>(args), comm);
    cmd("plugin load " GRANCOH_PLUGIN);
  }
  ~Lammps() { delete lmp; }
  Lammps(const Lammps &) = delete;
  Lammps &operator=(const Lammps &) = delete;

  void cmd(const std::string &line) { lmp->input->one(line); }
  void cmds(const std::vector<std::string> &lines)
  {
    for (const auto &l : lines) cmd(l);
  }

  // run a command that must fail; returns LAMMPS's error message ("" if it did not fail)
  std::string error_of(const std::string &line)
  {
    try {
      cmd(line);
    } catch (LAMMPS_NS::LAMMPSAbortException &e) {
      return e.what();
    } catch (LAMMPS_NS::LAMMPSException &e) {
      return e.what();
    }
    return "";
  }

  int local_index(int tag) const { return lmp->atom->map(tag); }
  Vec vec_of(double **array, int tag) const
  {
    const int i = local_index(tag);
    return {array[i][0], array[i][1], array[i][2]};
  }
  Vec force(int tag) const { return vec_of(lmp->atom->f, tag); }
  Vec torque(int tag) const { return vec_of(lmp->atom->torque, tag); }
  Vec position(int tag) const { return vec_of(lmp->atom->x, tag); }
  double pe() { return scalar("thermo_pe"); }
  double scalar(const std::string &id)
  {
    auto *c = lmp->modify->get_compute_by_id(id);
    return c->compute_scalar();
  }
  double *pvector() const { return lmp->force->pair->pvector; }

  LAMMPS_NS::LAMMPS *lmp;
};

inline std::string read_file(const std::string &path)
{
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// what LAMMPS wrote to its log while running the commands (warnings go there)
inline std::string logged(Lammps &L, const std::string &name, const std::vector<std::string> &lines)
{
  const std::string file = testing::TempDir() + name + ".log";
  L.cmd("log " + file);
  L.cmds(lines);
  L.cmd("log none");
  return read_file(file);
}

// Two particles of radius ri, rj, mass 1 each, in a non-periodic box; all else set by the caller.
inline void two_particles(Lammps &L, int dim, double ri, double rj, const Vec &xi, const Vec &xj,
                          const std::string &newton = "on", int ntypes = 1)
{
  L.cmds({"units lj", "atom_style sphere", "atom_modify map array", "dimension " + std::to_string(dim),
          "boundary f f " + std::string(dim == 2 ? "p" : "f"), "newton " + newton,
          "comm_modify vel yes",
          dim == 2 ? "region box block -10 10 -10 10 -0.5 0.5" : "region box block -10 10 -10 10 -10 10",
          "create_box " + std::to_string(ntypes) + " box"});
  auto place = [&](const Vec &x) {
    L.cmd("create_atoms 1 single " + num(x[0]) + " " + num(x[1]) + " " + num(x[2]) + " units box");
  };
  place(xi);
  place(xj);
  L.cmd("set atom 1 diameter " + num(2 * ri));
  L.cmd("set atom 2 diameter " + num(2 * rj));
  L.cmd("set atom * mass 1.0");
  L.cmd("pair_style gran/hooke/cohesive");
}

// two spheres of radius 1 at a gap (default: overlapping by 0.1), ready for a pair_coeff
inline void pair_setup(Lammps &L, double gap = -0.1)
{
  two_particles(L, 3, 1.0, 1.0, {0, 0, 0}, {2.0 + gap, 0, 0});
}

// two discs of radius 0.5 and mass 1, overlapping by 0.01, types 1 and 2, in 2d, integrated
inline void two_discs_2d(Lammps &L, const std::string &newton = "on")
{
  two_particles(L, 2, 0.5, 0.5, {0, 0, 0}, {0.99, 0, 0}, newton, 2);
  L.cmds({"set atom 2 type 2", "fix 1 all nve/sphere disc", "timestep 1e-4"});
}

// how often what occurs in text (a warning in a log, say)
inline int count_of(const std::string &text, const std::string &what)
{
  int n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) n++;
  return n;
}

}    // namespace grancoh_test

#endif
