// libFuzzer target for the LAMMPS-output readers of tools/lib: every input
// must either parse or raise InputError - never crash, hang or trip ASan/UBSan.
#include "lammps_io.h"
#include "table.h"

#include <cstdio>
#include <string>
#include <unistd.h>

extern "C" int LLVMFuzzerTestOneInput(const unsigned char *data, size_t size)
{
  static const std::string path = "/tmp/runwaydem_fuzz_" + std::to_string(::getpid());
  FILE *f = std::fopen(path.c_str(), "wb");
  if (!f) return 0;
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  using namespace runwaydem::post;
  try {
    read_dump(path);
  } catch (const InputError &) {
  }
  try {
    read_log(path);
  } catch (const InputError &) {
  }
  try {
    read_time_series(path);
  } catch (const InputError &) {
  }
  try {
    read_csv(path);
  } catch (const InputError &) {
  }
  return 0;
}
