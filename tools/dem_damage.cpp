// dem-damage: the radial extent of a shot's damage, where its broken bonds lie
// about the shot axis (doc/dem_damage.md). A thin CLI over tools/lib/damage.h.

#include "damage.h"
#include "lammps_io.h"
#include "table.h"

#include <CLI/CLI.hpp>

#include <cmath>
#include <iostream>
#include <limits>

using namespace runwaydem::post;

int main(int argc, char **argv)
{
  CLI::App app{"dem-damage: the radii about the shot axis within which 50/90/95/99% of a shot's broken bonds lie,\n"
               "and their counts in radial bins, one CSV row per broken_bonds.dump (dump local: time x y z mode fn)."};
  std::vector<std::string> files, names;
  std::string axis_spec, bins_spec = "0,0.05,0.1,0.15,0.2,0.25,0.3,0.35,0.4,0.45,0.5,0.55,0.6", out;
  double ztop = std::numeric_limits<double>::infinity();
  bool force = false;
  app.add_option("files", files, "broken_bonds.dump files of the decks (plain or .gz)")->required();
  app.add_option("--name", names, "the file column's label of each file, in order (default: the file name)")
      ->allow_extra_args(false);    // one value an occurrence: the files stay positional
  app.add_option("--axis", axis_spec, "X,Y of the shot axis [m] (concrete.in: R,R; runway.in: w/2,w/2)")->required();
  app.add_option("--ztop", ztop, "keep the bonds at z <= ztop [m] (the target's top face: leaves the ejecta out; "
                                 "default: all)");
  app.add_option("--bins", bins_spec, "comma-separated increasing radii [m] of the count bins")
      ->capture_default_str();
  app.add_option("-o,--out", out, "CSV to write (default: stdout)");
  app.add_flag("--force", force, "overwrite --out");
  CLI11_PARSE(app, argc, argv);
  try {
    double ax = 0.0, ay = 0.0;
    parse_axis(axis_spec, ax, ay);
    const std::vector<double> edges = parse_bins(bins_spec);
    if (std::isnan(ztop)) throw InputError("--ztop is not a number");
    names = file_labels(names, files);
    std::vector<std::vector<double>> radii;    // every file read before anything is written
    for (const auto &f : files) {
      std::cerr << "dem-damage: reading " << f << "\n";
      radii.push_back(broken_bond_radii(read_dump(f), f, ax, ay, ztop));
    }
    const std::string csv = damage_csv(names, radii, edges);
    if (out.empty())
      std::cout << csv;
    else
      write_text_atomic(out, csv, force);
  } catch (const InputError &e) {
    std::cerr << "dem-damage: error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
