// Analytic penetration formulas against hand values, and the Recht-Ipson
// ballistic-limit fit with its bootstrap interval on synthetic data.
#include "analytic.h"
#include "ballistic.h"
#include "input_error.h"
#include "table.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>
#include <vector>

using namespace runwaydem::post;

TEST(Analytic, ForrestalHandValue)
{
  // 13 kg, 76.2 mm, CRH 3 into 23 MPa concrete of 2380 kg/m^3 at 250 m/s, by hand:
  // N = 23/216 = 0.1065, S = 82.6 * 23^-0.544 = 15.02, V1 = 208.5 m/s,
  // P = 5.625 ln(1.0319) + 4a = 0.1768 + 0.1524 = 0.329 m
  EXPECT_NEAR(forrestal_dop(13.0, 0.0762, 3.0, 2380.0, 23e6, 250.0), 0.329, 0.002);
  // deeper for faster shots, heavier projectiles, weaker concrete
  EXPECT_GT(forrestal_dop(13.0, 0.0762, 3.0, 2380.0, 23e6, 337.0), 0.329);
  EXPECT_GT(forrestal_dop(13.0, 0.0762, 3.0, 2380.0, 13e6, 250.0), 0.329);
  EXPECT_EQ(forrestal_dop(13.0, 0.0762, 3.0, 2380.0, 23e6, 20.0), 0.0);    // crater stage only
}

TEST(Analytic, ModifiedNDRCMatchesTheImperialForm)
{
  // imperial: G = (180/sqrt(fc psi)) N* (W lb / d in) (V fps / (1000 d in))^1.8
  const double m = 13.0, d = 0.0762, fc = 23e6, v = 250.0;
  const double W = m / 0.45359237, din = d / 0.0254, fcpsi = fc / 6894.757, vfps = v / 0.3048;
  const double G = 180.0 / std::sqrt(fcpsi) * 1.14 * W / din * std::pow(vfps / (1000.0 * din), 1.8);
  const double x = (G <= 1.0 ? 2.0 * std::sqrt(G) : G + 1.0) * din * 0.0254;
  EXPECT_NEAR(ndrc_dop(m, d, fc, v), x, 0.01 * x);
  EXPECT_NEAR(ndrc_dop(m, d, fc, v), 0.326, 0.002);
}

TEST(Analytic, DegenPerforationThickness)
{
  const double d = 0.1;
  // the two branches meet at x/d = 1.52 (t/d = 2.651)
  EXPECT_NEAR(degen_perforation_thickness(1.52 * d, d), 2.651 * d, 1e-3 * d);
  EXPECT_NEAR(degen_perforation_thickness(1.0 * d, d), 1.9 * d, 1e-12);
  EXPECT_NEAR(degen_perforation_thickness(4.0 * d, d), (0.69 + 1.29 * 4.0) * d, 1e-12);
  const double v = ndrc_degen_perforation_velocity(13.0, 0.0762, 23e6, 0.3);
  EXPECT_NEAR(degen_perforation_thickness(ndrc_dop(13.0, 0.0762, 23e6, v), 0.0762), 0.3, 1e-9);
}

TEST(Ballistic, RechtIpsonRecoversTheLimitWithBootstrapInterval)
{
  const double a = 0.85, p = 2.2, vbl = 210.0;
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 2.0);
  std::vector<double> vs, vr;
  for (double v = 150.0; v <= 300.0; v += 7.5) {
    vs.push_back(v);
    const double t = v > vbl ? a * std::pow(std::pow(v, p) - std::pow(vbl, p), 1.0 / p) : 0.0;
    vr.push_back(t > 0.0 ? std::max(0.0, t + noise(rng)) : 0.0);
  }
  const auto fit = fit_recht_ipson(vs, vr);
  EXPECT_NEAR(fit.vbl, vbl, 3.0);
  EXPECT_NEAR(fit.a, a, 0.05);
  EXPECT_LT(fit.rmse, 3.0);
  const auto bi = bootstrap_vbl(vs, vr, 200, 9);
  EXPECT_GT(bi.samples, 150);
  EXPECT_LE(bi.lo, vbl);
  EXPECT_GE(bi.hi, vbl);
  EXPECT_LT(bi.hi - bi.lo, 20.0);
  EXPECT_THROW(fit_recht_ipson({200, 210, 220, 230}, {0, 0, 0, 0}), InputError);
}

TEST(Ballistic, TwoPerforatingVelocitiesHoldPAtTwo)
{
  // Recht-Ipson with p = 2, a = 0.6, Vbl = 225 m/s: Vr(230) = 0.6 sqrt(230^2 - 225^2) = 28.618,
  // Vr(260) = 0.6 sqrt(260^2 - 225^2) = 78.166 (by hand); three stopped shots below
  const std::vector<double> vs = {200, 215, 222, 230, 260}, vr = {0, 0, 0, 28.618, 78.166};
  const auto fit = fit_recht_ipson(vs, vr);
  EXPECT_TRUE(fit.p_held);
  EXPECT_EQ(fit.p, 2.0);
  EXPECT_EQ(fit.perforating, 2);
  EXPECT_NEAR(fit.vbl, 225.0, 0.05);
  EXPECT_NEAR(fit.a, 0.6, 1e-3);
  EXPECT_EQ(fit.v_stopped, 222.0);
  EXPECT_EQ(fit.v_perforated, 230.0);
  // every resample that keeps both perforating shots passes through them: the same Vbl
  const auto bi = bootstrap_vbl(vs, vr, 200, 3, 0.95, fit.p);
  EXPECT_GT(bi.samples, 50);
  EXPECT_NEAR(bi.lo, 225.0, 0.05);
  EXPECT_NEAR(bi.hi, 225.0, 0.05);
  // with p fitted, two perforating velocities leave one parameter free: refused
  EXPECT_THROW(fit_recht_ipson(vs, vr, -1.0), InputError);
  // the same perforating velocity twice counts once
  EXPECT_THROW(fit_recht_ipson({200, 230, 230, 260}, {0, 28.6, 28.7, 78.2}, -1.0), InputError);
}

TEST(Ballistic, OnePerforatingVelocityGivesTheBracketOnly)
{
  // any Vbl in (260, 290) fits one perforating shot exactly: no fit, the bracket named
  try {
    fit_recht_ipson({200, 230, 260, 290}, {0, 0, 0, 52.3});
    FAIL() << "one perforating shot was fitted";
  } catch (const InputError &e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("got 1"), std::string::npos) << msg;
    EXPECT_NE(msg.find("(260, 290]"), std::string::npos) << msg;
  }
}

// Young (1997): hand values in the report's US units. 13 kg = 28.660 lb, 76.2 mm, CRH 3, 23 MPa,
// 1.83 m wide thick target (Tc = 6), 250 m/s = 820.21 ft/s:
// N = 0.18 sqrt(2.75) + 0.56 = 0.858496; S = 0.085 * 11 * 6^-0.06 * (35/23)^0.3 = 0.952411;
// K = 0.4 * 28.660^0.15 = 0.661686; W/A = 28.660 lb / 7.0686 in^2 -> (W/A)^0.7 = 2.66414;
// D = 0.00178 * S N K (W/A)^0.7 * (820.21 - 100) ft = 1.84780 ft = 0.56321 m (Forrestal's test: 0.62 m)
TEST(Analytic, YoungHandValues)
{
  EXPECT_NEAR(young_nose_ogive(3.0), 0.858496, 1e-6);
  const double s = young_s_concrete(23e6, 0.0762, 1.83, 2.0);
  EXPECT_NEAR(s, 0.952411, 1e-6);
  EXPECT_NEAR(young_dop(13.0, 0.0762, 3.0, s, 250.0), 0.56321, 2e-4);
  // the low-velocity branch joins the high one at 200 ft/s within 1% (Young's two fits)
  const double lo = young_dop(13.0, 0.0762, 3.0, s, 60.9599), hi = young_dop(13.0, 0.0762, 3.0, s, 60.9601);
  EXPECT_NEAR(lo / hi, 1.0, 0.01);
  // narrow target (10 calibres): Ke = 2^0.3 raises S
  EXPECT_NEAR(young_s_concrete(23e6, 0.0762, 0.762, 2.0) / s, std::pow(2.0, 0.3), 1e-9);
  EXPECT_THROW(young_nose_ogive(0.1), InputError);
  EXPECT_THROW(young_s_concrete(23e6, 0.0762, 1.8, 2.0, 12.0), InputError);
}

// Young's refusals name what is wrong
TEST(Analytic, YoungBadInputMessages)
{
  EXPECT_EQ(error_of([] { return young_nose_ogive(0.2); }), "Young: ogive CRH must be at least 0.25, got 0.200000");
  const std::string nan_msg = error_of([] { return young_nose_ogive(std::nan("")); });
  EXPECT_NE(nan_msg.find("Young: ogive CRH must be at least 0.25, got "), std::string::npos) << nan_msg;
  EXPECT_NE(nan_msg.find("nan"), std::string::npos) << nan_msg;
  for (const auto &f : std::vector<std::function<double()>>{[] { return young_s_concrete(0.0, 0.0762, 1.8, 2.0); },
                                                           [] { return young_s_concrete(23e6, -0.07, 1.8, 2.0); },
                                                           [] { return young_s_concrete(23e6, 0.0762, 0.0, 2.0); },
                                                           [] { return young_s_concrete(23e6, 0.0762, 1.8, -1.0); }})
    EXPECT_EQ(error_of(f), "Young: fc, caliber, width and thickness must be positive");
  EXPECT_EQ(error_of([] { return young_s_concrete(23e6, 0.0762, 1.8, 2.0, -0.5); }),
            "Young: rebar percent must lie in [0, 11)");
  EXPECT_EQ(error_of([] { return young_s_concrete(23e6, 0.0762, 1.8, 2.0, 11.0); }),
            "Young: rebar percent must lie in [0, 11)");
  const double s = young_s_concrete(23e6, 0.0762, 1.83, 2.0);
  EXPECT_EQ(error_of([&] { return young_dop(0.0, 0.0762, 3.0, s, 250.0); }), "Young: mass, caliber and S must be positive");
  EXPECT_EQ(error_of([&] { return young_dop(13.0, 0.0, 3.0, s, 250.0); }), "Young: mass, caliber and S must be positive");
  EXPECT_EQ(error_of([&] { return young_dop(13.0, 0.0762, 3.0, -s, 250.0); }), "Young: mass, caliber and S must be positive");
  EXPECT_EQ(young_dop(13.0, 0.0762, 3.0, s, 0.0), 0.0);
}
