/* -*- c++ -*- ----------------------------------------------------------
   gran/hooke/cohesive plugin for LAMMPS: the cohesive granular friction
   model of Matthey and Hansen (1998) as a pair style.

   This software is distributed under the GNU General Public License,
   version 2 (see LICENSE).
------------------------------------------------------------------------- */

#ifndef LMP_PAIR_GRAN_HOOKE_COHESIVE_H
#define LMP_PAIR_GRAN_HOOKE_COHESIVE_H

#include "pair.h"
#include "pair_gran_hooke_cohesive_checks.h"
#include "pair_gran_hooke_cohesive_coeffs.h"
#include "pair_gran_hooke_cohesive_findings.h"

#include <utility>

namespace LAMMPS_NS {

class PairGranHookeCohesive : public Pair {
 public:
  PairGranHookeCohesive(class LAMMPS *);
  ~PairGranHookeCohesive() override;

  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void setup() override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  void write_data(FILE *) override;
  void write_data_all(FILE *) override;
  double single(int, int, int, int, double, double, double, double &) override;
  void *extract(const char *, int &) override;
  void *extract_peratom(const char *, int &) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;

  // coefficients of one type pair, packed for the force law
  using Param = GranCohesive::Param;

  // the force loop's parts (pair_gran_hooke_cohesive_kernel.h)
  struct PairBatch;    // pairs collected for the packed lanes
  struct Rows;         // one driver's share of the loop

  // the pair_coeff keywords: the rows of GranCohesive::COEFFICIENTS
  enum Key { KN, GAMMAN, RANGE, GAMMAS, MU, NKEYS };
  static_assert(NKEYS == GranCohesive::NCOEFFS, "one Key per row of the coefficient table");

  // entries of the global vector (compute pair gran/hooke/cohesive)
  enum { NPAIRS, NATTRACT, MAXOVERLAP, PDASHPOT, PFRICTION, NSTATS };

  // columns of the per-atom dissipated power (fix pair ... dissipation 1)
  enum { DDASHPOT, DFRICTION, DTOTAL, NDISS };

 protected:
  // user coefficients per type pair and keyword, as given or mixed; 0 means "term off"
  double **coeffs[NKEYS];
  double *maxrad;           // largest radius of each type, present or to be inserted
  double *minmass;          // smallest mass of each type, sets the contact period
  double *growth;           // how far a radius of each type may grow within the cutoff
  double **cutinit;         // cutoff of each type pair the neighbor lists were sized for
  int *handled;             // 1 for a type this style has a type pair for (not all under hybrid)
  double cutoff_min;        // pair_style cutoff: the smallest cutoff of every type pair
  double overlap_warn;      // warn once when an overlap exceeds this fraction of R_i + R_j
  int sized;                // cutinit is this run's: fix adapt may not outgrow it
  int terms_stale;          // coefficients changed (fix adapt): choose terms and kernel anew
  bigint natoms_checked;    // atom count minmass was taken for: insertions take it anew
  GranCohesive::DtWarnings dt_warnings;    // which timestep checks are beyond their bound

  // what the force loop found on this rank, written by rank 0 at the next check point
  GranCohesive::Findings findings;

  Param *params;                              // (ntypes+1)^2 packed copy of the coefficients
  int dashpot_on, attract_on, friction_on;    // terms simulated in this run
  int special_on;                             // special bonds may scale or exclude pairs

  // per-atom dissipated power, tallied only on steps fix pair asks for (dissipation_flag)
  int dissipation_flag;    // set by fix pair for the steps it reads the values
  double **dissipation;    // nmax x NDISS: dashpot, friction, their sum
  int nmax_dissipation;
  bigint dissipation_step;    // the step the values are of, -1 before the first

  struct PlainSink;    // tallies energy and virial through Pair
  template <class Sink> using Kernel = void (PairGranHookeCohesive::*)(const Rows &, Sink &);
  // the kernel table's entries: GranCohesive::kernel_entry() (pair_gran_hooke_cohesive_kernel.h)
  static constexpr int NKERNELS = 12;
  Kernel<PlainSink> kernel[NKERNELS];    // for the active terms
  PairBatch *batch;                      // reused from step to step
  int uniform;    // index in params of the coefficients of every type pair, or -1

  void allocate();
  std::string keyword_line(int, int) const;    // " kn ... mu ..." of type pair i, j
  void mix(int, int);
  void check_pair_modify();
  void update_terms();
  void check_coefficient(int, int, int, double) const;
  void take_masses();
  void check_timestep();
  void check_integrators();
  virtual void bind_kernels();
  int kernel_index() const;
  void update_growth();
  void check_radii();
  void check_point();
  void record_overlap(int, int, double, double);
  void record_coincident(int, int);
  void dissipation_begin();
  void dissipation_end();

  template <int DASHPOT, int ATTRACT, int FRICTION, int PLANAR, int EVFLAG, int NEWTON_PAIR,
            int SPECIAL, int DISSIPATION, class Sink>
  void eval(const Rows &, Sink &);
  template <int DASHPOT, int ATTRACT, int FRICTION, int PLANAR, int EVFLAG, int NEWTON_PAIR,
            int SPECIAL, int DISSIPATION, class Sink>
  void scalar_rows(const Rows &, Sink &);
  template <int DASHPOT, int ATTRACT, int PLANAR, int NEWTON_PAIR> void packed_rows(const Rows &);
  template <int PLANAR, int NEWTON_PAIR>
  void scatter_batch(const PairBatch &, int, bool, GranCohesive::Vec3 *, GranCohesive::Vec3 *);
  template <class Sink> void kernel_table(Kernel<Sink> *);
  template <int PLANAR, class Sink, int... TERMS>
  void kernel_rows(Kernel<Sink> *, int, std::integer_sequence<int, TERMS...>);
  template <int TERMS, int PLANAR, class Sink, int... K>
  void kernel_row(Kernel<Sink> *, std::integer_sequence<int, K...>);
};

}    // namespace LAMMPS_NS

#endif
