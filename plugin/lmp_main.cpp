// runwaydem's `lmp`: the stock LAMMPS driver with the project's styles
// registered at start-up.
//
// The styles live in runwaydemplugin.so.  Before LAMMPS starts, this driver
// puts the directory holding that plugin in front of LAMMPS_PLUGIN_PATH, so
// LAMMPS loads it through the plugin entry point when the instance is created
// (and again after every `clear`, which unloads plugins).  A deck therefore
// needs no `plugin load` line, and the styles are the very same objects a
// stock LAMMPS gets from `plugin load runwaydemplugin.so`.
//
// The study's decks include their shared fragments through the index
// variable `decks` (the folder holding common/, prep/, calibration/).  When
// the command line sets no `-var decks`, this driver passes the first of:
// $RUNWAYDEM_DECKS; the folder above the input file's (a deck run from a
// source or installed tree); the folder above the working directory; the
// installed <exe>/../share/runwaydem/decks; the source tree's decks/ (build
// tree).  So `cd decks/runway && lmp -in runway.in` and, in a copy of an
// installed deck folder, `lmp -in runway.in` both find their includes.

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
#include <vector>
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

bool is_decks_dir(const std::string &dir)
{
  return !dir.empty() && is_file(dir + "/common/materials.in");
}

std::string parent_of(const std::string &path)
{
  const auto slash = path.rfind('/');
  const std::string dir = slash == std::string::npos ? std::string(".") : path.substr(0, slash);
  return dir + "/..";
}

std::string absolute(const std::string &path)
{
  char buf[PATH_MAX];
  return ::realpath(path.c_str(), buf) ? std::string(buf) : path;
}

// the decks folder to pass as -var decks, or "" when the user set it or none is found
std::string decks_dir(int argc, char **argv)
{
  std::string input;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if ((a == "-var" || a == "-v") && i + 1 < argc && std::string(argv[i + 1]) == "decks") return {};
    if ((a == "-in" || a == "-i") && i + 1 < argc) input = argv[i + 1];
  }
  std::string cands[5];
  if (const char *env = std::getenv("RUNWAYDEM_DECKS"); env && *env) cands[0] = env;
  if (!input.empty()) cands[1] = parent_of(input);
  cands[2] = "..";
  cands[3] = executable_dir() + "/../share/runwaydem/decks";
#ifdef RUNWAYDEM_SOURCE_DECKS
  cands[4] = RUNWAYDEM_SOURCE_DECKS;
#endif
  for (const auto &c : cands)
    if (is_decks_dir(c)) return absolute(c);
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
  // -var decks DIR appended when the command line has none (see the top)
  std::vector<char *> args(argv, argv + argc);
  if (const char *env = std::getenv("RUNWAYDEM_DECKS"); env && *env && !is_decks_dir(env)) {
    if (me == 0)
      std::fprintf(stderr, "runwaydem lmp: ERROR: RUNWAYDEM_DECKS=%s is not a decks folder (no common/materials.in in it)\n",
                   env);
    MPI_Finalize();
    return 1;
  }
  std::string decks = decks_dir(argc, argv), var = "-var", name = "decks";
  if (!decks.empty()) {
    args.push_back(var.data());
    args.push_back(name.data());
    args.push_back(decks.data());
  }
  args.push_back(nullptr);
  const int nargs = static_cast<int>(args.size()) - 1;
  int rc = 0;
  LAMMPS_NS::LAMMPS *lammps = nullptr;
  try {
    lammps = new LAMMPS_NS::LAMMPS(nargs, args.data(), comm);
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
