/* ----------------------------------------------------------------------
   gran/hooke/cohesive plugin for LAMMPS: fix nve/disc.

   This software is distributed under the GNU General Public License,
   version 2 (see LICENSE).
------------------------------------------------------------------------- */

#include "fix_nve_disc.h"

#include "domain.h"
#include "error.h"
#include "lammps.h"

#include <cstring>
#include <vector>

using namespace LAMMPS_NS;

namespace {
// fix nve/sphere's arguments with disc added, checked for a 2d box first, so that the error
// names this style
std::vector<char *> with_disc(LAMMPS *lmp, int narg, char **arg)
{
  if (lmp->domain->dimension != 2)
    lmp->error->all(FLERR, "Fix {} needs a 2d simulation (dimension 2): it integrates discs",
                    narg > 2 ? arg[2] : "nve/disc");
  std::vector<char *> args(arg, arg + narg);
  for (int i = 3; i < narg; i++)
    if (strcmp(arg[i], "disc") == 0)
      lmp->error->all(FLERR, "Fix {}: the disc keyword is implied; leave it out", arg[2]);
  args.push_back(const_cast<char *>("disc"));
  return args;
}

bool has_update(int narg, char **arg)
{
  for (int i = 3; i < narg; i++)
    if (strcmp(arg[i], "update") == 0) return true;
  return false;
}
}    // namespace

FixNVEDisc::FixNVEDisc(LAMMPS *lmp, int narg, char **arg) :
    FixNVESphere(lmp, narg + 1, with_disc(lmp, narg, arg).data()),
    updates_dipole(has_update(narg, arg))
{
}
