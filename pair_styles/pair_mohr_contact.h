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

namespace LAMMPS_NS {

// Reuses the neighbor-list request, contact-history fix (NEIGH_HISTORY),
// cutoff from the particle radii and freeze handling of gran/hooke/history;
// replaces its contact law and coefficients.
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

 protected:
  int **pmode;                    // MohrCommon::MICRO or MACRO per type pair
  double **pkn, **pks, **pmup;    // micro values or per-unit-d scaling (MACRO)
  double **pE, **pnu, **pmu;      // macro inputs (for restart)
  double **pbn, **pbt;            // damping ratios
  double **pmur;                  // rolling friction coefficient mu_r (0: none)
  double **pcrush;                // crushing force [N] or strength [Pa] (MACRO); 0: elastic
  double **plock;                 // largest plastic overlap / smaller radius
  double **pharden;               // crush hardening h: the yield force is (1 + h) F_c at the lock

  static constexpr int NHISTORY = 4;    // shear spring (3), plastic overlap
  static constexpr int NSINGLE = 5;     // single(): Fs (3), |Fs|, delta_p

  // contact stiffnesses at d = R_i + R_j (Eqs. 7, 8 in macro mode)
  void contact_stiffness(int, int, double, double &, double &) const;
  // normal force magnitude of the (crushing) law at Kn; hist[3] = delta_p,
  // updated when update is set; delastic = the spring's part of the overlap
  double normal_force(int, int, double, double, double, double, double *, bool, double &) const;
  // effective mass of a damped pair (fix freeze: the other's mass)
  double pair_meff(int, int) const;
  // the contact history of pair i-j as seen from i (nullptr: no contact)
  double *find_history(int, int, double *);

  void allocate_coeffs();
  void destroy_coeffs();
};

}    // namespace LAMMPS_NS

#endif
#endif
