/* -*- c++ -*- ----------------------------------------------------------
   runwaydem - compute bpm/mohr/broken: broken-bond counts by failure mode
   (doc/compute_bpm_mohr_broken.md)
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(bpm/mohr/broken,ComputeBPMMohrBroken);
// clang-format on
#else

#ifndef LMP_COMPUTE_BPM_MOHR_BROKEN_H
#define LMP_COMPUTE_BPM_MOHR_BROKEN_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputeBPMMohrBroken : public Compute {
 public:
  ComputeBPMMohrBroken(class LAMMPS *, int, char **);
  ~ComputeBPMMohrBroken() override;
  void init() override;
  void compute_vector() override;

 private:
  double *counts;
};

}    // namespace LAMMPS_NS

#endif
#endif
