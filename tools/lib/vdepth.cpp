#include "vdepth.h"

#include "lammps_io.h"
#include "table.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace runwaydem::post {

double DepthHistory::max_depth() const
{
  return *std::max_element(depth.begin(), depth.end());
}

DepthHistory read_depth_history(const std::string &path, const std::string &depth_column,
                                const std::string &velocity_column)
{
  const Table t = read_time_series(path);    // never empty: it throws on no data lines
  const int cd = t.column(depth_column);
  const int cv = t.column(velocity_column);
  DepthHistory h;
  for (const auto &row : t.rows) {
    h.depth.push_back(row[cd]);
    h.velocity.push_back(row[cv]);
  }
  return h;
}

double velocity_at_depth(const DepthHistory &h, double depth)
{
  for (size_t k = 0; k < h.depth.size(); k++) {
    if (h.depth[k] < depth) continue;
    if (k == 0) return h.velocity[0];
    // h.depth[k-1] < depth <= h.depth[k]: the interval is never empty
    const double f = (depth - h.depth[k - 1]) / (h.depth[k] - h.depth[k - 1]);
    return h.velocity[k - 1] + f * (h.velocity[k] - h.velocity[k - 1]);
  }
  return std::numeric_limits<double>::quiet_NaN();
}

namespace {
std::string csv_field(const std::string &s)
{
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += (c == '"') ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}
std::string fmt(const char *f, double v)
{
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}
}    // namespace

std::vector<double> parse_depths(const std::string &spec)
{
  std::vector<std::string> fields = split_fields(spec);
  if (fields.empty()) fields.emplace_back();    // an empty list: its one field is empty
  std::vector<double> out;
  for (const auto &f : fields) {
    double d = 0.0;
    if (!parse_number(f, d) || !std::isfinite(d))
      throw InputError("--depths '" + spec + "': '" + f + "' is not a number (a comma-separated list of depths [m])");
    if (d < 0.0) throw InputError("--depths: depth " + f + " m is negative");
    out.push_back(d);
  }
  return out;
}

std::string vdepth_csv(const std::vector<std::string> &names, const std::vector<DepthHistory> &runs,
                       const std::vector<double> &depths)
{
  if (names.size() != runs.size())
    throw InputError(std::to_string(names.size()) + " names for " + std::to_string(runs.size()) + " runs");
  std::string out = "run,dop_m";
  for (double d : depths) out += ",v_at_" + fmt("%g", d);
  out += "\n";
  for (size_t k = 0; k < runs.size(); k++) {
    out += csv_field(names[k]) + "," + fmt("%.6g", runs[k].max_depth());
    for (double d : depths) {
      const double v = velocity_at_depth(runs[k], d);
      out += "," + (std::isnan(v) ? std::string() : fmt("%.2f", v));
    }
    out += "\n";
  }
  return out;
}

}    // namespace runwaydem::post
