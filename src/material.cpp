#include "material.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace runwaydem {

namespace {
constexpr double SQRT2 = 1.41421356237309504880;
// Eq. (8) gives Ks <= 0 for nu >= 0.2; Eq. (7) diverges at nu = 0.5.
constexpr double NU_MAX = 0.2;
// Eq. (10) gives Fs0 <= 0 for mu >= 1/sqrt(2).
constexpr double MU_MAX = 1.0 / SQRT2;
// Eq. (11) gives mu_p < 0 for mu < 1/(2 sqrt 2), where I < 2.
constexpr double MU_MIN = 1.0 / (2.0 * SQRT2);

std::string fmt(double v)
{
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}
}    // namespace

std::string check_macro(const MacroProperties &p, MacroUse use)
{
  if (!(p.E > 0.0) || !std::isfinite(p.E)) return "Young's modulus E = " + fmt(p.E) + " must be > 0";
  if (!(p.nu > -1.0) || !(p.nu < NU_MAX))
    return "Poisson's ratio nu = " + fmt(p.nu) +
        " is outside the range of Eq. (8): need -1 < nu < 0.2 (nu >= 0.2 gives Ks <= 0)";
  if (!(p.mu >= MU_MIN) || !(p.mu < MU_MAX))
    return "internal friction mu = " + fmt(p.mu) +
        " is outside the range of Eqs. (10)-(11): need 0.353553 <= mu < 0.707107 "
        "(mu >= 1/sqrt(2) gives Fs0 <= 0, mu < 1/(2 sqrt(2)) gives mu_p < 0)";
  if (use == MacroUse::Bond) {
    if (!(p.ft > 0.0) || !std::isfinite(p.ft)) return "tensile strength ft = " + fmt(p.ft) + " must be > 0";
    if (!(p.fc > 0.0) || !std::isfinite(p.fc))
      return "compressive strength fc = " + fmt(p.fc) + " must be > 0";
  }
  return {};
}

double friction_from_internal(double mu)
{
  // Eq. (11): mu_p = (-2 sqrt2 + sqrt2 I) / (2 + 2 I),  I = (sqrt(1 + mu^2) + mu)^2
  const double s = std::sqrt(1.0 + mu * mu) + mu;
  const double I = s * s;
  return (-2.0 * SQRT2 + SQRT2 * I) / (2.0 + 2.0 * I);
}

MicroScaling micro_scaling(const MacroProperties &p, MacroUse use)
{
  const std::string msg = check_macro(p, use);
  if (!msg.empty()) throw std::invalid_argument(msg);
  MicroScaling s;
  s.kn1 = SQRT2 * p.E / (4.0 * (1.0 - 2.0 * p.nu));                    // Eq. (7), per unit d
  s.ks1 = s.kn1 * (1.0 - 5.0 * p.nu) / (1.0 + p.nu);                   // Eq. (8)
  s.mu_p = friction_from_internal(p.mu);                               // Eq. (11)
  if (use == MacroUse::Bond) {
    // Eq. (9): Xb = (3Kn + Ks) / (6 sqrt2 Kn (Kn + Ks)) ft d^2; with Kn, Ks ~ d it is ~ d
    s.xb1 = (3.0 * s.kn1 + s.ks1) / (6.0 * SQRT2 * s.kn1 * (s.kn1 + s.ks1)) * p.ft;
    s.fs01 = (1.0 - SQRT2 * p.mu) / 6.0 * p.fc;                        // Eq. (10), per d^2
  }
  return s;
}

MicroParameters macro_to_micro(const MacroProperties &p, double d)
{
  if (!(d > 0.0) || !std::isfinite(d))
    throw std::invalid_argument("element diameter d = " + fmt(d) + " must be > 0");
  return micro_scaling(p, MacroUse::Bond).at(d);
}

double critical_timestep(double m_eff, double stiffness)
{
  if (!(m_eff > 0.0)) throw std::invalid_argument("mass " + fmt(m_eff) + " must be > 0");
  if (!(stiffness > 0.0)) throw std::invalid_argument("stiffness " + fmt(stiffness) + " must be > 0");
  return std::sqrt(m_eff / stiffness);
}

}    // namespace runwaydem
