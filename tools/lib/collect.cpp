#include "collect.h"

#include "analytic.h"
#include "lammps_io.h"
#include "plot.h"
#include "record.h"

#include <algorithm>
#include <map>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

namespace runwaydem::post {

namespace {
// the data set's record fields (record.h's shot schema, by name), then the
// analytic band
const std::vector<std::string> RECORD = {"mass",          "striking_velocity", "slab_thickness",     "dop",
                                         "residual_velocity", "peak_deceleration", "broken_tension",
                                         "broken_shear",  "com_depth",         "perforated",         "bottomed"};
const std::vector<std::string> ANALYTIC = {"ndrc_dop_m", "forrestal_dop_m", "young_dop_m"};

size_t record_index(const std::string &name)
{
  return static_cast<size_t>(std::find(RECORD.begin(), RECORD.end(), name) - RECORD.begin());
}
}    // namespace

const std::vector<std::string> &dataset_columns()
{
  static const std::vector<std::string> cols = [] {
    std::vector<std::string> c = {"run"};
    for (const auto &name : RECORD) c.push_back(shot_field(name).key());
    c.insert(c.end(), ANALYTIC.begin(), ANALYTIC.end());
    c.push_back("crater");
    return c;
  }();
  return cols;
}

RunRow collect_run(const std::string &dir, const CollectOptions &opt)
{
  RunRow row;
  row.dir = dir;
  const std::string logpath = dir + "/" + opt.log;
  if (!file_exists(logpath)) throw InputError(dir + ": no " + opt.log + " (not a run folder?)");
  const ShotRecord rec = ShotRecord::from_log(logpath);
  std::vector<double> v;
  for (const auto &name : RECORD) v.push_back(rec.value(name));

  // peak deceleration from the RESULT line (every step), else the maximum of
  // the time series (sampled)
  double &peak = v[record_index("peak_deceleration")];
  const std::string decpath = dir + "/" + opt.deceleration;
  if (std::isnan(peak) && file_exists(decpath)) {
    const Table t = read_time_series(decpath);
    double mx = 0.0;
    for (double g : t.values_any(opt.decel_column)) mx = std::max(mx, g);
    peak = mx;
  }

  // broken bonds by mode from the RESULT line, else counted in the dump
  double &nt = v[record_index("broken_tension")], &ns = v[record_index("broken_shear")];
  const std::string brpath = dir + "/" + opt.broken;
  if ((std::isnan(nt) || std::isnan(ns)) && file_exists(brpath)) {
    nt = ns = 0.0;
    for (const auto &fr : read_dump(brpath)) {
      const int c = fr.column("mode", brpath);
      for (const auto &r : fr.rows) (r[c] == 1.0 ? nt : ns) += 1.0;
    }
  }
  // the outside sanity band for this mass and velocity (semi-infinite concrete)
  const double m = v[0], vs = v[1];
  v.push_back(ndrc_dop(m, opt.caliber, opt.fc, vs));
  v.push_back(forrestal_dop(m, opt.caliber, opt.crh, opt.rho, opt.fc, vs));
  v.push_back(young_dop(m, opt.caliber, opt.crh, young_s_concrete(opt.fc, opt.caliber, 20 * opt.caliber, 6 * opt.caliber), vs));
  row.values = v;
  row.crater = rec.has("crater") ? rec.text("crater") : "unknown";
  return row;
}

std::string dataset_csv(const std::vector<RunRow> &rows)
{
  std::ostringstream os;
  os.precision(10);
  const auto &cols = dataset_columns();
  for (size_t k = 0; k < cols.size(); k++) os << (k ? "," : "") << cols[k];
  os << "\n";
  for (const auto &r : rows) {
    os << r.dir;
    for (double x : r.values) {
      os << ",";
      if (std::isnan(x))
        os << "nan";
      else
        os << x;
    }
    os << "," << r.crater << "\n";
  }
  return os.str();
}

std::vector<double> moving_average(const std::vector<double> &t, const std::vector<double> &y, double window)
{
  if (!(window >= 0.0)) throw InputError("moving average window " + format_number("%g", window) + " must be >= 0");
  if (t.size() != y.size())
    throw InputError("moving average: " + std::to_string(t.size()) + " times but " + std::to_string(y.size()) +
                     " values");
  for (size_t k = 1; k < t.size(); k++)
    if (t[k] < t[k - 1])
      throw InputError("moving average: time decreases at sample " + std::to_string(k) + " (" + format_number("%g", t[k - 1]) +
                       " then " + format_number("%g", t[k]) + ")");
  if (window == 0.0) return y;
  // two pointers over the sorted times, a running sum over [lo, hi)
  std::vector<double> out(y.size());
  size_t lo = 0, hi = 0;
  double sum = 0.0;
  const double h = 0.5 * window;
  for (size_t i = 0; i < t.size(); i++) {
    while (hi < t.size() && t[hi] <= t[i] + h) sum += y[hi++];
    while (t[lo] < t[i] - h) sum -= y[lo++];
    out[i] = sum / static_cast<double>(hi - lo);
  }
  return out;
}

namespace {
std::string label(const RunRow &r)
{
  char b[96];
  std::snprintf(b, sizeof b, "%g kg, %g m/s, slab %g m", r.values[0], r.values[1], r.values[2]);
  return b;
}
}    // namespace

std::vector<DecelCurve> deceleration_curves(const std::vector<RunRow> &rows, const CollectOptions &opt,
                                            const std::string &time_column)
{
  std::vector<DecelCurve> curves;
  // runs that differ in nothing the label shows (e.g. the target radius) get
  // their folder name added
  std::map<std::string, int> seen;
  for (const auto &r : rows) seen[label(r)]++;
  for (const auto &r : rows) {
    const std::string path = r.dir + "/" + opt.deceleration;
    if (!file_exists(path)) continue;
    DecelCurve c;
    c.dir = r.dir;
    c.title = label(r);
    if (seen[c.title] > 1) c.title += " (" + std::filesystem::path(r.dir).filename().string() + ")";
    const Table t = read_time_series(path);
    c.t = t.values_any(time_column);
    c.g = moving_average(c.t, t.values_any(opt.decel_column), opt.decel_window);
    curves.push_back(std::move(c));
  }
  if (curves.empty()) throw InputError("no run folder has a " + opt.deceleration + " to plot");
  return curves;
}

std::string deceleration_csv(const std::vector<DecelCurve> &curves)
{
  std::ostringstream os;
  os.precision(10);
  os << "run,time_ms,deceleration_G\n";
  for (const auto &c : curves)
    for (size_t k = 0; k < c.t.size(); k++) os << c.dir << "," << c.t[k] * 1e3 << "," << c.g[k] << "\n";
  return os.str();
}

bool plot_decelerations(const std::vector<RunRow> &rows, const CollectOptions &opt, const std::string &png,
                        const std::string &time_column)
{
  return plot_decelerations(deceleration_curves(rows, opt, time_column), opt, png);
}

bool plot_decelerations(const std::vector<DecelCurve> &curves, const CollectOptions &opt, const std::string &png)
{
  std::ostringstream data, plot;
  int n = 0;
  for (const auto &c : curves) {
    data << "$d" << n << " << EOD\n";
    for (size_t k = 0; k < c.t.size(); k++) data << c.t[k] * 1e3 << " " << c.g[k] << "\n";
    data << "EOD\n";
    // gnuplot cycles eight colours: the next eight curves are dashed
    plot << (n ? ", " : "plot ") << "$d" << n << " using 1:2 with lines lw 2 dt " << n / 8 + 1 << " title '"
         << c.title << "'";
    n++;
  }
  if (n == 0) throw InputError("no deceleration curve to plot");
  char ylabel[96] = "deceleration [G]";
  if (opt.decel_window > 0.0)
    std::snprintf(ylabel, sizeof ylabel, "deceleration [G], %g ms moving average", opt.decel_window * 1e3);
  return gnuplot(data.str() + "set grid\nset key top right\nset xlabel 'time [ms]'\nset ylabel '" + ylabel + "'\n" +
                     plot.str() + "\n",
                 png);
}

bool plot_dop_velocity(const std::vector<RunRow> &rows, const std::string &png)
{
  if (rows.empty()) throw InputError("no runs to plot");
  std::map<std::pair<double, double>, std::vector<std::pair<double, double>>> groups;    // (mass, slab) -> (v, dop)
  for (const auto &r : rows) groups[{r.values[0], r.values[2]}].push_back({r.values[1], r.values[3]});
  std::ostringstream data, plot;
  int n = 0;
  for (auto &[key, pts] : groups) {
    std::sort(pts.begin(), pts.end());
    data << "$g" << n << " << EOD\n";
    for (const auto &[v, d] : pts) data << v << " " << d << "\n";
    data << "EOD\n";
    char t[64];
    std::snprintf(t, sizeof t, "%g kg, slab %g m", key.first, key.second);
    plot << (n ? ", " : "plot ") << "$g" << n << " using 1:2 with linespoints lw 2 pt 7 dt " << n / 8 + 1 << " title '"
         << t << "'";
    n++;
  }
  return gnuplot(data.str() + "set grid\nset key top left\nset xlabel 'striking velocity [m/s]'\n"
                              "set ylabel 'DOP [m]'\n" + plot.str() + "\n",
                 png);
}

}    // namespace runwaydem::post
