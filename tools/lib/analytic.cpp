#include "analytic.h"

#include <cmath>

namespace runwaydem::post {

namespace {
constexpr double PI = 3.14159265358979323846;
}

double forrestal_dop(double mass, double caliber, double crh, double rho, double fc, double v)
{
  const double a = 0.5 * caliber;
  const double n = (8.0 * crh - 1.0) / (24.0 * crh * crh);
  const double s = 82.6 * std::pow(fc / 1e6, -0.544);
  const double v1sq = (mass * v * v - 4.0 * PI * a * a * a * s * fc) / (mass + 4.0 * PI * a * a * a * n * rho);
  if (v1sq <= 0.0) return 0.0;    // stops in the crater region (depth <= 4a); not resolved here
  return mass / (2.0 * PI * a * a * rho * n) * std::log(1.0 + n * rho * v1sq / (s * fc)) + 4.0 * a;
}

double ndrc_dop(double mass, double caliber, double fc, double v, double nstar)
{
  const double g = 3.8e-5 * nstar * mass / (caliber * std::sqrt(fc)) * std::pow(v / caliber, 1.8);
  const double xd = g <= 1.0 ? 2.0 * std::sqrt(g) : g + 1.0;
  return xd * caliber;
}

double degen_perforation_thickness(double x, double caliber)
{
  const double xd = x / caliber;
  const double td = xd <= 1.52 ? 2.2 * xd - 0.3 * xd * xd : 0.69 + 1.29 * xd;
  return td * caliber;
}

double ndrc_degen_perforation_velocity(double mass, double caliber, double fc, double h, double nstar)
{
  auto t = [&](double v) { return degen_perforation_thickness(ndrc_dop(mass, caliber, fc, v, nstar), caliber); };
  double lo = 0.0, hi = 100.0;
  while (t(hi) < h && hi < 1e5) hi *= 2.0;
  for (int it = 0; it < 200; it++) {
    const double mid = 0.5 * (lo + hi);
    (t(mid) < h ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}    // namespace runwaydem::post
