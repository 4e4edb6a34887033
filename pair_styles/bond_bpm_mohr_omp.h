/* -*- c++ -*- ----------------------------------------------------------
   runwaydem - bonded discrete elements for runway penetration, on LAMMPS
   bond_style bpm/mohr/omp: bond bpm/mohr with its bond loop shared among
   OpenMP threads (package omp; doc/bond_bpm_mohr.md)
------------------------------------------------------------------------- */

#ifdef BOND_CLASS
// clang-format off
BondStyle(bpm/mohr/omp,BondBPMMohrOMP);
// clang-format on
#else

#ifndef LMP_BOND_BPM_MOHR_OMP_H
#define LMP_BOND_BPM_MOHR_OMP_H

#include "bond_bpm_mohr.h"
#include "thr_omp.h"

namespace LAMMPS_NS {

class BondBPMMohrOMP : public BondBPMMohr, public ThrOMP {
 public:
  BondBPMMohrOMP(class LAMMPS *);
  void compute(int, int) override;

 private:
  struct ThrTally {
    double energy = 0.0, virial[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  };
  double eval(int, int, ThrData *, double *);
  void ev_tally_xyz_thr(int, int, int, int, double, const double[3], const double[3], int, ThrTally &) const;
};

}    // namespace LAMMPS_NS

#endif
#endif
