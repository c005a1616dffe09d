/* -*- c++ -*- ----------------------------------------------------------
   gran/hooke/cohesive plugin for LAMMPS: the force law of one contact,
   written once over the lane type V (S: one pair, P2/P4: packed pairs) and
   used by every driver: the scalar loop, the packed loop, the threaded loop
   and single().  Force law: doc/pair_gran_hooke_cohesive.rst.
------------------------------------------------------------------------- */

#ifndef LMP_PAIR_GRAN_HOOKE_COHESIVE_LAW_H
#define LMP_PAIR_GRAN_HOOKE_COHESIVE_LAW_H

#include "pair_gran_hooke_cohesive_lanes.h"

namespace LAMMPS_NS {
namespace GranCohesive {

  // the coefficients of the pairs in the lanes
  template <class V> struct LaneCoeffs {
    V kn, gamman, gammas, mu;
  };

  /* the relative motion of the pairs (i[l], j[l]) in the lanes: dv = v_i - v_j and
   w = R_i w_i + R_j w_j; in 2D (PLANAR) LAMMPS keeps v_z, w_x, w_y at zero and they are
   left out (exact zeros, so the result is the 3D one bit for bit) */
  template <class V, int DASHPOT, int FRICTION, int PLANAR>
  __attribute__((always_inline)) inline void motion(const Vec3 *v, const Vec3 *omega, const int *i,
                                                    const int *j, V ri, V rj, V dv[3], V w[3])
  {
    const V zero = V::zero();
    dv[0] = dv[1] = dv[2] = w[0] = w[1] = w[2] = zero;
    if (DASHPOT || FRICTION) {
      dv[0] = V::gather(v, i, &Vec3::x) - V::gather(v, j, &Vec3::x);
      dv[1] = V::gather(v, i, &Vec3::y) - V::gather(v, j, &Vec3::y);
      if (!PLANAR) dv[2] = V::gather(v, i, &Vec3::z) - V::gather(v, j, &Vec3::z);
    }
    if (FRICTION) {
      if (!PLANAR) {
        w[0] = ri * V::gather(omega, i, &Vec3::x) + rj * V::gather(omega, j, &Vec3::x);
        w[1] = ri * V::gather(omega, i, &Vec3::y) + rj * V::gather(omega, j, &Vec3::y);
      }
      w[2] = ri * V::gather(omega, i, &Vec3::z) + rj * V::gather(omega, j, &Vec3::z);
    }
  }

  /* The terms of the model, one piece each over the lane type V, composed by Contact at
   compile time: a term that is off (a template flag) is not compiled in, so it costs nothing.
   A new term is one more piece here, its flag and its tests. */

  // the geometry every contact has: the unit normal n from j to i and the gap r - R_i - R_j
  template <class V, int PLANAR> struct Normal {
    V n[3], gap;
    __attribute__((always_inline)) inline Normal(const V del[3], V rsq, V ri, V rj)
    {
      const V r = sqrt(rsq);
      const V rinv = V::all(1.0) / r;
      n[0] = del[0] * rinv;
      n[1] = del[1] * rinv;
      n[2] = PLANAR ? V::zero() : del[2] * rinv;
      gap = r - (ri + rj);
    }
    // the normal part of a relative velocity
    __attribute__((always_inline)) inline V along(const V dv[3]) const
    {
      return PLANAR ? dv[0] * n[0] + dv[1] * n[1] : dv[0] * n[0] + dv[1] * n[1] + dv[2] * n[2];
    }
  };

  // the attraction: the spring acts up to `range` beyond contact, so a pair is a contact
  // while r < R_i + R_j + range; without it (ATTRACT 0) only while the spheres touch
  template <int ATTRACT> inline double contact_reach(double radsum, double range)
  {
    return ATTRACT ? radsum + range : radsum;
  }

  // the normal spring: -kn gap, pushing apart in an overlap, pulling together in the gap
  template <class V> struct Spring {
    __attribute__((always_inline)) static inline V force(const LaneCoeffs<V> &c, V gap)
    {
      return -c.kn * gap;
    }
  };

  // the normal dashpot: -gamman vn added to the normal force, dissipating gamman vn^2
  template <class V> struct Dashpot {
    __attribute__((always_inline)) static inline void add(const LaneCoeffs<V> &c, V vn, V &fn,
                                                          V &pdash)
    {
      fn = fn - c.gamman * vn;
      pdash = c.gamman * vn * vn;
    }
  };

  // the shear friction: viscous, gammas |vt|, capped by Coulomb's mu |fn|, against the sliding
  // velocity vt at the contact point; dissipating |ft| |vt|
  template <class V, int PLANAR> struct CappedShearFriction {
    __attribute__((always_inline)) static inline void add(const LaneCoeffs<V> &c,
                                                          const Normal<V, PLANAR> &nm, V vn,
                                                          const V dv[3], const V w[3], V fn,
                                                          V ft[3], V &pfric)
    {
      const V zero = V::zero(), one = V::all(1.0);
      const V n0 = nm.n[0], n1 = nm.n[1], n2 = nm.n[2];
      // sliding velocity at the contact point: dv - vn n - w x n
      V vt0 = zero, vt1 = zero, vt2 = zero, vtsq = zero;
      if (PLANAR) {
        vt0 = dv[0] - vn * n0 + w[2] * n1;
        vt1 = dv[1] - vn * n1 - w[2] * n0;
        vtsq = vt0 * vt0 + vt1 * vt1;
      } else {
        vt0 = dv[0] - vn * n0 - (w[1] * n2 - w[2] * n1);
        vt1 = dv[1] - vn * n1 - (w[2] * n0 - w[0] * n2);
        vt2 = dv[2] - vn * n2 - (w[0] * n1 - w[1] * n0);
        vtsq = vt0 * vt0 + vt1 * vt1 + vt2 * vt2;
      }
      const V slide = less(zero, vtsq);
      const V vt = sqrt(vtsq);
      const V fmag = min(c.mu * fabs(fn), c.gammas * vt);
      // a pair that does not slide divides by 1 and is then zeroed: no shear force
      const V scale = -fmag / select(slide, vt, one);
      ft[0] = slide & (scale * vt0);
      ft[1] = slide & (scale * vt1);
      if (!PLANAR) ft[2] = slide & (scale * vt2);
      pfric = fmag * vt;
    }

    // the torques of the shear force about the middle of the overlap or gap: what the pair
    // subtracts from the torques of i and j, (R + gap/2) n x ft
    __attribute__((always_inline)) static inline void torques(const Normal<V, PLANAR> &nm, V ri,
                                                              V rj, const V ft[3], V ti[3], V tj[3])
    {
      const V half = V::all(0.5), gap = nm.gap;
      const V n0 = nm.n[0], n1 = nm.n[1], n2 = nm.n[2];
      const V li = ri + half * gap, lj = rj + half * gap;
      const V cz = n0 * ft[1] - n1 * ft[0];
      ti[2] = li * cz;
      tj[2] = lj * cz;
      if (!PLANAR) {
        const V cx = n1 * ft[2] - n2 * ft[1];
        const V cy = n2 * ft[0] - n0 * ft[2];
        ti[0] = li * cx;
        ti[1] = li * cy;
        tj[0] = lj * cx;
        tj[1] = lj * cy;
      }
    }
  };

  /* the contact of the pairs in the lanes, from the separation del = x_i - x_j (rsq its
   square), the radii, the coefficients and the relative motion:
     fn     normal force (positive pushes i away from j), ft the shear force
     f      force on i (on j: -f)
     ti, tj what the pair subtracts from the torques of i and of j
     gap    r - R_i - R_j (negative: overlap)
     pdash, pfric  power dissipated by the dashpot and by the shear friction
   The spring always; the dashpot with DASHPOT, the shear friction and its torques with
   FRICTION (terms that are off are not computed); in 2D (PLANAR) the z parts and the x, y
   torques are exact zeros and are left out. */
  template <class V, int DASHPOT, int FRICTION, int PLANAR> struct Contact {
    V gap, fn, ft[3], f[3], ti[3], tj[3], pdash, pfric;

    __attribute__((always_inline)) inline Contact(const V del[3], V rsq, V ri, V rj,
                                                  const LaneCoeffs<V> &c, const V dv[3],
                                                  const V w[3])
    {
      const V zero = V::zero();
      const Normal<V, PLANAR> nm(del, rsq, ri, rj);
      gap = nm.gap;

      fn = Spring<V>::force(c, gap);
      ft[0] = ft[1] = ft[2] = pdash = pfric = zero;
      if (DASHPOT || FRICTION) {
        const V vn = nm.along(dv);
        if (DASHPOT) Dashpot<V>::add(c, vn, fn, pdash);
        if (FRICTION) CappedShearFriction<V, PLANAR>::add(c, nm, vn, dv, w, fn, ft, pfric);
      }
      // without friction there is no shear force to add (not even a zero)
      f[0] = FRICTION ? fn * nm.n[0] + ft[0] : fn * nm.n[0];
      f[1] = FRICTION ? fn * nm.n[1] + ft[1] : fn * nm.n[1];
      f[2] = PLANAR ? zero : (FRICTION ? fn * nm.n[2] + ft[2] : fn * nm.n[2]);

      ti[0] = ti[1] = ti[2] = tj[0] = tj[1] = tj[2] = zero;
      if (FRICTION) CappedShearFriction<V, PLANAR>::torques(nm, ri, rj, ft, ti, tj);
    }
  };

}    // namespace GranCohesive
}    // namespace LAMMPS_NS

#endif
