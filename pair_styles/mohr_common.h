/* -*- c++ -*- ----------------------------------------------------------
   runwaydem - pieces shared by bond_style bpm/mohr and pair_style
   mohr/contact: contact kinematics and the coefficient syntax
     <micro|macro> v1 ... vN [damp beta_n beta_t]
------------------------------------------------------------------------- */

#ifndef LMP_MOHR_COMMON_H
#define LMP_MOHR_COMMON_H

#include <cmath>

namespace LAMMPS_NS {
class LAMMPS;

class Bond;
class Force;
class Pair;

namespace MohrCommon {

enum Mode { MICRO = 0, MACRO = 1 };

struct CoeffArgs {
  int mode = MICRO;
  double val[5] = {0.0, 0.0, 0.0, 0.0, 0.0};
  double beta_n = 0.0, beta_t = 0.0;
  double friction = -1.0;    // `friction mu_c` (pair only); < 0: not given
  double rolling = 0.0;      // `rolling mu_r` or `rollspring mu_r eta_r` (pair only): rolling friction; 0: none
  double roll_eta = -1.0;    // `rollspring mu_r eta_r`: the rolling spring's damping ratio; < 0: `rolling` (model A)
  int rolling_keywords = 0;  // how many of `rolling`, `rollspring` were given (at most one)
  double crush = 0.0;        // `crush sigma_c lock` (pair only): crushing strength; 0: elastic contact
  double lock = 0.0;         // largest plastic overlap, a fraction of the smaller radius
  double harden = 0.0;       // `harden h` (pair only, with crush): the yield force rises to (1 + h) F_c at the lock
  double confine = 0.0;      // `confine k` (pair only, with crush): the yield stress rises by k times the spheres' mean stress
  double crush_d0 = 0.0;     // `crushsize d0 m` (pair only, with crush): sigma_c is the strength at d = d0 [m]; 0: none
  double crush_m = 0.0;      // the size exponent: the strength at d is sigma_c (d / d0)^-m
  double tau = 0.0;          // `rate tau gmax` (bond only): overstress time [s]; 0: off
  double gmax = 0.0;         // largest overstress ratio; 0: no cap
  double gmax_shear = 0.0;   // `shearcap gs` (bond only, with rate): the cap of a shear overstress; 0: gmax
  double gf = 0.0;           // `soften Gf` (bond only): fracture energy [J/m^2]; 0: brittle
};

// Parse arg[0] = micro|macro, arg[1..nvalues], then optional `damp bn bt`,
// where allow_friction is true `friction mu_c`, `rolling mu_r` or `rollspring mu_r eta_r`,
// `crush sigma_c lock`, `harden h`, `confine k`
// and `crushsize d0 m`, where allow_rate is true
// `rate tau gmax`, `shearcap gs` and `soften Gf` (the bond-only failure keywords).
// `cmd` names the command in error messages (e.g. "bond_coeff bpm/mohr").
CoeffArgs parse_coeff(LAMMPS *lmp, const char *cmd, int nvalues, int narg, char **arg,
                      bool allow_friction = false, bool allow_rate = false);

// Tangential relative velocity of the contact point of spheres 1 and 2 with
// lever arms a1, a2 along the unit normal n (from 2 to 1):
//   v_c = v1 + w1 x (-a1 n) - v2 - w2 x (a2 n) = vr - (a1 w1 + a2 w2) x n,
// minus its normal part.  w1, w2 may be null (no rotation).  Returns vr.n.
inline double tangential_velocity(const double *v1, const double *v2, const double *w1,
                                  const double *w2, double a1, double a2, const double n[3],
                                  double vt[3])
{
  const double vrx = v1[0] - v2[0], vry = v1[1] - v2[1], vrz = v1[2] - v2[2];
  const double vn = vrx * n[0] + vry * n[1] + vrz * n[2];
  vt[0] = vrx - vn * n[0];
  vt[1] = vry - vn * n[1];
  vt[2] = vrz - vn * n[2];
  if (w1) {
    const double wx = a1 * w1[0] + a2 * w2[0];
    const double wy = a1 * w1[1] + a2 * w2[1];
    const double wz = a1 * w1[2] + a2 * w2[2];
    vt[0] -= wy * n[2] - wz * n[1];
    vt[1] -= wz * n[0] - wx * n[2];
    vt[2] -= wx * n[1] - wy * n[0];
  }
  return vn;
}

// Rotate a stored shear displacement into the plane normal to n, keeping its
// magnitude, then add this step's tangential displacement vt*dt.  Removing
// the normal part sdn leaves |s|^2 (1 - x), x = sdn^2 / |s|^2; the magnitude
// is restored by 1/sqrt(1 - x), by its series 1 + x/2 + 3x^2/8 when x is
// tiny (the usual per-step rotation; error below 1e-12 for x < 1e-4).
inline void update_shear(double s[3], const double n[3], const double vt[3], double dt)
{
  const double smag2 = s[0] * s[0] + s[1] * s[1] + s[2] * s[2];
  if (smag2 > 0.0) {
    const double sdn = s[0] * n[0] + s[1] * n[1] + s[2] * n[2];
    const double x = sdn * sdn / smag2;
    double scale;
    if (x < 1e-4)
      scale = 1.0 + x * (0.5 + 0.375 * x);
    else if (x < 1.0)
      scale = 1.0 / std::sqrt(1.0 - x);
    else
      scale = 0.0;    // displacement along the normal only: nothing left in the plane
    s[0] = (s[0] - sdn * n[0]) * scale;
    s[1] = (s[1] - sdn * n[1]) * scale;
    s[2] = (s[2] - sdn * n[2]) * scale;
  }
  s[0] += vt[0] * dt;
  s[1] += vt[1] * dt;
  s[2] += vt[2] * dt;
}

// this package's pair and bond as LAMMPS holds them, with or without the
// OPENMP suffix (pair_style mohr/contact/omp, bond_style bpm/mohr/omp):
// the pair mohr/contact (one instance, or hybrid's only one), the bond
// bpm/mohr (or hybrid's), nullptr where there is none
Pair *contact_pair(Force *);
Bond *mohr_bond(Force *);

// x += v, atomically where OpenMP threads share x (the confinement sums)
inline void add_shared(double &x, double v, bool atomic)
{
  if (atomic) {
#if defined(_OPENMP)
#pragma omp atomic
#endif
    x += v;
  } else {
    x += v;
  }
}

}    // namespace MohrCommon
}    // namespace LAMMPS_NS

#endif
