/* -*- c++ -*- ----------------------------------------------------------
   runwaydem - bonded discrete elements for runway penetration, on LAMMPS
   pair_style mohr/contact/omp: pair mohr/contact with its neighbour loop
   shared among OpenMP threads (package omp; doc/pair_mohr_contact.md)
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(mohr/contact/omp,PairMohrContactOMP);
// clang-format on
#else

#ifndef LMP_PAIR_MOHR_CONTACT_OMP_H
#define LMP_PAIR_MOHR_CONTACT_OMP_H

#include "pair_mohr_contact.h"
#include "thr_omp.h"

namespace LAMMPS_NS {

class PairMohrContactOMP : public PairMohrContact, public ThrOMP {
 public:
  PairMohrContactOMP(class LAMMPS *);
  void compute(int, int) override;
  double memory_usage() override;

 private:
  void eval(int, int, ThrData *, const double *);
};

}    // namespace LAMMPS_NS

#endif
#endif
