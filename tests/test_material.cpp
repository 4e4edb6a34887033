// Eqs. (7)-(11) against values computed by hand (issue: concrete, nu = 0.15,
// d = 10 mm, E = 30 GPa, ft = 3 MPa, fc = 23 MPa, mu = 0.5).
#include "material.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using runwaydem::MacroProperties;

namespace {
MacroProperties concrete()
{
  MacroProperties p;
  p.E = 30e9;
  p.nu = 0.15;
  p.ft = 3e6;
  p.fc = 23e6;
  p.mu = 0.5;
  return p;
}
}    // namespace

TEST(Material, HandValuesConcrete)
{
  const auto m = runwaydem::macro_to_micro(concrete(), 0.01);
  // Kn = sqrt2 * 30e9 * 0.01 / (4 * 0.7) = 1.51523e8
  EXPECT_NEAR(m.kn, 1.515e8, 0.0005e8);
  // Ks = Kn * 0.25 / 1.15
  EXPECT_NEAR(m.ks, 3.294e7, 0.0005e7);
  // Xb = (3Kn + Ks) / (6 sqrt2 Kn (Kn + Ks)) * 3e6 * 1e-4
  EXPECT_NEAR(m.xb, 6.17e-7, 0.005e-7);
  // Fs0 = (1 - sqrt2 * 0.5) / 6 * 23e6 * 1e-4
  EXPECT_NEAR(m.fs0, 112.3, 0.05);
  // mu_p: I = (sqrt(1.25) + 0.5)^2 = 2.61803, (-2 sqrt2 + sqrt2 I) / (2 + 2I) = 0.120788
  EXPECT_NEAR(m.mu_p, 0.120788, 1e-6);
}

TEST(Material, ScalesWithDiameter)
{
  const auto s = runwaydem::micro_scaling(concrete());
  for (double d : {0.005, 0.01, 0.015}) {
    const auto m = runwaydem::macro_to_micro(concrete(), d);
    EXPECT_DOUBLE_EQ(m.kn, s.kn1 * d);
    EXPECT_DOUBLE_EQ(m.xb, s.xb1 * d);
    EXPECT_NEAR(m.fs0, s.fs01 * d * d, 1e-12 * m.fs0);
  }
}

TEST(Material, RangeErrorsNameValueAndLimit)
{
  auto p = concrete();
  p.nu = 0.283;    // the paper's own concrete: Eq. (8) gives Ks < 0
  auto msg = runwaydem::check_macro(p);
  EXPECT_NE(msg.find("nu = 0.283"), std::string::npos) << msg;
  EXPECT_NE(msg.find("0.2"), std::string::npos) << msg;
  EXPECT_THROW(runwaydem::macro_to_micro(p, 0.01), std::invalid_argument);

  p = concrete();
  p.mu = 0.8;    // Eq. (10) gives Fs0 < 0
  msg = runwaydem::check_macro(p);
  EXPECT_NE(msg.find("mu = 0.8"), std::string::npos) << msg;
  EXPECT_NE(msg.find("Fs0 <= 0"), std::string::npos) << msg;

  p = concrete();
  p.mu = 0.2;    // Eq. (11) gives mu_p < 0
  EXPECT_NE(runwaydem::check_macro(p).find("mu_p < 0"), std::string::npos);

  p = concrete();
  p.E = -1.0;
  EXPECT_NE(runwaydem::check_macro(p).find("E = -1"), std::string::npos);
  p = concrete();
  p.ft = 0.0;
  EXPECT_NE(runwaydem::check_macro(p).find("ft = 0"), std::string::npos);
  p = concrete();
  p.fc = -5.0;
  EXPECT_NE(runwaydem::check_macro(p).find("fc = -5"), std::string::npos);
  // the contact law does not need strengths
  EXPECT_TRUE(runwaydem::check_macro(p, runwaydem::MacroUse::Contact).empty());

  EXPECT_THROW(runwaydem::macro_to_micro(concrete(), 0.0), std::invalid_argument);
  EXPECT_THROW(runwaydem::macro_to_micro(concrete(), -0.01), std::invalid_argument);
}

TEST(Material, CriticalTimestep)
{
  EXPECT_DOUBLE_EQ(runwaydem::critical_timestep(4.0, 16.0), 0.5);
  EXPECT_THROW(runwaydem::critical_timestep(0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(runwaydem::critical_timestep(1.0, -1.0), std::invalid_argument);
}
