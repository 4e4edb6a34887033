// Ballistic limit from residual velocities: the Recht-Ipson form
//   Vr = a (Vs^p - Vbl^p)^(1/p)  for Vs > Vbl,  0 otherwise,
// fitted by least squares (Eigen's LevenbergMarquardt with a numerical
// Jacobian), with a bootstrap percentile interval of Vbl.
#ifndef RUNWAYDEM_TOOLS_BALLISTIC_H
#define RUNWAYDEM_TOOLS_BALLISTIC_H

#include <vector>

namespace runwaydem::post {

struct RechtIpson {
  double a = 1.0, p = 2.0, vbl = 0.0;
  double rmse = 0.0;
  int status = 0;
  bool p_held = false;          // p was held (fewer than 3 perforating velocities), not fitted
  int perforating = 0;          // distinct striking velocities with Vr > 0
  double v_stopped = 0.0;       // fastest stopped shot (0: none)
  double v_perforated = 0.0;    // slowest perforating shot
  double operator()(double vs) const;
};

// p_mode > 0: p held at p_mode; 0 (auto): p fitted with >= 3 distinct
// perforating velocities, held at 2 (Recht and Ipson's energy balance) with 2;
// < 0: p always fitted (>= 3 needed). Fewer perforating velocities than the
// free parameters throw InputError naming the data's bracket of Vbl.
RechtIpson fit_recht_ipson(const std::vector<double> &vs, const std::vector<double> &vr, double p_mode = 0.0);

struct BootstrapInterval {
  double lo = 0.0, hi = 0.0;
  int samples = 0;
};
// resamples fitted with the same p_mode (pass the full fit's: held p or < 0)
BootstrapInterval bootstrap_vbl(const std::vector<double> &vs, const std::vector<double> &vr, int samples,
                                unsigned seed, double level = 0.95, double p_mode = 0.0);

}    // namespace runwaydem::post

#endif
