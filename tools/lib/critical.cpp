#include "critical.h"

#include "table.h"

#include <cmath>

namespace runwaydem::post {

Criterion parse_criterion(const std::string &s)
{
  if (s == "tip") return Criterion::Tip;
  if (s == "com") return Criterion::Com;
  if (s == "tail") return Criterion::Tail;
  throw InputError("criterion '" + s + "' must be tip, com or tail");
}

std::string criterion_name(Criterion c)
{
  switch (c) {
    case Criterion::Tip: return "tip (nose tip at rest at the interface: DOP = h_c, the paper's reading)";
    case Criterion::Com: return "com (centre of mass - the charge - at rest at the interface: DOP = h_c + s_com)";
    case Criterion::Tail: return "tail (rear face at rest at the interface: DOP = h_c + L)";
  }
  return "?";
}

double criterion_offset(const CriticalOptions &opt)
{
  switch (opt.criterion) {
    case Criterion::Tip: return 0.0;
    case Criterion::Com: return opt.s_com;
    case Criterion::Tail: return opt.length;
  }
  return 0.0;
}

CriticalResult critical_velocity(const std::function<double(double)> &dop, double slab, const CriticalOptions &opt)
{
  if (!(opt.vmax > opt.vmin)) throw InputError("velocity range: vmax must exceed vmin");
  CriticalResult res;
  res.target_depth = slab + criterion_offset(opt);
  auto f = [&](double v) { return dop(v) - res.target_depth; };

  // bracketing: first sign change from below to above the target, then bisection
  const double f_vmin = f(opt.vmin);
  double a = opt.vmin, fa = f_vmin;
  for (double b = opt.vmin + opt.vstep; b <= opt.vmax + 1e-12; b += opt.vstep) {
    const double fb = f(b);
    if (fa < 0.0 && fb >= 0.0) {
      double lo = a, hi = b;
      for (int it = 0; it < 100 && hi - lo > 1e-9; it++) {
        const double mid = 0.5 * (lo + hi);
        (f(mid) < 0.0 ? lo : hi) = mid;
      }
      res.bracketed = true;
      res.v_root = 0.5 * (lo + hi);
      break;
    }
    a = b;
    fa = fb;
  }

  // no upward crossing: say on which side of the range the critical velocity lies
  if (!res.bracketed) res.outside = f_vmin >= 0.0 ? -1 : 1;

  // GA on |DOP(v) - target| over the same range (without a crossing its best is
  // where the DOP comes nearest the target, for a growing DOP the range's end)
  res.ga = ga_minimize([&](const std::vector<double> &v) { return std::fabs(f(v[0])); }, {opt.vmin},
                       {opt.vmax}, opt.ga);
  res.v_ga = res.ga.best[0];
  res.ga_residual = res.ga.fbest;
  return res;
}

}    // namespace runwaydem::post
