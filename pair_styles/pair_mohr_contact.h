/* -*- c++ -*- ----------------------------------------------------------
   runwaydem - bonded discrete elements for runway penetration, on LAMMPS
   pair_style mohr/contact: compression-only spring contact with Coulomb
   friction for unbonded or broken pairs (doc/pair_mohr_contact.md)
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(mohr/contact,PairMohrContact);
// clang-format on
#else

#ifndef LMP_PAIR_MOHR_CONTACT_H
#define LMP_PAIR_MOHR_CONTACT_H

#include "mohr_contact_model.h"
#include "pair_gran_hooke_history.h"

#include "atom.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "neigh_list.h"
#include "update.h"

#include <string>

namespace LAMMPS_NS {

// Reuses the neighbor-list request, contact-history fix (NEIGH_HISTORY),
// cutoff from the particle radii and freeze handling of gran/hooke/history;
// replaces its contact law and coefficients by a MohrContactModel, which
// extract("contact_model") hands to other styles (fix projectile).
class PairMohrContact : public PairGranHookeHistory {
 public:

  PairMohrContact(class LAMMPS *);
  ~PairMohrContact() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  double single(int, int, int, int, double, double, double, double &) override;
  void transfer_history(double *, double *, int, int) override;
  void *extract(const char *, int &) override;
  // a bond style adds its bonds' a Fn to this step's confinement sums
  // (nullptr: none open) and closes them after its loop (bond_style bpm/mohr)
  double *confinement_sums() { return summing ? pacc : nullptr; }
  void confinement_close();
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;

 protected:
  MohrContactModel *model;    // the contact law and its coefficients (mohr_contact_model.h)

  static constexpr int NSINGLE = 5;    // single(): Fs (3), |Fs|, delta_p

  // the spheres' confinement (pair_coeff ... confine k), lagged one step
  // (fix property/atom MOHR_CONFINE holds d_mohr_confine, p_next, and d_mohr_confine_used)
  double *pacc;              // this step's sum of a Fn per sphere, owned and ghost
  double *pnext, *pused_vec;    // the fix's vectors during compute()
  int nmax_acc;
  int inext, iused;     // atom->dvector indices of d_mohr_confine and d_mohr_confine_used (init_style)
  bool summing;         // this step's sums are open (compute() ran, not yet closed)
  bool bond_closes;     // bond_style bpm/mohr adds its bonds and closes the sums
  void confinement_fix();
  std::string confine_fix_id() const;
  std::string confine_name() const;
  std::string confine_suffix() const;
  double *confinement_begin();
  double confinement_used(int, int) const;

  // the neighbour loop of compute() over ilist[iifrom, iito), shared with
  // pair mohr/contact/omp (a thread's chunk): each touching unbonded pair's
  // force and torques into f and torque (the atoms' or a thread's), its a Fn
  // into the confinement sums where pused is set (atomic where threads share
  // them), and tally(i, j, out, del) where evflag asks for the energy and virial
  template <class Tally>
  void contact_loop(int iifrom, int iito, const double *pused, bool atomic, double **f, double **torque,
                    Tally &&tally);

  // the neighbour loop's parts
  bool contact_pair(int, int, int &, double *, const double *, MohrContact &, MohrContactForce &,
                    double[3]) const;
  static void add_contact(int, int, bool, const MohrContactForce &, double **, double **);
  void add_confinement(int, int, bool, double, double, bool);

  // atoms i and j as the contact law sees them (not r, n, the history)
  void fill_contact(int, int, MohrContact &) const;
  // the contact history of pair i-j as seen from i (nullptr: no contact)
  double *find_history(int, int, double *);
};

template <class Tally>
void PairMohrContact::contact_loop(int iifrom, int iito, const double *pused, bool atomic, double **f,
                                   double **torque, Tally &&tally)
{
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const double *special_lj = force->special_lj;
  const int *ilist = list->ilist;
  const int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  int **firsttouch = fix_history->firstflag;
  double **firstshear = fix_history->firstvalue;

  MohrContact c;
  c.update = !update->setupflag;
  c.dt = update->dt;
  MohrContactForce out;

  for (int ii = iifrom; ii < iito; ii++) {
    const int i = ilist[ii];
    int *touch = firsttouch[i];
    double *allshear = firstshear[i];
    const int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    for (int jj = 0; jj < jnum; jj++) {
      int j = jlist[jj];
      const double factor_lj = special_lj[sbmask(j)];
      j &= NEIGHMASK;
      if (factor_lj == 0.0) continue;    // bonded pair: the bond style acts

      double del[3];
      double *shear = &allshear[size_history * jj];
      if (!contact_pair(i, j, touch[jj], shear, pused, c, out, del)) continue;
      // j gets the opposite force and rolling torque, and its own sliding torque
      const bool jtoo = newton_pair || j < nlocal;
      if (pused) add_confinement(i, j, jtoo, c.r, out.fn, atomic);
      add_contact(i, j, jtoo, out, f, torque);
      if (evflag) tally(i, j, out, del);
    }
  }
}

}    // namespace LAMMPS_NS

#endif
#endif
