/* ----------------------------------------------------------------------
   gran/hooke/cohesive plugin for LAMMPS: Hookean spring with a normal
   dashpot that reaches `range` beyond contact (the attraction) and a
   viscous shear friction capped by Coulomb's mu |F_n| (Matthey and Hansen
   1998).  No contact history.  Force law: doc/pair_gran_hooke_cohesive.rst.

   This software is distributed under the GNU General Public License,
   version 2 (see LICENSE).
------------------------------------------------------------------------- */

#include "pair_gran_hooke_cohesive.h"
#include "pair_gran_hooke_cohesive_kernel.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix.h"
#include "fix_nve_sphere.h"
#include "force.h"
#include "math_const.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

using namespace LAMMPS_NS;
using MathConst::MY_PI;

using GranCohesive::COEFFICIENTS;

namespace {
constexpr int NKEYS = PairGranHookeCohesive::NKEYS;

constexpr double BIG = 1.0e300;

// restart files open the style's settings with this tag, the layout's number and the number of
// coefficients per type pair: a file of another layout is an error, not numbers read out of
// place.  Layout 1, the files of version 0.1, had no tag and is read as it was written.
constexpr int RESTART_TAG = 0x484f4347;    // "GCOH" in a little-endian file
constexpr int RESTART_LAYOUT = 2;

}    // namespace

/* ---------------------------------------------------------------------- */

PairGranHookeCohesive::PairGranHookeCohesive(LAMMPS *lmp) : Pair(lmp)
{
  writedata = 1;
  // finitecutflag stays 0: the cutoffs are per type pair (the largest radii plus range), so
  // neighbor multi sorts types into collections by them, with collection/type or /interval

  nextra = NSTATS;
  pvector = new double[nextra];
  for (int k = 0; k < nextra; k++) pvector[k] = 0.0;
  single_extra = 5;
  svector = new double[single_extra];

  for (auto &c : coeffs) c = nullptr;
  maxrad = minmass = growth = nullptr;
  cutinit = nullptr;
  handled = nullptr;
  cutoff_min = 0.0;
  overlap_warn = GranCohesive::OVERLAP_WARN;
  sized = terms_stale = 0;
  natoms_checked = -1;
  params = nullptr;
  dashpot_on = attract_on = friction_on = special_on = 0;
  for (auto &k : kernel) k = nullptr;
  batch = new PairBatch;
  uniform = -1;

  dissipation_flag = 0;
  dissipation = nullptr;
  nmax_dissipation = 0;
  dissipation_step = -1;
  comm_reverse = 2;    // the dashpot and friction columns of ghosts (newton on)
}

/* ---------------------------------------------------------------------- */

PairGranHookeCohesive::~PairGranHookeCohesive()
{
  delete[] pvector;
  delete[] svector;
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    for (auto &c : coeffs) memory->destroy(c);
    memory->destroy(maxrad);
    memory->destroy(minmass);
    memory->destroy(growth);
    memory->destroy(cutinit);
    memory->destroy(handled);
  }
  memory->destroy(params);
  memory->destroy(dissipation);
  delete batch;
}

/* ---------------------------------------------------------------------- */

void PairGranHookeCohesive::allocate()
{
  allocated = 1;
  const int np1 = atom->ntypes + 1;
  memory->create(setflag, np1, np1, "pair:setflag");
  memory->create(cutsq, np1, np1, "pair:cutsq");
  for (int k = 0; k < NKEYS; k++)
    memory->create(coeffs[k], np1, np1, fmt::format("pair:{}", COEFFICIENTS[k].keyword).c_str());
  memory->create(maxrad, np1, "pair:maxrad");
  memory->create(minmass, np1, "pair:minmass");
  memory->create(growth, np1, "pair:growth");
  memory->create(cutinit, np1, np1, "pair:cutinit");
  memory->create(handled, np1, "pair:handled");
  for (int i = 0; i < np1; i++) {
    maxrad[i] = growth[i] = 0.0;
    minmass[i] = BIG;
    handled[i] = 0;
    for (int j = 0; j < np1; j++) {
      setflag[i][j] = 0;
      cutinit[i][j] = 0.0;
      for (auto &c : coeffs) c[i][j] = 0.0;
    }
  }
}

/* ----------------------------------------------------------------------
   pair_style gran/hooke/cohesive [overlap/warn fraction] [cutoff distance]
   a re-issued pair_style starts from the defaults again
------------------------------------------------------------------------- */

void PairGranHookeCohesive::settings(int narg, char **arg)
{
  overlap_warn = GranCohesive::OVERLAP_WARN;
  cutoff_min = 0.0;
  bool have_warn = false, have_cutoff = false;
  for (int iarg = 0; iarg < narg; iarg += 2) {
    const std::string key = arg[iarg];
    bool *given = key == "overlap/warn" ? &have_warn : key == "cutoff" ? &have_cutoff : nullptr;
    if (!given)
      error->all(FLERR,
                 "Pair gran/hooke/cohesive: unknown pair_style keyword {} "
                 "(expected overlap/warn or cutoff)",
                 key);
    if (*given)
      error->all(FLERR, "Pair gran/hooke/cohesive: pair_style keyword {} given twice", key);
    *given = true;
    if (iarg + 1 >= narg)
      utils::missing_cmd_args(FLERR, "pair_style gran/hooke/cohesive " + key, error);
    const char *text = arg[iarg + 1];
    if (!utils::is_double(text))
      error->all(FLERR, "Pair gran/hooke/cohesive: {} value {} is not a number", key, text);
    const double value = utils::numeric(FLERR, text, false, lmp);
    if (key == "overlap/warn") {
      if (!(value > 0.0))
        error->all(FLERR, "Pair gran/hooke/cohesive: overlap/warn must be > 0, got {}", text);
      overlap_warn = value;
    } else {
      if (!(value >= 0.0) || !std::isfinite(value))
        error->all(FLERR, "Pair gran/hooke/cohesive: cutoff must be >= 0, got {}", text);
      cutoff_min = value;
    }
  }
}

/* ----------------------------------------------------------------------
   pair_coeff I J kn value [gamman value] [range value] [gammas value] [mu value]
------------------------------------------------------------------------- */

void PairGranHookeCohesive::coeff(int narg, char **arg)
{
  if (narg < 2)
    utils::missing_cmd_args(FLERR, "pair_coeff (I J kn value [keyword value ...])", error);
  if (!allocated) allocate();

  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);

  double value[NKEYS] = {0.0, 0.0, 0.0, 0.0, 0.0};
  bool given[NKEYS] = {false, false, false, false, false};
  for (int iarg = 2; iarg < narg; iarg += 2) {
    const std::string key = arg[iarg];
    const int k = GranCohesive::coefficient_index(key);
    if (k < 0)
      error->all(FLERR,
                 "Pair gran/hooke/cohesive: unknown pair_coeff keyword {} "
                 "(expected kn, gamman, range, gammas or mu)",
                 key);
    if (iarg + 1 >= narg) utils::missing_cmd_args(FLERR, "pair_coeff " + key, error);
    const char *text = arg[iarg + 1];
    if (!utils::is_double(text))
      error->all(FLERR, "Pair gran/hooke/cohesive: pair_coeff {} value {} is not a number", key,
                 text);
    if (given[k])
      error->all(FLERR, "Pair gran/hooke/cohesive: pair_coeff keyword {} given twice", key);
    value[k] = utils::numeric(FLERR, text, false, lmp);
    const char *bound = GranCohesive::bound_broken(k, value[k]);
    if (*bound)
      error->all(FLERR, "Pair gran/hooke/cohesive: pair_coeff {} must be {}, got {}", key, bound,
                 text);
    given[k] = true;
  }
  if (!given[KN]) error->all(FLERR, "Pair gran/hooke/cohesive: pair_coeff requires keyword kn");
  if ((value[GAMMAS] > 0.0) != (value[MU] > 0.0) && comm->me == 0)
    error->warning(FLERR,
                   "Pair gran/hooke/cohesive: shear friction needs both gammas and mu; "
                   "with gammas {} and mu {} types {} {} have none",
                   value[GAMMAS], value[MU], arg[0], arg[1]);

  int count = 0;
  for (int i = ilo; i <= ihi; i++) {
    for (int j = MAX(jlo, i); j <= jhi; j++) {
      for (int k = 0; k < NKEYS; k++) coeffs[k][i][j] = value[k];
      setflag[i][j] = 1;
      count++;
    }
  }
  if (count == 0)
    error->all(FLERR, "Pair gran/hooke/cohesive: pair_coeff {} {} selects no type pair", arg[0],
               arg[1]);
}

/* ---------------------------------------------------------------------- */

void PairGranHookeCohesive::init_style()
{
  if (!atom->radius_flag)
    error->all(FLERR, "Pair gran/hooke/cohesive: requires per-atom radius (atom_style sphere)");

  // a plain (not size-based) half list: its cutoff per type pair covers
  // max(R_i) + max(R_j) + range, so pairs closing in from beyond the skin
  // within the attraction range are found as well
  neighbor->add_request(this);

  // per type: the largest radius sets the cutoff; particles that fix pour or fix deposit
  // will insert count with their largest radius (their masses count once they arrive)
  const int ntypes = atom->ntypes;
  std::vector<double> rad(ntypes + 1, 0.0);
  for (const char *style : {"^pour", "^deposit"})
    for (const auto &fix : modify->get_fix_by_style(style))
      for (int t = 1; t <= ntypes; t++) {
        int itype = t;
        const auto *r = (const double *) fix->extract("radius", itype);
        if (r) rad[t] = MAX(rad[t], *r);
      }
  const double *radius = atom->radius;
  const int *type = atom->type;
  for (int i = 0; i < atom->nlocal; i++) rad[type[i]] = MAX(rad[type[i]], radius[i]);
  MPI_Allreduce(rad.data(), maxrad, ntypes + 1, MPI_DOUBLE, MPI_MAX, world);
  take_masses();

  // every type pair this style handles (as set, or mixed from I I and J J; under
  // pair_style hybrid only some are), packed for the kernel; the rest stay zero
  const int np1 = ntypes + 1;
  memory->destroy(params);
  memory->create(params, np1 * np1, "pair:params");
  for (int k = 0; k < np1 * np1; k++) params[k] = {0.0, 0.0, 0.0, 0.0, 0.0};
  for (int i = 0; i < np1; i++) handled[i] = 0;
  check_pair_modify();
  for (int i = 1; i <= ntypes; i++)
    for (int j = i; j <= ntypes; j++)
      if (setflag[i][j] || (setflag[i][i] && setflag[j][j])) {
        mix(i, j);
        handled[i] = handled[j] = 1;
      }

  // a range beyond the box is no short-range attraction (and LAMMPS's bins would fail)
  const double *prd = domain->prd;
  const double box = domain->dimension == 2 ? MIN(prd[0], prd[1])
                                            : MIN(prd[0], MIN(prd[1], prd[2]));
  for (int i = 1; i <= ntypes; i++)
    for (int j = i; j <= ntypes; j++)
      if (handled[i] && handled[j] && coeffs[RANGE][i][j] >= box)
        error->all(FLERR,
                   "Pair gran/hooke/cohesive: range {} of types {} {} is not shorter than "
                   "the box ({}): the attraction must be short-ranged",
                   coeffs[RANGE][i][j], i, j, box);

  sized = 0;
  special_on = 0;
  if (atom->molecular != Atom::ATOMIC)
    for (int k = 1; k < 4; k++)
      if (force->special_lj[k] != 1.0) special_on = 1;
  dt_warnings.reset();
  update_terms();
  check_integrators();

  findings.reset();
}

/* ----------------------------------------------------------------------
   LAMMPS's fix nve/sphere/omp (4 Feb 2025, 4 Jul 2026) accepts the disc
   keyword but integrates with a sphere's inertia, 0.4 m r^2, not 0.5: under
   -sf omp the discs of a 2d deck would spin 25 % too fast, and the friction
   would be wrong without a word.  FixNVESphere keeps the keyword's inertia.
------------------------------------------------------------------------- */

namespace {
struct InertiaOf : public FixNVESphere {
  static double prefactor(const FixNVESphere *fix) { return fix->*(&InertiaOf::inertia); }
};
}    // namespace

void PairGranHookeCohesive::check_integrators()
{
  if (domain->dimension != 2) return;
  for (const auto &fix : modify->get_fix_by_style("^nve/sphere/omp$"))
    if (InertiaOf::prefactor(static_cast<const FixNVESphere *>(fix)) == 0.5)
      error->all(FLERR,
                 "Pair gran/hooke/cohesive: fix {} nve/sphere/omp ignores its disc keyword "
                 "(LAMMPS's OPENMP version integrates discs with a sphere's inertia, "
                 "0.4 m r^2): use fix nve/disc, this plugin's, whose /omp version keeps "
                 "the disc inertia, or give nve/sphere without the omp suffix",
                 fix->id);
}

/* ----------------------------------------------------------------------
   pair_modify settings that mean nothing for a contact force are refused
   where they would change the physics
------------------------------------------------------------------------- */

void PairGranHookeCohesive::check_pair_modify()
{
  if (tail_flag)
    error->all(FLERR,
               "Pair gran/hooke/cohesive: pair_modify tail yes is not supported: "
               "a contact force has no long-range tail");
  if (offset_flag && comm->me == 0)
    error->warning(FLERR,
                   "Pair gran/hooke/cohesive: pair_modify shift yes changes nothing: the "
                   "energy is zero at the cutoff already");
  if (mix_flag == GEOMETRIC) return;
  const int ntypes = atom->ntypes;
  for (int i = 1; i <= ntypes; i++)
    for (int j = i + 1; j <= ntypes; j++)
      if (!setflag[i][j] && setflag[i][i] && setflag[j][j])
        error->all(FLERR,
                   "Pair gran/hooke/cohesive: pair_modify mix {} is not supported (only "
                   "geometric): set types {} {} with pair_coeff",
                   mix_flag == ARITHMETIC ? "arithmetic" : "sixthpower", i, j);
}

/* ----------------------------------------------------------------------
   pairs never set by pair_coeff take geometric means of the I I and J J
   values: a term off for either type is off for the pair.  Called at init
   and by fix adapt (through Pair::reinit(), also under pair_style hybrid):
   the cutoff is sized at init, and adapted coefficients may not outgrow it
------------------------------------------------------------------------- */

double PairGranHookeCohesive::init_one(int i, int j)
{
  mix(i, j);
  terms_stale = 1;

  // a type with no atoms and none to be inserted: the largest contact distance, so that
  // LAMMPS's neighbor bins stay sized for the particles there are
  double cut = maxrad[i] + maxrad[j];
  if (maxrad[i] == 0.0 || maxrad[j] == 0.0)
    for (int k = 1; k <= atom->ntypes; k++) cut = MAX(cut, 2.0 * maxrad[k]);
  cut += coeffs[RANGE][i][j];
  if (!sized) {
    cut = MAX(cut, cutoff_min);
    cutinit[i][j] = cutinit[j][i] = cut;
  } else if (cut > cutinit[i][j] * (1.0 + 1.0e-12)) {
    error->all(FLERR,
               "Pair gran/hooke/cohesive: range {} of types {} {} (set by fix adapt) "
               "reaches beyond the cutoff {} the neighbor lists were built for: set "
               "pair_style gran/hooke/cohesive cutoff {} or more",
               coeffs[RANGE][i][j], i, j, cutinit[i][j], cut);
  }
  return cutinit[i][j];
}

// the run's neighbor lists are sized: from here on the cutoffs stay
void PairGranHookeCohesive::setup()
{
  sized = 1;
  update_growth();
}

/* ----------------------------------------------------------------------
   complete type pair i,j (mixing it if never set) and its packed copy
------------------------------------------------------------------------- */

void PairGranHookeCohesive::mix(int i, int j)
{
  Param p;
  for (int k = 0; k < NKEYS; k++) {
    double **c = coeffs[k];
    if (setflag[i][j] == 0) {
      check_coefficient(k, i, i, c[i][i]);
      check_coefficient(k, j, j, c[j][j]);
      c[i][j] = GranCohesive::mixed(c[i][i], c[j][j]);
    }
    check_coefficient(k, i, j, c[i][j]);
    c[j][i] = c[i][j];
    p.*COEFFICIENTS[k].member = c[i][j];
  }
  const int np1 = atom->ntypes + 1;
  params[i * np1 + j] = params[j * np1 + i] = p;
}

/* ----------------------------------------------------------------------
   the bounds of pair_coeff hold for every later change too: fix adapt writes
   the coefficients in place, a restart file brings them back
------------------------------------------------------------------------- */

void PairGranHookeCohesive::check_coefficient(int k, int i, int j, double value) const
{
  const char *bound = GranCohesive::bound_broken(k, value);
  if (*bound)
    error->all(FLERR,
               "Pair gran/hooke/cohesive: {} of types {} {} is {} at step {} (set by fix adapt "
               "or read from a restart file): it must be {}, as in pair_coeff",
               COEFFICIENTS[k].keyword, i, j, value, update->ntimestep, bound);
}

/* ----------------------------------------------------------------------
   a term no type pair uses is not simulated: pick the kernel without it;
   at init and again after fix adapt changed a coefficient
------------------------------------------------------------------------- */

void PairGranHookeCohesive::update_terms()
{
  const int np1 = atom->ntypes + 1;
  dashpot_on = attract_on = friction_on = 0;
  for (int k = 0; k < np1 * np1; k++) {
    const Param &p = params[k];
    if (p.gamman > 0.0) dashpot_on = 1;
    if (p.range > 0.0) attract_on = 1;
    if (p.gammas > 0.0 && p.mu > 0.0) friction_on = 1;
  }

  if (friction_on && (!atom->omega_flag || !atom->torque_flag))
    error->all(FLERR,
               "Pair gran/hooke/cohesive: shear friction (gammas and mu) requires "
               "per-atom omega and torque (atom_style sphere)");
  if ((dashpot_on || friction_on) && !comm->ghost_velocity)
    error->all(FLERR,
               "Pair gran/hooke/cohesive: gamman or gammas requires ghost atoms to "
               "store velocities: use comm_modify vel yes");
  bind_kernels();
  if (sized) update_growth();
  check_timestep();
  terms_stale = 0;
}

// the smallest mass of each type, which sets its contact period; taken again when atoms
// arrive or leave (fix pour, fix deposit, fix evaporate)
void PairGranHookeCohesive::take_masses()
{
  const int ntypes = atom->ntypes;
  std::vector<double> mass(ntypes + 1, BIG);
  const int *type = atom->type;
  for (int i = 0; i < atom->nlocal; i++) {
    const int t = type[i];
    mass[t] = MIN(mass[t], atom->rmass_flag ? atom->rmass[i] : atom->mass[t]);
  }
  MPI_Allreduce(mass.data(), minmass, ntypes + 1, MPI_DOUBLE, MPI_MIN, world);
  natoms_checked = atom->natoms;
}

/* ----------------------------------------------------------------------
   how far the atoms of each type may grow (fix adapt diameter) before a pair
   could reach beyond the cutoff: half the smallest slack of its type pairs
------------------------------------------------------------------------- */

void PairGranHookeCohesive::update_growth()
{
  const int ntypes = atom->ntypes;
  for (int i = 1; i <= ntypes; i++) {
    growth[i] = BIG;
    for (int j = 1; j <= ntypes; j++) {
      if (!handled[i] || !handled[j]) continue;
      const double slack = cutinit[i][j] - (maxrad[i] + maxrad[j] + coeffs[RANGE][i][j]);
      growth[i] = MIN(growth[i], 0.5 * MAX(slack, 0.0));
    }
  }
}

/* ----------------------------------------------------------------------
   warn when dt resolves the fastest contact poorly: the undamped period
   2 pi sqrt(m_eff / (kn ftm2v)) of the two lightest particles of a type pair,
   and the relaxation times m_eff / (gamman ftm2v) of the dashpot and
   m_eff / (gammas ftm2v) of the shear friction (ftm2v: LAMMPS's force x time
   / mass to velocity, 1 in lj, si, cgs, micro, nano).  Run at init, after
   every change of a coefficient and when atoms arrive; each check warns when
   dt crosses its bound, so a ramp of fix adapt warns once, not every step.
------------------------------------------------------------------------- */

void PairGranHookeCohesive::check_timestep()
{
  using namespace GranCohesive;
  if (comm->me != 0) return;
  const double dt = update->dt;
  const int ntypes = atom->ntypes;
  struct Worst {
    double ratio = 0.0, time = 0.0;    // dt over the shortest time, and that time
    int i = 0, j = 0;
  } worst[NDTCHECKS];
  for (int i = 1; i <= ntypes; i++)
    for (int j = i; j <= ntypes; j++) {
      if (!handled[i] || !handled[j]) continue;
      if (minmass[i] >= BIG || minmass[j] >= BIG) continue;    // no atoms of this type
      const double meff = minmass[i] * minmass[j] / (minmass[i] + minmass[j]);
      double times[NDTCHECKS];
      contact_times(meff, coeffs[KN][i][j], coeffs[GAMMAN][i][j], coeffs[GAMMAS][i][j],
                    force->ftm2v, times);
      for (int c = 0; c < NDTCHECKS; c++)
        if (times[c] > 0.0 && dt / times[c] > worst[c].ratio)
          worst[c] = {dt / times[c], times[c], i, j};
    }

  const Worst &w = worst[DT_PERIOD];
  if (dt_warnings.crossed(DT_PERIOD, w.ratio))
    error->warning(
        FLERR,
        "Pair gran/hooke/cohesive: timestep {} is {:.3g} of the shortest contact "
        "period {:.4g} (types {} {}, kn {}, lightest mass {}) at step {}; keep it below {} of the "
        "period for accuracy (a lone pair turns unstable at 1/pi, a dense packing near 0.18)",
        dt, w.ratio, w.time, w.i, w.j, coeffs[KN][w.i][w.j], MIN(minmass[w.i], minmass[w.j]),
        update->ntimestep, DT_WARN);
  for (int c : {DT_GAMMAN, DT_GAMMAS}) {
    const Worst &r = worst[c];
    const bool dashpot = c == DT_GAMMAN;
    if (dt_warnings.crossed(c, r.ratio))
      error->warning(FLERR,
                     "Pair gran/hooke/cohesive: timestep {} exceeds the relaxation time "
                     "m_eff/{} = {:.4g} of types {} {}: the {} is integrated unstably (step {})",
                     dt, dashpot ? "gamman" : "gammas", r.time, r.i, r.j,
                     dashpot ? "dashpot" : "shear friction", update->ntimestep);
  }
}

// the kernel for the terms in use and the dimension (2D: the planar kernel)
void PairGranHookeCohesive::bind_kernels()
{
  // one set of coefficients for every type pair this style handles (kn > 0): the packed
  // kernel then broadcasts it instead of looking it up per pair
  const int np1 = atom->ntypes + 1;
  bool same = true;
  uniform = -1;
  for (int i = 1; i < np1; i++)
    for (int j = 1; j < np1; j++) {
      const Param &p = params[i * np1 + j];
      if (p.kn == 0.0) continue;    // a pair of another sub-style under pair_style hybrid
      if (uniform < 0) uniform = i * np1 + j;
      const Param &q = params[uniform];
      for (const auto &c : COEFFICIENTS) same = same && p.*c.member == q.*c.member;
    }
  if (!same) uniform = -1;
  kernel_table<PlainSink>(kernel);
}

int PairGranHookeCohesive::kernel_index() const
{
  return GranCohesive::kernel_entry(special_on ? 1 : 0, evflag ? 1 : 0, force->newton_pair ? 1 : 0,
                                    dissipation_flag ? 1 : 0);
}

/* ---------------------------------------------------------------------- */

void PairGranHookeCohesive::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  if (terms_stale) update_terms();
  for (int k = 0; k < NSTATS; k++) pvector[k] = 0.0;
  if (dissipation_flag) dissipation_begin();
  const Rows rows{0,
                  list->inum,
                  (GranCohesive::Vec3 *) atom->f[0],
                  friction_on ? (GranCohesive::Vec3 *) atom->torque[0] : nullptr,
                  batch,
                  pvector,
                  dissipation};
  PlainSink sink{*this};
  (this->*kernel[kernel_index()])(rows, sink);
  if (dissipation_flag) dissipation_end();
  if (vflag_fdotr) virial_fdotr_compute();
  check_point();
}

/* ----------------------------------------------------------------------
   per-atom dissipated power, on the steps fix pair sets dissipation_flag:
   zeroed for owned and ghost atoms before the force loop; after it the
   ghosts' shares are added to their owners (newton on) and the sum is formed
------------------------------------------------------------------------- */

void PairGranHookeCohesive::dissipation_begin()
{
  if (atom->nmax > nmax_dissipation) {
    nmax_dissipation = atom->nmax;
    memory->destroy(dissipation);
    memory->create(dissipation, nmax_dissipation, NDISS, "pair:dissipation");
  }
  const int nall = atom->nlocal + atom->nghost;
  if (nall) memset(&dissipation[0][0], 0, sizeof(double) * nall * NDISS);
}

void PairGranHookeCohesive::dissipation_end()
{
  if (force->newton_pair) comm->reverse_comm(this);
  for (int i = 0; i < atom->nlocal; i++)
    dissipation[i][DTOTAL] = dissipation[i][DDASHPOT] + dissipation[i][DFRICTION];
  dissipation_step = update->ntimestep;
}

int PairGranHookeCohesive::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++) {
    buf[m++] = dissipation[i][DDASHPOT];
    buf[m++] = dissipation[i][DFRICTION];
  }
  return m;
}

void PairGranHookeCohesive::unpack_reverse_comm(int n, int *list, double *buf)
{
  int m = 0;
  for (int i = 0; i < n; i++) {
    const int j = list[i];
    dissipation[j][DDASHPOT] += buf[m++];
    dissipation[j][DFRICTION] += buf[m++];
  }
}

/* ----------------------------------------------------------------------
   check points, the same step on every rank: a new neighbor list, an energy
   step, the run's last step; there what any rank found is written by rank 0
------------------------------------------------------------------------- */

void PairGranHookeCohesive::check_point()
{
  if (GranCohesive::is_check_point(lmp, eflag_global)) {
    if (atom->natoms != natoms_checked) {    // inserted or removed: the lightest may be new
      take_masses();
      check_timestep();
    }
    check_radii();
    // on energy steps the largest overlap goes to rank 0 for compute pair
    findings.report(world, error, eflag_global ? &pvector[MAXOVERLAP] : nullptr);
  }
}

/* ----------------------------------------------------------------------
   what the force loop finds is kept on the rank that found it (the first of
   each kind, GranCohesive::Findings) and written at the next check point; a
   coincident pair is left out until then
------------------------------------------------------------------------- */

void PairGranHookeCohesive::record_overlap(int i, int j, double gap, double radsum)
{
  findings.overlap([&] {
    const double *xi = atom->x[i];
    return fmt::format(
        "Pair gran/hooke/cohesive: overlap {:.6g} of atoms {} and {} exceeds overlap/warn {} of "
        "R_i + R_j = {:.6g} at step {} near ({:.6g} {:.6g} {:.6g}); the load is more than the "
        "springs carry or dt is too large",
        -gap, atom->tag[i], atom->tag[j], overlap_warn, radsum, update->ntimestep, xi[0], xi[1],
        xi[2]);
  });
}

void PairGranHookeCohesive::record_coincident(int i, int j)
{
  findings.error([&] {
    const double *xi = atom->x[i];
    return fmt::format("Pair gran/hooke/cohesive: atoms {} and {} coincide at step {} "
                       "(at {:.8g} {:.8g} {:.8g}): their normal is undefined",
                       atom->tag[i], atom->tag[j], update->ntimestep, xi[0], xi[1], xi[2]);
  });
}

// atoms grown (fix adapt diameter) beyond what the cutoff was sized for would lose pairs
void PairGranHookeCohesive::check_radii()
{
  if (findings.has_error()) return;
  const double *radius = atom->radius;
  const int *type = atom->type;
  for (int i = 0; i < atom->nlocal; i++) {
    const int t = type[i];
    if (handled[t] && radius[i] > maxrad[t] + growth[t]) {
      findings.error([&] {
        return fmt::format(
            "Pair gran/hooke/cohesive: atom {} of type {} has grown to radius {} at step {}, "
            "beyond the largest radius {} the neighbor cutoff of its type was sized for: set "
            "pair_style gran/hooke/cohesive cutoff to the largest R_i + R_j + range the run "
            "will reach",
            atom->tag[i], t, radius[i], update->ntimestep, maxrad[t] + growth[t]);
      });
      return;
    }
  }
}

/* ----------------------------------------------------------------------
   one pair for compute pair/local and compute group/group:
   fforce * del is the normal force on i; svector holds
   Fn, Ft_x, Ft_y, Ft_z, the gap
------------------------------------------------------------------------- */

double PairGranHookeCohesive::single(int i, int j, int itype, int jtype, double rsq,
                                     double /*factor_coul*/, double factor_lj, double &fforce)
{
  for (int k = 0; k < single_extra; k++) svector[k] = 0.0;
  fforce = 0.0;
  if (factor_lj == 0.0) return 0.0;    // a special pair switched off
  // pair_write evaluates atoms 0 and 1 of each rank: their radii set the contact distance
  const int nall = atom->nlocal + atom->nghost;
  if (i >= nall || j >= nall)
    error->one(FLERR,
               "Pair gran/hooke/cohesive: single() needs atoms {} and {}, this rank has {}: "
               "pair_write takes the radii of the first two atoms, so create two first",
               i, j, nall);
  const Param &p = params[itype * (atom->ntypes + 1) + jtype];
  const double radi = atom->radius[i], radj = atom->radius[j];
  const double radsum = radi + radj;
  const double reach = radsum + p.range;
  if (rsq >= reach * reach) return 0.0;
  if (rsq <= GranCohesive::COINCIDENT * GranCohesive::COINCIDENT * radsum * radsum) {
    record_coincident(i, j);
    return 0.0;
  }

  using namespace GranCohesive;
  const double *xi = atom->x[i], *xj = atom->x[j];
  const S del[3] = {{xi[0] - xj[0]}, {xi[1] - xj[1]}, {xi[2] - xj[2]}}, ri{radi}, rj{radj};
  S dv[3], w[3];
  const auto *v = (const Vec3 *) (atom->v ? atom->v[0] : nullptr);
  const auto *omega = (const Vec3 *) (atom->omega ? atom->omega[0] : nullptr);
  if (friction_on)
    motion<S, 1, 1, 0>(v, omega, &i, &j, ri, rj, dv, w);
  else if (dashpot_on)
    motion<S, 1, 0, 0>(v, nullptr, &i, &j, ri, rj, dv, w);
  else
    motion<S, 0, 0, 0>(nullptr, nullptr, &i, &j, ri, rj, dv, w);
  const Contact<S, 1, 1, 0> c(del, {rsq}, ri, rj, {{p.kn}, {p.gamman}, {p.gammas}, {p.mu}}, dv, w);
  const double gap = c.gap.m;

  fforce = factor_lj * c.fn.m / std::sqrt(rsq);
  svector[0] = factor_lj * c.fn.m;
  svector[1] = factor_lj * c.ft[0].m;
  svector[2] = factor_lj * c.ft[1].m;
  svector[3] = factor_lj * c.ft[2].m;
  svector[4] = gap;
  return factor_lj * 0.5 * p.kn * (gap * gap - p.range * p.range);
}

/* ---------------------------------------------------------------------- */

void PairGranHookeCohesive::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      fwrite(&setflag[i][j], sizeof(int), 1, fp);
      if (setflag[i][j]) {
        for (auto &c : coeffs) fwrite(&c[i][j], sizeof(double), 1, fp);
      }
    }
}

void PairGranHookeCohesive::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate();
  const int me = comm->me;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      if (me == 0) utils::sfread(FLERR, &setflag[i][j], sizeof(int), 1, fp, nullptr, error);
      MPI_Bcast(&setflag[i][j], 1, MPI_INT, 0, world);
      if (setflag[i][j]) {
        double value[NKEYS];
        if (me == 0) utils::sfread(FLERR, value, sizeof(double), NKEYS, fp, nullptr, error);
        MPI_Bcast(value, NKEYS, MPI_DOUBLE, 0, world);
        for (int k = 0; k < NKEYS; k++) coeffs[k][i][j] = value[k];
      }
    }
}

void PairGranHookeCohesive::write_restart_settings(FILE *fp)
{
  const int head[3] = {RESTART_TAG, RESTART_LAYOUT, NKEYS};
  fwrite(head, sizeof(int), 3, fp);
  fwrite(&overlap_warn, sizeof(double), 1, fp);
  fwrite(&cutoff_min, sizeof(double), 1, fp);
}

void PairGranHookeCohesive::read_restart_settings(FILE *fp)
{
  int head[3] = {0, 1, NKEYS};    // layout 1 (untagged) unless the tag is there
  if (comm->me == 0) {
    utils::sfread(FLERR, head, sizeof(int), 1, fp, nullptr, error);
    if (head[0] == RESTART_TAG)
      utils::sfread(FLERR, head + 1, sizeof(int), 2, fp, nullptr, error);
    else if (fseek(fp, -(long) sizeof(int), SEEK_CUR) != 0)
      error->one(FLERR, "Pair gran/hooke/cohesive: cannot read the restart file back");
  }
  MPI_Bcast(head, 3, MPI_INT, 0, world);
  if (head[0] == RESTART_TAG && (head[1] != RESTART_LAYOUT || head[2] != NKEYS))
    error->all(FLERR,
               "Pair gran/hooke/cohesive: the restart file has layout {} with {} coefficients per "
               "type pair; this version reads layout {} with {} (and the untagged layout 1): "
               "write it anew with the version that wrote it (write_data keeps the coefficients)",
               head[1], head[2], RESTART_LAYOUT, (int) NKEYS);
  double value[2];
  if (comm->me == 0) utils::sfread(FLERR, value, sizeof(double), 2, fp, nullptr, error);
  MPI_Bcast(value, 2, MPI_DOUBLE, 0, world);
  overlap_warn = value[0];
  cutoff_min = value[1];
}

/* ----------------------------------------------------------------------
   data files store the keywords, so read_data passes them back to coeff()
------------------------------------------------------------------------- */

std::string PairGranHookeCohesive::keyword_line(int i, int j) const
{
  std::string line;
  for (int k = 0; k < NKEYS; k++)
    line += fmt::format(" {} {:.17g}", COEFFICIENTS[k].keyword, coeffs[k][i][j]);
  return line;
}

void PairGranHookeCohesive::write_data(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++) utils::print(fp, "{}{}\n", i, keyword_line(i, i));
}

void PairGranHookeCohesive::write_data_all(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) utils::print(fp, "{} {}{}\n", i, j, keyword_line(i, j));
}

/* ---------------------------------------------------------------------- */

void *PairGranHookeCohesive::extract(const char *str, int &dim)
{
  // the trigger of fix pair ... dissipation 1: set on the steps it reads the per-atom power
  if (strcmp(str, "dissipation_flag") == 0) {
    dim = 0;
    return (void *) &dissipation_flag;
  }
  dim = 2;
  for (int k = 0; k < NKEYS; k++)
    if (strcmp(str, COEFFICIENTS[k].keyword) == 0) return (void *) coeffs[k];
  return nullptr;
}

/* ----------------------------------------------------------------------
   per-atom data for fix pair: "dissipation", the power dissipated at each
   atom (half of each of its pairs'): dashpot, shear friction and their sum.
   Tallied only on the steps fix pair triggers, so during a run values of
   another step would be stale: that is an error, not silently old numbers
------------------------------------------------------------------------- */

void *PairGranHookeCohesive::extract_peratom(const char *str, int &ncol)
{
  if (strcmp(str, "dissipation") != 0) return nullptr;
  ncol = NDISS;
  if (update->whichflag != 0 && dissipation_step != update->ntimestep)
    error->all(FLERR,
               "Pair gran/hooke/cohesive: per-atom dissipation was not computed on step {}: "
               "give fix pair the trigger flag 1 (fix ID group pair N gran/hooke/cohesive "
               "dissipation 1)",
               update->ntimestep);
  return (void *) dissipation;
}

double PairGranHookeCohesive::memory_usage()
{
  const double np1 = atom->ntypes + 1;
  return Pair::memory_usage() + np1 * np1 * (7.0 * sizeof(double) + sizeof(int) + sizeof(Param)) +
      np1 * (5.0 * sizeof(double) + sizeof(int)) + batch->bytes() +
      (double) nmax_dissipation * NDISS * sizeof(double);
}
