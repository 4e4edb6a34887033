/* ----------------------------------------------------------------------
   runwaydem - compute bpm/mohr/broken (doc/compute_bpm_mohr_broken.md)
   global vector: [1] broken bonds in total, [2] in tension, [3] in shear,
   cumulative since the bonds were created (kept in restart files)
------------------------------------------------------------------------- */

#include "compute_bpm_mohr_broken.h"

#include "mohr_common.h"

#include "bond.h"
#include "error.h"
#include "force.h"
#include "update.h"

using namespace LAMMPS_NS;

ComputeBPMMohrBroken::ComputeBPMMohrBroken(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), counts(nullptr)
{
  if (narg != 3) error->all(FLERR, "Illegal compute bpm/mohr/broken command: takes no arguments after the group");
  vector_flag = 1;
  size_vector = 3;
  extvector = 1;
  counts = new double[3];
  counts[0] = counts[1] = counts[2] = 0.0;
  vector = counts;
}

ComputeBPMMohrBroken::~ComputeBPMMohrBroken()
{
  delete[] counts;
}

void ComputeBPMMohrBroken::init()
{
  if (!force->bond || force->bond != MohrCommon::mohr_bond(force))
    error->all(FLERR, "Compute bpm/mohr/broken requires bond_style bpm/mohr or bpm/mohr/omp, not {}",
               force->bond ? force->bond_style : "none");
}

void ComputeBPMMohrBroken::compute_vector()
{
  invoked_vector = update->ntimestep;
  int dim = 0;
  auto *local = static_cast<double *>(force->bond->extract("nbroken_local", dim));
  if (!local) error->all(FLERR, "Compute bpm/mohr/broken: bond style does not provide broken-bond counts");
  MPI_Allreduce(local, counts, 3, MPI_DOUBLE, MPI_SUM, world);
}
