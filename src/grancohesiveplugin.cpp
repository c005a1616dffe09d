/* ----------------------------------------------------------------------
   gran/hooke/cohesive plugin for LAMMPS: the entry point.
   `plugin load grancohesiveplugin.so` registers pair_style gran/hooke/cohesive,
   where LAMMPS has the OPENMP package gran/hooke/cohesive/omp, and
   fix wall/gran/cohesive and fix wall/gran/cohesive/region, and fix nve/disc
   (with nve/disc/omp and enforce2d/omp, threaded versions for 2d decks).

   This software is distributed under the GNU General Public License,
   version 2 (see LICENSE).
------------------------------------------------------------------------- */

#include "lammpsplugin.h"
#include "version.h"

#include "fix_nve_disc.h"
#include "fix_wall_gran_cohesive.h"
#include "fix_wall_gran_cohesive_region.h"
#include "pair_gran_hooke_cohesive.h"
#if defined(GRANCOH_OMP)
#include "fix_enforce2d_omp.h"
#include "fix_nve_disc_omp.h"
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

static Fix *nve_disc_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new FixNVEDisc(lmp, argc, argv);
}

#if defined(GRANCOH_OMP)
static Pair *gran_hooke_cohesive_omp_creator(LAMMPS *lmp)
{
  return new PairGranHookeCohesiveOMP(lmp);
}

static Fix *nve_disc_omp_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new FixNVEDiscOMP(lmp, argc, argv);
}

static Fix *enforce2d_omp_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new FixEnforce2DOMP(lmp, argc, argv);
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
  plugin.name = "nve/disc";
  plugin.info = "fix nve/sphere disc, with a threaded version under -sf omp, v0.1";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &nve_disc_creator;
  (*register_plugin)(&plugin, lmp);
#if defined(GRANCOH_OMP)
  plugin.name = "nve/disc/omp";
  plugin.info = "fix nve/sphere disc with OpenMP threads v0.1";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &nve_disc_omp_creator;
  (*register_plugin)(&plugin, lmp);
  plugin.name = "enforce2d/omp";
  plugin.info = "fix enforce2d with OpenMP threads v0.1";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &enforce2d_omp_creator;
  (*register_plugin)(&plugin, lmp);
#endif
}
