/* ----------------------------------------------------------------------
   gran/hooke/cohesive plugin for LAMMPS: fix enforce2d/omp.

   This software is distributed under the GNU General Public License,
   version 2 (see LICENSE).
------------------------------------------------------------------------- */

#include "fix_enforce2d_omp.h"
#include "omp_atom_range.h"

#include "atom.h"
#include "comm.h"

#include "omp_compat.h"

using namespace LAMMPS_NS;

FixEnforce2DOMP::FixEnforce2DOMP(LAMMPS *lmp, int narg, char **arg) : FixEnforce2D(lmp, narg, arg)
{
}

/* ----------------------------------------------------------------------
   what fix enforce2d zeroes: v and f in z, and the x and y components of
   omega, angmom and torque where the atom style has them
------------------------------------------------------------------------- */

void FixEnforce2DOMP::post_force(int /*vflag*/)
{
  double *const *const v = atom->v;
  double *const *const f = atom->f;
  double *const *const omega = atom->omega_flag ? atom->omega : nullptr;
  double *const *const angmom = atom->angmom_flag ? atom->angmom : nullptr;
  double *const *const torque = atom->torque_flag ? atom->torque : nullptr;
  const int *const mask = atom->mask;
  const int nlocal = (igroup == atom->firstgroup) ? atom->nfirst : atom->nlocal;
  const int nall = atom->nlocal + atom->nghost;
  const int nthreads = comm->nthreads;

#if defined(_OPENMP)
#pragma omp parallel LMP_DEFAULT_NONE
#endif
  {
    const int tid = GranCohesive::thread_id();
    const GranCohesive::AtomRange range(nlocal, nall, nthreads, tid);
    for (int i = range.from; i < range.to; i++) {
      if (!(mask[i] & groupbit)) continue;
      v[i][2] = 0.0;
      f[i][2] = 0.0;
      if (omega) omega[i][0] = omega[i][1] = 0.0;
      if (angmom) angmom[i][0] = angmom[i][1] = 0.0;
      if (torque) torque[i][0] = torque[i][1] = 0.0;
    }
  }
}
