/* -*- c++ -*- ----------------------------------------------------------
   runwaydem - the contact law of unbonded pairs (never bonded, or bonded
   and broken) of the bonded model, doc/pair_mohr_contact.md:

     normal     Fn = Kn (delta - delta_p), compression only, delta = R_i + R_j - r
     crushing   delta_p grows so that Fn <= F_y = F_c (1 + h delta_p / delta_L) + k p d^2,
                up to the lock delta_L = lock min(R_i, R_j)   (crush, harden, confine)
     confinement p = (p_i + p_j) / 2, p_i = sum_c a_c Fn_c / (4 pi R_i^3): the mean
                stress in sphere i from its contacts and bonds (Love-Weber particle
                stress, Christoffersen et al. 1981, J. Appl. Mech. 48, 339) at the last step
     shear      Fs = -Ks Xs, Xs accumulated in the contact plane
     Coulomb    |Fs| <= mu_p Fn                                         (6)
     damping    -2 beta sqrt(K m_eff) v, normal and tangential
     rolling    M = min(mu_r R* Fn, I* |w_r| / dt) against w_r    (Ai et al. 2011, model A)
     rollspring M_k += -k_r w_r dt, |M_k| <= mu_r R* Fn, k_r = 2.25 Kn mu_r^2 R*^2,
                damping -eta_r 2 sqrt(I_r k_r) w_r below the limit     (Ai et al. 2011, model C)
     macro      Kn = kn1 d, Ks = ks1 d (7, 8), mu_p of Eq. (11),
                F_c = sigma_c d^2 (the d^2 of Eq. 10), d = R_i + R_j
     size       F_c x (d / d0)^-m: smaller grains crush at a higher stress (crushsize)

   One MohrContactModel holds the coefficients of every type pair and the
   law; pair_style mohr/contact applies it to each touching pair of its
   neighbor list, fix projectile asks it for the stiffness of a sphere's
   contact with the body (sphere_stiffness). The per-contact functions are
   inline: they run in the pair's inner loop, and code holding the model
   (a test, a fix) calls them without linking the plugin.
------------------------------------------------------------------------- */

#ifndef LMP_MOHR_CONTACT_MODEL_H
#define LMP_MOHR_CONTACT_MODEL_H

#include "mohr_common.h"
#include "pointers.h"    // IWYU pragma: export

#include <array>
#include <cmath>
#include <cstdio>

namespace LAMMPS_NS {

// One touching pair i-j as the law sees it, filled by the caller: centre
// distance r < R_i + R_j, unit normal n from j to i.
struct MohrContact {
  int itype = 0, jtype = 0;
  double radi = 0.0, radj = 0.0;                // R_i, R_j
  double r = 0.0;                               // centre distance
  double n[3] = {0.0, 0.0, 0.0};                // unit normal, from j to i
  const double *vi = nullptr, *vj = nullptr;    // velocities
  const double *wi = nullptr, *wj = nullptr;    // angular velocities
  double mi = 0.0, mj = 0.0;                    // masses
  bool frozen_i = false, frozen_j = false;      // held by fix freeze: infinitely heavy for the damping
  double pconf = 0.0;        // the pair's confinement p [Pa]: the mean of the spheres' particle stresses
  double *hist = nullptr;    // MohrContactModel::nhistory() values: shear spring Xs (3), delta_p,
                             // [the rolling spring's torque on i M_k (3)]
  bool update = true;        // advance the history (not in the setup step, not in single())
  double dt = 0.0;           // time step: the shear increment, the rolling cap
};

// What the law puts on the pair: on i, and on j where said
struct MohrContactForce {
  double f[3] = {0.0, 0.0, 0.0};         // force on i, normal + tangential (-f on j)
  double ft[3] = {0.0, 0.0, 0.0};        // its tangential part: spring within Eq. (6) + damping
  double fn = 0.0;                       // its normal magnitude, damping included (never pulls)
  double tq_i[3] = {0.0, 0.0, 0.0};      // torque of ft on i: -a_i n x ft
  double tq_j[3] = {0.0, 0.0, 0.0};      // on j: -a_j n x ft
  bool rolling = false;                  // roll is set (mu_r > 0 and a relative rolling rate)
  double roll[3] = {0.0, 0.0, 0.0};      // rolling torque pair: -roll on i, +roll on j
  double energy = 0.0;                   // 0.5 Kn (delta - delta_p)^2 + 0.5 Ks |Xs|^2
};

struct MohrStiffness {
  double kn, ks;    // normal and tangential contact stiffness [N/m]
};

// One type pair's coefficients as pair_coeff gives them (micro or macro form)
struct MohrContactCoeffs {
  int mode = MohrCommon::MICRO;
  double kn = 0.0, ks = 0.0, mup = 0.0;    // micro values, or per unit d (MACRO: Eqs. 7, 8, 11)
  double E = 0.0, nu = 0.0, mu = 0.0;      // macro inputs (0 in micro form)
  double beta_n = 0.0, beta_t = 0.0;       // damping ratios
  double mu_r = 0.0;                       // rolling friction (0: none)
  double roll_eta = -1.0;                  // rollspring's damping ratio eta_r (< 0: model A, `rolling`)
  double crush = 0.0, lock = 0.0;          // crushing force [N] / strength [Pa] (0: elastic), lock
  double harden = 0.0;                     // crush hardening h
  double confine = 0.0;                    // crush confinement k: + k p d^2 on the yield force
  double crush_d0 = 0.0, crush_m = 0.0;    // crush size effect: sigma_c (d / d0)^-m (d0 0: none)
};

class MohrContactModel : protected Pointers {
 public:
  static constexpr int NHISTORY = 4;    // per contact: shear spring Xs (3), plastic overlap delta_p
  static constexpr int MAXHISTORY = 7;  // ... and the rolling spring's torque M_k (3) where one is set

  explicit MohrContactModel(class LAMMPS *);
  ~MohrContactModel() override;
  MohrContactModel(const MohrContactModel &) = delete;    // owns its arrays
  MohrContactModel &operator=(const MohrContactModel &) = delete;

  // coefficients, per type pair (mohr_contact_model.cpp)
  void allocate();                                          // ntypes x ntypes, all zero (micro)
  bool allocated() const { return pmode != nullptr; }
  MohrContactCoeffs convert(const MohrCommon::CoeffArgs &c) const;    // checked; Eqs. 7, 8, 11
  void set_coeff(int i, int j, const MohrContactCoeffs &k);           // both orders
  void write_restart(FILE *fp, int i, int j) const;
  // rank 0 reads, all get it, both orders; layout 1 (no confine), 2 (no crushsize) or 3 (this build's)
  void read_restart(FILE *fp, int i, int j, int layout);    // ... 4: no rollspring
  void *extract(const char *name, int &dim) const;          // "kn", ..., "mode": dim 2

  // the per-type-pair size scaling, the one place it is written
  double size_factor(int itype, int jtype, double d) const;
  MohrStiffness stiffness(int itype, int jtype, double d) const;
  double crush_force(int itype, int jtype, double d) const;
  double sphere_stiffness(int type, double radius) const;

  // the law of one contact: compute()'s step, and single()'s report of it
  void contact_force(MohrContact &c, MohrContactForce &out) const;
  void stored_force(MohrContact &c, MohrContactForce &out) const;

  // the sub-laws
  double normal_force(const MohrContact &c, double kn, double overlap, double &delastic) const;
  double coulomb_limit(MohrContact &c, double ks, double fn) const;
  void damp(const MohrContact &c, const MohrStiffness &k, double vn, const double vt[3], double &fn,
            double ft[3]) const;
  bool rolling_torque(const MohrContact &c, double fn, double roll[3]) const;
  bool confined() const { return any_confine; }    // a type pair's crushing rises with p (confine k > 0)
  bool damped(int itype, int jtype) const { return pbn[itype][jtype] > 0.0 || pbt[itype][jtype] > 0.0; }
  // values a contact keeps: NHISTORY, MAXHISTORY where a type pair has a rolling spring
  int nhistory() const { return any_rollspring ? MAXHISTORY : NHISTORY; }
  bool rolling_spring(MohrContact &c, double kn, double fn, double roll[3], double &energy) const;
  static double effective_mass(const MohrContact &c);
  static void relative_rolling(const MohrContact &c, double wr[3]);
  static void transfer_history(const double *source, double *target, int n);

 private:
  int **pmode;                    // MohrCommon::MICRO or MACRO
  double **pkn, **pks, **pmup;    // micro values, or per unit d (MACRO: Eqs. 7, 8, 11)
  double **pE, **pnu, **pmu;      // macro inputs (restart)
  double **pbn, **pbt;            // damping ratios
  double **pmur;                  // rolling friction coefficient mu_r (0: none)
  double **prollspring;           // 1: mu_r is rollspring's (model C), 0: rolling's (model A)
  double **prolleta;              // rollspring's damping ratio eta_r
  double **pcrush;                // crushing force [N] (MICRO) or strength [Pa] (MACRO); 0: elastic
  double **plock;                 // largest plastic overlap / smaller radius
  double **pharden;               // crush hardening h: the yield force is (1 + h) F_c at the lock
  double **pconfine;              // crush confinement k: the yield force rises by k p d^2
  double **pcrushd0, **pcrushm;   // crush size effect: F_c = sigma_c (d / d0)^-m d^2 (d0 0: none)
  bool any_confine;               // some type pair has k > 0: the pair keeps the spheres' p
  bool any_rollspring;            // some type pair has a rolling spring: nhistory() MAXHISTORY

  static constexpr int NARRAYS = 17;    // the double arrays above, pkn ... pcrushm, prollspring, prolleta
  void find_switches();                 // any_confine, any_rollspring from the arrays
  std::array<double ***, NARRAYS> arrays();
  std::array<double **, NARRAYS> record() const;
  void destroy();
};

/* ----------------------------------------------------------------------
   size scaling: the macro coefficients are per unit d = R_i + R_j of the
   contact, Kn = kn1 d and Ks = ks1 d (Eqs. 7, 8), F_c = sigma_c d^2 (the
   d^2 of Eq. 10); micro coefficients are the values themselves (factor 1)
------------------------------------------------------------------------- */

inline double MohrContactModel::size_factor(int itype, int jtype, double d) const
{
  return (pmode[itype][jtype] == MohrCommon::MACRO) ? d : 1.0;
}

inline MohrStiffness MohrContactModel::stiffness(int itype, int jtype, double d) const
{
  const double s = size_factor(itype, jtype, d);
  return {pkn[itype][jtype] * s, pks[itype][jtype] * s};
}

inline double MohrContactModel::crush_force(int itype, int jtype, double d) const
{
  const double s = size_factor(itype, jtype, d);
  const double fc = pcrush[itype][jtype] * s * s;
  // smaller grains are stronger: sigma_c (d / d0)^-m (Weibull size effect,
  // m = 3 / m_W; McDowell & Bolton 1998, Geotechnique 48, 667)
  const double d0 = pcrushd0[itype][jtype];
  return (d0 > 0.0) ? fc * std::pow(d / d0, -pcrushm[itype][jtype]) : fc;
}

// normal stiffness of a sphere of this type and radius against a rigid
// body (fix projectile's default kn): the law's at d = 2 R, its contact
// with a sphere like itself
inline double MohrContactModel::sphere_stiffness(int type, double radius) const
{
  return stiffness(type, type, radius + radius).kn;
}

/* ----------------------------------------------------------------------
   |Fn| = Kn (overlap - delta_p), delta_p = 0 without crushing. With it the
   contact is elastic-plastic up to the lock delta_L = lock min(R_i, R_j):
   when Kn (delta - delta_p) would exceed F_y(delta_p) = F_0 + slope delta_p,
   F_0 = F_c + k p d^2 (confinement p of the pair, d = R_i + R_j),
   slope = h F_c / delta_L, delta_p grows to where they are equal,
     delta_p = min((Kn delta - F_0) / (Kn + slope), delta_L),
   kept in hist[3] when the history advances. delastic: the spring's part
   of the overlap.
------------------------------------------------------------------------- */

inline double MohrContactModel::normal_force(const MohrContact &c, double kn, double overlap,
                                             double &delastic) const
{
  const int it = c.itype, jt = c.jtype;
  delastic = overlap;
  if (pcrush[it][jt] > 0.0) {
    const double d = c.radi + c.radj;
    const double fc = crush_force(it, jt, d);
    const double fcrush = fc + pconfine[it][jt] * c.pconf * d * d;
    double dplastic = c.hist[3];
    // F_y >= F_c: below F_c (most contacts, most steps) nothing else to do
    if (kn * (overlap - dplastic) > fcrush) {
      const double dlock = plock[it][jt] * MIN(c.radi, c.radj);
      const double h = pharden[it][jt];
      const double slope = (h > 0.0) ? h * fc / dlock : 0.0;    // dF_y / d delta_p
      if (dplastic < dlock && kn * (overlap - dplastic) > fcrush + slope * dplastic) {
        // h = 0: delta - F_c / Kn, written so that the perfectly plastic law keeps its digits
        const double dyield = (h > 0.0) ? (kn * overlap - fcrush) / (kn + slope) : overlap - fcrush / kn;
        dplastic = MIN(dyield, dlock);
        if (c.update) c.hist[3] = dplastic;
      }
    }
    delastic = MAX(0.0, overlap - dplastic);
  }
  return kn * delastic;
}

/* ----------------------------------------------------------------------
   Coulomb limit, Eq. (6): Ks |Xs| <= mu_p Fn. On sliding the spring is
   reset to the limit (the slip is irreversible) when the history advances.
   Returns |Xs| within the limit.
------------------------------------------------------------------------- */

inline double MohrContactModel::coulomb_limit(MohrContact &c, double ks, double fn) const
{
  double *s = c.hist;
  double smag = std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
  const double fslim = pmup[c.itype][c.jtype] * fn;
  if (ks * smag > fslim) {
    const double scale = (smag > 0.0) ? fslim / (ks * smag) : 0.0;
    if (c.update) {
      s[0] *= scale;
      s[1] *= scale;
      s[2] *= scale;
    }
    smag *= scale;
  }
  return smag;
}

// effective mass of a damped pair; a frozen partner (fix freeze) counts as
// infinitely heavy (j first: both frozen gives m_i)
inline double MohrContactModel::effective_mass(const MohrContact &c)
{
  if (c.frozen_j) return c.mi;
  if (c.frozen_i) return c.mj;
  return c.mi * c.mj / (c.mi + c.mj);
}

// viscous damping gamma = 2 beta sqrt(K m_eff) on the normal (beta_n, Kn)
// and tangential (beta_t, Ks) relative velocities; a contact never pulls
inline void MohrContactModel::damp(const MohrContact &c, const MohrStiffness &k, double vn,
                                   const double vt[3], double &fn, double ft[3]) const
{
  const double bn = pbn[c.itype][c.jtype], bt = pbt[c.itype][c.jtype];
  const double meff = effective_mass(c);
  fn -= 2.0 * bn * std::sqrt(k.kn * meff) * vn;
  if (fn < 0.0) fn = 0.0;
  const double gt = 2.0 * bt * std::sqrt(k.ks * meff);
  ft[0] -= gt * vt[0];
  ft[1] -= gt * vt[1];
  ft[2] -= gt * vt[2];
}

// the relative rolling rate w_r = (w_i - w_j) - ((w_i - w_j).n) n of a
// contact (twisting about the normal is not rolling)
inline void MohrContactModel::relative_rolling(const MohrContact &c, double wr[3])
{
  const double *n = c.n;
  for (int k = 0; k < 3; k++) wr[k] = c.wi[k] - c.wj[k];
  const double wn = wr[0] * n[0] + wr[1] * n[1] + wr[2] * n[2];
  for (int k = 0; k < 3; k++) wr[k] -= wn * n[k];
}

/* ----------------------------------------------------------------------
   rolling friction (Ai et al. 2011, Powder Technol. 206, model A): on the
   relative rolling rate w_r = (w_i - w_j) - ((w_i - w_j).n) n the torque
   pair M_i = -M w_r / |w_r|, M_j = -M_i, with
     M = min(mu_r R* |Fn|, I* |w_r| / dt),  R* = R_i R_j / (R_i + R_j),
     I* = I_i I_j / (I_i + I_j),  I = 0.4 m R^2:
   the cap stops the relative rolling in one step rather than reverse it.
   roll = M w_r / |w_r|; false when there is none.
------------------------------------------------------------------------- */

inline bool MohrContactModel::rolling_torque(const MohrContact &c, double fn, double roll[3]) const
{
  const double mur = pmur[c.itype][c.jtype];
  if (!(mur > 0.0)) return false;
  double wr[3];
  relative_rolling(c, wr);
  const double wmag = std::sqrt(wr[0] * wr[0] + wr[1] * wr[1] + wr[2] * wr[2]);
  if (!(wmag > 0.0)) return false;
  constexpr double INERTIA = 0.4;    // solid sphere: I = 0.4 m R^2
  const double ii = INERTIA * c.mi * c.radi * c.radi, ij = INERTIA * c.mj * c.radj * c.radj;
  const double istar = ii * ij / (ii + ij);
  const double mroll = MIN(mur * c.radi * c.radj / (c.radi + c.radj) * fn, istar * wmag / c.dt);
  const double s = mroll / wmag;
  for (int k = 0; k < 3; k++) roll[k] = s * wr[k];
  return true;
}

/* ----------------------------------------------------------------------
   rolling resistance as an elastic-plastic spring-dashpot (Ai et al. 2011,
   Powder Technol. 206, 269, model C; the stiffness of Iwashita & Oda 1998,
   J. Eng. Mech. 124, 285, as Ai et al. take it): the spring torque on i,
   M_k in hist[4..6], is turned with the contact plane as the shear spring
   is (MohrCommon::update_shear) and advanced by -k_r w_r dt,
     k_r = 2.25 Kn mu_r^2 R*^2,  |M_k| <= M_m = mu_r R* Fn  (Fn undamped),
   reset to M_m when it would exceed it (rolling slip); below M_m a dashpot
   -eta_r 2 sqrt(I_r k_r) w_r, I_r = 1 / (1 / (1.4 m_i R_i^2) + 1 / (1.4
   m_j R_j^2)) (I + m R^2 of a solid sphere about its contact point), is
   added, at M_m none (Ai et al.'s f = 0). The torque on i is M_k + M_d, so
   roll = -(M_k + M_d); energy: |M_k|^2 / (2 k_r). Unlike model A it holds a
   static rolling moment (a heap, a stress path at rest).
------------------------------------------------------------------------- */

inline bool MohrContactModel::rolling_spring(MohrContact &c, double kn, double fn, double roll[3],
                                             double &energy) const
{
  const double mur = pmur[c.itype][c.jtype];
  const double *n = c.n;
  double wr[3];
  relative_rolling(c, wr);

  const double rstar = c.radi * c.radj / (c.radi + c.radj);
  const double kr = 2.25 * kn * mur * mur * rstar * rstar;
  double mk[3] = {c.hist[4], c.hist[5], c.hist[6]};
  const double rate[3] = {-kr * wr[0], -kr * wr[1], -kr * wr[2]};
  // in setup and single() the stored torque is only turned into the plane
  MohrCommon::update_shear(mk, n, rate, c.update ? c.dt : 0.0);

  const double mmax = mur * rstar * fn;
  const double mmag = std::sqrt(mk[0] * mk[0] + mk[1] * mk[1] + mk[2] * mk[2]);
  const bool slipping = mmag > mmax;
  if (slipping) {
    const double scale = (mmag > 0.0) ? mmax / mmag : 0.0;
    for (double &m : mk) m *= scale;
  }
  if (c.update)
    for (int k = 0; k < 3; k++) c.hist[4 + k] = mk[k];
  double cr = 0.0;
  const double eta = prolleta[c.itype][c.jtype];
  if (!slipping && eta > 0.0) {
    constexpr double ICONTACT = 1.4;    // I + m R^2 = 1.4 m R^2: a solid sphere about its contact point
    const double ii = ICONTACT * c.mi * c.radi * c.radi, ij = ICONTACT * c.mj * c.radj * c.radj;
    const double ir = c.frozen_j ? ii : (c.frozen_i ? ij : ii * ij / (ii + ij));
    cr = eta * 2.0 * std::sqrt(ir * kr);
  }
  for (int k = 0; k < 3; k++) roll[k] = -(mk[k] - cr * wr[k]);
  energy = (kr > 0.0) ? 0.5 * (mk[0] * mk[0] + mk[1] * mk[1] + mk[2] * mk[2]) / kr : 0.0;
  return roll[0] != 0.0 || roll[1] != 0.0 || roll[2] != 0.0;
}

/* ----------------------------------------------------------------------
   one step of a touching pair (pair compute()): the normal force with
   crushing, the shear spring advanced and held within Eq. (6), damping,
   the torques of the tangential force about each centre (lever arms to
   the contact point a_i = R_i - delta / 2), rolling friction on the
   undamped Fn, the pair energy
------------------------------------------------------------------------- */

inline void MohrContactModel::contact_force(MohrContact &c, MohrContactForce &out) const
{
  const double radsum = c.radi + c.radj;
  const MohrStiffness k = stiffness(c.itype, c.jtype, radsum);
  const double overlap = radsum - c.r;    // = -Xn > 0
  double delastic;
  const double fn = normal_force(c, k.kn, overlap, delastic);

  const double a1 = c.radi - 0.5 * overlap, a2 = c.radj - 0.5 * overlap;
  double vt[3];
  const double vn = MohrCommon::tangential_velocity(c.vi, c.vj, c.wi, c.wj, a1, a2, c.n, vt);
  if (c.update) MohrCommon::update_shear(c.hist, c.n, vt, c.dt);
  const double smag = coulomb_limit(c, k.ks, fn);

  for (int m = 0; m < 3; m++) out.ft[m] = -k.ks * c.hist[m];
  out.fn = fn;
  if (damped(c.itype, c.jtype)) damp(c, k, vn, vt, out.fn, out.ft);
  for (int m = 0; m < 3; m++) out.f[m] = out.fn * c.n[m] + out.ft[m];

  const double *n = c.n, *ft = out.ft;
  const double t[3] = {n[1] * ft[2] - n[2] * ft[1], n[2] * ft[0] - n[0] * ft[2], n[0] * ft[1] - n[1] * ft[0]};
  for (int m = 0; m < 3; m++) {
    out.tq_i[m] = -a1 * t[m];
    out.tq_j[m] = -a2 * t[m];
  }
  double eroll = 0.0;
  if (prollspring[c.itype][c.jtype] > 0.0)
    out.rolling = rolling_spring(c, k.kn, fn, out.roll, eroll);
  else
    out.rolling = rolling_torque(c, fn, out.roll);
  out.energy = 0.5 * k.kn * delastic * delastic + 0.5 * k.ks * smag * smag + eroll;
}

/* ----------------------------------------------------------------------
   the pair as contact_force() left it at the last step, for single() and
   compute pair/local: the history is read, not advanced (c.update is
   ignored); the spring's force is held within Eq. (6) again in case the
   normal force has dropped since; f, ft, fn and energy are set (no torques)
------------------------------------------------------------------------- */

inline void MohrContactModel::stored_force(MohrContact &c, MohrContactForce &out) const
{
  c.update = false;
  const double radsum = c.radi + c.radj;
  const MohrStiffness k = stiffness(c.itype, c.jtype, radsum);
  const double overlap = radsum - c.r;
  double delastic;
  const double fn = normal_force(c, k.kn, overlap, delastic);

  const double *s = c.hist;
  for (int m = 0; m < 3; m++) out.ft[m] = -k.ks * s[m];
  const double smag = std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
  const double fslim = pmup[c.itype][c.jtype] * fn;
  if (k.ks * smag > fslim) {
    const double scale = fslim / (k.ks * smag);
    for (double &f : out.ft) f *= scale;
  }

  out.fn = fn;
  if (damped(c.itype, c.jtype)) {
    const double a1 = c.radi - 0.5 * overlap, a2 = c.radj - 0.5 * overlap;
    double vt[3];
    const double vn = MohrCommon::tangential_velocity(c.vi, c.vj, c.wi, c.wj, a1, a2, c.n, vt);
    damp(c, k, vn, vt, out.fn, out.ft);
  }
  for (int m = 0; m < 3; m++) out.f[m] = out.fn * c.n[m] + out.ft[m];
  const double smag_c = MIN(smag, (k.ks > 0.0) ? fslim / k.ks : 0.0);
  double eroll = 0.0, roll[3];
  if (prollspring[c.itype][c.jtype] > 0.0) rolling_spring(c, k.kn, fn, roll, eroll);
  out.energy = 0.5 * k.kn * delastic * delastic + 0.5 * k.ks * smag_c * smag_c + eroll;
}

// the history of pair i-j handed to j-i (newton off, ghost partners), n
// values: the shear spring changes sign with the normal, the plastic
// overlap does not, the rolling spring's torque on i is minus that on j
inline void MohrContactModel::transfer_history(const double *source, double *target, int n)
{
  target[0] = -source[0];
  target[1] = -source[1];
  target[2] = -source[2];
  target[3] = source[3];
  for (int k = NHISTORY; k < n; k++) target[k] = -source[k];
}

}    // namespace LAMMPS_NS

#endif
