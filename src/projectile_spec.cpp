#include "projectile_spec.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <map>

namespace runwaydem {

namespace {
// each output's name beside its enumerator: the compiler checks that the
// table follows the enum's order and covers it (the k-th name is f_ID[k+1])
struct OutputName {
  ProjectileOutput id;
  const char *name;
};
constexpr OutputName OUTPUT_NAMES[] = {
    {OUT_TIME, "time"},           {OUT_TIP_X, "tip_x"},       {OUT_TIP_Y, "tip_y"},
    {OUT_TIP_Z, "tip_z"},         {OUT_TIP_DEPTH, "tip_depth"}, {OUT_VELOCITY, "velocity"},
    {OUT_ACCEL, "accel"},         {OUT_DECEL_G, "decel_g"},   {OUT_FORCE, "force"},
    {OUT_DOP, "dop"},             {OUT_VRES, "vres"},         {OUT_PERFORATED, "perforated"},
    {OUT_COM_DEPTH, "com_depth"}, {OUT_TAIL_DEPTH, "tail_depth"}, {OUT_SPEED, "speed"},
    {OUT_CONTACTS, "contacts"},   {OUT_YAW_DEG, "yaw_deg"},   {OUT_PEAK_G, "peak_g"},
    {OUT_MASS, "mass"}};
constexpr bool names_follow_enum()
{
  if (sizeof(OUTPUT_NAMES) / sizeof(OUTPUT_NAMES[0]) != NOUTPUT) return false;
  for (int k = 0; k < NOUTPUT; k++)
    if (OUTPUT_NAMES[k].id != k) return false;
  return true;
}
static_assert(names_follow_enum(), "OUTPUT_NAMES must list every ProjectileOutput once, in the enum's order");
}    // namespace

const std::vector<std::string> &projectile_output_names()
{
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const OutputName &o : OUTPUT_NAMES) v.emplace_back(o.name);
    return v;
  }();
  return names;
}

std::string format_number(double value)
{
  if (!std::isfinite(value)) return std::isnan(value) ? "nan" : (value > 0 ? "inf" : "-inf");
  if (value == 0.0) return "0";
  // the fewest significant digits that read back the same value
  char buf[48];
  int digits = 1;
  for (; digits < 17; digits++) {
    std::snprintf(buf, sizeof(buf), "%.*e", digits - 1, value);
    if (std::strtod(buf, nullptr) == value) break;
  }
  std::snprintf(buf, sizeof(buf), "%.*e", digits - 1, value);
  const int exponent = std::atoi(std::strchr(buf, 'e') + 1);
  // fixed notation for exponents -4 to 15 (as fmt writes 7850, 0.0001), else 1e-05, 1e+16
  if (exponent >= -4 && exponent < 16) {
    const int decimals = digits - 1 - exponent;
    std::snprintf(buf, sizeof(buf), "%.*f", decimals > 0 ? decimals : 0, value);
  } else {
    std::snprintf(buf, sizeof(buf), "%.*g", digits, value);
  }
  return buf;
}

namespace {

[[noreturn]] void fail(const std::string &msg)
{
  throw SpecError(msg);
}

std::string num(double v)
{
  return format_number(v);
}

// the keyword list, read from left to right; the numbers checked as LAMMPS's
// utils::numeric, inumeric and logical check them (the same messages)
class Reader {
 public:
  explicit Reader(const std::vector<std::string> &args) : args_(args) {}
  bool done() const { return pos_ >= args_.size(); }
  const std::string &next() { return args_[pos_++]; }
  // the keyword kw needs n more words
  void need(const std::string &kw, size_t n) const
  {
    if (pos_ + n > args_.size())
      fail("keyword " + kw + " needs " + std::to_string(n) + " value(s)");
  }
  double number()
  {
    const std::string &s = next();
    const bool chars = !s.empty() && s.find_first_not_of("0123456789+-.eE") == std::string::npos;
    char *end = nullptr;
    const double v = chars ? std::strtod(s.c_str(), &end) : 0.0;
    if (!chars || *end != '\0' || !std::isfinite(v))
      fail("Expected floating point parameter instead of '" + s + "' in input script or data file");
    return v;
  }
  int integer()
  {
    const std::string &s = next();
    const size_t first = (!s.empty() && (s[0] == '-' || s[0] == '+')) ? 1 : 0;
    if (s.size() == first || s.find_first_not_of("0123456789", first) != std::string::npos)
      fail("Expected integer parameter instead of '" + s + "' in input script or data file");
    return std::atoi(s.c_str());
  }
  bool logical()
  {
    const std::string &s = next();
    if (s == "yes" || s == "on" || s == "true" || s == "1") return true;
    if (s == "no" || s == "off" || s == "false" || s == "0") return false;
    fail("Expected boolean parameter instead of '" + s + "' in input script or data file");
  }
  void vector3(double v[3])
  {
    for (int k = 0; k < 3; k++) v[k] = number();
  }

 private:
  const std::vector<std::string> &args_;
  size_t pos_ = 0;
};

void parse_nose(Reader &in, ProjectileSpec &s)
{
  in.need("nose", 1);
  const std::string kind = in.next();
  if (kind == "ogive") {
    in.need("nose ogive", 1);
    s.nose = ProjectileSpec::OGIVE;
    s.crh = in.number();
  } else if (kind == "cone") {
    in.need("nose cone", 2);
    const std::string how = in.next();
    if (how == "angle")
      s.nose = ProjectileSpec::CONE_ANGLE;
    else if (how == "length")
      s.nose = ProjectileSpec::CONE_LENGTH;
    else
      fail("nose cone needs 'angle' or 'length', not '" + how + "'");
    s.cone = in.number();
  } else if (kind == "flat") {
    s.nose = ProjectileSpec::FLAT;
  } else if (kind == "hemisphere") {
    s.nose = ProjectileSpec::HEMI;
  } else {
    fail("unknown nose '" + kind + "' (ogive, cone, flat, hemisphere)");
  }
}

void parse_plane(Reader &in, ProjectileSpec &s)
{
  in.need("plane", 2);
  s.plane = true;
  s.plane_depth = in.number();
  const std::string ref = in.next();
  if (ref == "tip")
    s.plane_ref = ProjectileSpec::TIP;
  else if (ref == "com")
    s.plane_ref = ProjectileSpec::COM;
  else if (ref == "tail")
    s.plane_ref = ProjectileSpec::TAIL;
  else
    fail("plane reference '" + ref + "' must be tip, com or tail");
}

void parse_stop(Reader &in, ProjectileSpec &s)
{
  in.need("stop", 1);
  const std::string how = in.next();
  if (how == "rest") {
    in.need("stop rest", 1);
    s.stop_rest = true;
    s.stop_vmin = in.number();
    if (s.stop_vmin <= 0.0) fail("stop rest speed " + num(s.stop_vmin) + " must be > 0");
  } else if (how == "rebound") {
    s.stop_rebound = true;
  } else if (how == "depth") {
    in.need("stop depth", 1);
    s.stop_depth = true;
    s.stop_depth_value = in.number();
  } else {
    fail("stop '" + how + "' must be rest, rebound or depth");
  }
}

void parse_symmetry(Reader &in, ProjectileSpec &s)
{
  in.need("symmetry", 1);
  const std::string how = in.next();
  if (how == "none")
    s.nsym = 1;
  else if (how == "half")
    s.nsym = 2;
  else if (how == "quarter")
    s.nsym = 4;
  else
    fail("symmetry '" + how + "' must be none, half or quarter");
}

// variables PREFIX: a LAMMPS variable name's letters, digits and underscores
void parse_variables(Reader &in, ProjectileSpec &s)
{
  in.need("variables", 1);
  s.variables = in.next();
  for (const char c : s.variables)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_'))
      fail("variables prefix '" + s.variables + "' may hold only letters, digits and underscores");
}

// a keyword with one number that must be > 0 (or >= 0 with zero_ok)
double positive(Reader &in, const std::string &kw, const std::string &what, bool zero_ok = false)
{
  in.need(kw, 1);
  const double v = in.number();
  if (zero_ok && v < 0.0) fail(what + " " + num(v) + " must be >= 0");
  if (!zero_ok && v <= 0.0) fail(what + " " + num(v) + " must be > 0");
  return v;
}

// the keywords with one plain value or a vector, by name
using Handler = std::function<void(Reader &, ProjectileSpec &)>;

const std::map<std::string, Handler> &handlers()
{
  using S = ProjectileSpec;
  static const std::map<std::string, Handler> h = {
      {"nose", parse_nose},
      {"plane", parse_plane},
      {"stop", parse_stop},
      {"symmetry", parse_symmetry},
      {"caliber", [](Reader &in, S &s) { in.need("caliber", 1); s.caliber = in.number(); }},
      {"length", [](Reader &in, S &s) { in.need("length", 1); s.length = in.number(); }},
      {"mass", [](Reader &in, S &s) { s.mass = positive(in, "mass", "mass"); }},
      {"density", [](Reader &in, S &s) { s.density = positive(in, "density", "density"); }},
      {"wall", [](Reader &in, S &s) { s.wall = positive(in, "wall", "wall thickness"); }},
      {"tip", [](Reader &in, S &s) { in.need("tip", 3); in.vector3(s.tip); s.tip_set = true; }},
      {"dir", [](Reader &in, S &s) { in.need("dir", 3); in.vector3(s.dir); }},
      {"veldir", [](Reader &in, S &s) { in.need("veldir", 3); in.vector3(s.veldir); s.veldir_set = true; }},
      {"vel", [](Reader &in, S &s) { in.need("vel", 1); s.speed = in.number(); }},
      {"drive", [](Reader &in, S &s) { in.need("drive", 1); s.drive = in.logical(); }},
      {"omega", [](Reader &in, S &s) { in.need("omega", 3); in.vector3(s.omega); s.omega_set = true; }},
      {"dof",
       [](Reader &in, S &s) {
         in.need("dof", 1);
         s.dof = in.integer();
         if (s.dof != 1 && s.dof != 6) fail("dof " + std::to_string(s.dof) + " must be 1 or 6");
       }},
      {"kn", [](Reader &in, S &s) { s.kn = positive(in, "kn", "kn"); }},
      {"damp",
       [](Reader &in, S &s) {
         in.need("damp", 1);
         s.damp = in.number();
         if (s.damp < 0.0 || s.damp >= 1.0) fail("damping ratio " + num(s.damp) + " must be in [0, 1)");
       }},
      {"mu", [](Reader &in, S &s) { s.mu = positive(in, "mu", "friction mu", true); }},
      {"vslip", [](Reader &in, S &s) { s.vslip = positive(in, "vslip", "vslip"); }},
      {"gravity", [](Reader &in, S &s) { in.need("gravity", 3); in.vector3(s.gvec); s.gravity = true; }},
      {"surface", [](Reader &in, S &s) { in.need("surface", 3); in.vector3(s.surface); s.surface_set = true; }},
      {"variables", parse_variables},
  };
  return h;
}

void unit(const double v[3], double out[3], const char *what)
{
  const double len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (len == 0.0) fail(std::string(what) + " has zero length");
  for (int k = 0; k < 3; k++) out[k] = v[k] / len;
}

ProjectileShape make_shape(const ProjectileSpec &s)
{
  if (s.nose == ProjectileSpec::NONE) fail("nose is required");
  if (s.caliber < 0.0) fail("caliber is required");
  if (s.length < 0.0) fail("length is required");
  ProjectileShape shape;
  std::string msg;
  switch (s.nose) {
    case ProjectileSpec::OGIVE: msg = shape.set_ogive(s.caliber, s.length, s.crh); break;
    case ProjectileSpec::CONE_ANGLE: msg = shape.set_cone(s.caliber, s.length, s.cone, 0.0); break;
    case ProjectileSpec::CONE_LENGTH:
      msg = s.cone <= 0.0 ? "cone nose length " + num(s.cone) + " must be > 0"
                          : shape.set_cone(s.caliber, s.length, 0.0, s.cone);
      break;
    case ProjectileSpec::FLAT: msg = shape.set_flat(s.caliber, s.length); break;
    default: msg = shape.set_hemisphere(s.caliber, s.length); break;
  }
  if (!msg.empty()) fail(msg);
  return shape;
}

MassProperties make_mass(const ProjectileSpec &s, const ProjectileShape &shape)
{
  if (s.mass > 0.0 && s.density > 0.0) fail("give mass or density, not both");
  if (s.mass <= 0.0 && s.density <= 0.0) fail("mass or density is required");
  if (s.wall > 0.0 && s.density <= 0.0) fail("wall needs density (the mass follows from both)");
  if (s.wall >= shape.radius())
    fail("wall thickness " + num(s.wall) + " must be below the radius " + num(shape.radius()));
  MassProperties m = shape.mass_properties(s.density > 0.0 ? s.density : 1.0, s.wall);
  if (s.mass > 0.0) {
    const double scale = s.mass / m.mass;
    m.mass = s.mass;
    m.i_axial *= scale;
    m.i_transverse *= scale;
  }
  return m;
}

// the initial motion: tip and axis, then what drive, veldir, omega and
// symmetry need of the degrees of freedom, then the velocity direction
void make_motion(const ProjectileSpec &s, ProjectileBody &body)
{
  if (!s.tip_set) fail("tip x y z is required");
  unit(s.dir, body.axis, "dir");
  if (s.drive && s.dof != 1) fail("drive yes needs dof 1 (the velocity is held along the axis)");
  if (s.drive && s.speed <= 0.0) fail("drive yes needs vel > 0 (got " + num(s.speed) + ")");
  if (s.dof == 1 && (s.veldir_set || s.omega_set)) fail("veldir and omega need dof 6");
  if (s.nsym > 1 && s.dof != 1)
    fail(std::string("symmetry ") + (s.nsym == 2 ? "half" : "quarter") +
         " needs dof 1 (a sector of the target cannot balance lateral forces or torques)");
  if (s.veldir_set)
    unit(s.veldir, body.veldir, "veldir");
  else
    for (int k = 0; k < 3; k++) body.veldir[k] = body.axis[k];
}

}    // namespace

ProjectileSpec parse_projectile(const std::vector<std::string> &args)
{
  if (args.empty()) fail("missing keywords");
  ProjectileSpec spec;
  Reader in(args);
  while (!in.done()) {
    const std::string kw = in.next();
    const auto h = handlers().find(kw);
    if (h == handlers().end()) fail("unknown keyword '" + kw + "'");
    h->second(in, spec);
  }
  if (!spec.surface_set)
    for (int k = 0; k < 3; k++) spec.surface[k] = spec.tip[k];
  return spec;
}

ProjectileBody make_projectile_body(const ProjectileSpec &spec)
{
  ProjectileBody body;
  body.shape = make_shape(spec);
  body.mass = make_mass(spec, body.shape);
  make_motion(spec, body);
  return body;
}

}    // namespace runwaydem
