#include "ballistic.h"

#include "table.h"

#include <unsupported/Eigen/LevenbergMarquardt>
#include <unsupported/Eigen/NumericalDiff>

#include <algorithm>
#include <cmath>
#include <random>

namespace runwaydem::post {

double RechtIpson::operator()(double v) const
{
  if (v <= vbl) return 0.0;
  return a * std::pow(std::pow(v, p) - std::pow(vbl, p), 1.0 / p);
}

namespace {
struct RIResiduals : Eigen::DenseFunctor<double> {
  const std::vector<double> &vs, &vr;
  RIResiduals(const std::vector<double> &s, const std::vector<double> &r) :
      DenseFunctor<double>(3, static_cast<int>(s.size())), vs(s), vr(r)
  {
  }
  int operator()(const Eigen::VectorXd &q, Eigen::VectorXd &f) const
  {
    RechtIpson m;
    m.a = q[0];
    m.p = std::max(1.0, q[1]);
    m.vbl = q[2];
    for (size_t k = 0; k < vs.size(); k++) f[k] = m(vs[k]) - vr[k];
    return 0;
  }
};
}    // namespace

RechtIpson fit_recht_ipson(const std::vector<double> &vs, const std::vector<double> &vr)
{
  if (vs.size() != vr.size() || vs.size() < 4)
    throw InputError("Recht-Ipson fit needs at least 4 (Vs, Vr) pairs, got " + std::to_string(vs.size()));
  // start: Vbl between the fastest stopped shot and the slowest perforating one
  double stopped = 0.0, perf = 1e300;
  for (size_t k = 0; k < vs.size(); k++) {
    if (vr[k] <= 0.0)
      stopped = std::max(stopped, vs[k]);
    else
      perf = std::min(perf, vs[k]);
  }
  if (perf == 1e300) throw InputError("Recht-Ipson fit: no perforating shot (all residual velocities are 0)");
  const double v0 = stopped > 0.0 && stopped < perf ? 0.5 * (stopped + perf) : 0.9 * perf;
  RechtIpson best;
  double best_sse = 1e300;
  for (double p0 : {1.5, 2.0, 3.0}) {
    Eigen::VectorXd q(3);
    q << 1.0, p0, v0;
    RIResiduals f(vs, vr);
    Eigen::NumericalDiff<RIResiduals> nd(f);
    Eigen::LevenbergMarquardt<Eigen::NumericalDiff<RIResiduals>> lm(nd);
    lm.setMaxfev(2000);
    const auto status = lm.minimize(q);
    Eigen::VectorXd r(vs.size());
    f(q, r);
    const double sse = r.squaredNorm();
    if (sse < best_sse) {
      best_sse = sse;
      best.a = q[0];
      best.p = std::max(1.0, q[1]);
      best.vbl = q[2];
      best.status = static_cast<int>(status);
    }
  }
  best.rmse = std::sqrt(best_sse / vs.size());
  return best;
}

BootstrapInterval bootstrap_vbl(const std::vector<double> &vs, const std::vector<double> &vr, int samples,
                                unsigned seed, double level)
{
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<size_t> pick(0, vs.size() - 1);
  std::vector<double> est;
  for (int b = 0; b < samples; b++) {
    std::vector<double> s, r;
    for (size_t k = 0; k < vs.size(); k++) {
      const size_t i = pick(rng);
      s.push_back(vs[i]);
      r.push_back(vr[i]);
    }
    try {
      est.push_back(fit_recht_ipson(s, r).vbl);
    } catch (const InputError &) {
      // a resample without any perforating shot: skipped
    }
  }
  BootstrapInterval bi;
  bi.samples = static_cast<int>(est.size());
  if (est.empty()) return bi;
  std::sort(est.begin(), est.end());
  const double alpha = 0.5 * (1.0 - level);
  bi.lo = est[static_cast<size_t>(std::floor(alpha * (est.size() - 1)))];
  bi.hi = est[static_cast<size_t>(std::ceil((1.0 - alpha) * (est.size() - 1)))];
  return bi;
}

}    // namespace runwaydem::post
