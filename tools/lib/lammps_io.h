// Readers for what LAMMPS decks write: log files (thermo blocks by header
// name, several runs per log, RESULT key=value lines), fix ave/time and fix
// print files, dump custom / dump local files (plain or .gz), columns mapped
// by their header names, atoms indexed by id. Malformed or truncated input
// raises InputError naming the file and line.
#ifndef RUNWAYDEM_TOOLS_LAMMPS_IO_H
#define RUNWAYDEM_TOOLS_LAMMPS_IO_H

#include "table.h"

#include <map>
#include <string>
#include <vector>

namespace runwaydem::post {

struct ThermoBlock {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  int first_line = 0;
  bool complete = false;    // ended by a "Loop time" line
  int column(const std::string &name, const std::string &source) const;
};

struct LogFile {
  std::string path;
  std::vector<ThermoBlock> runs;
  // "RESULT <tag> key=value ..." lines: one map per line, in order
  std::vector<std::map<std::string, std::string>> results;
  std::vector<std::string> result_tags;
};
LogFile read_log(const std::string &path);

// fix ave/time (scalar mode) and fix print files: '#' comment lines, the
// last comment line before the data names the columns.
Table read_time_series(const std::string &path);

// The columns of a shot's history (deceleration.txt, decks/common/shot.in's
// fix ave/time of fix projectile's outputs), as Table::column_any takes
// them: the name the decks write (fix projectile's variables shot),
// then the fix's output by number that older histories carry (doc/data,
// tests/fixtures: "# TimeStep f_shot[1] f_shot[5] f_shot[6] f_shot[8]").
// The tools' --*-column defaults.
namespace shot_history {
inline const std::string time = "v_shot_time,f_shot[1]";              // [s]
inline const std::string tip_depth = "v_shot_tip_depth,f_shot[5]";    // [m]
inline const std::string velocity = "v_shot_velocity,f_shot[6]";      // axial [m/s]
inline const std::string decel_g = "v_shot_decel_g,f_shot[8]";        // [G]
}    // namespace shot_history

struct DumpFrame {
  long long timestep = 0;
  std::vector<std::string> columns;          // ITEM: ATOMS ... or ITEM: ENTRIES ...
  std::vector<std::vector<double>> rows;
  double box[3][2] = {{0, 0}, {0, 0}, {0, 0}};
  int column(const std::string &name, const std::string &source) const;
  // row index of each atom id (dump custom with an id column)
  std::map<long long, int> index_by_id(const std::string &source) const;
};
// All frames of a dump custom or dump local file, plain text or gzip.
std::vector<DumpFrame> read_dump(const std::string &path);

// Read a whole (possibly gzip-compressed) text file, one string per line.
std::vector<std::string> read_lines(const std::string &path);

}    // namespace runwaydem::post

#endif
