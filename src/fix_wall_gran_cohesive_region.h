/* -*- c++ -*- ----------------------------------------------------------
   gran/hooke/cohesive plugin for LAMMPS: fix wall/gran/cohesive/region, the
   surfaces of any LAMMPS region (moving, rotating, of variable shape) met
   with the contact law of pair_style gran/hooke/cohesive, one contact per
   surface within reach; the contact itself is FixWallGranCohesive's.
   Manual: doc/fix_wall_gran_cohesive_region.rst.

   This software is distributed under the GNU General Public License,
   version 2 (see LICENSE).
------------------------------------------------------------------------- */

#ifndef LMP_FIX_WALL_GRAN_COHESIVE_REGION_H
#define LMP_FIX_WALL_GRAN_COHESIVE_REGION_H

#include "fix_wall_gran_cohesive.h"

#include <string>

namespace LAMMPS_NS {

class FixWallGranCohesiveRegion : public FixWallGranCohesive {
 public:
  FixWallGranCohesiveRegion(class LAMMPS *, int, char **);
  void init() override;
  void post_force(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;

 protected:
  std::string idregion;
  class Region *region;
  int motion_reset;    // the restart record did not fit the region: its motion starts anew

  void check_region(class Region *);
  template <int DASHPOT, int FRICTION, int PLANAR> void surfaces(int dynamic);
};

}    // namespace LAMMPS_NS

#endif
