#include "stress_strain.h"

#include "table.h"

#include <algorithm>
#include <cmath>

namespace runwaydem::post {

CurveSummary analyse_curve(const std::vector<double> &strain, const std::vector<double> &stress, double lo, double hi,
                           const std::vector<double> &lateral, const std::vector<double> &broken, double burst)
{
  if (!broken.empty() && broken.size() != strain.size())
    throw InputError("broken-bond column has " + std::to_string(broken.size()) + " points, the curve " +
                     std::to_string(strain.size()));
  if (!lateral.empty() && lateral.size() != strain.size())
    throw InputError("lateral strain has " + std::to_string(lateral.size()) + " points, the curve " +
                     std::to_string(strain.size()));
  if (strain.size() != stress.size() || strain.size() < 3)
    throw InputError("stress-strain curve needs at least 3 points, got " + std::to_string(strain.size()));
  CurveSummary s;
  // peak of the 3-point running median: a single-sample burst (the platens
  // hit by the energy released when the specimen snaps) is not the strength
  size_t kmax = stress.size();
  if (burst > 0.0) {
    double gmax = 0.0, run = 0.0;
    for (double x : stress) gmax = std::max(gmax, x);
    for (size_t k = 1; k < stress.size(); k++) {
      run = std::max(run, stress[k - 1]);
      // only past half the largest stress: on the rising branch a coarsely
      // sampled curve (triaxial.in) rises by more than `burst` between samples
      const bool failing = run > 0.5 * gmax && (broken.empty() || broken[k] > broken[k - 1]);
      if (failing && run > 0.0 && stress[k] - stress[k - 1] > burst * run) {
        kmax = k;
        s.burst_strain = strain[k];
        break;
      }
    }
  }
  long ip = 0;
  s.peak = -1e300;
  for (size_t k = 1; k + 1 < kmax; k++) {
    double a = stress[k - 1], b = stress[k], c = stress[k + 1];
    const double med = std::max(std::min(a, b), std::min(std::max(a, b), c));
    if (med > s.peak) {
      s.peak = med;
      ip = static_cast<long>(k);
    }
  }
  s.strain_at_peak = strain[ip];
  if (!(s.peak > 0.0)) throw InputError("stress-strain curve has no positive stress");
  // least-squares slopes of stress and lateral strain against axial strain
  // on the window [lo, hi] x peak of the rising branch
  long kend = ip;
  if (!broken.empty()) {
    long kb = 0, inwin = 0;
    while (kb <= ip && broken[kb] <= 0.0) {
      if (stress[kb] >= lo * s.peak && stress[kb] <= hi * s.peak) inwin++;
      kb++;
    }
    if (inwin >= 5 && kb <= ip) {
      kend = kb - 1;
      s.fit_before_first_break = true;
    }
  }
  double sx = 0, sy = 0, sxx = 0, sxy = 0, sl = 0, sxl = 0;
  int n = 0;
  for (long k = 0; k <= kend; k++) {
    if (stress[k] < lo * s.peak || stress[k] > hi * s.peak) continue;
    sx += strain[k];
    sy += stress[k];
    sxx += strain[k] * strain[k];
    sxy += strain[k] * stress[k];
    if (!lateral.empty()) {
      sl += lateral[k];
      sxl += strain[k] * lateral[k];
    }
    n++;
  }
  s.points_in_fit = n;
  const double den = n * sxx - sx * sx;
  s.poisson = std::nan("");
  if (n >= 2 && den > 0.0) {
    s.modulus = (n * sxy - sx * sy) / den;
    if (!lateral.empty()) s.poisson = (n * sxl - sx * sl) / den;
  }
  return s;
}

CurveSummary analyse_curve(const Table &t, const std::string &xcol, const std::string &ycol, double lo, double hi,
                           const std::string &latcol)
{
  auto optional = [&](const std::string &name) {
    const bool has = std::find(t.header.begin(), t.header.end(), name) != t.header.end();
    return has ? t.values(name) : std::vector<double>{};
  };
  return analyse_curve(t.values(xcol), t.values(ycol), lo, hi, optional(latcol), optional("broken_total"));
}

}    // namespace runwaydem::post
