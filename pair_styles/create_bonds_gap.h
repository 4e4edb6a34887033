/* -*- c++ -*- ----------------------------------------------------------
   runwaydem - bonded discrete elements for runway penetration, on LAMMPS
   create_bonds/gap: bond particle pairs whose surface gap is at most a
   fraction of their mean diameter (doc/create_bonds_gap.md)
------------------------------------------------------------------------- */

#ifdef COMMAND_CLASS
// clang-format off
CommandStyle(create_bonds/gap,CreateBondsGap);
// clang-format on
#else

#ifndef LMP_CREATE_BONDS_GAP_H
#define LMP_CREATE_BONDS_GAP_H

#include "command.h"

#include <utility>

namespace LAMMPS_NS {

class CreateBondsGap : public Command {
 public:
  CreateBondsGap(class LAMMPS *);
  void command(int, char **) override;

 private:
  int group1bit, group2bit, btype;
  double gapfrac;
  void unlock(class NeighList *);
};

}    // namespace LAMMPS_NS

#endif
#endif
