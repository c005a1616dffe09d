/* -*- c++ -*- ----------------------------------------------------------
   gran/hooke/cohesive plugin for LAMMPS: the coefficients of the contact
   model, one row each.  Parsing, the bounds every change of a coefficient
   is held to (pair_coeff, fix adapt, read_restart, read_data), the order of
   restart and data files and the names extract() gives all come from this
   table.  Nothing here depends on the Pair class.
------------------------------------------------------------------------- */

#ifndef LMP_PAIR_GRAN_HOOKE_COHESIVE_COEFFS_H
#define LMP_PAIR_GRAN_HOOKE_COHESIVE_COEFFS_H

#include "pair_gran_hooke_cohesive_lanes.h"

#include <cmath>
#include <string>

namespace LAMMPS_NS {
namespace GranCohesive {

  struct Coefficient {
    const char *keyword;
    double Param::*member;
    bool positive;       // must be > 0 (required); otherwise >= 0, and 0 switches its term off
    const char *term;    // what it sets (manual, messages)
  };

  // in the order of Param, restart files and data files
  inline constexpr Coefficient COEFFICIENTS[] = {
      {"kn", &Param::kn, true, "normal spring"},
      {"gamman", &Param::gamman, false, "normal dashpot"},
      {"range", &Param::range, false, "attraction beyond contact"},
      {"gammas", &Param::gammas, false, "shear friction"},
      {"mu", &Param::mu, false, "Coulomb cap of the shear friction"},
  };
  inline constexpr int NCOEFFS = sizeof(COEFFICIENTS) / sizeof(COEFFICIENTS[0]);

  // the row of a keyword, or -1
  inline int coefficient_index(const std::string &keyword)
  {
    for (int k = 0; k < NCOEFFS; k++)
      if (keyword == COEFFICIENTS[k].keyword) return k;
    return -1;
  }

  // "" when value is allowed for coefficient k, else the bound it breaks ("> 0", ">= 0")
  inline const char *bound_broken(int k, double value)
  {
    const bool positive = COEFFICIENTS[k].positive;
    if (std::isfinite(value) && (positive ? value > 0.0 : value >= 0.0)) return "";
    return positive ? "> 0" : ">= 0";
  }

  // a type pair never set takes the geometric mean of its types' values: a term off for
  // either type is off for the pair
  inline double mixed(double vi, double vj)
  {
    return std::sqrt(vi * vj);
  }

}    // namespace GranCohesive
}    // namespace LAMMPS_NS

#endif
