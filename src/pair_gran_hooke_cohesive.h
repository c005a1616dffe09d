/* -*- c++ -*- ----------------------------------------------------------
   gran/hooke/cohesive: the cohesive granular friction model of
   Matthey and Hansen (1998) as a LAMMPS pair style, loaded as a plugin.
------------------------------------------------------------------------- */

#ifndef LMP_PAIR_GRAN_HOOKE_COHESIVE_H
#define LMP_PAIR_GRAN_HOOKE_COHESIVE_H

#include "pair.h"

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
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  void write_data(FILE *) override;
  void write_data_all(FILE *) override;
  double single(int, int, int, int, double, double, double, double &) override;
  void *extract(const char *, int &) override;
  double memory_usage() override;

  // coefficients of one type pair, packed for the force kernel
  struct Param {
    double kn, gamman, range, gammas, mu;
  };

  struct PairBatch;    // pairs collected for the packed kernel (pair_gran_hooke_cohesive_packed.h)

  // the pair_coeff keywords, in the order of Param, restart files and data files
  enum Key { KN, GAMMAN, RANGE, GAMMAS, MU, NKEYS };

  // entries of the global vector (compute pair gran/hooke/cohesive)
  enum { NPAIRS, NATTRACT, MAXOVERLAP, PDASHPOT, PFRICTION, NSTATS };

 protected:
  // user coefficients per type pair and keyword, as given or mixed; 0 means "term off"
  double **coeffs[NKEYS];
  double *maxrad;             // largest radius of each type, sets the cutoff
  double *minmass;            // smallest mass of each type, sets the contact period
  double overlap_warn;        // warn once when an overlap exceeds this fraction of R_i + R_j
  int overlap_warned;

  Param *params;              // (ntypes+1)^2 packed copy of the coefficients
  int dashpot_on, attract_on, friction_on;    // terms simulated in this run

  using Kernel = void (PairGranHookeCohesive::*)();
  Kernel kernel[4];           // chosen at init for the active terms; index evflag*2+newton
  PairBatch *batch;           // reused from step to step
  int uniform;                // index in params of the coefficients of every type pair, or -1

  void allocate();
  std::string keyword_line(int, int) const;    // " kn ... mu ..." of type pair i, j
  void mix(int, int);
  void choose_terms();
  void check_timestep();
  void pick_kernels();
  void check_overlap(int, int, double, double);
  [[noreturn]] void coincident(int, int);

  template <int DASHPOT, int ATTRACT, int FRICTION, int PLANAR, int EVFLAG, int NEWTON_PAIR>
  void eval();
  template <int DASHPOT, int ATTRACT, int FRICTION, int PLANAR> void set_kernels();
  template <int PLANAR> void pick_terms();
};

}    // namespace LAMMPS_NS

#endif
