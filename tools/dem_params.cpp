// dem-params: print the micro parameters of the bonded DEM model for given
// macroscopic properties and element diameter(s), Eqs. (7)-(11), and the
// critical time step of one bond.  A thin CLI over src/material.h, the same
// code that `bond_coeff ... macro` and `pair_coeff ... macro` call.

#include "material.h"

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <stdexcept>
#include <vector>

int main(int argc, char **argv)
{
  CLI::App app{"dem-params: micro parameters (Kn, Ks, Xb, Fs0, mu_p) of the bonded DEM model\n"
               "from macroscopic properties, Eqs. (7)-(11) of the reference study."};
  runwaydem::MacroProperties p;
  std::vector<double> diameters;
  double density = 0.0;
  std::string format = "table";
  app.add_option("-E,--youngs-modulus", p.E, "Young's modulus [Pa]")->required();
  app.add_option("--nu,--poisson", p.nu, "Poisson's ratio [-] (-1 < nu < 0.2)")->required();
  app.add_option("--ft,--tensile-strength", p.ft, "tensile strength [Pa]")->required();
  app.add_option("--fc,--compressive-strength", p.fc, "compressive strength [Pa]")->required();
  app.add_option("--mu,--friction", p.mu, "internal friction coefficient [-] (0.3536 <= mu < 0.7071)")
      ->required();
  app.add_option("-d,--diameter", diameters, "element diameter(s) [m]")->required();
  app.add_option("--density", density,
                 "particle density [kg/m^3]: also print the critical time step sqrt(m_eff/Kn)");
  app.add_option("--format", format, "output format: table or csv")
      ->check(CLI::IsMember({"table", "csv"}));
  CLI11_PARSE(app, argc, argv);

  const std::string msg = runwaydem::check_macro(p);
  if (!msg.empty()) {
    std::cerr << "dem-params: error: " << msg << "\n";
    return 2;
  }
  if (density < 0.0) {
    std::cerr << "dem-params: error: density = " << density << " must be > 0\n";
    return 2;
  }

  if (format == "csv")
    std::printf("d_m,Kn_N_per_m,Ks_N_per_m,Xb_m,Fs0_N,mu_p%s\n", density > 0 ? ",tcrit_s,dt_recommended_s" : "");
  else
    std::printf("%12s %14s %14s %14s %14s %10s%s\n", "d [m]", "Kn [N/m]", "Ks [N/m]", "Xb [m]",
                "Fs0 [N]", "mu_p", density > 0 ? "      tcrit [s]  dt<=0.2tc [s]" : "");
  for (double d : diameters) {
    runwaydem::MicroParameters m;
    try {
      m = runwaydem::macro_to_micro(p, d);
    } catch (const std::invalid_argument &e) {
      std::cerr << "dem-params: error: " << e.what() << "\n";
      return 2;
    }
    double tc = 0.0;
    if (density > 0.0) {
      const double mass = density * M_PI * d * d * d / 6.0;
      tc = runwaydem::critical_timestep(0.5 * mass, m.kn);
    }
    if (format == "csv") {
      std::printf("%.9g,%.9g,%.9g,%.9g,%.9g,%.9g", d, m.kn, m.ks, m.xb, m.fs0, m.mu_p);
      if (density > 0.0) std::printf(",%.9g,%.9g", tc, 0.2 * tc);
      std::printf("\n");
    } else {
      std::printf("%12.6g %14.6g %14.6g %14.6g %14.6g %10.6g", d, m.kn, m.ks, m.xb, m.fs0, m.mu_p);
      if (density > 0.0) std::printf(" %14.6g %14.6g", tc, 0.2 * tc);
      std::printf("\n");
    }
  }
  return 0;
}
