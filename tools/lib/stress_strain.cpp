#include "stress_strain.h"

#include "table.h"

#include <algorithm>

namespace runwaydem::post {

CurveSummary analyse_curve(const std::vector<double> &strain, const std::vector<double> &stress, double lo, double hi)
{
  if (strain.size() != stress.size() || strain.size() < 3)
    throw InputError("stress-strain curve needs at least 3 points, got " + std::to_string(strain.size()));
  CurveSummary s;
  // peak of the 3-point running median: a single-sample burst (the platens
  // hit by the energy released when the specimen snaps) is not the strength
  long ip = 0;
  s.peak = -1e300;
  for (size_t k = 1; k + 1 < stress.size(); k++) {
    double a = stress[k - 1], b = stress[k], c = stress[k + 1];
    const double med = std::max(std::min(a, b), std::min(std::max(a, b), c));
    if (med > s.peak) {
      s.peak = med;
      ip = static_cast<long>(k);
    }
  }
  s.strain_at_peak = strain[ip];
  if (!(s.peak > 0.0)) throw InputError("stress-strain curve has no positive stress");
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (long k = 0; k <= ip; k++) {
    if (stress[k] < lo * s.peak || stress[k] > hi * s.peak) continue;
    sx += strain[k];
    sy += stress[k];
    sxx += strain[k] * strain[k];
    sxy += strain[k] * stress[k];
    n++;
  }
  s.points_in_fit = n;
  if (n >= 2 && n * sxx - sx * sx > 0.0) s.modulus = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  return s;
}

}    // namespace runwaydem::post
