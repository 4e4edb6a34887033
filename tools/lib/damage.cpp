#include "damage.h"

#include "table.h"

#include <algorithm>
#include <cmath>

namespace runwaydem::post {

std::vector<double> broken_bond_radii(const std::vector<DumpFrame> &frames, const std::string &source, double ax,
                                      double ay, double ztop)
{
  std::vector<double> r;
  for (const auto &fr : frames) {
    const int cx = fr.column("x", source), cy = fr.column("y", source), cz = fr.column("z", source);
    for (const auto &row : fr.rows)
      if (row[cz] <= ztop) r.push_back(std::hypot(row[cx] - ax, row[cy] - ay));
  }
  if (r.empty())
    throw InputError(source + ": no broken bond" +
                     (std::isinf(ztop) ? std::string() : " at or below --ztop " + format_number("%g", ztop) + " m"));
  std::sort(r.begin(), r.end());
  return r;
}

double radius_quantile(const std::vector<double> &sorted, double q)
{
  if (sorted.empty()) throw InputError("radius_quantile: no radii");
  if (!(q > 0.0 && q <= 1.0)) throw InputError("radius_quantile: fraction " + format_number("%g", q) + " not in (0, 1]");
  const auto k = static_cast<long long>(std::ceil(q * static_cast<double>(sorted.size()))) - 1;
  return sorted[static_cast<size_t>(std::max(0LL, k))];
}

long long count_between(const std::vector<double> &sorted, double lo, double hi)
{
  return std::lower_bound(sorted.begin(), sorted.end(), hi) - std::lower_bound(sorted.begin(), sorted.end(), lo);
}

void parse_axis(const std::string &spec, double &ax, double &ay)
{
  const auto f = split_fields(spec);
  if (f.size() != 2 || !parse_number(f[0], ax) || !parse_number(f[1], ay) || !std::isfinite(ax) ||
      !std::isfinite(ay))
    throw InputError("--axis '" + spec + "': give X,Y (two numbers, the shot axis [m])");
}

std::vector<double> parse_bins(const std::string &spec)
{
  std::vector<double> e;
  for (const auto &f : split_fields(spec)) {
    double v = 0.0;
    if (!parse_number(f, v) || !std::isfinite(v))
      throw InputError("--bins '" + spec + "': '" + f + "' is not a number (comma-separated radii [m])");
    e.push_back(v);
  }
  bool ok = e.size() >= 2 && e[0] >= 0.0;
  for (size_t k = 1; ok && k < e.size(); k++) ok = e[k] > e[k - 1];
  if (!ok) throw InputError("--bins '" + spec + "': need at least two increasing radii >= 0");
  return e;
}

std::string damage_csv(const std::vector<std::string> &names, const std::vector<std::vector<double>> &radii,
                       const std::vector<double> &edges)
{
  if (names.size() != radii.size())
    throw InputError(std::to_string(names.size()) + " names for " + std::to_string(radii.size()) + " runs");
  std::string out = "file,broken,r50_m,r90_m,r95_m,r99_m";
  for (size_t k = 0; k + 1 < edges.size(); k++)
    out += ",n_" + format_number("%g", edges[k]) + "-" + format_number("%g", edges[k + 1]);
  out += "\n";
  for (size_t j = 0; j < radii.size(); j++) {
    const auto &r = radii[j];
    if (r.empty()) throw InputError(names[j] + ": no broken bond at or below --ztop");
    out += csv_field(names[j]) + "," + std::to_string(r.size());
    for (double q : {0.5, 0.9, 0.95, 0.99}) out += "," + format_number("%.4f", radius_quantile(r, q));
    for (size_t k = 0; k + 1 < edges.size(); k++) out += "," + std::to_string(count_between(r, edges[k], edges[k + 1]));
    out += "\n";
  }
  return out;
}

}    // namespace runwaydem::post
