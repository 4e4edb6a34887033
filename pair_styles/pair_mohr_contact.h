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

#include "pair_gran_hooke_history.h"

#include <string>

namespace LAMMPS_NS {

class MohrContactModel;
struct MohrContact;
struct MohrContactForce;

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

  // the neighbour loop's parts, shared with pair mohr/contact/omp
  bool contact_pair(int, int, int &, double *, const double *, MohrContact &, MohrContactForce &,
                    double[3]) const;
  static void add_contact(int, int, bool, const MohrContactForce &, double **, double **);
  void add_confinement(int, int, bool, double, double, bool);

  // atoms i and j as the contact law sees them (not r, n, the history)
  void fill_contact(int, int, MohrContact &) const;
  // the contact history of pair i-j as seen from i (nullptr: no contact)
  double *find_history(int, int, double *);
};

}    // namespace LAMMPS_NS

#endif
#endif
