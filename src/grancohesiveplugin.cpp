/* Plugin entry point: `plugin load grancohesiveplugin.so` registers
   pair_style gran/hooke/cohesive. */

#include "lammpsplugin.h"
#include "version.h"

#include "pair_gran_hooke_cohesive.h"

using namespace LAMMPS_NS;

static Pair *gran_hooke_cohesive_creator(LAMMPS *lmp)
{
  return new PairGranHookeCohesive(lmp);
}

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
}
