// CSV tables with named columns, and atomic, non-clobbering writes.
#ifndef RUNWAYDEM_TOOLS_TABLE_H
#define RUNWAYDEM_TOOLS_TABLE_H

#include <stdexcept>
#include <string>
#include <vector>

namespace runwaydem::post {

// An error that names the file and line (or option) at fault.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  // index of a column by name; throws InputError naming the column and the file
  int column(const std::string &name) const;
  std::vector<double> values(const std::string &name) const;
  std::string source;    // file it came from
};

// Numeric CSV with a header line; '#' lines are skipped. Every row must have
// as many fields as the header and every field must be a number.
Table read_csv(const std::string &path);

// Write through a temporary file and rename; refuses to replace an existing
// file unless force is set.
void write_text_atomic(const std::string &path, const std::string &text, bool force);
std::string to_csv(const Table &t, int precision = 10);

}    // namespace runwaydem::post

#endif
