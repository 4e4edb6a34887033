#include "ballistic.h"

#include "table.h"

#include <unsupported/Eigen/LevenbergMarquardt>
#include <unsupported/Eigen/NumericalDiff>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <sstream>
#include <string>

namespace runwaydem::post {

double RechtIpson::operator()(double v) const
{
  if (v <= vbl) return 0.0;
  return a * std::pow(std::pow(v, p) - std::pow(vbl, p), 1.0 / p);
}

namespace {
// residuals of the Recht-Ipson form; q = (a, p, Vbl), or (a, Vbl) with p held
struct RIResiduals : Eigen::DenseFunctor<double> {
  const std::vector<double> &vs, &vr;
  double p_held;    // > 0: p held at this value
  RIResiduals(const std::vector<double> &s, const std::vector<double> &r, double ph) :
      DenseFunctor<double>(ph > 0.0 ? 2 : 3, static_cast<int>(s.size())), vs(s), vr(r), p_held(ph)
  {
  }
  RechtIpson model(const Eigen::VectorXd &q) const
  {
    RechtIpson m;
    m.a = q[0];
    m.p = p_held > 0.0 ? p_held : std::max(1.0, q[1]);
    m.vbl = q[p_held > 0.0 ? 1 : 2];
    return m;
  }
  int operator()(const Eigen::VectorXd &q, Eigen::VectorXd &f) const
  {
    const RechtIpson m = model(q);
    for (size_t k = 0; k < vs.size(); k++) f[k] = m(vs[k]) - vr[k];
    return 0;
  }
};

std::string velocity(double v)
{
  std::ostringstream os;
  os << v;
  return os.str();
}
}    // namespace

RechtIpson fit_recht_ipson(const std::vector<double> &vs, const std::vector<double> &vr, double p_mode)
{
  if (vs.size() != vr.size() || vs.empty())
    throw InputError("Recht-Ipson fit: " + std::to_string(vs.size()) + " striking and " +
                     std::to_string(vr.size()) + " residual velocities");
  // the data's bracket: Vbl between the fastest stopped shot and the slowest perforating one
  double stopped = 0.0;
  std::set<double> perforating;
  for (size_t k = 0; k < vs.size(); k++) {
    if (vr[k] <= 0.0)
      stopped = std::max(stopped, vs[k]);
    else
      perforating.insert(vs[k]);
  }
  if (perforating.empty()) throw InputError("Recht-Ipson fit: no perforating shot (all residual velocities are 0)");
  const double perf = *perforating.begin();    // the slowest perforating shot
  const int np = static_cast<int>(perforating.size());
  // free parameters: (a, p, Vbl), or (a, Vbl) with p held; each needs a perforating velocity
  const double p_held = p_mode > 0.0 ? p_mode : (p_mode == 0.0 && np < 3 ? 2.0 : 0.0);
  const int nfree = p_held > 0.0 ? 2 : 3;
  if (np < nfree)
    throw InputError("Recht-Ipson fit with " + std::string(p_held > 0.0 ? "p held" : "p fitted") + " needs " +
                     std::to_string(nfree) + " perforating shots at different velocities, got " +
                     std::to_string(np) + ": Vbl lies in (" + velocity(stopped) + ", " + velocity(perf) +
                     "] m/s, between the fastest stopped and the slowest perforating shot");
  const double v0 = stopped > 0.0 && stopped < perf ? 0.5 * (stopped + perf) : 0.9 * perf;
  RechtIpson best;
  double best_sse = 1e300;
  const std::vector<double> starts = p_held > 0.0 ? std::vector<double>{p_held} : std::vector<double>{1.5, 2.0, 3.0};
  for (double p0 : starts) {
    Eigen::VectorXd q(nfree);
    if (nfree == 2)
      q << 1.0, v0;
    else
      q << 1.0, p0, v0;
    RIResiduals f(vs, vr, p_held);
    Eigen::NumericalDiff<RIResiduals> nd(f);
    Eigen::LevenbergMarquardt<Eigen::NumericalDiff<RIResiduals>> lm(nd);
    lm.setMaxfev(2000);
    const auto status = lm.minimize(q);
    Eigen::VectorXd r(vs.size());
    f(q, r);
    const double sse = r.squaredNorm();
    if (sse < best_sse) {
      best_sse = sse;
      best = f.model(q);
      best.status = static_cast<int>(status);
    }
  }
  best.rmse = std::sqrt(best_sse / vs.size());
  best.p_held = p_held > 0.0;
  best.perforating = np;
  best.v_stopped = stopped;
  best.v_perforated = perf;
  return best;
}

BootstrapInterval bootstrap_vbl(const std::vector<double> &vs, const std::vector<double> &vr, int samples,
                                unsigned seed, double level, double p_mode)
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
      est.push_back(fit_recht_ipson(s, r, p_mode).vbl);
    } catch (const InputError &) {
      // a resample with too few perforating velocities for the free parameters: skipped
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
