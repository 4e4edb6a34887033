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
  double operator()(double vs) const;
};

RechtIpson fit_recht_ipson(const std::vector<double> &vs, const std::vector<double> &vr);

struct BootstrapInterval {
  double lo = 0.0, hi = 0.0;
  int samples = 0;
};
BootstrapInterval bootstrap_vbl(const std::vector<double> &vs, const std::vector<double> &vr, int samples,
                                unsigned seed, double level = 0.95);

}    // namespace runwaydem::post

#endif
