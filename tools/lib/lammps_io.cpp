#include "lammps_io.h"

#include <zlib.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <sstream>

namespace runwaydem::post {

namespace {
std::vector<std::string> words(const std::string &line)
{
  std::vector<std::string> w;
  std::istringstream is(line);
  std::string s;
  while (is >> s) w.push_back(s);
  return w;
}

std::string where(const std::string &path, int line)
{
  return path + ":" + std::to_string(line);
}

int find_col(const std::vector<std::string> &cols, const std::string &name, const std::string &source)
{
  for (size_t i = 0; i < cols.size(); i++)
    if (cols[i] == name) return static_cast<int>(i);
  std::string have;
  for (const auto &c : cols) have += (have.empty() ? "" : " ") + c;
  throw InputError(source + ": no column '" + name + "' (have: " + have + ")");
}
}    // namespace

std::vector<std::string> read_lines(const std::string &path)
{
  gzFile f = gzopen(path.c_str(), "rb");    // reads plain files transparently
  if (!f) throw InputError(path + ": cannot open (" + std::string(std::strerror(errno)) + ")");
  std::vector<std::string> lines;
  std::string cur;
  char buf[65536];
  while (gzgets(f, buf, sizeof(buf))) {
    cur += buf;
    if (!cur.empty() && cur.back() == '\n') {
      cur.pop_back();
      if (!cur.empty() && cur.back() == '\r') cur.pop_back();
      lines.push_back(cur);
      cur.clear();
    }
  }
  int err = 0;
  const char *msg = gzerror(f, &err);
  const bool eof = gzeof(f);
  gzclose(f);
  if (err != Z_OK && err != Z_STREAM_END) throw InputError(path + ": read error: " + msg);
  if (!eof) throw InputError(path + ": read stopped before the end of the file");
  if (!cur.empty()) lines.push_back(cur);    // last line without newline
  return lines;
}

int ThermoBlock::column(const std::string &name, const std::string &source) const
{
  return find_col(columns, name, source);
}

LogFile read_log(const std::string &path)
{
  LogFile log;
  log.path = path;
  const auto lines = read_lines(path);
  ThermoBlock *cur = nullptr;
  for (size_t k = 0; k < lines.size(); k++) {
    const std::string &line = lines[k];
    const int lineno = static_cast<int>(k) + 1;
    auto w = words(line);
    if (w.empty()) continue;
    if (w[0] == "RESULT") {
      std::map<std::string, std::string> kv;
      for (size_t i = 2; i < w.size(); i++) {
        const auto eq = w[i].find('=');
        if (eq == std::string::npos || eq == 0)
          throw InputError(where(path, lineno) + ": RESULT field '" + w[i] + "' is not key=value");
        kv[w[i].substr(0, eq)] = w[i].substr(eq + 1);
      }
      log.result_tags.push_back(w.size() > 1 ? w[1] : "");
      log.results.push_back(kv);
      continue;
    }
    if (cur) {
      if (w[0] == "Loop") {
        cur->complete = true;
        cur = nullptr;
        continue;
      }
      // a thermo row: as many numbers as columns (warnings may interleave)
      std::vector<double> row;
      bool numeric = true;
      for (const auto &s : w) {
        double v;
        if (!parse_number(s, v)) {
          numeric = false;
          break;
        }
        row.push_back(v);
      }
      if (!numeric) {
        if (w[0] == "WARNING:" || w[0] == "Fix" || w[0] == "Bond") continue;
        throw InputError(where(path, lineno) + ": thermo line does not match the header: '" + line + "'");
      }
      if (row.size() != cur->columns.size())
        throw InputError(where(path, lineno) + ": thermo row has " + std::to_string(row.size()) +
                         " values, the header has " + std::to_string(cur->columns.size()));
      cur->rows.push_back(row);
      continue;
    }
    if (w[0] == "Step" && w.size() >= 2) {
      log.runs.emplace_back();
      cur = &log.runs.back();
      cur->columns = w;
      cur->first_line = lineno;
    }
  }
  if (cur && !log.runs.empty())
    throw InputError(path + ": truncated: the thermo block starting at line " + std::to_string(cur->first_line) +
                     " has no 'Loop time' line (the run did not finish)");
  return log;
}

Table read_time_series(const std::string &path)
{
  const auto lines = read_lines(path);
  Table t;
  t.source = path;
  std::vector<std::string> last_comment;
  for (size_t k = 0; k < lines.size(); k++) {
    const int lineno = static_cast<int>(k) + 1;
    auto w = words(lines[k]);
    if (w.empty()) continue;
    if (w[0][0] == '#') {
      w[0] = w[0].substr(1);
      if (w[0].empty()) w.erase(w.begin());
      last_comment = w;
      continue;
    }
    if (t.header.empty()) {
      if (last_comment.size() != w.size())
        throw InputError(where(path, lineno) + ": " + std::to_string(w.size()) +
                         " values, but the header comment names " + std::to_string(last_comment.size()) + " columns");
      t.header = last_comment;
    }
    if (w.size() != t.header.size())
      throw InputError(where(path, lineno) + ": " + std::to_string(w.size()) + " values, expected " +
                       std::to_string(t.header.size()) + " (truncated or malformed line)");
    std::vector<double> row;
    for (size_t i = 0; i < w.size(); i++) {
      double v;
      if (!parse_number(w[i], v))
        throw InputError(where(path, lineno) + ": column '" + t.header[i] + "' value '" + w[i] + "' is not a number");
      row.push_back(v);
    }
    t.rows.push_back(row);
  }
  if (t.rows.empty()) throw InputError(path + ": no data lines");
  return t;
}

int DumpFrame::column(const std::string &name, const std::string &source) const
{
  return find_col(columns, name, source);
}

std::map<long long, int> DumpFrame::index_by_id(const std::string &source) const
{
  const int c = column("id", source);
  std::map<long long, int> m;
  for (size_t r = 0; r < rows.size(); r++) {
    const auto id = static_cast<long long>(rows[r][c]);
    if (!m.emplace(id, static_cast<int>(r)).second)
      throw InputError(source + ": atom id " + std::to_string(id) + " appears twice in frame " + std::to_string(timestep));
  }
  return m;
}

std::vector<DumpFrame> read_dump(const std::string &path)
{
  const auto lines = read_lines(path);
  std::vector<DumpFrame> frames;
  size_t k = 0;
  auto expect = [&](const char *item) {
    if (k >= lines.size())
      throw InputError(path + ": truncated after line " + std::to_string(k) + " (expected 'ITEM: " + item + "')");
    if (lines[k].rfind(std::string("ITEM: ") + item, 0) != 0)
      throw InputError(where(path, static_cast<int>(k) + 1) + ": expected 'ITEM: " + item + "', found '" + lines[k] + "'");
  };
  while (k < lines.size()) {
    if (words(lines[k]).empty()) {
      k++;
      continue;
    }
    DumpFrame fr;
    expect("TIMESTEP");
    k++;
    double v;
    if (k >= lines.size() || !parse_number(words(lines[k]).empty() ? "" : words(lines[k])[0], v))
      throw InputError(where(path, static_cast<int>(k) + 1) + ": bad or missing timestep");
    fr.timestep = static_cast<long long>(v);
    k++;
    if (k >= lines.size()) throw InputError(path + ": truncated after the timestep at line " + std::to_string(k));
    const bool local = lines[k].rfind("ITEM: NUMBER OF ENTRIES", 0) == 0;
    if (!local) expect("NUMBER OF ATOMS");
    k++;
    if (k >= lines.size() || !parse_number(words(lines[k]).empty() ? "" : words(lines[k])[0], v) || v < 0)
      throw InputError(where(path, static_cast<int>(k) + 1) + ": bad or missing count");
    const long long n = static_cast<long long>(v);
    k++;
    expect("BOX BOUNDS");
    for (int d = 0; d < 3; d++) {
      k++;
      const auto b = k < lines.size() ? words(lines[k]) : std::vector<std::string>{};
      if (b.size() < 2 || !parse_number(b[0], fr.box[d][0]) || !parse_number(b[1], fr.box[d][1]))
        throw InputError(where(path, static_cast<int>(k) + 1) + ": bad box bounds line");
    }
    k++;
    expect(local ? "ENTRIES" : "ATOMS");
    auto head = words(lines[k]);
    fr.columns.assign(head.begin() + 2, head.end());
    if (fr.columns.empty()) throw InputError(where(path, static_cast<int>(k) + 1) + ": no column names");
    k++;
    for (long long r = 0; r < n; r++, k++) {
      if (k >= lines.size())
        throw InputError(path + ": truncated: frame at step " + std::to_string(fr.timestep) + " announces " +
                         std::to_string(n) + " rows, file ends after " + std::to_string(r));
      const auto w = words(lines[k]);
      if (w.size() != fr.columns.size())
        throw InputError(where(path, static_cast<int>(k) + 1) + ": " + std::to_string(w.size()) + " values, expected " +
                         std::to_string(fr.columns.size()));
      std::vector<double> row;
      for (size_t i = 0; i < w.size(); i++) {
        if (!parse_number(w[i], v))
          throw InputError(where(path, static_cast<int>(k) + 1) + ": column '" + fr.columns[i] + "' value '" + w[i] +
                           "' is not a number");
        row.push_back(v);
      }
      fr.rows.push_back(row);
    }
    frames.push_back(std::move(fr));
  }
  if (frames.empty()) throw InputError(path + ": no frames");
  return frames;
}

}    // namespace runwaydem::post
