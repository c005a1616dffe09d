/* ----------------------------------------------------------------------
   gran/hooke/cohesive plugin for LAMMPS: fix wall/gran/cohesive/region.

   The surfaces of a LAMMPS region meet each particle of the group with
   the force law of pair_style gran/hooke/cohesive, through the contact of
   fix wall/gran/cohesive (FixWallGranCohesive::contact()): the wall is
   partner j with radius 0 at the surface point, moving with the region.
   Region::surface() is asked for every surface point closer to the
   particle's centre than R_i + range, so contacts in the gap up to range
   are found, one per surface (a particle in the corner of a block meets
   three); the velocity of the point comes from Region::velocity_contact()
   (the region's move, rotate and variable shape, by differences over one
   step, as for fix wall/gran/region).

   This software is distributed under the GNU General Public License,
   version 2 (see LICENSE).
------------------------------------------------------------------------- */

#include "fix_wall_gran_cohesive_region.h"

#include "pair_gran_hooke_cohesive_coeffs.h"
#include "pair_gran_hooke_cohesive_law.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "region.h"
#include "update.h"

#include <cmath>
#include <cstring>
#include <vector>

using namespace LAMMPS_NS;

// the global restart record: this tag, the layout's number, the number of regions (the region
// and, depth first, its sub-regions), for each its motion at the step written (MOTION values),
// then the region's own restart string (Region::write_restart(): id, style, sub-regions and the
// displacement and angle of the step before).  A record of another layout is an error; one of
// another region is a warning, and the region's motion starts anew (as fix wall/gran/region).
static constexpr double RESTART_TAG = 0x57474352;    // "WGCR"
static constexpr double RESTART_LAYOUT = 1;
static constexpr int HEADER = 3;
// v (3), omega (3), rpoint (3), rprev, xcenter (3), the step of the velocity
static constexpr int MOTION = 14;
// a contact whose separation leaves the xy plane by more than this share of its length (in 2d)
static constexpr double PLANAR_TOL = 1.0e-10;

// the region and its sub-regions, depth first
static void regions_of(Region *r, std::vector<Region *> &out)
{
  out.push_back(r);
  if (r->reglist)
    for (int k = 0; k < r->nregion; k++) regions_of(r->reglist[k], out);
}

/* ---------------------------------------------------------------------- */

FixWallGranCohesiveRegion::FixWallGranCohesiveRegion(LAMMPS *lmp, int narg, char **arg) :
    FixWallGranCohesive(lmp, narg, arg, Derived{}), region(nullptr), motion_reset(0)
{
  const std::string me = name();
  auto is_region = [](const char *word) {
    return strcmp(word, "region") == 0;
  };
  int iarg = parse_coefficients(narg, arg, 3, is_region, "then region ID");
  if (iarg >= narg) error->all(FLERR, "{}: needs the keyword region and a region ID", me);
  if (iarg + 1 >= narg) error->all(FLERR, "{}: region needs a region ID", me);
  idregion = arg[iarg + 1];
  region = domain->get_region_by_id(idregion);
  if (!region) error->all(FLERR, "{}: region {} does not exist", me, idregion);
  check_region(region);
  iarg += 2;

  while (iarg < narg) {
    const std::string word = arg[iarg];
    if (int next = common_keyword(narg, arg, iarg); next > iarg) {
      iarg = next;
    } else if (word == "wiggle" || word == "shear") {
      error->all(FLERR,
                 "{}: keyword {} is for fix wall/gran/cohesive: move or rotate region {} instead "
                 "(region keywords move, rotate)",
                 me, word, idregion);
    } else if (GranCohesive::coefficient_index(word) >= 0) {
      error->all(FLERR, "{}: coefficient {} must come before the keyword region", me, word);
    } else if (word == "region") {
      error->all(FLERR, "{}: one region per fix: region {} after region {} (use a second fix)", me,
                 iarg + 1 < narg ? arg[iarg + 1] : "", idregion);
    } else {
      error->all(FLERR, "{}: unknown keyword {} (expected contacts or overlap/warn)", me, word);
    }
  }
  set_outputs();
}

/* ----------------------------------------------------------------------
   a region whose surfaces can be met: one that lists contacts
------------------------------------------------------------------------- */

void FixWallGranCohesiveRegion::check_region(Region *r)
{
  if (r->cmax <= 0 || !r->contact)
    error->all(FLERR,
               "{}: region {} (style {}) lists no surface contacts: it cannot be a granular wall",
               name(), idregion, r->style);
}

/* ---------------------------------------------------------------------- */

void FixWallGranCohesiveRegion::init()
{
  FixWallGranCohesive::init();

  // the region may have been deleted and defined again since the last run
  Region *now = domain->get_region_by_id(idregion);
  if (!now) error->all(FLERR, "{}: region {} does not exist", name(), idregion);
  if (now != region) {
    check_region(now);
    region = now;
    if (comm->me == 0)
      error->warning(FLERR,
                     "{} {}: region {} was defined again since the last run: its motion "
                     "starts anew",
                     name(), id, idregion);
    region->reset_vel();
  }
  if (motion_reset) {
    if (comm->me == 0)
      error->warning(FLERR,
                     "{} {}: region {} does not match the restart file (id, style or "
                     "sub-regions): its motion starts anew",
                     name(), id, idregion);
    region->reset_vel();
    motion_reset = 0;
  }
}

/* ----------------------------------------------------------------------
   the region's motion at this step, then the contacts with the terms that
   are on
------------------------------------------------------------------------- */

void FixWallGranCohesiveRegion::post_force(int /*vflag*/)
{
  const int dynamic = region->dynamic_check();
  if (dynamic) {
    region->prematch();
    region->set_velocity();    // once per step, whichever fix asks first
  }

  for (int k = 0; k < NSTATS; k++) stats[k] = 0.0;
  reduced = 0;
  if (peratom_flag) clear_contacts();

  if (domain->dimension == 2) {
    if (friction_on)
      dashpot_on ? surfaces<1, 1, 1>(dynamic) : surfaces<0, 1, 1>(dynamic);
    else
      dashpot_on ? surfaces<1, 0, 1>(dynamic) : surfaces<0, 0, 1>(dynamic);
  } else {
    if (friction_on)
      dashpot_on ? surfaces<1, 1, 0>(dynamic) : surfaces<0, 1, 0>(dynamic);
    else
      dashpot_on ? surfaces<1, 0, 0>(dynamic) : surfaces<0, 0, 0>(dynamic);
  }
  check_point();
}

/* ----------------------------------------------------------------------
   every atom of the group on the region's side (Region::match(): inside
   for side in, outside for side out) and every surface point of the region
   within R_i + range of its centre
------------------------------------------------------------------------- */

template <int DASHPOT, int FRICTION, int PLANAR>
void FixWallGranCohesiveRegion::surfaces(int dynamic)
{
  double **x = atom->x;
  const double *radius = atom->radius;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const double range = param.range;

  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    if (!region->match(x[i][0], x[i][1], x[i][2])) continue;
    const double reach = GranCohesive::contact_reach<1>(radius[i], range);
    const int nc = region->surface(x[i][0], x[i][1], x[i][2], reach);
    for (int ic = 0; ic < nc; ic++) {
      const Region::Contact &rc = region->contact[ic];
      if (!(rc.r < reach)) continue;
      if (!(rc.r > 0.0)) {
        no_normal(i, "on a surface of region " + idregion);
        continue;
      }
      const double del[3] = {rc.delx, rc.dely, rc.delz};
      double vw[3] = {0.0, 0.0, 0.0};
      if (dynamic) region->velocity_contact(vw, x[i], ic);
      if (PLANAR && (std::fabs(del[2]) > PLANAR_TOL * rc.r || vw[2] != 0.0)) {
        findings.error([&] {
          return fmt::format(
              "{}: in 2d, atom {} meets a surface of region {} {} at step {}: give the region "
              "INF z bounds (or z bounds beyond the atoms' reach) and move and rotate it in "
              "the xy plane only",
              name(), atom->tag[i], idregion,
              vw[2] != 0.0 ? "that moves along z" : "facing along z", update->ntimestep);
        });
        continue;
      }
      // the distance the region measured (|del| of a rotated region differs by round-off)
      contact<DASHPOT, FRICTION, PLANAR>(i, del, rc.r * rc.r, vw);
    }
  }
}

/* ----------------------------------------------------------------------
   the motion of the region: the displacement and angle of the step before
   (the region's own record, as fix wall/gran/region writes it) and the
   velocities of this step, so that a continued run sees the wall move as the
   uninterrupted one does, from its first force computation on
------------------------------------------------------------------------- */

void FixWallGranCohesiveRegion::write_restart(FILE *fp)
{
  if (comm->me != 0) return;
  std::vector<Region *> all;
  regions_of(region, all);
  std::vector<double> list = {RESTART_TAG, RESTART_LAYOUT, (double) all.size()};
  for (Region *r : all) {
    for (int k = 0; k < 3; k++) list.push_back(r->v[k]);
    for (int k = 0; k < 3; k++) list.push_back(r->omega[k]);
    for (int k = 0; k < 3; k++) list.push_back(r->rpoint[k]);
    list.push_back(r->rprev);
    for (int k = 0; k < 3; k++) list.push_back(r->xcenter[k]);
    list.push_back((double) r->vel_timestep);
  }
  int size = (int) (list.size() * sizeof(double));
  region->length_restart_string(size);
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(list.data(), sizeof(double), list.size(), fp);
  region->write_restart(fp);
}

/* ---------------------------------------------------------------------- */

void FixWallGranCohesiveRegion::restart(char *buf)
{
  const auto *list = (const double *) buf;
  if (list[0] != RESTART_TAG || list[1] != RESTART_LAYOUT)
    error->all(FLERR,
               "{}: the restart file holds a state of another layout (tag {} layout {}, expected "
               "{} layout {})",
               name(), list[0], list[1], RESTART_TAG, RESTART_LAYOUT);
  std::vector<Region *> all;
  regions_of(region, all);
  const int nstored = (int) list[2];
  int n = (int) ((HEADER + nstored * MOTION) * sizeof(double));
  if (nstored != (int) all.size() || !region->restart(buf, n)) {
    motion_reset = 1;
    return;
  }
  const double *m = list + HEADER;
  for (Region *r : all) {
    for (int k = 0; k < 3; k++) r->v[k] = m[k];
    for (int k = 0; k < 3; k++) r->omega[k] = m[3 + k];
    for (int k = 0; k < 3; k++) r->rpoint[k] = m[6 + k];
    r->rprev = m[9];
    for (int k = 0; k < 3; k++) r->xcenter[k] = m[10 + k];
    r->vel_timestep = (int) m[13];
    m += MOTION;
  }
}
