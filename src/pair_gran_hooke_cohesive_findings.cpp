/* ----------------------------------------------------------------------
   gran/hooke/cohesive plugin for LAMMPS: the reporting of what the force
   loops find (pair_gran_hooke_cohesive_findings.h).

   This software is distributed under the GNU General Public License,
   version 2 (see LICENSE).
------------------------------------------------------------------------- */

#include "pair_gran_hooke_cohesive_findings.h"

#include "error.h"
#include "lammps.h"
#include "neighbor.h"
#include "update.h"

using namespace LAMMPS_NS;
using namespace GranCohesive;

void Findings::report(MPI_Comm world, Error *error, double *maxoverlap)
{
  int me = 0, nprocs = 1;
  MPI_Comm_rank(world, &me);
  MPI_Comm_size(world, &nprocs);
  // the lowest rank with a warning, with an error, and the largest overlap: one collective
  double found[3] = {(double) (warning.empty() ? nprocs : me),
                     (double) (failure.empty() ? nprocs : me), maxoverlap ? -*maxoverlap : 0.0};
  MPI_Allreduce(MPI_IN_PLACE, found, 3, MPI_DOUBLE, MPI_MIN, world);
  if (maxoverlap) *maxoverlap = me == 0 ? -found[2] : 0.0;

  auto from_rank = [&](int root, std::string &text) {
    int n = (int) text.size();
    MPI_Bcast(&n, 1, MPI_INT, root, world);
    text.resize(n);
    MPI_Bcast(&text[0], n, MPI_CHAR, root, world);
    return text;
  };
  if (found[0] < nprocs) {
    const std::string text = from_rank((int) found[0], warning);
    if (me == 0) error->warning(FLERR, text);
    warned = true;
    warning.clear();
  }
  if (found[1] < nprocs) error->all(FLERR, from_rank((int) found[1], failure));
}

bool GranCohesive::is_check_point(LAMMPS *lmp, bool energy_step)
{
  return lmp->neighbor->ago == 0 || energy_step || lmp->update->ntimestep == lmp->update->laststep;
}
