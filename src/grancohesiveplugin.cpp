/* ----------------------------------------------------------------------
   gran/hooke/cohesive plugin for LAMMPS: the entry point.
   `plugin load grancohesiveplugin.so` registers pair_style gran/hooke/cohesive,
   where LAMMPS has the OPENMP package gran/hooke/cohesive/omp, and
   fix wall/gran/cohesive and fix wall/gran/cohesive/region.

   This software is distributed under the GNU General Public License,
   version 2 (see LICENSE).
------------------------------------------------------------------------- */

#include "lammpsplugin.h"
#include "version.h"

#include "fix_wall_gran_cohesive.h"
#include "fix_wall_gran_cohesive_region.h"
#include "pair_gran_hooke_cohesive.h"
#if defined(GRANCOH_OMP)
#include "pair_gran_hooke_cohesive_omp.h"
#endif

using namespace LAMMPS_NS;

static Pair *gran_hooke_cohesive_creator(LAMMPS *lmp)
{
  return new PairGranHookeCohesive(lmp);
}

static Fix *wall_gran_cohesive_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new FixWallGranCohesive(lmp, argc, argv);
}

static Fix *wall_gran_cohesive_region_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new FixWallGranCohesiveRegion(lmp, argc, argv);
}

#if defined(GRANCOH_OMP)
static Pair *gran_hooke_cohesive_omp_creator(LAMMPS *lmp)
{
  return new PairGranHookeCohesiveOMP(lmp);
}
#endif

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  auto register_plugin = (lammpsplugin_regfunc) regfunc;
  lammpsplugin_t plugin;
  plugin.version = LAMMPS_VERSION;
  plugin.style = "pair";
  plugin.name = "gran/hooke/cohesive";
  plugin.info = "cohesive granular friction (Matthey and Hansen 1998) v0.1";
  plugin.author = "gran-hooke-cohesive project";
  plugin.creator.v1 = (lammpsplugin_factory1 *) &gran_hooke_cohesive_creator;
  plugin.handle = handle;
  (*register_plugin)(&plugin, lmp);
#if defined(GRANCOH_OMP)
  plugin.name = "gran/hooke/cohesive/omp";
  plugin.info = "cohesive granular friction (Matthey and Hansen 1998), OpenMP threads, v0.1";
  plugin.creator.v1 = (lammpsplugin_factory1 *) &gran_hooke_cohesive_omp_creator;
  (*register_plugin)(&plugin, lmp);
#endif
  plugin.style = "fix";
  plugin.name = "wall/gran/cohesive";
  plugin.info = "walls with the cohesive granular contact (Matthey and Hansen 1998) v0.1";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &wall_gran_cohesive_creator;
  (*register_plugin)(&plugin, lmp);
  plugin.name = "wall/gran/cohesive/region";
  plugin.info = "region walls with the cohesive granular contact (Matthey and Hansen 1998) v0.1";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &wall_gran_cohesive_region_creator;
  (*register_plugin)(&plugin, lmp);
}
