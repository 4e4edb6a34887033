/* -*- c++ -*- ----------------------------------------------------------
   runwaydem - the failure laws of bond_style bpm/mohr (doc/bond_bpm_mohr.md),
   one object per bond type chosen at bond_coeff:

     brittle   break at Xn > Xb (tension), else at |Fs| > Fs_max (shear),
               Fs_max = Fs0 - mu_p Fn                                    (5)
     rate      dD/dt = (g - 1) / tau, g = max(Xn/Xb, |Fs|/Fs_max),
               break at D >= 1 or g > gmax (a shear overstress: g > gs,
               the shearcap, where given)                               (R1)
     soften    kappa = max over time of g, the forces scaled by
               1 - w = (gc - kappa) / ((gc - 1) kappa), break at kappa >= gc,
               gc = Gf d^2 / (2 Kn Xb^2)                           (S1)-(S3)

   The laws read the bond's elastic state (BondLoad) and its damage history
   value (D or kappa) and say whether the bond fails this step, and how much
   of its force it keeps. They hold no LAMMPS state: tests call them on
   hand-computed bonds (tests/unit/test_bond_failure.cpp).
------------------------------------------------------------------------- */

#ifndef LMP_MOHR_BOND_FAILURE_H
#define LMP_MOHR_BOND_FAILURE_H

#include <cmath>

namespace MohrBond {

enum Failure { NONE = 0, TENSION = 1, SHEAR = 2 };

// the elastic state of one bond at this step
struct BondLoad {
  double xn = 0.0;       // stretch r - r0 (> 0 in tension)
  double xb = 0.0;       // breaking stretch Xb
  double fn = 0.0;       // normal spring force Kn Xn (tension > 0)
  double ks = 0.0;       // shear stiffness Ks
  double s2 = 0.0;       // |Xs|^2 of the shear spring
  double fsmax = 0.0;    // shear strength Fs0 - mu_p Fn, Eq. (5)

  bool over_tension() const { return xn > xb; }
  // |Fs| > Fs_max, compared squared (no sqrt per bond); a non-positive
  // strength fails any shear (and a negative one fails the bond outright)
  bool over_shear() const
  {
    return fsmax <= 0.0 ? s2 > 0.0 || fsmax < 0.0 : ks * ks * s2 > fsmax * fsmax;
  }
  double ratio_tension() const { return xn / xb; }
  double ratio_shear() const { return fsmax > 0.0 ? ks * std::sqrt(s2) / fsmax : INFINITY; }
};

// what one step of a law decides
struct Outcome {
  int failure = NONE;    // NONE: the bond holds
  double keep = 1.0;     // soften: 1 - w of Eq. (S2), scaling tension, shear and damping
};

class FailureLaw {
 public:
  enum Kind { BRITTLE, RATE, SOFTEN };

  // bond_coeff's keywords: rate tau gmax [shearcap gs] (tau > 0), soften Gf
  // (Gf > 0), else brittle
  static FailureLaw from_keywords(double tau, double gmax, double gf, double gmax_shear = 0.0)
  {
    FailureLaw law;
    if (tau > 0.0) {
      law.kind_ = RATE;
      law.tau_ = tau;
      law.gmax_ = gmax;
      law.gmax_shear_ = gmax_shear > 0.0 ? gmax_shear : gmax;
    } else if (gf > 0.0) {
      law.kind_ = SOFTEN;
      law.gf_ = gf;
    }
    return law;
  }

  Kind kind() const { return kind_; }

  // ductility gc = Xc / Xb of a bond of diameter d, Eq. (S1): a crack plane
  // of unit area is crossed by 4 / d^2 bonds (a face-centred cubic packing of
  // spacing d, (100) plane), each dissipating 0.5 Kn Xb Xc on its linear
  // softening branch: 4 / d^2 * 0.5 Kn Xb Xc = Gf  =>  Xc = Gf d^2 / (2 Kn Xb)
  double ductility(double d, double kn, double xb) const
  {
    return kind_ == SOFTEN ? gf_ * d * d / (2.0 * kn * xb * xb) : 0.0;
  }

  // one step of the bond: damage is its history value (D of Eq. R1, kappa
  // of Eq. S2), advanced when update; gc is ductility() (soften only; a
  // softening law with gc <= 1 is brittle)
  Outcome step(const BondLoad &b, double gc, double &damage, bool update, double dt) const
  {
    if (kind_ == SOFTEN && gc > 1.0) return soften(b, gc, damage, update);
    if (kind_ == RATE) return rate(b, damage, update, dt);
    return brittle(b);
  }

  // the force a softened bond keeps between steps (single(), compute bond/local)
  static double kept(double gc, double kappa)
  {
    if (!(gc > 1.0 && kappa > 1.0)) return 1.0;
    const double keep = (gc - kappa) / ((gc - 1.0) * kappa);
    return keep > 0.0 ? keep : 0.0;
  }

 private:
  Kind kind_ = BRITTLE;
  double tau_ = 0.0, gmax_ = 0.0, gmax_shear_ = 0.0, gf_ = 0.0;

  // tension first, then Mohr-Coulomb shear, Eq. (5)
  static Outcome brittle(const BondLoad &b)
  {
    Outcome o;
    if (b.over_tension())
      o.failure = TENSION;
    else if (b.over_shear())
      o.failure = SHEAR;
    return o;
  }

  // the larger overstress ratio and the mode it belongs to
  static double overstress(const BondLoad &b, bool shear, int &mode)
  {
    const double gt = b.ratio_tension();
    const double gs = shear ? b.ratio_shear() : 0.0;
    mode = gt >= gs ? TENSION : SHEAR;
    return gt > gs ? gt : gs;
  }

  // a bond beyond its static strength breaks only once the overstress has
  // lasted long enough (Eq. R1; for a constant stretch rate: strength factor
  // 1 + sqrt(2 tau rate / eps_b)), or at once past its cap: gmax for a
  // tensile overstress, gs for a shear one (the shearcap: concrete's
  // compressive dynamic increase is far below its tensile one, CEB-FIP
  // Model Code 1990 against Malvar and Ross 1998)
  Outcome rate(const BondLoad &b, double &damage, bool update, double dt) const
  {
    Outcome o;
    const bool shear = b.over_shear();
    if (!(b.over_tension() || shear)) return o;
    int mode;
    const double g = overstress(b, shear, mode);
    if (update && std::isfinite(g)) damage += (g - 1.0) * dt / tau_;
    const double cap = mode == SHEAR ? gmax_shear_ : gmax_;
    if (!std::isfinite(g) || damage >= 1.0 || (cap > 0.0 && g > cap)) o.failure = mode;
    return o;
  }

  // the overstress drives a damage on a linear softening envelope: the force
  // on the envelope falls linearly from the strength at g = 1 to zero at
  // g = gc, where the bond breaks; unloading is secant (S2, S3)
  static Outcome soften(const BondLoad &b, double gc, double &kappa, bool update)
  {
    Outcome o;
    double k = kappa;
    const bool shear = b.over_shear();
    if (b.over_tension() || shear) {
      int mode;
      const double g = overstress(b, shear, mode);
      if (!(g < gc)) {
        o.failure = mode;
        return o;
      }
      if (g > k) {
        k = g;
        if (update) kappa = g;
      }
    }
    if (k > 1.0) o.keep = (gc - k) / ((gc - 1.0) * k);
    return o;
  }
};

}    // namespace MohrBond

#endif
