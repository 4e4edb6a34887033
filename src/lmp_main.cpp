// runwaydem's `lmp`: the stock LAMMPS driver with the project's styles
// registered at start-up.
//
// The styles live in runwaydemplugin.so.  Before LAMMPS starts, this driver
// puts the directory holding that plugin in front of LAMMPS_PLUGIN_PATH, so
// LAMMPS loads it through the plugin entry point when the instance is created
// (and again after every `clear`, which unloads plugins).  A deck therefore
// needs no `plugin load` line, and the styles are the very same objects a
// stock LAMMPS gets from `plugin load runwaydemplugin.so`.

#include "lammps.h"

#include "exceptions.h"
#include "input.h"

#include <mpi.h>

#include <climits>
#include <dlfcn.h>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <new>
#include <string>
#include <unistd.h>
#include <sys/stat.h>

namespace {

bool is_file(const std::string &path)
{
  struct stat st;
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

std::string executable_dir()
{
  char buf[PATH_MAX];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof(buf) - 1);
  if (n <= 0) return ".";
  buf[n] = '\0';
  std::string path(buf);
  const auto slash = path.rfind('/');
  return slash == std::string::npos ? std::string(".") : path.substr(0, slash);
}

// The plugin directory: $RUNWAYDEM_PLUGIN_DIR, else <exe>/plugins (build
// tree), else <exe>/../lib/runwaydem (install tree).
std::string plugin_dir()
{
  const char *env = std::getenv("RUNWAYDEM_PLUGIN_DIR");
  if (env && *env) return env;
  const std::string exe = executable_dir();
  for (const std::string cand : {exe + "/plugins", exe + "/../lib/runwaydem"})
    if (is_file(cand + "/runwaydemplugin.so")) return cand;
  return {};
}

}    // namespace

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  MPI_Comm comm = MPI_COMM_WORLD;
  int me = 0;
  MPI_Comm_rank(comm, &me);

  const std::string dir = plugin_dir();
  if (dir.empty()) {
    if (me == 0)
      std::fprintf(stderr,
                   "runwaydem lmp: ERROR: runwaydemplugin.so not found next to this executable "
                   "(looked in %s/plugins and %s/../lib/runwaydem); set RUNWAYDEM_PLUGIN_DIR\n",
                   executable_dir().c_str(), executable_dir().c_str());
    MPI_Finalize();
    return 1;
  }
  std::string path = dir;
  if (const char *old = std::getenv("LAMMPS_PLUGIN_PATH"); old && *old) path += ":" + std::string(old);
  ::setenv("LAMMPS_PLUGIN_PATH", path.c_str(), 1);

  // RUNWAYDEM_DELETE_ON_ERROR=1: after a deck's ERROR, delete the LAMMPS
  // instance before exiting (as the library interface's lammps_close does),
  // so a leak checker sees what the error path itself leaves allocated
  // (tests/mutate/mutate_decks.py sets it under AddressSanitizer). Off by
  // default: the stock driver exits without deleting.
  const char *del = std::getenv("RUNWAYDEM_DELETE_ON_ERROR");
  const bool delete_on_error = del && std::string(del) == "1";
  // ... and keep the plugin mapped to the end (LAMMPS unloads it with the
  // instance), so a leak report can still name the plugin's frames
  if (delete_on_error) ::dlopen((dir + "/runwaydemplugin.so").c_str(), RTLD_NOW | RTLD_GLOBAL | RTLD_NODELETE);
  int rc = 0;
  LAMMPS_NS::LAMMPS *lammps = nullptr;
  try {
    lammps = new LAMMPS_NS::LAMMPS(argc, argv, comm);
    lammps->input->file();
    delete lammps;
    lammps = nullptr;
  } catch (LAMMPS_NS::LAMMPSAbortException &ae) {
    MPI_Abort(ae.get_universe(), 1);
  } catch (LAMMPS_NS::LAMMPSException &) {
    rc = 1;
    if (delete_on_error) delete lammps;
  } catch (std::bad_alloc &e) {
    std::fprintf(stderr, "C++ memory allocation failed: %s\n", e.what());
    MPI_Abort(comm, 1);
  } catch (std::exception &e) {
    std::fprintf(stderr, "Exception: %s\n", e.what());
    MPI_Abort(comm, 1);
  }
  MPI_Barrier(comm);
  MPI_Finalize();
  return rc;
}
