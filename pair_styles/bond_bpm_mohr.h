/* -*- c++ -*- ----------------------------------------------------------
   runwaydem - bonded discrete elements for runway penetration, on LAMMPS
   bond_style bpm/mohr: breakable normal + shear spring bond with a
   Mohr-Coulomb shear strength (doc/bond_bpm_mohr.md)
------------------------------------------------------------------------- */

#ifdef BOND_CLASS
// clang-format off
BondStyle(bpm/mohr,BondBPMMohr);
// clang-format on
#else

#ifndef LMP_BOND_BPM_MOHR_H
#define LMP_BOND_BPM_MOHR_H

#include "bond_bpm.h"
#include "mohr_bond_failure.h"

#include "atom.h"
#include "force.h"
#include "update.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class BondBPMMohr : public BondBPM {
 public:
  enum Failure { TENSION = MohrBond::TENSION, SHEAR = MohrBond::SHEAR };

  BondBPMMohr(class LAMMPS *);
  ~BondBPMMohr() override;
  void compute(int, int) override;
  void coeff(int, char **) override;
  void init_style() override;
  void settings(int, char **) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_data(FILE *) override;
  double single(int, double, int, int, double &) override;
  void *extract(const char *, int &) override;

  // cumulative broken-bond counts on this rank: [0] total, [1] tension, [2] shear
  double nbroken_local[3];
  // their sum over ranks at the last sync_counts() (what restart files store)
  double nbroken_global[3];
  // largest Kn/m_eff over the bonds of this rank at the last setup (for time step advice)
  double omega2_max;
  class PairMohrContact *pair_confine;    // pair mohr/contact whose confinement sums take the bonds (or nullptr)

 protected:
  int *mode;                                    // MohrCommon::MICRO or MACRO per type
  double *kn, *ks, *xb, *fs0, *mup;             // micro values, or per-unit-d scaling (MACRO)
  double *E, *nu, *ft, *fc, *mu;                // macro inputs (MACRO only, for restart/data)
  double *betan, *betat;                        // damping ratios
  double *tau, *gmax;                           // rate: overstress time [s] (0: off), cap (0: none)
  double *gmaxs;                                // shearcap: the cap of a shear overstress (0: gmax)
  double *gf;                                   // soften: fracture energy [J/m^2] (0: brittle)
  int rot_flag;                                 // particles carry omega/torque

  // state of the bond being broken, read by the pack functions
  double break_mode, break_fn, break_fs;

  void allocate();
  void store_data();
  double store_bond(int, int, int);
  void bond_params(int, int, int, double &, double &, double &, double &, double &) const;
  double reduced_mass(int, int) const;

  // the failure law of each bond type (index 1..nbondtypes), made by
  // init_style from tau, gmax and gf
  std::vector<MohrBond::FailureLaw> laws;

  // the per-bond kernels of compute()
  struct BondKinematics {
    double del[3];        // x_i1 - x_i2
    double r, n[3];       // its length and unit vector
    double a1, a2;        // lever arms from each centre to the contact point
    double vn, vt[3];     // contact point's relative normal speed, tangential velocity
  };
  void kinematics(int, int, BondKinematics &) const;
  void bond_force(int, int, int, const BondKinematics &, const MohrBond::BondLoad &, double,
                  const double[3], double, double[3], double[3]) const;
  void apply_force(int, int, int, int, const BondKinematics &, const double[3], const double[3], double **,
                   double **) const;
  void record_break(int, const MohrBond::BondLoad &, bool);
  void add_confinement(double *, int, int, int, const BondKinematics &, const double[3], bool) const;

  // one bond through one step, shared with bond_style bpm/mohr/omp
  struct BondStep {
    int i1, i2;                   // its atoms, ordered by tag
    BondKinematics k;
    MohrBond::BondLoad load;      // the elastic state and strength
    double kn, ks;                // its springs
    double keep;                  // softening: the share of the force kept (1 intact)
    int failure;                  // 0, or the mode it fails in at this step
    double f[3], ft[3];           // its force on i1 and the force's tangential part
  };
  double *compute_begin(int, int);
  void compute_end(double);
  // the bond loop of compute() over bonds [nfrom, nto) of the bond list,
  // shared with bond bpm/mohr/omp (a thread's chunk): each bond's step, its
  // failure (one thread at a time where atomic: it touches the atoms'
  // arrays) or its force and torques into f and torque (the atoms' or a
  // thread's), its a Fn into the confinement sums csum where open (atomic
  // where threads share them), and tally(st) where evflag asks for the
  // energy and virial; returns the largest Kn/m_eff at a setup, else 0
  template <class Tally>
  double bond_loop(int nfrom, int nto, double *csum, bool atomic, double **f, double **torque, Tally &&tally);
  bool bond_step(int, int, bool, double &, BondStep &);
  void break_bond(int, const BondStep &);
  double bond_energy(const BondStep &) const;
  void timestep_advice();
  void sync_counts();

  // the bond_style arguments, kept for restart files: BondBPM's own restart
  // data holds neither store/local nor its values, so a restarted run would
  // lose the broken-bond output (or, given the bond_style command again,
  // its broken-bond counts)
  std::vector<std::string> style_args;
  // a restart file is written at the end of this step (compute sees it):
  // the next compute marks the bond history updated again (compute)
  bool restart_written;

  void pack_mode(int, int, int);
  void pack_fn(int, int, int);
  void pack_fs(int, int, int);
};

template <class Tally>
double BondBPMMohr::bond_loop(int nfrom, int nto, double *csum, bool atomic, double **f, double **torque,
                              Tally &&tally)
{
  const int nlocal = atom->nlocal;
  const int newton_bond = force->newton_bond;
  const int shearupdate = update->setupflag ? 0 : 1;
  const bool advice = update->setupflag != 0;
  double w2max = 0.0;

  for (int n = nfrom; n < nto; n++) {
    BondStep st;
    if (!bond_step(n, shearupdate, advice, w2max, st)) continue;
    if (st.failure) {
      if (atomic) {
#if defined(_OPENMP)
#pragma omp critical(bpm_mohr_atoms)
#endif
        break_bond(n, st);
      } else {
        break_bond(n, st);
      }
      continue;
    }
    apply_force(st.i1, st.i2, nlocal, newton_bond, st.k, st.f, st.ft, f, torque);
    if (csum) add_confinement(csum, st.i1, st.i2, nlocal, st.k, st.f, atomic);
    if (evflag) tally(st);
  }
  return w2max;
}

}    // namespace LAMMPS_NS

#endif
#endif
