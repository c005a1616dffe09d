/* ----------------------------------------------------------------------
   gran/hooke/cohesive: Hookean spring with a normal dashpot that reaches
   `range` beyond contact (the attraction) and a viscous shear friction
   capped by Coulomb's mu |F_n| (Matthey and Hansen 1998).  No contact
   history.  Force law: doc/pair_gran_hooke_cohesive.rst.
------------------------------------------------------------------------- */

#include "pair_gran_hooke_cohesive.h"
#include "pair_gran_hooke_cohesive_packed.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "math_const.h"
#include "update.h"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

using namespace LAMMPS_NS;
using MathConst::MY_PI;
#if GRANCOH_PACKED
using GranCohesive::have_avx;
using GranCohesive::packed_avx;
using GranCohesive::packed_sse2;
#endif

using GranCohesive::Vec3;

namespace {
// the five pair_coeff keywords, in the order restart files and data files store them
const char *const KEYWORDS[] = {"kn", "gamman", "range", "gammas", "mu"};
constexpr int NKEYS = PairGranHookeCohesive::NKEYS;

constexpr double BIG = 1.0e300;

// dt above this fraction of the shortest contact period 2 pi sqrt(m_eff / kn) draws a warning
constexpr double DT_WARN = 0.1;

// pairs closer than this fraction of R_i + R_j have no defined normal
constexpr double COINCIDENT = 1.0e-10;

/* force of one active pair on atom i; shared by the kernel and single()
   fn: normal force (positive pushes i away from j), ft: shear force,
   pdash/pfric: power dissipated by the dashpot and by the shear friction
   PLANAR: 2D, where LAMMPS keeps z, v_z, w_x, w_y at zero (fix enforce2d):
   n[2], dv[2], wsum[0], wsum[1] are not read and ft[2] is zero; the terms
   left out are exact zeros, so the result is the 3D one bit for bit */
template <int DASHPOT, int FRICTION, int PLANAR> struct Contact {
  double fn, ft[3], pdash, pfric;

  inline Contact(const PairGranHookeCohesive::Param &p, const double n[3], double delta,
                 const double dv[3], const double wsum[3])
  {
    fn = -p.kn * delta;
    double vn = 0.0;
    if (DASHPOT || FRICTION) {
      vn = dv[0] * n[0] + dv[1] * n[1];
      if (!PLANAR) vn += dv[2] * n[2];
    }
    pdash = pfric = 0.0;
    if (DASHPOT) {
      fn -= p.gamman * vn;
      pdash = p.gamman * vn * vn;
    }
    ft[0] = ft[1] = ft[2] = 0.0;
    if (FRICTION) {
      // sliding velocity at the contact point: dv - vn n - (R_i w_i + R_j w_j) x n
      double vt0, vt1, vt2 = 0.0, vtsq;
      if (PLANAR) {
        vt0 = dv[0] - vn * n[0] + wsum[2] * n[1];
        vt1 = dv[1] - vn * n[1] - wsum[2] * n[0];
        vtsq = vt0 * vt0 + vt1 * vt1;
      } else {
        vt0 = dv[0] - vn * n[0] - (wsum[1] * n[2] - wsum[2] * n[1]);
        vt1 = dv[1] - vn * n[1] - (wsum[2] * n[0] - wsum[0] * n[2]);
        vt2 = dv[2] - vn * n[2] - (wsum[0] * n[1] - wsum[1] * n[0]);
        vtsq = vt0 * vt0 + vt1 * vt1 + vt2 * vt2;
      }
      if (vtsq > 0.0) {
        const double vt = sqrt(vtsq);
        // the smaller of the two, as fmin() gives it for numbers: inline, where a call to
        // libm's fmin would make the compiler spill every live register around it
        const double fvisc = p.gammas * vt, fcoul = p.mu * fabs(fn);
        const double fmag = fcoul < fvisc ? fcoul : fvisc;
        const double scale = -fmag / vt;
        ft[0] = scale * vt0;
        ft[1] = scale * vt1;
        if (!PLANAR) ft[2] = scale * vt2;
        pfric = fmag * vt;
      }
    }
  }
};

// the separation of atom i (at xi, yi, zi) from atom j and whether j is closer than reach;
// in 2D (PLANAR) z is left out
template <int PLANAR>
inline bool within(double xi, double yi, double zi, const Vec3 &xj, double reach, double &delx,
                   double &dely, double &delz, double &rsq)
{
  delx = xi - xj.x;
  dely = yi - xj.y;
  delz = PLANAR ? 0.0 : zi - xj.z;
  rsq = delx * delx + dely * dely;
  if (!PLANAR) rsq += delz * delz;
  return rsq < reach * reach;
}

// adds what the pairs of atom i's row summed up to atom i (in 2D no z force, no x, y torque)
template <int FRICTION, int PLANAR>
inline void add_row_sums(Vec3 &f, Vec3 *torque, double fx, double fy, double fz, double tx,
                         double ty, double tz)
{
  f.x += fx;
  f.y += fy;
  if (!PLANAR) f.z += fz;
  if (FRICTION) {
    if (!PLANAR) {
      torque->x += tx;
      torque->y += ty;
    }
    torque->z += tz;
  }
}
}    // namespace

/* ---------------------------------------------------------------------- */

PairGranHookeCohesive::PairGranHookeCohesive(LAMMPS *lmp) : Pair(lmp)
{
  single_enable = 1;
  restartinfo = 1;
  writedata = 1;
  finitecutflag = 1;
  no_virial_fdotr_compute = 0;
  comm_forward = comm_reverse = 0;

  nextra = NSTATS;
  pvector = new double[nextra];
  for (int k = 0; k < nextra; k++) pvector[k] = 0.0;
  single_extra = 5;
  svector = new double[single_extra];

  for (auto &c : coeffs) c = nullptr;
  maxrad = minmass = nullptr;
  params = nullptr;
  overlap_warn = 0.25;
  overlap_warned = 0;
  dashpot_on = attract_on = friction_on = 0;
  for (auto &k : kernel) k = nullptr;
  batch = new PairBatch;
  uniform = -1;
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
  }
  memory->destroy(params);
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
    memory->create(coeffs[k], np1, np1, fmt::format("pair:{}", KEYWORDS[k]).c_str());
  memory->create(maxrad, np1, "pair:maxrad");
  memory->create(minmass, np1, "pair:minmass");
  for (int i = 0; i < np1; i++) {
    maxrad[i] = 0.0;
    minmass[i] = BIG;
    for (int j = 0; j < np1; j++) {
      setflag[i][j] = 0;
      for (auto &c : coeffs) c[i][j] = 0.0;
    }
  }
}

/* ----------------------------------------------------------------------
   pair_style gran/hooke/cohesive [overlap/warn fraction]
------------------------------------------------------------------------- */

void PairGranHookeCohesive::settings(int narg, char **arg)
{
  int iarg = 0;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (key == "overlap/warn") {
      if (iarg + 1 >= narg)
        error->all(FLERR, "Pair style gran/hooke/cohesive: keyword overlap/warn needs a value");
      if (!utils::is_double(arg[iarg + 1]))
        error->all(FLERR, "Pair style gran/hooke/cohesive: overlap/warn value {} is not a number",
                   arg[iarg + 1]);
      overlap_warn = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (overlap_warn <= 0.0)
        error->all(FLERR, "Pair style gran/hooke/cohesive: overlap/warn must be > 0, got {}",
                   arg[iarg + 1]);
      iarg += 2;
    } else
      error->all(FLERR, "Pair style gran/hooke/cohesive: unknown keyword {}", key);
  }
}

/* ----------------------------------------------------------------------
   pair_coeff I J kn value [gamman value] [range value] [gammas value] [mu value]
------------------------------------------------------------------------- */

void PairGranHookeCohesive::coeff(int narg, char **arg)
{
  if (narg < 2)
    error->all(FLERR, "Incorrect args for pair coefficients: pair_coeff I J kn value [keyword value ...]");
  if (!allocated) allocate();

  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);

  double value[NKEYS] = {0.0, 0.0, 0.0, 0.0, 0.0};
  bool given[NKEYS] = {false, false, false, false, false};
  for (int iarg = 2; iarg < narg; iarg += 2) {
    const std::string key = arg[iarg];
    int k = 0;
    while (k < NKEYS && key != KEYWORDS[k]) k++;
    if (k == NKEYS)
      error->all(FLERR, "Pair gran/hooke/cohesive: unknown pair_coeff keyword {} "
                 "(expected kn, gamman, range, gammas or mu)", key);
    if (iarg + 1 >= narg)
      error->all(FLERR, "Pair gran/hooke/cohesive: pair_coeff keyword {} needs a value", key);
    const char *text = arg[iarg + 1];
    if (!utils::is_double(text))
      error->all(FLERR, "Pair gran/hooke/cohesive: pair_coeff {} value {} is not a number", key, text);
    value[k] = utils::numeric(FLERR, text, false, lmp);
    const bool positive = (k == KN);    // kn > 0, every other coefficient >= 0
    if (!std::isfinite(value[k]) || value[k] < 0.0 || (positive && value[k] == 0.0))
      error->all(FLERR, "Pair gran/hooke/cohesive: pair_coeff {} must be {} 0, got {}", key,
                 positive ? ">" : ">=", text);
    given[k] = true;
  }
  if (!given[KN]) error->all(FLERR, "Pair gran/hooke/cohesive: pair_coeff requires keyword kn");
  if ((value[GAMMAS] > 0.0) != (value[MU] > 0.0) && comm->me == 0)
    error->warning(FLERR, "Pair gran/hooke/cohesive: shear friction needs both gammas and mu; "
                   "with gammas {} and mu {} types {} {} have none", value[GAMMAS], value[MU], arg[0],
                   arg[1]);

  int count = 0;
  for (int i = ilo; i <= ihi; i++) {
    for (int j = MAX(jlo, i); j <= jhi; j++) {
      for (int k = 0; k < NKEYS; k++) coeffs[k][i][j] = value[k];
      setflag[i][j] = 1;
      count++;
    }
  }
  if (count == 0) error->all(FLERR, "Incorrect args for pair coefficients: no type pair in {} {}", arg[0], arg[1]);
}

/* ---------------------------------------------------------------------- */

void PairGranHookeCohesive::init_style()
{
  if (!atom->radius_flag)
    error->all(FLERR, "Pair gran/hooke/cohesive requires per-atom radius (atom_style sphere)");

  // a plain (not size-based) half list: its cutoff per type pair covers
  // max(R_i) + max(R_j) + range, so pairs closing in from beyond the skin
  // within the attraction range are found as well
  neighbor->add_request(this);

  // per type: the largest radius sets the cutoff, the smallest mass the contact period
  const int ntypes = atom->ntypes;
  std::vector<double> rad(ntypes + 1, 0.0), mass(ntypes + 1, BIG);
  const double *radius = atom->radius;
  const int *type = atom->type;
  for (int i = 0; i < atom->nlocal; i++) {
    const int t = type[i];
    rad[t] = MAX(rad[t], radius[i]);
    mass[t] = MIN(mass[t], atom->rmass_flag ? atom->rmass[i] : atom->mass[t]);
  }
  MPI_Allreduce(rad.data(), maxrad, ntypes + 1, MPI_DOUBLE, MPI_MAX, world);
  MPI_Allreduce(mass.data(), minmass, ntypes + 1, MPI_DOUBLE, MPI_MIN, world);

  // every type pair this style handles (as set, or mixed from I I and J J; under
  // pair_style hybrid only some are), packed for the kernel; the rest stay zero
  const int np1 = ntypes + 1;
  memory->destroy(params);
  memory->create(params, np1 * np1, "pair:params");
  for (int k = 0; k < np1 * np1; k++) params[k] = {0.0, 0.0, 0.0, 0.0, 0.0};
  for (int i = 1; i <= ntypes; i++)
    for (int j = i; j <= ntypes; j++)
      if (setflag[i][j] || (setflag[i][i] && setflag[j][j])) mix(i, j);
  choose_terms();

  overlap_warned = 0;
}

/* ----------------------------------------------------------------------
   pairs never set by pair_coeff take geometric means of the I I and J J
   values: a term off for either type is off for the pair
------------------------------------------------------------------------- */

double PairGranHookeCohesive::init_one(int i, int j)
{
  mix(i, j);
  return maxrad[i] + maxrad[j] + coeffs[RANGE][i][j];
}

/* ----------------------------------------------------------------------
   complete type pair i,j (mixing it if never set) and its packed copy
------------------------------------------------------------------------- */

void PairGranHookeCohesive::mix(int i, int j)
{
  double value[NKEYS];
  for (int k = 0; k < NKEYS; k++) {
    double **c = coeffs[k];
    if (setflag[i][j] == 0) c[i][j] = sqrt(c[i][i] * c[j][j]);
    c[j][i] = c[i][j];
    value[k] = c[i][j];
  }
  const int np1 = atom->ntypes + 1;
  params[i * np1 + j] = params[j * np1 + i] = {value[KN], value[GAMMAN], value[RANGE],
                                               value[GAMMAS], value[MU]};
}

/* ----------------------------------------------------------------------
   a term no type pair uses is not simulated: pick the kernel without it
------------------------------------------------------------------------- */

void PairGranHookeCohesive::choose_terms()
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
    error->all(FLERR, "Pair gran/hooke/cohesive with shear friction (gammas and mu) requires "
               "per-atom omega and torque (atom_style sphere)");
  if ((dashpot_on || friction_on) && !comm->ghost_velocity)
    error->all(FLERR, "Pair gran/hooke/cohesive with gamman or gammas requires ghost atoms to "
               "store velocities: use comm_modify vel yes");
  check_timestep();
  pick_kernels();
}

/* ----------------------------------------------------------------------
   warn when dt resolves the fastest contact poorly: the undamped period
   2 pi sqrt(m_eff / kn) of the two lightest particles of a type pair, and
   the dashpot's relaxation time m_eff / gamman
------------------------------------------------------------------------- */

void PairGranHookeCohesive::check_timestep()
{
  if (comm->me != 0) return;
  const double dt = update->dt;
  double **const kn = coeffs[KN], **const gamman = coeffs[GAMMAN];
  const int ntypes = atom->ntypes;
  double worst = 0.0, worst_damp = 0.0;
  int wi = 0, wj = 0, di = 0, dj = 0;
  double period = 0.0, relax = 0.0;
  for (int i = 1; i <= ntypes; i++)
    for (int j = i; j <= ntypes; j++) {
      if (minmass[i] >= BIG || minmass[j] >= BIG) continue;    // no atoms of this type
      const double meff = minmass[i] * minmass[j] / (minmass[i] + minmass[j]);
      const double t = 2.0 * MY_PI * sqrt(meff / kn[i][j]);
      if (dt / t > worst) {
        worst = dt / t;
        period = t;
        wi = i;
        wj = j;
      }
      if (gamman[i][j] > 0.0 && dt * gamman[i][j] / meff > worst_damp) {
        worst_damp = dt * gamman[i][j] / meff;
        relax = meff / gamman[i][j];
        di = i;
        dj = j;
      }
    }
  if (worst > DT_WARN)
    error->warning(FLERR, "Pair gran/hooke/cohesive: timestep {} is {:.3g} of the shortest contact "
                   "period {:.4g} (types {} {}, kn {}, lightest mass {}); keep it below {} of the "
                   "period for accuracy (a lone pair turns unstable at 1/pi, a dense packing near 0.18)",
                   dt, worst, period, wi, wj, kn[wi][wj], MIN(minmass[wi], minmass[wj]), DT_WARN);
  if (worst_damp > 1.0)
    error->warning(FLERR, "Pair gran/hooke/cohesive: timestep {} exceeds the dashpot relaxation "
                   "time m_eff/gamman = {:.4g} of types {} {}: the dashpot is integrated unstably",
                   dt, relax, di, dj);
}

/* ---------------------------------------------------------------------- */

template <int DASHPOT, int ATTRACT, int FRICTION, int PLANAR>
void PairGranHookeCohesive::set_kernels()
{
  kernel[0] = &PairGranHookeCohesive::eval<DASHPOT, ATTRACT, FRICTION, PLANAR, 0, 0>;
  kernel[1] = &PairGranHookeCohesive::eval<DASHPOT, ATTRACT, FRICTION, PLANAR, 0, 1>;
  kernel[2] = &PairGranHookeCohesive::eval<DASHPOT, ATTRACT, FRICTION, PLANAR, 1, 0>;
  kernel[3] = &PairGranHookeCohesive::eval<DASHPOT, ATTRACT, FRICTION, PLANAR, 1, 1>;
}

// the kernel for the terms in use and the dimension (2D: the planar kernel)
void PairGranHookeCohesive::pick_kernels()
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
      same = same && p.kn == q.kn && p.gamman == q.gamman && p.range == q.range &&
          p.gammas == q.gammas && p.mu == q.mu;
    }
  if (!same) uniform = -1;

  if (domain->dimension == 2)
    pick_terms<1>();
  else
    pick_terms<0>();
}

template <int PLANAR> void PairGranHookeCohesive::pick_terms()
{
  switch (dashpot_on * 4 + attract_on * 2 + friction_on) {
    case 0: set_kernels<0, 0, 0, PLANAR>(); break;
    case 1: set_kernels<0, 0, 1, PLANAR>(); break;
    case 2: set_kernels<0, 1, 0, PLANAR>(); break;
    case 3: set_kernels<0, 1, 1, PLANAR>(); break;
    case 4: set_kernels<1, 0, 0, PLANAR>(); break;
    case 5: set_kernels<1, 0, 1, PLANAR>(); break;
    case 6: set_kernels<1, 1, 0, PLANAR>(); break;
    default: set_kernels<1, 1, 1, PLANAR>(); break;
  }
}

/* ---------------------------------------------------------------------- */

void PairGranHookeCohesive::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  const int index = (evflag ? 2 : 0) + (force->newton_pair ? 1 : 0);
  (this->*kernel[index])();
  if (vflag_fdotr) virial_fdotr_compute();
}

/* ----------------------------------------------------------------------
   the force kernel; terms that are off compile away with their memory traffic
   PLANAR (dimension 2): x, y forces and the z torque only; LAMMPS keeps z,
   v_z, w_x, w_y at zero in 2D (fix enforce2d), so this is the 3D kernel
   with its exact zeros left out: the same numbers, bit for bit
------------------------------------------------------------------------- */

template <int DASHPOT, int ATTRACT, int FRICTION, int PLANAR, int EVFLAG, int NEWTON_PAIR>
void PairGranHookeCohesive::eval()
{
  constexpr int VEL = DASHPOT || FRICTION;
  const auto *_noalias const x = (Vec3 *) atom->x[0];
  const auto *_noalias const v = VEL ? (Vec3 *) atom->v[0] : nullptr;
  const auto *_noalias const omega = FRICTION ? (Vec3 *) atom->omega[0] : nullptr;
  auto *_noalias const f = (Vec3 *) atom->f[0];
  auto *_noalias const torque = FRICTION ? (Vec3 *) atom->torque[0] : nullptr;
  const double *_noalias const radius = atom->radius;
  const int *_noalias const type = atom->type;
  const int nlocal = atom->nlocal;
  const int np1 = atom->ntypes + 1;
  const double warn = overlap_warn;

  const int inum = list->inum;
  const int *_noalias const ilist = list->ilist;
  const int *_noalias const numneigh = list->numneigh;
  int **const firstneigh = list->firstneigh;

  const bool stats = EVFLAG && eflag_global;
  double tally[NSTATS] = {0.0, 0.0, 0.0, 0.0, 0.0};

#if GRANCOH_PACKED
  // steps without energy or virial, with friction: the packed kernel; the scalar loop below
  // does the rest.  Without friction (one sqrt and one division per pair) collecting the pairs
  // costs more than the lanes save: 10 % more instructions in 2D and 3D, no faster in time
  if (!EVFLAG && FRICTION) {
    // room for a full batch plus the longest possible row: the arrays stay put during the step
    PairBatch &b = *batch;
    b.reserve(PairBatch::SIZE + neighbor->oneatom + 1);
    double *_noalias const bdelx = b.delx, *_noalias const bdely = b.dely,
                           *_noalias const bdelz = b.delz, *_noalias const brsq = b.rsq,
                           *_noalias const bradi = b.radi, *_noalias const bradj = b.radj;
    int *_noalias const bi = b.i, *_noalias const bj = b.j, *_noalias const browend = b.rowend;
    const Param **_noalias const bp = b.p;
    const double coincident2 = COINCIDENT * COINCIDENT;
    const bool avx = have_avx();
    const Param *const uni = uniform >= 0 ? params + uniform : nullptr;    // see pick_kernels()
    int n = 0, nrows = 0;

    // forces of the pairs in the batch, a lane each, then their sums row by row, in list order
    auto flush = [&](int npairs, int nrow) {
      bool check;
      if (avx)
        check = uni ? packed_avx<DASHPOT, FRICTION, PLANAR, 1>(b, b.pad(npairs, 4), uni, v, omega, coincident2, warn)
                    : packed_avx<DASHPOT, FRICTION, PLANAR, 0>(b, b.pad(npairs, 4), uni, v, omega, coincident2, warn);
      else
        check = uni ? packed_sse2<DASHPOT, FRICTION, PLANAR, 1>(b, b.pad(npairs, 2), uni, v, omega, coincident2, warn)
                    : packed_sse2<DASHPOT, FRICTION, PLANAR, 0>(b, b.pad(npairs, 2), uni, v, omega, coincident2, warn);
      const double *_noalias const fx = b.fx, *_noalias const fy = b.fy, *_noalias const fz = b.fz;
      const double *_noalias const tix = b.tix, *_noalias const tiy = b.tiy,
                                  *_noalias const tiz = b.tiz;
      const double *_noalias const tjx = b.tjx, *_noalias const tjy = b.tjy,
                                  *_noalias const tjz = b.tjz;
      int k = 0;
      for (int row = 0; row < nrow; row++) {
        const int i = bi[k];
        double fxi = 0.0, fyi = 0.0, fzi = 0.0, txi = 0.0, tyi = 0.0, tzi = 0.0;
        for (; k < browend[row]; k++) {
          const int j = bj[k];
          if (check) {
            const double radsum = bradi[k] + bradj[k];
            if (brsq[k] <= coincident2 * radsum * radsum) coincident(i, j);
            if (b.delta[k] < -warn * radsum) check_overlap(i, j, b.delta[k], radsum);
          }
          fxi += fx[k];
          fyi += fy[k];
          if (!PLANAR) fzi += fz[k];
          const bool jown = NEWTON_PAIR || j < nlocal;
          if (jown) {
            f[j].x -= fx[k];
            f[j].y -= fy[k];
            if (!PLANAR) f[j].z -= fz[k];
          }
          if (FRICTION) {
            tzi -= tiz[k];
            if (jown) torque[j].z -= tjz[k];
            if (!PLANAR) {
              txi -= tix[k];
              tyi -= tiy[k];
              if (jown) {
                torque[j].x -= tjx[k];
                torque[j].y -= tjy[k];
              }
            }
          }
        }
        add_row_sums<FRICTION, PLANAR>(f[i], torque ? &torque[i] : nullptr, fxi, fyi, fzi, txi, tyi, tzi);
      }
    };

    for (int ii = 0; ii < inum; ii++) {
      const int i = ilist[ii];
      const double xi = x[i].x, yi = x[i].y, zi = PLANAR ? 0.0 : x[i].z;
      const double radi = radius[i];
      const Param *_noalias const prow = params + type[i] * np1;
      const int *_noalias const jlist = firstneigh[i];
      const int jnum = numneigh[i];

      // the pairs within reach, in list order
      const int first = n;
      for (int jj = 0; jj < jnum; jj++) {
        const int j = jlist[jj] & NEIGHMASK;
        const double radj = radius[j];
        double reach = radi + radj;
        if (ATTRACT) reach += uni ? uni->range : prow[type[j]].range;
        double delx, dely, delz, rsq;
        if (!within<PLANAR>(xi, yi, zi, x[j], reach, delx, dely, delz, rsq)) continue;
        if (!uni) bp[n] = prow + type[j];
        bdelx[n] = delx;
        bdely[n] = dely;
        if (!PLANAR) bdelz[n] = delz;
        brsq[n] = rsq;
        bradi[n] = radi;
        bradj[n] = radj;
        bi[n] = i;
        bj[n] = j;
        n++;
      }
      if (n > first) browend[nrows++] = n;
      if (n >= PairBatch::SIZE) {
        flush(n, nrows);
        n = nrows = 0;
      }
    }
    if (n) flush(n, nrows);
    return;
  }
#endif

  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const double xi = x[i].x, yi = x[i].y, zi = PLANAR ? 0.0 : x[i].z;
    const double radi = radius[i];
    const Param *_noalias const prow = params + type[i] * np1;
    const int *_noalias const jlist = firstneigh[i];
    const int jnum = numneigh[i];
    double fxi = 0.0, fyi = 0.0, fzi = 0.0, txi = 0.0, tyi = 0.0, tzi = 0.0;

    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const double radj = radius[j];
      const double radsum = radi + radj;
      const Param &p = prow[type[j]];
      const double reach = ATTRACT ? radsum + p.range : radsum;
      double delx, dely, delz, rsq;
      if (!within<PLANAR>(xi, yi, zi, x[j], reach, delx, dely, delz, rsq)) continue;

      if (rsq <= COINCIDENT * COINCIDENT * radsum * radsum) coincident(i, j);
      const double r = sqrt(rsq);
      const double rinv = 1.0 / r;
      const double n[3] = {delx * rinv, dely * rinv, PLANAR ? 0.0 : delz * rinv};
      const double delta = r - radsum;
      if (delta < -warn * radsum) check_overlap(i, j, delta, radsum);

      double dv[3] = {0.0, 0.0, 0.0}, wsum[3] = {0.0, 0.0, 0.0};
      if (VEL) {
        dv[0] = v[i].x - v[j].x;
        dv[1] = v[i].y - v[j].y;
        if (!PLANAR) dv[2] = v[i].z - v[j].z;
      }
      if (FRICTION) {
        if (!PLANAR) {
          wsum[0] = radi * omega[i].x + radj * omega[j].x;
          wsum[1] = radi * omega[i].y + radj * omega[j].y;
        }
        wsum[2] = radi * omega[i].z + radj * omega[j].z;
      }
      const Contact<DASHPOT, FRICTION, PLANAR> c(p, n, delta, dv, wsum);

      const double fx = c.fn * n[0] + c.ft[0];
      const double fy = c.fn * n[1] + c.ft[1];
      const double fz = PLANAR ? 0.0 : c.fn * n[2] + c.ft[2];
      fxi += fx;
      fyi += fy;
      if (!PLANAR) fzi += fz;
      const bool jown = NEWTON_PAIR || j < nlocal;
      if (jown) {
        f[j].x -= fx;
        f[j].y -= fy;
        if (!PLANAR) f[j].z -= fz;
      }

      if (FRICTION) {
        // torque on i: -(R_i + delta/2) n x F_t; on j: -(R_j + delta/2) n x F_t
        const double cz = n[0] * c.ft[1] - n[1] * c.ft[0];
        const double li = radi + 0.5 * delta;
        const double lj = radj + 0.5 * delta;
        tzi -= li * cz;
        if (jown) torque[j].z -= lj * cz;
        if (!PLANAR) {
          const double cx = n[1] * c.ft[2] - n[2] * c.ft[1];
          const double cy = n[2] * c.ft[0] - n[0] * c.ft[2];
          txi -= li * cx;
          tyi -= li * cy;
          if (jown) {
            torque[j].x -= lj * cx;
            torque[j].y -= lj * cy;
          }
        }
      }

      if (EVFLAG) {
        const double evdwl = eflag_either ? 0.5 * p.kn * (delta * delta - p.range * p.range) : 0.0;
        ev_tally_xyz(i, j, nlocal, NEWTON_PAIR, evdwl, 0.0, fx, fy, fz, delx, dely, delz);
        if (stats) {
          const double w = jown ? 1.0 : 0.5;    // a pair shared with another rank counts half
          tally[NPAIRS] += w;
          if (delta > 0.0) tally[NATTRACT] += w;
          tally[MAXOVERLAP] = fmax(tally[MAXOVERLAP], -delta);
          tally[PDASHPOT] += w * c.pdash;
          tally[PFRICTION] += w * c.pfric;
        }
      }
    }

    add_row_sums<FRICTION, PLANAR>(f[i], torque ? &torque[i] : nullptr, fxi, fyi, fzi, txi, tyi, tzi);
  }

  if (stats) {
    // compute pair sums pvector over ranks: the maximum goes to rank 0 alone
    double maxall;
    MPI_Allreduce(&tally[MAXOVERLAP], &maxall, 1, MPI_DOUBLE, MPI_MAX, world);
    tally[MAXOVERLAP] = (comm->me == 0) ? maxall : 0.0;
    for (int k = 0; k < NSTATS; k++) pvector[k] = tally[k];
  }
}

/* ---------------------------------------------------------------------- */

void PairGranHookeCohesive::check_overlap(int i, int j, double delta, double radsum)
{
  if (overlap_warned) return;
  overlap_warned = 1;
  const double *xi = atom->x[i];
  error->warning(FLERR, "Pair gran/hooke/cohesive: overlap {:.6g} of atoms {} and {} exceeds "
                 "overlap/warn {} of R_i + R_j = {:.6g} at step {} near ({:.6g} {:.6g} {:.6g}); "
                 "the load is more than the springs carry or dt is too large",
                 -delta, atom->tag[i], atom->tag[j], overlap_warn, radsum, update->ntimestep,
                 xi[0], xi[1], xi[2]);
}

void PairGranHookeCohesive::coincident(int i, int j)
{
  const double *xi = atom->x[i];
  error->one(FLERR, "Pair gran/hooke/cohesive: atoms {} and {} coincide at step {} "
             "(at {:.8g} {:.8g} {:.8g}): their normal is undefined",
             atom->tag[i], atom->tag[j], update->ntimestep, xi[0], xi[1], xi[2]);
}

/* ----------------------------------------------------------------------
   one pair for compute pair/local and compute group/group:
   fforce * del is the normal force on i; svector holds
   Fn, Ft_x, Ft_y, Ft_z, delta
------------------------------------------------------------------------- */

double PairGranHookeCohesive::single(int i, int j, int itype, int jtype, double rsq,
                                     double /*factor_coul*/, double /*factor_lj*/, double &fforce)
{
  for (int k = 0; k < single_extra; k++) svector[k] = 0.0;
  fforce = 0.0;
  const Param &p = params[itype * (atom->ntypes + 1) + jtype];
  const double radi = atom->radius[i], radj = atom->radius[j];
  const double radsum = radi + radj;
  const double reach = radsum + p.range;
  if (rsq >= reach * reach) return 0.0;
  if (rsq <= COINCIDENT * COINCIDENT * radsum * radsum) coincident(i, j);

  const double r = sqrt(rsq);
  const double *xi = atom->x[i], *xj = atom->x[j];
  const double n[3] = {(xi[0] - xj[0]) / r, (xi[1] - xj[1]) / r, (xi[2] - xj[2]) / r};
  const double delta = r - radsum;
  double dv[3] = {0.0, 0.0, 0.0}, wsum[3] = {0.0, 0.0, 0.0};
  if (dashpot_on || friction_on)
    for (int k = 0; k < 3; k++) dv[k] = atom->v[i][k] - atom->v[j][k];
  if (friction_on)
    for (int k = 0; k < 3; k++) wsum[k] = radi * atom->omega[i][k] + radj * atom->omega[j][k];
  const Contact<1, 1, 0> c(p, n, delta, dv, wsum);

  fforce = c.fn / r;
  svector[0] = c.fn;
  svector[1] = c.ft[0];
  svector[2] = c.ft[1];
  svector[3] = c.ft[2];
  svector[4] = delta;
  return 0.5 * p.kn * (delta * delta - p.range * p.range);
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
  fwrite(&overlap_warn, sizeof(double), 1, fp);
}

void PairGranHookeCohesive::read_restart_settings(FILE *fp)
{
  if (comm->me == 0) utils::sfread(FLERR, &overlap_warn, sizeof(double), 1, fp, nullptr, error);
  MPI_Bcast(&overlap_warn, 1, MPI_DOUBLE, 0, world);
}

/* ----------------------------------------------------------------------
   data files store the keywords, so read_data passes them back to coeff()
------------------------------------------------------------------------- */

std::string PairGranHookeCohesive::keyword_line(int i, int j) const
{
  std::string line;
  for (int k = 0; k < NKEYS; k++) line += fmt::format(" {} {:.17g}", KEYWORDS[k], coeffs[k][i][j]);
  return line;
}

void PairGranHookeCohesive::write_data(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++) fmt::print(fp, "{}{}\n", i, keyword_line(i, i));
}

void PairGranHookeCohesive::write_data_all(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) fmt::print(fp, "{} {}{}\n", i, j, keyword_line(i, j));
}

/* ---------------------------------------------------------------------- */

void *PairGranHookeCohesive::extract(const char *str, int &dim)
{
  dim = 2;
  for (int k = 0; k < NKEYS; k++)
    if (strcmp(str, KEYWORDS[k]) == 0) return (void *) coeffs[k];
  return nullptr;
}

double PairGranHookeCohesive::memory_usage()
{
  const double np1 = atom->ntypes + 1;
  return Pair::memory_usage() + np1 * np1 * (6.0 * sizeof(double) + sizeof(int) + sizeof(Param));
}
