/* ----------------------------------------------------------------------
   runwaydem - bonded discrete elements for runway penetration, on LAMMPS
   pair_style mohr/contact/omp (doc/pair_mohr_contact.md)

   The neighbour loop of pair mohr/contact cut into one chunk of owned
   atoms per OpenMP thread (LAMMPS's OPENMP package: ThrOMP, fix omp).
   Each thread sums its forces and torques into its own arrays, which
   fix omp reduces; a pair's history belongs to its atom i, so the threads
   write disjoint history. The confinement sums (pair_coeff ... confine k)
   are shared by the threads and added atomically. The contact law is the
   serial style's (contact_pair, add_contact): the same forces, summed in
   another order.
------------------------------------------------------------------------- */

#include "pair_mohr_contact_omp.h"

#include "mohr_contact_model.h"

#include "atom.h"
#include "comm.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "neigh_list.h"
#include "suffix.h"
#include "timer.h"
#include "update.h"

#if defined(_OPENMP)
#include <omp.h>
#endif

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

PairMohrContactOMP::PairMohrContactOMP(LAMMPS *lmp) : PairMohrContact(lmp), ThrOMP(lmp, THR_PAIR)
{
  suffix_flag |= Suffix::OMP;
  respa_enable = 0;
}

/* ---------------------------------------------------------------------- */

void PairMohrContactOMP::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);

  const int nall = atom->nlocal + atom->nghost;
  const int nthreads = comm->nthreads;
  const int inum = list->inum;
  const double *pused = model->confined() ? confinement_begin() : nullptr;

#if defined(_OPENMP)
#pragma omp parallel
#endif
  {
    int ifrom, ito, tid;
    loop_setup_thr(ifrom, ito, tid, inum, nthreads);
    ThrData *thr = fix->get_thr(tid);
    thr->timer(Timer::START);
    ev_setup_thr(eflag, vflag, nall, eatom, vatom, nullptr, thr);
    eval(ifrom, ito, thr, pused);
    thr->timer(Timer::PAIR);
    reduce_thr(this, eflag, vflag, thr);
  }

  if (pused && !bond_closes) confinement_close();
}

/* ----------------------------------------------------------------------
   the owned atoms ilist[iifrom, iito) of one thread, as compute() of
   pair mohr/contact, into the thread's force and torque arrays
------------------------------------------------------------------------- */

void PairMohrContactOMP::eval(int iifrom, int iito, ThrData *thr, const double *pused)
{
  const int nlocal = atom->nlocal, newton_pair = force->newton_pair;
  contact_loop(iifrom, iito, pused, true, thr->get_f(), thr->get_torque(),
               [&](int i, int j, const MohrContactForce &out, const double *del) {
                 ev_tally_xyz_thr(this, i, j, nlocal, newton_pair, out.energy, 0.0, out.f[0], out.f[1], out.f[2],
                                  del[0], del[1], del[2], thr);
               });
}

/* ---------------------------------------------------------------------- */

double PairMohrContactOMP::memory_usage()
{
  double bytes = memory_usage_thr();
  bytes += PairMohrContact::memory_usage();
  return bytes;
}
