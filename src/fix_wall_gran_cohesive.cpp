/* ----------------------------------------------------------------------
   gran/hooke/cohesive plugin for LAMMPS: fix wall/gran/cohesive.

   A plane or z cylinder wall meets each particle of the group with the
   force law of pair_style gran/hooke/cohesive, written once in
   pair_gran_hooke_cohesive_law.h: the wall is the partner j with radius 0,
   the wall's velocity and no spin.  So the gap is the distance to the wall
   less R_i, the attraction reaches `range` beyond contact, and the torque
   acts about the middle of the overlap or gap (lever R_i + gap/2).
   The geometry, the wiggle and the shear are those of fix wall/gran.

   This software is distributed under the GNU General Public License,
   version 2 (see LICENSE).
------------------------------------------------------------------------- */

#include "fix_wall_gran_cohesive.h"

#include "pair_gran_hooke_cohesive_coeffs.h"
#include "pair_gran_hooke_cohesive_law.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "math_const.h"
#include "memory.h"
#include "respa.h"
#include "update.h"

#include <cmath>
#include <cstring>
#include <string>

using namespace LAMMPS_NS;
using namespace FixConst;

static constexpr double BIG = 1.0e20;    // a NULL plane, as in fix wall/gran
// the global restart record: this tag, the layout's number, then the time origin of the
// wiggle; a record of another layout is an error, not numbers read out of place
static constexpr double RESTART_TAG = 0x57474353;    // "WGCS"
static constexpr double RESTART_LAYOUT = 1;
static constexpr int RESTART_SIZE = 3;
static const char *const AXES = "xyz";

/* ---------------------------------------------------------------------- */

FixWallGranCohesive::FixWallGranCohesive(LAMMPS *lmp, int narg, char **arg) :
    FixWallGranCohesive(lmp, narg, arg, Derived{})
{
  const std::string me = name();
  auto number = [&](const std::string &what, int i) {
    return number_of(what, narg, arg, i);
  };
  auto is_wallstyle = [](const char *word) {
    return strcmp(word, "xplane") == 0 || strcmp(word, "yplane") == 0 ||
        strcmp(word, "zplane") == 0 || strcmp(word, "zcylinder") == 0;
  };
  int iarg = parse_coefficients(narg, arg, 3, is_wallstyle,
                                "then a wallstyle xplane, yplane, zplane or zcylinder");

  // the wall
  const int dim = domain->dimension;
  if (iarg >= narg)
    error->all(FLERR, "{}: needs a wallstyle (xplane, yplane, zplane or zcylinder)", me);
  const std::string style_word = arg[iarg];
  if (style_word == "zcylinder") {
    wallstyle = ZCYLINDER;
    cylradius = number("zcylinder radius", iarg + 1);
    if (!(cylradius > 0.0))
      error->all(FLERR, "{}: zcylinder radius must be > 0, got {}", me, arg[iarg + 1]);
    if (domain->xperiodic || domain->yperiodic)
      error->all(FLERR, "{}: zcylinder needs non-periodic x and y boundaries (x {}, y {})", me,
                 domain->xperiodic ? "periodic" : "non-periodic",
                 domain->yperiodic ? "periodic" : "non-periodic");
    iarg += 2;
  } else {
    wallstyle = style_word == "xplane" ? XPLANE : (style_word == "yplane" ? YPLANE : ZPLANE);
    if (wallstyle == ZPLANE && dim == 2)
      error->all(FLERR, "{}: zplane is a z wall, and the simulation is 2d", me);
    if (domain->periodicity[wallstyle])
      error->all(FLERR, "{}: {} is a wall along {}, a periodic dimension", me, style_word,
                 AXES[wallstyle]);
    if (iarg + 2 >= narg)
      error->all(FLERR, "{}: {} needs lo and hi (NULL for none)", me, style_word);
    if (strcmp(arg[iarg + 1], "NULL") != 0) lo = number(style_word + " lo", iarg + 1);
    if (strcmp(arg[iarg + 2], "NULL") != 0) hi = number(style_word + " hi", iarg + 2);
    if (lo == -BIG && hi == BIG)
      error->all(FLERR, "{}: {} NULL NULL is no wall: give lo, hi or both", me, style_word);
    if (lo != -BIG && hi != BIG && !(lo < hi))
      error->all(FLERR, "{}: {} lo {} must be below hi {}", me, style_word, arg[iarg + 1],
                 arg[iarg + 2]);
    iarg += 3;
  }

  // the motion of the wall, and the per-atom output
  auto direction = [&](const std::string &keyword, int i) {
    if (i >= narg) error->all(FLERR, "{}: {} needs a dimension x, y or z", me, keyword);
    const std::string d = arg[i];
    if (d != "x" && d != "y" && d != "z")
      error->all(FLERR, "{}: {} dimension must be x, y or z, got {}", me, keyword, d);
    if (d == "z" && dim == 2) error->all(FLERR, "{}: {} along z in a 2d simulation", me, keyword);
    return d == "x" ? 0 : (d == "y" ? 1 : 2);
  };
  while (iarg < narg) {
    const std::string word = arg[iarg];
    if (word == "wiggle") {
      if (wiggle) error->all(FLERR, "{}: keyword wiggle given twice", me);
      axis = direction(word, iarg + 1);
      amplitude = number("wiggle amplitude", iarg + 2);
      period = number("wiggle period", iarg + 3);
      if (!(period > 0.0))
        error->all(FLERR, "{}: wiggle period must be > 0, got {}", me, arg[iarg + 3]);
      wiggle = 1;
      iarg += 4;
    } else if (word == "shear") {
      if (wshear) error->all(FLERR, "{}: keyword shear given twice", me);
      axis = direction(word, iarg + 1);
      vshear = number("shear velocity", iarg + 2);
      wshear = 1;
      iarg += 3;
    } else if (int next = common_keyword(narg, arg, iarg); next > iarg) {
      iarg = next;
    } else if (GranCohesive::coefficient_index(word) >= 0) {
      error->all(FLERR, "{}: coefficient {} must come before the wallstyle {}", me, word,
                 style_word);
    } else if (is_wallstyle(word.c_str())) {
      error->all(FLERR, "{}: one wallstyle per fix: {} after {} (use a second fix)", me, word,
                 style_word);
    } else {
      error->all(FLERR, "{}: unknown keyword {} (expected wiggle, shear, contacts or overlap/warn)",
                 me, word);
    }
  }
  if (wiggle && wshear) error->all(FLERR, "{}: cannot both wiggle and shear the wall", me);
  if (wiggle && wallstyle == ZCYLINDER && axis != 2)
    error->all(FLERR, "{}: a zcylinder wiggles along z only, not {}", me, AXES[axis]);
  if (wshear && wallstyle != ZCYLINDER && axis == wallstyle)
    error->all(FLERR, "{}: shear {} is normal to the {} wall: it must lie in the wall's plane", me,
               AXES[axis], style_word);
  if (wiggle) wiggle_omega = 2.0 * MathConst::MY_PI / period;

  set_outputs();
}

/* ----------------------------------------------------------------------
   the checks of the atom style, for every style of this family
------------------------------------------------------------------------- */

FixWallGranCohesive::FixWallGranCohesive(LAMMPS *lmp, int narg, char **arg, Derived) :
    Fix(lmp, narg, arg), wallstyle(-1), lo(-BIG), hi(BIG), cylradius(0.0), wiggle(0), wshear(0),
    axis(0), amplitude(0.0), period(0.0), wiggle_omega(0.0), vshear(0.0), time_origin(0), dt(0.0),
    nlevels_respa(0), dashpot_on(0), friction_on(0), reduced(0), natoms_checked(-1),
    overlap_warn(GranCohesive::OVERLAP_WARN), grow_callback(0)
{
  if (!atom->radius_flag) error->all(FLERR, "{} requires atom attribute radius", name());
}

std::string FixWallGranCohesive::name() const
{
  return std::string("Fix ") + style;
}

/* ----------------------------------------------------------------------
   a number given for `what` at arg[iarg] (keyword and value named when it is not one)
------------------------------------------------------------------------- */

double FixWallGranCohesive::number_of(const std::string &what, int narg, char **arg, int iarg)
{
  if (iarg >= narg) error->all(FLERR, "{}: {} needs a value", name(), what);
  if (!utils::is_double(arg[iarg]))
    error->all(FLERR, "{}: {} value {} is not a number", name(), what, arg[iarg]);
  return utils::numeric(FLERR, arg[iarg], false, lmp);
}

/* ----------------------------------------------------------------------
   the coefficients from arg[iarg] on, in any order, through the table of the
   pair style, up to the word `stop` accepts; returns the index of that word
------------------------------------------------------------------------- */

int FixWallGranCohesive::parse_coefficients(int narg, char **arg, int iarg,
                                            bool (*stop)(const char *), const char *then)
{
  using namespace GranCohesive;
  const std::string me = name();
  double value[NCOEFFS] = {0.0};
  bool given[NCOEFFS] = {false};
  while (iarg < narg && !stop(arg[iarg])) {
    const int k = coefficient_index(arg[iarg]);
    if (k < 0)
      error->all(FLERR, "{}: unknown keyword {} (expected kn, gamman, range, gammas or mu, {})", me,
                 arg[iarg], then);
    if (given[k]) error->all(FLERR, "{}: keyword {} given twice", me, arg[iarg]);
    value[k] = number_of(arg[iarg], narg, arg, iarg + 1);
    const char *bound = bound_broken(k, value[k]);
    if (*bound) error->all(FLERR, "{}: {} must be {}, got {}", me, arg[iarg], bound, arg[iarg + 1]);
    given[k] = true;
    iarg += 2;
  }
  for (int k = 0; k < NCOEFFS; k++)    // the coefficients that must be > 0 must be given
    if (COEFFICIENTS[k].positive && !given[k])
      error->all(FLERR, "{}: requires keyword {}", me, COEFFICIENTS[k].keyword);
  for (int k = 0; k < NCOEFFS; k++) param.*(COEFFICIENTS[k].member) = value[k];
  dashpot_on = param.gamman > 0.0;
  friction_on = param.gammas > 0.0 && param.mu > 0.0;
  if ((param.gammas > 0.0) != (param.mu > 0.0) && comm->me == 0)
    error->warning(FLERR,
                   "{}: shear friction needs both gammas and mu; with gammas {} and mu {} "
                   "the wall has none",
                   me, param.gammas, param.mu);
  if (friction_on && (!atom->omega_flag || !atom->torque_flag))
    error->all(FLERR,
               "{}: shear friction (gammas and mu) requires atom attributes omega and torque", me);
  return iarg;
}

/* ----------------------------------------------------------------------
   the keywords of every style of this family, after its geometry:
   contacts, overlap/warn fraction; returns the index after the keyword, or
   iarg when arg[iarg] is neither
------------------------------------------------------------------------- */

int FixWallGranCohesive::common_keyword(int narg, char **arg, int iarg)
{
  const std::string word = arg[iarg];
  if (word == "contacts") {
    peratom_flag = 1;
    return iarg + 1;
  }
  if (word == "overlap/warn") {
    overlap_warn = number_of(word, narg, arg, iarg + 1);
    if (!(overlap_warn > 0.0))
      error->all(FLERR, "{}: overlap/warn must be > 0, got {}", name(), arg[iarg + 1]);
    return iarg + 2;
  }
  return iarg;
}

/* ----------------------------------------------------------------------
   the global and per-atom outputs, once the arguments are parsed
------------------------------------------------------------------------- */

void FixWallGranCohesive::set_outputs()
{
  scalar_flag = 1;
  vector_flag = 1;
  size_vector = NSTATS;
  global_freq = 1;
  extscalar = 1;
  extvector = 1;
  energy_global_flag = 1;
  restart_global = 1;
  dynamic_group_allow = 1;
  for (int k = 0; k < NSTATS; k++) stats[k] = stats_all[k] = 0.0;
  reduced = 1;

  if (peratom_flag) {
    size_peratom_cols = NCOLS;
    peratom_freq = 1;
    create_attribute = 1;
    FixWallGranCohesive::grow_arrays(atom->nmax);
    atom->add_callback(Atom::GROW);
    grow_callback = 1;
    clear_contacts();
  }

  time_origin = update->ntimestep;
}

/* ---------------------------------------------------------------------- */

FixWallGranCohesive::~FixWallGranCohesive()
{
  if (copymode) return;
  // (a constructor stopped by an error before set_outputs() registered nothing)
  if (grow_callback) atom->delete_callback(id, Atom::GROW);
  memory->destroy(array_atom);
}

/* ---------------------------------------------------------------------- */

int FixWallGranCohesive::setmask()
{
  int mask = 0;
  mask |= POST_FORCE;
  mask |= POST_FORCE_RESPA;
  return mask;
}

/* ---------------------------------------------------------------------- */

void FixWallGranCohesive::init()
{
  dt = update->dt;
  if (utils::strmatch(update->integrate_style, "^respa"))
    nlevels_respa = (dynamic_cast<Respa *>(update->integrate))->nlevels;
  findings.reset();
  check_timestep();
}

/* ----------------------------------------------------------------------
   at a check point (the same step on every rank, as the pair style's):
   the timestep checked again when atoms arrived or left (fix pour, fix
   deposit, delete_atoms), then what any rank's contacts found written
------------------------------------------------------------------------- */

void FixWallGranCohesive::check_point()
{
  if (!GranCohesive::is_check_point(lmp, update->eflag_global == update->ntimestep)) return;
  if (atom->natoms != natoms_checked) check_timestep();
  findings.report(world, error);
}

// a contact without a normal: left out, and an error at the check point
void FixWallGranCohesive::no_normal(int i, const std::string &where)
{
  findings.error([&] {
    const double *xi = atom->x[i];
    return fmt::format("{} {}: atom {} has its centre {} at step {} (at {:.8g} {:.8g} {:.8g}): "
                       "no normal",
                       name(), id, atom->tag[i], where, update->ntimestep, xi[0], xi[1], xi[2]);
  });
}

/* ----------------------------------------------------------------------
   warn when dt resolves the wall contact of the lightest atom of the group
   poorly, with the bounds of the pair style: the undamped period
   2 pi sqrt(m / (kn ftm2v)) (the wall's mass is infinite: m_eff = m) above
   DT_WARN, the relaxation times m / (gamman ftm2v) and m / (gammas ftm2v)
   above 1.  Checked when each run starts; each bound warns when dt
   crosses it, not on every run.
------------------------------------------------------------------------- */

void FixWallGranCohesive::check_timestep()
{
  using namespace GranCohesive;
  double mass = BIG;
  const int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++)
    if (mask[i] & groupbit)
      mass = MIN(mass, atom->rmass_flag ? atom->rmass[i] : atom->mass[atom->type[i]]);
  double lightest = BIG;
  MPI_Allreduce(&mass, &lightest, 1, MPI_DOUBLE, MPI_MIN, world);
  natoms_checked = atom->natoms;
  if (comm->me != 0 || lightest >= BIG) return;
  const double step = update->dt;
  double times[NDTCHECKS];    // the wall's mass is infinite: m_eff = m
  contact_times(lightest, param.kn, dashpot_on ? param.gamman : 0.0,
                friction_on ? param.gammas : 0.0, force->ftm2v, times);
  if (dt_warnings.crossed(DT_PERIOD, step / times[DT_PERIOD]))
    error->warning(FLERR,
                   "{} {}: timestep {} is {:.3g} of the wall contact's period "
                   "{:.4g} (kn {}, lightest mass {}); keep it below {} of the period for accuracy",
                   name(), id, step, step / times[DT_PERIOD], times[DT_PERIOD], param.kn, lightest,
                   DT_WARN);
  for (int c : {DT_GAMMAN, DT_GAMMAS}) {
    const bool dashpot = c == DT_GAMMAN;
    if (times[c] > 0.0 && dt_warnings.crossed(c, step / times[c]))
      error->warning(FLERR,
                     "{} {}: timestep {} exceeds the relaxation time m/{} = "
                     "{:.4g} of the lightest atom (mass {}): the wall's {} is integrated unstably",
                     name(), id, step, dashpot ? "gamman" : "gammas", times[c], lightest,
                     dashpot ? "dashpot" : "shear friction");
  }
}

/* ---------------------------------------------------------------------- */

void FixWallGranCohesive::setup(int vflag)
{
  if (utils::strmatch(update->integrate_style, "^verlet"))
    post_force(vflag);
  else {
    auto *respa = dynamic_cast<Respa *>(update->integrate);
    respa->copy_flevel_f(nlevels_respa - 1);
    post_force_respa(vflag, nlevels_respa - 1, 0);
    respa->copy_f_flevel(nlevels_respa - 1);
  }
}

/* ---------------------------------------------------------------------- */

void FixWallGranCohesive::reset_dt()
{
  dt = update->dt;
}

/* ----------------------------------------------------------------------
   the position and velocity of the wall at this step (as fix wall/gran),
   then the contacts with the terms that are on
------------------------------------------------------------------------- */

void FixWallGranCohesive::post_force(int /*vflag*/)
{
  double wlo = lo, whi = hi;
  double vwall[3] = {0.0, 0.0, 0.0};
  if (wiggle) {
    const double phase = wiggle_omega * (update->ntimestep - time_origin) * dt;
    if (wallstyle == axis) {
      wlo = lo + amplitude - amplitude * std::cos(phase);
      whi = hi + amplitude - amplitude * std::cos(phase);
    }
    vwall[axis] = amplitude * wiggle_omega * std::sin(phase);
  } else if (wshear && !(wallstyle == ZCYLINDER && axis != 2)) {
    vwall[axis] = vshear;    // a zcylinder sheared along x or y spins: per atom, in walls()
  }

  for (int k = 0; k < NSTATS; k++) stats[k] = 0.0;
  reduced = 0;
  if (peratom_flag) clear_contacts();

  const int planar = domain->dimension == 2;
  if (planar) {
    if (friction_on)
      dashpot_on ? walls<1, 1, 1>(wlo, whi, vwall) : walls<0, 1, 1>(wlo, whi, vwall);
    else
      dashpot_on ? walls<1, 0, 1>(wlo, whi, vwall) : walls<0, 0, 1>(wlo, whi, vwall);
  } else {
    if (friction_on)
      dashpot_on ? walls<1, 1, 0>(wlo, whi, vwall) : walls<0, 1, 0>(wlo, whi, vwall);
    else
      dashpot_on ? walls<1, 0, 0>(wlo, whi, vwall) : walls<0, 0, 0>(wlo, whi, vwall);
  }
  check_point();
}

/* ----------------------------------------------------------------------
   every atom of the group within reach of the wall: gap < range
------------------------------------------------------------------------- */

template <int DASHPOT, int FRICTION, int PLANAR>
void FixWallGranCohesive::walls(double wlo, double whi, const double vwall[3])
{
  double **x = atom->x;
  const double *radius = atom->radius;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const double range = param.range;
  const int spin = wshear && wallstyle == ZCYLINDER && axis != 2;

  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double radi = radius[i], reach = GranCohesive::contact_reach<1>(radi, range);

    // del: from the nearest point of the wall to the atom
    double del[3] = {0.0, 0.0, 0.0};
    double vw[3] = {vwall[0], vwall[1], vwall[2]};
    if (wallstyle == ZCYLINDER) {
      const double delxy = std::sqrt(x[i][0] * x[i][0] + x[i][1] * x[i][1]);
      const double delr = cylradius - delxy;
      if (delxy == 0.0) {    // on the axis: no normal, and only a cylinder within reach cares
        if (cylradius < reach) no_normal(i, "on the axis of the zcylinder");
        continue;
      }
      del[0] = -delr / delxy * x[i][0];
      del[1] = -delr / delxy * x[i][1];
      if (spin) {    // the surface moves at vshear about the z axis, clockwise for vshear > 0
        vw[0] = vshear * x[i][1] / delxy;
        vw[1] = -vshear * x[i][0] / delxy;
        vw[2] = 0.0;
      }
    } else {
      const double del1 = x[i][wallstyle] - wlo, del2 = whi - x[i][wallstyle];
      del[wallstyle] = del1 < del2 ? del1 : -del2;
    }
    const double rsq = PLANAR ? del[0] * del[0] + del[1] * del[1]
                              : del[0] * del[0] + del[1] * del[1] + del[2] * del[2];
    if (!(rsq < reach * reach)) continue;
    if (rsq == 0.0) {
      no_normal(i, "on the wall");
      continue;
    }
    contact<DASHPOT, FRICTION, PLANAR>(i, del, rsq, vw);
  }
}

/* ----------------------------------------------------------------------
   one contact of atom i with a wall point at x_i - del, moving at vwall:
   the wall is partner j with radius 0, velocity vwall and no spin
------------------------------------------------------------------------- */

template <int DASHPOT, int FRICTION, int PLANAR>
void FixWallGranCohesive::contact(int i, const double del[3], double rsq, const double vwall[3])
{
  using namespace GranCohesive;
  double **x = atom->x;
  double **f = atom->f;
  double **torque = atom->torque;
  const auto *v = (const Vec3 *) (atom->v ? atom->v[0] : nullptr);
  const auto *omega = (const Vec3 *) (atom->omega ? atom->omega[0] : nullptr);
  const LaneCoeffs<S> c{{param.kn}, {param.gamman}, {param.gammas}, {param.mu}};
  const double range = param.range, radi = atom->radius[i];

  const Vec3 vpair[2] = {v ? v[i] : Vec3{0.0, 0.0, 0.0}, {vwall[0], vwall[1], vwall[2]}};
  const Vec3 wpair[2] = {omega ? omega[i] : Vec3{0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}};
  const int ia = 0, ja = 1;
  const S d[3] = {{del[0]}, {del[1]}, {del[2]}}, ri{radi}, rj{0.0};
  S dv[3], w[3];
  motion<S, DASHPOT, FRICTION, PLANAR>(vpair, wpair, &ia, &ja, ri, rj, dv, w);
  const Contact<S, DASHPOT, FRICTION, PLANAR> ct(d, {rsq}, ri, rj, c, dv, w);
  const double gap = ct.gap.m;
  if (gap < -overlap_warn * radi)
    findings.overlap([&] {
      return fmt::format("{} {}: overlap {:.6g} of atom {} with the wall exceeds overlap/warn {} "
                         "of its radius {:.6g} at step {} near ({:.6g} {:.6g} {:.6g}); the load "
                         "is more than the wall's spring carries or dt is too large",
                         name(), id, -gap, atom->tag[i], overlap_warn, radi, update->ntimestep,
                         x[i][0], x[i][1], x[i][2]);
    });
  const double fw[3] = {ct.f[0].m, ct.f[1].m, PLANAR ? 0.0 : ct.f[2].m};

  f[i][0] += fw[0];
  f[i][1] += fw[1];
  if (!PLANAR) f[i][2] += fw[2];
  if (FRICTION) {
    if (!PLANAR) {
      torque[i][0] -= ct.ti[0].m;
      torque[i][1] -= ct.ti[1].m;
    }
    torque[i][2] -= ct.ti[2].m;
  }

  stats[FX] -= fw[0];
  stats[FY] -= fw[1];
  stats[FZ] -= fw[2];
  stats[ENERGY] += 0.5 * param.kn * (gap * gap - range * range);
  if (DASHPOT) stats[PDASHPOT] += ct.pdash.m;
  if (FRICTION) stats[PFRICTION] += ct.pfric.m;
  stats[NCONTACT] += 1.0;
  if (gap > 0.0) stats[NATTRACT] += 1.0;

  if (peratom_flag) {    // summed over the atom's contacts; point and gap of the nearest
    double *out = array_atom[i];
    if (out[CTOUCH] == 0.0 || gap < out[CGAP]) {
      out[CPX] = x[i][0] - del[0];
      out[CPY] = x[i][1] - del[1];
      out[CPZ] = x[i][2] - del[2];
      out[CGAP] = gap;
    }
    out[CTOUCH] += 1.0;
    out[CFX] += fw[0];
    out[CFY] += fw[1];
    out[CFZ] += fw[2];
    out[CRADIUS] = radi;
    if (DASHPOT) out[CPDASH] += ct.pdash.m;
    if (FRICTION) out[CPFRIC] += ct.pfric.m;
  }
}

// the contacts the derived styles use (defined here, with the law)
template void FixWallGranCohesive::contact<0, 0, 0>(int, const double *, double, const double *);
template void FixWallGranCohesive::contact<0, 0, 1>(int, const double *, double, const double *);
template void FixWallGranCohesive::contact<0, 1, 0>(int, const double *, double, const double *);
template void FixWallGranCohesive::contact<0, 1, 1>(int, const double *, double, const double *);
template void FixWallGranCohesive::contact<1, 0, 0>(int, const double *, double, const double *);
template void FixWallGranCohesive::contact<1, 0, 1>(int, const double *, double, const double *);
template void FixWallGranCohesive::contact<1, 1, 0>(int, const double *, double, const double *);
template void FixWallGranCohesive::contact<1, 1, 1>(int, const double *, double, const double *);

/* ---------------------------------------------------------------------- */

void FixWallGranCohesive::post_force_respa(int vflag, int ilevel, int /*iloop*/)
{
  if (ilevel == nlevels_respa - 1) post_force(vflag);
}

/* ----------------------------------------------------------------------
   the energy of the wall's springs, for fix_modify energy yes
------------------------------------------------------------------------- */

double FixWallGranCohesive::compute_scalar()
{
  return compute_vector(ENERGY);
}

/* ---------------------------------------------------------------------- */

double FixWallGranCohesive::compute_vector(int n)
{
  if (!reduced) {
    MPI_Allreduce(stats, stats_all, NSTATS, MPI_DOUBLE, MPI_SUM, world);
    reduced = 1;
  }
  return stats_all[n];
}

/* ----------------------------------------------------------------------
   the fix keeps no contact history; its one state is the time origin of
   the wiggle, kept so that a restarted run wiggles on in phase
------------------------------------------------------------------------- */

void FixWallGranCohesive::write_restart(FILE *fp)
{
  if (comm->me == 0) {
    const double list[RESTART_SIZE] = {RESTART_TAG, RESTART_LAYOUT, (double) time_origin};
    const int size = RESTART_SIZE * sizeof(double);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list, sizeof(double), RESTART_SIZE, fp);
  }
}

/* ---------------------------------------------------------------------- */

void FixWallGranCohesive::restart(char *buf)
{
  const auto *list = (const double *) buf;
  if (list[0] != RESTART_TAG || list[1] != RESTART_LAYOUT)
    error->all(FLERR,
               "Fix wall/gran/cohesive: the restart file holds a state of another layout "
               "(tag {} layout {}, expected {} layout {})",
               list[0], list[1], RESTART_TAG, RESTART_LAYOUT);
  time_origin = (bigint) list[2];
}

/* ----------------------------------------------------------------------
   the per-atom contact array (keyword contacts)
------------------------------------------------------------------------- */

void FixWallGranCohesive::clear_contacts()
{
  const int nlocal = atom->nlocal;
  for (int i = 0; i < nlocal; i++)
    for (int m = 0; m < NCOLS; m++) array_atom[i][m] = 0.0;
}

double FixWallGranCohesive::memory_usage()
{
  return peratom_flag ? (double) atom->nmax * NCOLS * sizeof(double) : 0.0;
}

void FixWallGranCohesive::grow_arrays(int nmax)
{
  if (peratom_flag) memory->grow(array_atom, nmax, NCOLS, "wall/gran/cohesive:array_atom");
}

void FixWallGranCohesive::copy_arrays(int i, int j, int /*delflag*/)
{
  if (peratom_flag)
    for (int m = 0; m < NCOLS; m++) array_atom[j][m] = array_atom[i][m];
}

void FixWallGranCohesive::set_arrays(int i)
{
  if (peratom_flag)
    for (int m = 0; m < NCOLS; m++) array_atom[i][m] = 0.0;
}

int FixWallGranCohesive::pack_exchange(int i, double *buf)
{
  if (!peratom_flag) return 0;
  for (int m = 0; m < NCOLS; m++) buf[m] = array_atom[i][m];
  return NCOLS;
}

int FixWallGranCohesive::unpack_exchange(int nlocal, double *buf)
{
  if (!peratom_flag) return 0;
  for (int m = 0; m < NCOLS; m++) array_atom[nlocal][m] = buf[m];
  return NCOLS;
}
