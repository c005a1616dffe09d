/* ----------------------------------------------------------------------
   gran/hooke/cohesive plugin for LAMMPS: fix nve/disc/omp.

   This software is distributed under the GNU General Public License,
   version 2 (see LICENSE).
------------------------------------------------------------------------- */

#include "fix_nve_disc_omp.h"
#include "omp_atom_range.h"

#include "atom.h"
#include "comm.h"

#include "omp_compat.h"

using namespace LAMMPS_NS;

FixNVEDiscOMP::FixNVEDiscOMP(LAMMPS *lmp, int narg, char **arg) : FixNVEDisc(lmp, narg, arg) {}

/* ---------------------------------------------------------------------- */

void FixNVEDiscOMP::initial_integrate(int vflag)
{
  // the dipole update is fix nve/sphere's, on one thread
  if (updates_dipole) return FixNVEDisc::initial_integrate(vflag);
  integrate<true>();
}

void FixNVEDiscOMP::final_integrate()
{
  integrate<false>();
}

/* ----------------------------------------------------------------------
   half a step of v and omega (d omega/dt = torque / (inertia m r^2),
   inertia 0.5 for a disc), and with MOVE the whole step of x
------------------------------------------------------------------------- */

template <bool MOVE> void FixNVEDiscOMP::integrate()
{
  double *const *const x = atom->x;
  double *const *const v = atom->v;
  const double *const *const f = atom->f;
  double *const *const omega = atom->omega;
  const double *const *const torque = atom->torque;
  const double *const radius = atom->radius;
  const double *const rmass = atom->rmass;
  const int *const mask = atom->mask;
  const int nlocal = (igroup == atom->firstgroup) ? atom->nfirst : atom->nlocal;
  const int nall = atom->nlocal + atom->nghost;
  const int nthreads = comm->nthreads;
  const double dtfrotate = dtf / inertia;

#if defined(_OPENMP)
#pragma omp parallel LMP_DEFAULT_NONE
#endif
  {
    const int tid = GranCohesive::thread_id();
    const GranCohesive::AtomRange range(nlocal, nall, nthreads, tid);
    for (int i = range.from; i < range.to; i++) {
      if (!(mask[i] & groupbit)) continue;
      const double dtfm = dtf / rmass[i];
      const double dtirotate = dtfrotate / (radius[i] * radius[i] * rmass[i]);
      for (int d = 0; d < 3; d++) {
        v[i][d] += dtfm * f[i][d];
        if (MOVE) x[i][d] += dtv * v[i][d];
        omega[i][d] += dtirotate * torque[i][d];
      }
    }
  }
}
