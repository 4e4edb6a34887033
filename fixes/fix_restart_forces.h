/* -*- c++ -*- ----------------------------------------------------------
   runwaydem - fix restart/forces: keeps the per-atom forces and torques of
   the step a restart file is written, and puts them back on the first step
   after the restart, so velocity-dependent forces (damping, friction) do not
   differ there (doc/fix_restart_forces.md)
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(restart/forces,FixRestartForces);
// clang-format on
#else

#ifndef LMP_FIX_RESTART_FORCES_H
#define LMP_FIX_RESTART_FORCES_H

#include "fix.h"

#include <string>

namespace LAMMPS_NS {

class FixRestartForces : public Fix {
 public:
  FixRestartForces(class LAMMPS *, int, char **);
  ~FixRestartForces() override;
  void post_constructor() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void end_of_step() override;
  void post_run() override;

  // true once, on the first setup after a restart that brought stored forces
  bool restoring() const;

 private:
  std::string id_store;
  class FixStoreAtom *store = nullptr;
  void transfer(bool to_store);
};

}    // namespace LAMMPS_NS

#endif
#endif
