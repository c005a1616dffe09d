/* -*- c++ -*- ----------------------------------------------------------
   gran/hooke/cohesive plugin for LAMMPS: how well the timestep resolves a
   contact of the model, for every style that uses it (the pair style, the
   walls).  Nothing here depends on a style's class.
------------------------------------------------------------------------- */

#ifndef LMP_PAIR_GRAN_HOOKE_COHESIVE_CHECKS_H
#define LMP_PAIR_GRAN_HOOKE_COHESIVE_CHECKS_H

#include "math_const.h"

#include <cmath>

namespace LAMMPS_NS {
namespace GranCohesive {

  // the times a contact has: its undamped period and the relaxation times of the dashpot and
  // of the shear friction
  enum { DT_PERIOD, DT_GAMMAN, DT_GAMMAS, NDTCHECKS };

  // dt above this fraction of the period warns (velocity Verlet turns unstable at 1/pi of it
  // for a lone pair, near 0.18 in a dense packing); dt above a relaxation time warns
  inline constexpr double DT_WARN = 0.1;
  inline constexpr double dt_bound(int check)
  {
    return check == DT_PERIOD ? DT_WARN : 1.0;
  }

  // the times of a contact of effective mass meff: 2 pi sqrt(meff / (kn ftm2v)), meff /
  // (gamman ftm2v), meff / (gammas ftm2v), with LAMMPS's ftm2v (force x time / mass to
  // velocity: 1 in lj, si, cgs, micro, nano); 0 for a term that is off
  inline void contact_times(double meff, double kn, double gamman, double gammas, double ftm2v,
                            double times[NDTCHECKS])
  {
    const double rate[NDTCHECKS] = {kn * ftm2v, gamman * ftm2v, gammas * ftm2v};
    for (int c = 0; c < NDTCHECKS; c++) {
      if (!(rate[c] > 0.0))
        times[c] = 0.0;
      else
        times[c] = c == DT_PERIOD ? 2.0 * MathConst::MY_PI * std::sqrt(meff / rate[c])
                                  : meff / rate[c];
    }
  }

  // each check warns when dt crosses its bound, not at every change beyond it: a ramp of fix
  // adapt warns once, and again only after it came back below
  struct DtWarnings {
    int warned[NDTCHECKS] = {0, 0, 0};
    void reset()
    {
      for (auto &w : warned) w = 0;
    }
    // ratio: dt over the check's time; true when this is the crossing to warn of
    bool crossed(int check, double ratio)
    {
      const bool above = ratio > dt_bound(check);
      const bool warn = above && !warned[check];
      warned[check] = above;
      return warn;
    }
  };

}    // namespace GranCohesive
}    // namespace LAMMPS_NS

#endif
