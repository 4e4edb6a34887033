// PNG plots through gnuplot (Debian's gnuplot-nox, pngcairo terminal): the
// data go to a file beside the PNG, the script is piped to gnuplot.
#ifndef RUNWAYDEM_TOOLS_PLOT_H
#define RUNWAYDEM_TOOLS_PLOT_H

#include <string>

namespace runwaydem::post {

// Run a gnuplot script whose output is `png`; returns false (and says why on
// stderr) when gnuplot is missing or fails, so a plot never costs the data.
bool gnuplot(const std::string &script, const std::string &png);

}    // namespace runwaydem::post

#endif
