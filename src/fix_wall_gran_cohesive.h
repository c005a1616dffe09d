/* -*- c++ -*- ----------------------------------------------------------
   gran/hooke/cohesive plugin for LAMMPS: fix wall/gran/cohesive, flat and
   cylindrical walls that meet the particles with the contact law of
   pair_style gran/hooke/cohesive (pair_gran_hooke_cohesive_law.h), the wall
   being a partner of radius 0 and infinite mass.  The contact with a wall
   point (contact()) is shared with fix wall/gran/cohesive/region.
   Manual: doc/fix_wall_gran_cohesive.rst.

   This software is distributed under the GNU General Public License,
   version 2 (see LICENSE).
------------------------------------------------------------------------- */

#ifndef LMP_FIX_WALL_GRAN_COHESIVE_H
#define LMP_FIX_WALL_GRAN_COHESIVE_H

#include "fix.h"

#include <string>

#include "pair_gran_hooke_cohesive_checks.h"
#include "pair_gran_hooke_cohesive_findings.h"
#include "pair_gran_hooke_cohesive_lanes.h"

namespace LAMMPS_NS {

class FixWallGranCohesive : public Fix {
 public:
  FixWallGranCohesive(class LAMMPS *, int, char **);
  ~FixWallGranCohesive() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void post_force(int) override;
  void post_force_respa(int, int, int) override;
  void reset_dt() override;
  double compute_scalar() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;

  double memory_usage() override;
  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;

  // the global vector: force on the wall (3), energy, dashpot and friction power, contacts,
  // contacts in the attraction zone
  enum { FX, FY, FZ, ENERGY, PDASHPOT, PFRICTION, NCONTACT, NATTRACT, NSTATS };
  // the per-atom array with `contacts`: LAMMPS's 8 columns of fix wall/gran, then these
  enum { CTOUCH, CFX, CFY, CFZ, CPX, CPY, CPZ, CRADIUS, CGAP, CPDASH, CPFRIC, NCOLS };

 protected:
  // for a derived style: only the checks of the atom style; the style then parses with
  // parse_coefficients() and its own arguments, and ends with set_outputs()
  struct Derived {};
  FixWallGranCohesive(class LAMMPS *, int, char **, Derived);
  std::string name() const;    // "Fix <style>", for messages
  double number_of(const std::string &what, int narg, char **arg, int iarg);
  int parse_coefficients(int narg, char **arg, int iarg, bool (*stop)(const char *),
                         const char *then);
  int common_keyword(int narg, char **arg, int iarg);
  void set_outputs();
  // the contact of atom i with the wall point at x_i - del (rsq: |del|^2, gap < range
  // checked by the caller), moving at vwall: forces, torques, the global vector and the
  // per-atom contacts (summed over the contacts of an atom; point and gap of the nearest)
  template <int DASHPOT, int FRICTION, int PLANAR>
  void contact(int i, const double del[3], double rsq, const double vwall[3]);

  enum { XPLANE = 0, YPLANE = 1, ZPLANE = 2, ZCYLINDER = 3 };
  int wallstyle;
  double lo, hi, cylradius;
  int wiggle, wshear, axis;
  double amplitude, period, wiggle_omega, vshear;
  bigint time_origin;
  double dt;
  int nlevels_respa;

  GranCohesive::Param param;
  int dashpot_on, friction_on;

  double stats[NSTATS], stats_all[NSTATS];
  int reduced;    // stats_all is the sum of this step's stats over the ranks
  GranCohesive::DtWarnings dt_warnings;    // which timestep checks are beyond their bound
  bigint natoms_checked;    // atom count the timestep was checked for: insertions check anew
  double overlap_warn;      // warn once when an overlap exceeds this fraction of R_i
  // what the contacts found on this rank, written by rank 0 at the next check point
  GranCohesive::Findings findings;
  int grow_callback;    // the per-atom array is registered with Atom

  template <int DASHPOT, int FRICTION, int PLANAR>
  void walls(double wlo, double whi, const double vwall[3]);
  void clear_contacts();
  void check_timestep();
  void check_point();
  void no_normal(int i, const std::string &where);
};

}    // namespace LAMMPS_NS

#endif
