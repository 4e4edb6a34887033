// Analytic cross-checks of DEM / surrogate answers (SI units), printed beside
// them as an outside sanity band (doc/dem_surrogate.md cites the sources):
//  * Forrestal et al. (1994) ogive-nose penetration of semi-infinite concrete,
//    cavity-expansion form with the crater depth 2d:
//      P = m / (2 pi a^2 rho N) ln(1 + N rho V1^2 / (S fc)) + 4a,
//      V1^2 = (m Vs^2 - 4 pi a^3 S fc) / (m + 4 pi a^3 N rho),
//      N = (8 psi - 1) / (24 psi^2) (psi = CRH), S = 82.6 fc[MPa]^-0.544 (Frew et al. 1998)
//  * modified NDRC (Kennedy 1976) in SI: G = 3.8e-5 N* m / (d sqrt(fc)) (V / d)^1.8,
//      x/d = 2 sqrt(G) (G <= 1), x/d = G + 1 (G > 1); N* = 1.14 sharp (ogive) nose
//  * Degen (1980) perforation thickness from the NDRC depth:
//      t/d = 2.2 x/d - 0.3 (x/d)^2 (x/d <= 1.52), t/d = 0.69 + 1.29 x/d (x/d > 1.52)
#ifndef RUNWAYDEM_TOOLS_ANALYTIC_H
#define RUNWAYDEM_TOOLS_ANALYTIC_H

namespace runwaydem::post {

// Forrestal DOP [m]; 0 when the crater stage absorbs the energy (V1^2 < 0)
double forrestal_dop(double mass, double caliber, double crh, double rho_target, double fc, double v);
double ndrc_dop(double mass, double caliber, double fc, double v, double nstar = 1.14);
double degen_perforation_thickness(double x, double caliber);
// velocity at which Degen's perforation thickness (from the NDRC depth) equals h
double ndrc_degen_perforation_velocity(double mass, double caliber, double fc, double h, double nstar = 1.14);

}    // namespace runwaydem::post

#endif
