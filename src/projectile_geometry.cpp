#include "projectile_geometry.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace runwaydem {

namespace {
constexpr double PI = 3.14159265358979323846;

std::string num(double v)
{
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

struct Candidate {
  double d2 = 1e300;    // squared distance
  double s = 0.0, rho = 0.0, ns = 0.0, nrho = 0.0;
};

// closest point on segment (s0,r0)-(s1,r1) with outward normal (ns,nr)
void segment(double ps, double pr, double s0, double r0, double s1, double r1, double ns,
             double nr, Candidate &best)
{
  const double ds = s1 - s0, dr = r1 - r0;
  const double len2 = ds * ds + dr * dr;
  double t = len2 > 0.0 ? ((ps - s0) * ds + (pr - r0) * dr) / len2 : 0.0;
  t = std::min(1.0, std::max(0.0, t));
  const double qs = s0 + t * ds, qr = r0 + t * dr;
  const double d2 = (ps - qs) * (ps - qs) + (pr - qr) * (pr - qr);
  if (d2 < best.d2) best = {d2, qs, qr, ns, nr};
}
}    // namespace

std::string ProjectileShape::check_common(double caliber, double length) const
{
  if (!(caliber > 0.0) || !std::isfinite(caliber)) return "caliber " + num(caliber) + " must be > 0";
  if (!(length > 0.0) || !std::isfinite(length)) return "length " + num(length) + " must be > 0";
  return {};
}

std::string ProjectileShape::set_ogive(double caliber, double length, double crh)
{
  auto msg = check_common(caliber, length);
  if (!msg.empty()) return msg;
  if (!(crh >= 0.5) || !std::isfinite(crh))
    return "ogive CRH " + num(crh) + " must be >= 0.5 (0.5 is a hemisphere)";
  nose_ = Nose::Ogive;
  a_ = 0.5 * caliber;
  length_ = length;
  big_r_ = crh * caliber;
  // tangent ogive: arc of radius R through the tip, tangent to the shank at s = Ln
  ln_ = std::sqrt(2.0 * big_r_ * a_ - a_ * a_);
  cs_ = ln_;
  crho_ = a_ - big_r_;
  theta_tip_ = std::atan2(big_r_ - a_, -cs_);    // R - a >= 0: pi for a hemisphere, not -pi
  if (ln_ > length)
    return "ogive nose length " + num(ln_) + " (CRH " + num(crh) + ") is longer than the body length " +
        num(length);
  return {};
}

std::string ProjectileShape::set_hemisphere(double caliber, double length)
{
  auto msg = set_ogive(caliber, length, 0.5);
  if (!msg.empty()) return msg;
  nose_ = Nose::Hemisphere;
  return {};
}

std::string ProjectileShape::set_cone(double caliber, double length, double half_angle_deg,
                                      double nose_length)
{
  auto msg = check_common(caliber, length);
  if (!msg.empty()) return msg;
  a_ = 0.5 * caliber;
  length_ = length;
  if (half_angle_deg > 0.0) {
    if (!(half_angle_deg < 90.0)) return "cone half-angle " + num(half_angle_deg) + " must be in (0, 90) degrees";
    ln_ = a_ / std::tan(half_angle_deg * PI / 180.0);
  } else {
    if (!(nose_length > 0.0)) return "cone nose length " + num(nose_length) + " must be > 0";
    ln_ = nose_length;
  }
  nose_ = Nose::Cone;
  if (ln_ > length) return "cone nose length " + num(ln_) + " is longer than the body length " + num(length);
  return {};
}

std::string ProjectileShape::set_flat(double caliber, double length)
{
  auto msg = check_common(caliber, length);
  if (!msg.empty()) return msg;
  nose_ = Nose::Flat;
  a_ = 0.5 * caliber;
  length_ = length;
  ln_ = 0.0;
  return {};
}

double ProjectileShape::profile(double s) const
{
  if (s < 0.0 || s > length_) return 0.0;
  if (s >= ln_) return a_;
  switch (nose_) {
    case Nose::Ogive:
    case Nose::Hemisphere: {
      const double ds = s - cs_;
      return crho_ + std::sqrt(std::max(0.0, big_r_ * big_r_ - ds * ds));
    }
    case Nose::Cone:
      return a_ * s / ln_;
    case Nose::Flat:
      return a_;
  }
  return a_;
}

ClosestPoint ProjectileShape::closest(double ps, double pr) const
{
  Candidate best;
  // nose
  if (nose_ == Nose::Ogive || nose_ == Nose::Hemisphere) {
    const double vs = ps - cs_, vr = pr - crho_;
    const double vlen = std::sqrt(vs * vs + vr * vr);
    const double th = std::atan2(vr, vs);
    if (vlen > 0.0 && th >= 0.5 * PI && th <= theta_tip_) {
      const double qs = cs_ + big_r_ * vs / vlen, qr = crho_ + big_r_ * vr / vlen;
      const double d = vlen - big_r_;
      best = {d * d, qs, qr, vs / vlen, vr / vlen};
    } else {
      // arc end points: the tip (normal along -axis) and the shoulder (radial)
      segment(ps, pr, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, best);
      segment(ps, pr, ln_, a_, ln_, a_, 0.0, 1.0, best);
    }
  } else if (nose_ == Nose::Cone) {
    const double l = std::sqrt(ln_ * ln_ + a_ * a_);
    segment(ps, pr, 0.0, 0.0, ln_, a_, -a_ / l, ln_ / l, best);
  } else {
    segment(ps, pr, 0.0, 0.0, 0.0, a_, -1.0, 0.0, best);    // flat front face
  }
  segment(ps, pr, ln_, a_, length_, a_, 0.0, 1.0, best);     // shank
  segment(ps, pr, length_, a_, length_, 0.0, 1.0, 0.0, best);  // rear face

  ClosestPoint c;
  const double d = std::sqrt(best.d2);
  const bool inside = ps >= 0.0 && ps <= length_ && pr <= profile(ps);
  c.s = best.s;
  c.rho = best.rho;
  if (inside) {
    c.dist = -d;
    c.ns = best.ns;
    c.nrho = best.nrho;
  } else {
    c.dist = d;
    // convex body: the direction to the point is the outward normal (also at edges)
    if (d > 1e-14 * (a_ + length_)) {
      c.ns = (ps - best.s) / d;
      c.nrho = (pr - best.rho) / d;
    } else {
      c.ns = best.ns;
      c.nrho = best.nrho;
    }
  }
  return c;
}

MassProperties ProjectileShape::mass_properties(double density, double wall, int n) const
{
  MassProperties m;
  const double ds = length_ / n;
  double sum_m = 0.0, sum_ms = 0.0, sum_ms2 = 0.0, sum_iax = 0.0, sum_itr = 0.0;
  for (int k = 0; k < n; k++) {
    const double s = (k + 0.5) * ds;
    const double r = profile(s);
    double ri = 0.0;
    if (wall > 0.0 && s > wall && s < length_ - wall) ri = std::max(0.0, r - wall);
    const double dm = density * PI * (r * r - ri * ri) * ds;
    sum_m += dm;
    sum_ms += dm * s;
    sum_ms2 += dm * s * s;
    sum_iax += 0.5 * dm * (r * r + ri * ri);
    sum_itr += 0.25 * dm * (r * r + ri * ri);
  }
  m.mass = sum_m;
  m.s_com = sum_ms / sum_m;
  m.i_axial = sum_iax;
  // transverse inertia about the centre of mass: disks' own + parallel-axis term
  m.i_transverse = sum_itr + sum_ms2 - sum_m * m.s_com * m.s_com;
  return m;
}

}    // namespace runwaydem
