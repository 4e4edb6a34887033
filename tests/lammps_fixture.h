// In-process LAMMPS test fixture, in the manner of LAMMPS's unittest/:
// owns a LAMMPS instance with its output hidden, sends commands, and
// asserts expected errors by regular expression on the message.
#ifndef RUNWAYDEM_TESTS_LAMMPS_FIXTURE_H
#define RUNWAYDEM_TESTS_LAMMPS_FIXTURE_H

#include "atom.h"
#include "exceptions.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"
#include "compute.h"
#include "fix.h"
#include "force.h"
#include "bond.h"
#include "pair.h"
#include "update.h"

#include <gtest/gtest.h>
#include <mpi.h>

#include <cstdio>
#include <cstdlib>
#include <regex>
#include <string>
#include <vector>

// a double as LAMMPS input text, exactly (17 significant digits)
inline std::string fmtd(double v)
{
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

class LAMMPSTest : public ::testing::Test {
 public:
  void command(const std::string &line) { lmp->input->one(line); }
  void commands(const std::vector<std::string> &lines)
  {
    for (const auto &l : lines) command(l);
  }
  double compute_scalar(const std::string &id)
  {
    auto *c = lmp->modify->get_compute_by_id(id);
    if (!c) throw std::runtime_error("no compute " + id);
    return c->compute_scalar();
  }
  double compute_vector(const std::string &id, int i)
  {
    auto *c = lmp->modify->get_compute_by_id(id);
    if (!c) throw std::runtime_error("no compute " + id);
    c->compute_vector();
    return c->vector[i];
  }
  // local index of the atom with this tag (-1 if not on this rank)
  int local(int tag) { return lmp->atom->map(tag); }

 protected:
  LAMMPS_NS::LAMMPS *lmp = nullptr;
  bool verbose = std::getenv("TEST_VERBOSE") != nullptr;

  void SetUp() override
  {
    std::vector<const char *> args = {"test", "-log", "none", "-nocite", "-echo", "screen"};
    if (!verbose) {
      args.push_back("-screen");
      args.push_back("none");
    }
    lmp = new LAMMPS_NS::LAMMPS(static_cast<int>(args.size()), const_cast<char **>(args.data()),
                                MPI_COMM_WORLD);
  }
  void TearDown() override
  {
    delete lmp;
    lmp = nullptr;
  }
};

// Run the statements; pass only if they raise a LAMMPS error whose message
// matches the regular expression.
#define TEST_FAILURE(errmsg, ...)                                                   \
  do {                                                                              \
    bool raised_ = false;                                                           \
    std::string what_;                                                              \
    try {                                                                           \
      __VA_ARGS__;                                                                  \
    } catch (LAMMPS_NS::LAMMPSException & e) {                                      \
      raised_ = true;                                                               \
      what_ = e.what();                                                             \
    }                                                                               \
    ASSERT_TRUE(raised_) << "no error raised; expected: " << errmsg;                \
    ASSERT_TRUE(std::regex_search(what_, std::regex(errmsg)))                       \
        << "error message '" << what_ << "' does not match '" << errmsg << "'";     \
  } while (0)

#endif
