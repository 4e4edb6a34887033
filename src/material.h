// Macro-to-micro conversion of the bonded discrete-element model.
//
// The five micro parameters of a bond (Kn, Ks, Xb, Fs0, mu_p) follow from five
// macroscopic properties (E, nu, ft, fc, mu) and the element diameter d through
// the regular-packing formulas, Eqs. (7)-(11) of the reference study
// (doc/material.md gives them with their ranges).  The bond style, the pair
// style and the `dem-params` tool all call these functions.
#ifndef RUNWAYDEM_MATERIAL_H
#define RUNWAYDEM_MATERIAL_H

#include <string>

namespace runwaydem {

struct MacroProperties {
  double E = 0.0;     // Young's modulus [Pa]
  double nu = 0.0;    // Poisson's ratio [-], -1 < nu < 0.2
  double ft = 0.0;    // tensile strength [Pa]
  double fc = 0.0;    // compressive strength [Pa]
  double mu = 0.0;    // internal friction coefficient [-], 1/(2 sqrt 2) <= mu < 1/sqrt 2
};

struct MicroParameters {
  double kn = 0.0;     // normal stiffness [N/m]
  double ks = 0.0;     // shear stiffness [N/m]
  double xb = 0.0;     // tensile breaking displacement [m]
  double fs0 = 0.0;    // initial shear resistance [N]
  double mu_p = 0.0;   // inter-particle friction coefficient [-]
};

// Micro parameters per unit diameter: Kn = kn1*d, Ks = ks1*d, Xb = xb1*d,
// Fs0 = fs01*d^2, mu_p independent of d.  Lets a style evaluate Eqs. (7)-(11)
// for every bond's own diameter with three multiplications.
struct MicroScaling {
  double kn1 = 0.0, ks1 = 0.0, xb1 = 0.0, fs01 = 0.0, mu_p = 0.0;
  MicroParameters at(double d) const { return {kn1 * d, ks1 * d, xb1 * d, fs01 * d * d, mu_p}; }
};

// Which properties a caller needs: the pair style uses only E, nu and mu.
enum class MacroUse { Bond, Contact };

// Empty when the properties are inside the formulas' range, else a message
// naming the first bad value and its limit.
std::string check_macro(const MacroProperties &p, MacroUse use = MacroUse::Bond);

// Eq. (11): inter-particle friction from the internal friction coefficient.
double friction_from_internal(double mu);

// Eqs. (7)-(11) per unit diameter.  Precondition: check_macro(p, use) is empty
// (throws std::invalid_argument with that message otherwise).
MicroScaling micro_scaling(const MacroProperties &p, MacroUse use = MacroUse::Bond);

// Eqs. (7)-(11) at diameter d (d > 0, else std::invalid_argument).
MicroParameters macro_to_micro(const MacroProperties &p, double d);

// Critical time step of a mass-spring pair: sqrt(m_eff / K) with m_eff the
// reduced mass; a stable velocity-Verlet step is below 2*sqrt(m/K), the usual
// DEM choice is a fraction of this value (see doc/material.md).
double critical_timestep(double m_eff, double stiffness);

}    // namespace runwaydem

#endif
