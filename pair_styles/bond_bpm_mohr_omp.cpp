/* ----------------------------------------------------------------------
   runwaydem - bonded discrete elements for runway penetration, on LAMMPS
   bond_style bpm/mohr/omp (doc/bond_bpm_mohr.md)

   The bond loop of bond bpm/mohr cut into one chunk of the bond list per
   OpenMP thread (LAMMPS's OPENMP package: ThrOMP, fix omp). Each thread
   sums its forces and torques into its own arrays, which fix omp reduces;
   a bond's history (fix BOND_HISTORY's row n) belongs to its thread. What
   the threads share is done one at a time: a bond's failure (the bond and
   atom arrays, fix store/local, the special-bond updates) and a new
   bond's reference length; the confinement sums are added atomically.
   The bond law is the serial style's (bond_step, apply_force).
------------------------------------------------------------------------- */

#include "bond_bpm_mohr_omp.h"

#include "atom.h"
#include "comm.h"
#include "force.h"
#include "neighbor.h"
#include "suffix.h"
#include "timer.h"
#include "update.h"

#include <algorithm>

#if defined(_OPENMP)
#include <omp.h>
#endif

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

BondBPMMohrOMP::BondBPMMohrOMP(LAMMPS *lmp) : BondBPMMohr(lmp), ThrOMP(lmp, THR_BOND)
{
  suffix_flag |= Suffix::OMP;
}

/* ---------------------------------------------------------------------- */

void BondBPMMohrOMP::compute(int eflag, int vflag)
{
  double *csum = compute_begin(eflag, vflag);

  const int nall = atom->nlocal + atom->nghost;
  const int nthreads = comm->nthreads;
  const int nbondlist = neighbor->nbondlist;
  double w2max = 0.0;

#if defined(_OPENMP)
#pragma omp parallel
#endif
  {
    int ifrom, ito, tid;
    loop_setup_thr(ifrom, ito, tid, nbondlist, nthreads);
    ThrData *thr = fix->get_thr(tid);
    thr->timer(Timer::START);
    ev_setup_thr(eflag, vflag, nall, eatom, vatom, nullptr, thr);
    const double w2 = (nbondlist > 0) ? eval(ifrom, ito, thr, csum) : 0.0;
#if defined(_OPENMP)
#pragma omp critical(bpm_mohr_w2max)
#endif
    w2max = std::max(w2max, w2);
    thr->timer(Timer::BOND);
    reduce_thr(this, eflag, vflag, thr);
  }

  compute_end(w2max);
}

/* ----------------------------------------------------------------------
   bonds [nfrom, nto) of the bond list, as compute() of bond bpm/mohr,
   into the thread's force and torque arrays and energy and virial sums
   (ev_tally_xyz_thr); returns their largest
   Kn/m_eff at a setup (time step advice), else 0
------------------------------------------------------------------------- */

double BondBPMMohrOMP::eval(int nfrom, int nto, ThrData *thr, double *csum)
{
  const int offset = thr->get_tid() * (atom->nlocal + atom->nghost);
  const int nlocal = atom->nlocal, newton_bond = force->newton_bond;
  ThrTally t;
  const double w2max = bond_loop(nfrom, nto, csum, true, thr->get_f(), thr->get_torque(), [&](const BondStep &st) {
    ev_tally_xyz_thr(st.i1, st.i2, nlocal, newton_bond, bond_energy(st), st.f, st.k.del, offset, t);
  });
  if (evflag) {
#if defined(_OPENMP)
#pragma omp critical(bpm_mohr_tally)
#endif
    {
      energy += t.energy;
      for (int m = 0; m < 6; m++) virial[m] += t.virial[m];
    }
  }
  return w2max;
}

/* ----------------------------------------------------------------------
   Bond::ev_tally_xyz (a non-central force f on i, -f on j, del = x_i - x_j)
   for one thread: the global energy and virial into its sums t, added to
   the style's after its loop, the per-atom ones into its slice of eatom
   and vatom (fix omp's layout: thread tid at tid x nall), which fix omp's
   reduction adds up; half to each atom, of owned atoms only with newton
   bond off
------------------------------------------------------------------------- */

void BondBPMMohrOMP::ev_tally_xyz_thr(int i, int j, int nlocal, int newton_bond, double ebond, const double f[3],
                                      const double del[3], int offset, ThrTally &t) const
{
  const double wi = (newton_bond || i < nlocal) ? 0.5 : 0.0;
  const double wj = (newton_bond || j < nlocal) ? 0.5 : 0.0;
  if (eflag_global) t.energy += (wi + wj) * ebond;
  if (eflag_atom) {
    eatom[offset + i] += wi * ebond;
    eatom[offset + j] += wj * ebond;
  }
  if (!vflag_either) return;
  const double v[6] = {del[0] * f[0], del[1] * f[1], del[2] * f[2],
                       del[0] * f[1], del[0] * f[2], del[1] * f[2]};
  for (int m = 0; m < 6; m++) {
    if (vflag_global) t.virial[m] += (wi + wj) * v[m];
    if (vflag_atom) {
      vatom[offset + i][m] += wi * v[m];
      vatom[offset + j][m] += wj * v[m];
    }
  }
}
