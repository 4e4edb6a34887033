// The failure laws of bond_style bpm/mohr (pair_styles/mohr_bond_failure.h)
// on hand-computed bonds, without LAMMPS: brittle tension and Mohr-Coulomb
// shear (Eq. 5), the rate law's damage (Eq. R1), softening (Eqs. S1-S3).

#include "mohr_bond_failure.h"

#include <gtest/gtest.h>

using MohrBond::BondLoad;
using MohrBond::FailureLaw;

namespace {

// a bond of Xb = 1e-5 m, Ks = 2e7 N/m and shear strength fsmax, stretched by xn
BondLoad load(double xn, double shear = 0.0, double fsmax = 100.0)
{
  BondLoad b;
  b.xn = xn;
  b.xb = 1e-5;
  b.fn = 1e8 * xn;
  b.ks = 2e7;
  b.s2 = shear * shear;
  b.fsmax = fsmax;
  return b;
}

}    // namespace

TEST(BondFailure, BrittleTensionThenShear)
{
  const FailureLaw law = FailureLaw::from_keywords(0.0, 0.0, 0.0);
  EXPECT_EQ(law.kind(), FailureLaw::BRITTLE);
  double d = 0.0;
  EXPECT_EQ(law.step(load(0.9e-5), 0.0, d, true, 1e-6).failure, MohrBond::NONE);
  EXPECT_EQ(law.step(load(1.1e-5), 0.0, d, true, 1e-6).failure, MohrBond::TENSION);
  // |Fs| = 2e7 * 4e-6 = 80 N: holds under 100 N, fails under 79 N
  EXPECT_EQ(law.step(load(0.0, 4e-6, 100.0), 0.0, d, true, 1e-6).failure, MohrBond::NONE);
  EXPECT_EQ(law.step(load(0.0, 4e-6, 79.0), 0.0, d, true, 1e-6).failure, MohrBond::SHEAR);
  // a tension past the shear strength's root (Fs_max < 0) fails even unsheared
  EXPECT_EQ(law.step(load(0.0, 0.0, -1.0), 0.0, d, true, 1e-6).failure, MohrBond::SHEAR);
  EXPECT_EQ(law.step(load(0.0, 0.0, 0.0), 0.0, d, true, 1e-6).failure, MohrBond::NONE);
  EXPECT_DOUBLE_EQ(law.step(load(0.9e-5), 0.0, d, true, 1e-6).keep, 1.0);
  EXPECT_EQ(d, 0.0);
}

TEST(BondFailure, RateDamageAccumulates)
{
  // g = 2 at dt / tau = 0.25: D grows by (g - 1) dt / tau = 0.25 a step, Eq. (R1)
  const FailureLaw law = FailureLaw::from_keywords(4e-6, 0.0, 0.0);
  EXPECT_EQ(law.kind(), FailureLaw::RATE);
  double damage = 0.0;
  for (int step = 1; step <= 3; step++) {
    EXPECT_EQ(law.step(load(2e-5), 0.0, damage, true, 1e-6).failure, MohrBond::NONE) << "step " << step;
    EXPECT_DOUBLE_EQ(damage, 0.25 * step);
  }
  EXPECT_EQ(law.step(load(2e-5), 0.0, damage, true, 1e-6).failure, MohrBond::TENSION);
  EXPECT_DOUBLE_EQ(damage, 1.0);
  // not advanced outside the time integration (setup, single)
  double held = 0.5;
  EXPECT_EQ(law.step(load(2e-5), 0.0, held, false, 1e-6).failure, MohrBond::NONE);
  EXPECT_EQ(held, 0.5);
  // below the static strength nothing accumulates
  double none = 0.0;
  law.step(load(0.5e-5), 0.0, none, true, 1e-6);
  EXPECT_EQ(none, 0.0);
  // shear overstress: |Fs| = 2e7 * 1e-5 = 200 N against 100 N, g = 2
  double ds = 0.0;
  law.step(load(0.0, 1e-5, 100.0), 0.0, ds, true, 1e-6);
  EXPECT_DOUBLE_EQ(ds, 0.25);
}

TEST(BondFailure, RateCapBreaksAtOnce)
{
  const FailureLaw law = FailureLaw::from_keywords(1.0, 3.0, 0.0);
  double damage = 0.0;
  EXPECT_EQ(law.step(load(2.9e-5), 0.0, damage, true, 1e-6).failure, MohrBond::NONE);
  EXPECT_EQ(law.step(load(3.1e-5), 0.0, damage, true, 1e-6).failure, MohrBond::TENSION);
  double ds = 0.0;    // a non-positive strength with shear: g infinite, shear failure
  EXPECT_EQ(law.step(load(0.0, 1e-6, 0.0), 0.0, ds, true, 1e-6).failure, MohrBond::SHEAR);
}

TEST(BondFailure, SoftenLinearEnvelope)
{
  // gc = Gf d^2 / (2 Kn Xb^2) = 200 * 4e-4 / (2e8 * 1e-10) = 4, Eq. (S1)
  const FailureLaw law = FailureLaw::from_keywords(0.0, 0.0, 200.0);
  EXPECT_EQ(law.kind(), FailureLaw::SOFTEN);
  const double gc = law.ductility(0.02, 1e8, 1e-5);
  EXPECT_DOUBLE_EQ(gc, 4.0);
  double kappa = 0.0;
  EXPECT_DOUBLE_EQ(law.step(load(0.5e-5), gc, kappa, true, 1e-6).keep, 1.0);
  // at g = 2 the envelope carries (gc - g) / (gc - 1) = 2/3 of the strength,
  // i.e. 1/3 of the elastic force 2 Kn Xb, Eq. (S2)
  const auto o = law.step(load(2e-5), gc, kappa, true, 1e-6);
  EXPECT_EQ(o.failure, MohrBond::NONE);
  EXPECT_DOUBLE_EQ(kappa, 2.0);
  EXPECT_DOUBLE_EQ(o.keep, 1.0 / 3.0);
  // unloading is secant: kappa and the kept fraction stay, Eq. (S3)
  EXPECT_DOUBLE_EQ(law.step(load(1e-5), gc, kappa, true, 1e-6).keep, 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(kappa, 2.0);
  EXPECT_DOUBLE_EQ(FailureLaw::kept(gc, kappa), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(FailureLaw::kept(gc, 0.5), 1.0);
  EXPECT_DOUBLE_EQ(FailureLaw::kept(gc, 5.0), 0.0);
  // not advanced when update is off
  double k0 = 0.0;
  law.step(load(3e-5), gc, k0, false, 1e-6);
  EXPECT_EQ(k0, 0.0);
  // g reaching gc breaks the bond
  EXPECT_EQ(law.step(load(4e-5), gc, kappa, true, 1e-6).failure, MohrBond::TENSION);
  // a ductility <= 1 is brittle
  double kb = 0.0;
  EXPECT_EQ(law.step(load(1.1e-5), 0.9, kb, true, 1e-6).failure, MohrBond::TENSION);
  EXPECT_DOUBLE_EQ(FailureLaw::from_keywords(0.0, 0.0, 0.0).ductility(0.02, 1e8, 1e-5), 0.0);
}

TEST(BondFailure, ShearCapBreaksShearSooner)
{
  // rate tau 1 s gmax 10 shearcap 1.3: a shear overstress of 1.5 breaks at
  // once, a tensile one of 1.5 only accumulates damage (0.5 dt / tau)
  const FailureLaw law = FailureLaw::from_keywords(1.0, 10.0, 0.0, 1.3);
  double ds = 0.0, dt_ = 0.0;
  EXPECT_EQ(law.step(load(0.0, 7.5e-6, 100.0), 0.0, ds, true, 1e-6).failure, MohrBond::SHEAR);    // 150 N / 100 N
  EXPECT_EQ(law.step(load(1.5e-5), 0.0, dt_, true, 1e-6).failure, MohrBond::NONE);
  EXPECT_DOUBLE_EQ(dt_, 0.5e-6);
  double dh = 0.0;    // a shear overstress of 1.2 holds, below the cap
  EXPECT_EQ(law.step(load(0.0, 6e-6, 100.0), 0.0, dh, true, 1e-6).failure, MohrBond::NONE);
  EXPECT_NEAR(dh, 0.2e-6, 1e-18);
  // without the shearcap, gmax caps both modes
  const FailureLaw both = FailureLaw::from_keywords(1.0, 10.0, 0.0);
  double d2 = 0.0;
  EXPECT_EQ(both.step(load(0.0, 7.5e-6, 100.0), 0.0, d2, true, 1e-6).failure, MohrBond::NONE);
}
