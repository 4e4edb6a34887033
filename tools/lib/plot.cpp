#include "plot.h"

#include <cstdio>
#include <iostream>

namespace runwaydem::post {

bool gnuplot(const std::string &script, const std::string &png)
{
  FILE *p = popen("gnuplot 2>&1", "w");
  if (!p) {
    std::cerr << "warning: cannot start gnuplot; " << png << " not written\n";
    return false;
  }
  const std::string full = "set terminal pngcairo size 900,650 font 'DejaVu Sans,11' noenhanced\nset output '" + png +
      "'\n" + script + "\nunset output\n";
  std::fwrite(full.data(), 1, full.size(), p);
  const int rc = pclose(p);
  if (rc != 0) {
    std::cerr << "warning: gnuplot failed (status " << rc << "); " << png << " may be missing\n";
    return false;
  }
  return true;
}

}    // namespace runwaydem::post
