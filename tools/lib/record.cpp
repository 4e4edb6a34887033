#include "record.h"

#include "lammps_io.h"
#include "table.h"

#include <cmath>

namespace runwaydem::post {

std::string FieldSpec::unit_label() const
{
  static const std::map<std::string, std::string> labels = {{"m_s", "m/s"}, {"m_s2", "m/s^2"}, {"", "-"}};
  const auto it = labels.find(unit);
  return it == labels.end() ? unit : it->second;
}

const std::vector<FieldSpec> &shot_fields()
{
  // the shot's inputs, its answer, what it broke and how it ran; then the
  // fields of one deck (runway: sand, residual velocity, crater; validation:
  // target, its width or radius)
  static const std::vector<FieldSpec> fields = {
      {"mass", "kg", true},
      {"striking_velocity", "m_s", true},
      {"slab_thickness", "m", true},
      {"dop", "m", true},
      {"com_depth", "m", false},
      {"peak_deceleration", "G", false},
      {"broken_tension", "", false},
      {"broken_shear", "", false},
      {"bottomed", "", false},
      {"natoms", "", false},
      {"ejected", "", false},
      {"time", "s", false},
      {"gravity", "m_s2", false},
      {"settle_support", "", false},
      {"sand_thickness", "m", false},
      {"residual_velocity", "m_s", false},
      {"perforated", "", false},
      {"crater", "", false, true},
      {"target", "", false, true},
      {"width", "m", false},
      {"radius", "m", false},
  };
  return fields;
}

const FieldSpec &shot_field(const std::string &name)
{
  for (const auto &f : shot_fields())
    if (f.name == name) return f;
  throw InputError("no shot field named '" + name + "'");
}

ShotRecord ShotRecord::from_result(const std::string &tag, const std::map<std::string, std::string> &kv,
                                   const std::string &where)
{
  ShotRecord r;
  r.tag_ = tag;
  std::map<std::string, std::string> rest = kv;
  for (const auto &f : shot_fields()) {
    const auto it = rest.find(f.key());
    if (it == rest.end()) {
      if (f.required) throw InputError(where + ": RESULT line has no " + f.key());
      continue;
    }
    const std::string s = it->second;
    rest.erase(it);
    if (f.text) {
      r.texts_[f.name] = s;
      continue;
    }
    double v = 0.0;
    if (!parse_number(s, v)) throw InputError(where + ": RESULT " + f.key() + "=" + s + " is not a number");
    r.values_[f.name] = v;
  }
  const std::string crater = r.text("crater");
  if (!crater.empty() && crater != "open" && crater != "bulge" && crater != "hidden")
    throw InputError(where + ": RESULT crater=" + crater + " is not open, bulge or hidden");
  r.extras_ = rest;
  return r;
}

ShotRecord ShotRecord::from_log(const std::string &logpath)
{
  const LogFile log = read_log(logpath);
  if (log.results.empty())
    throw InputError(logpath + ": no RESULT line (the run did not finish or the deck prints none)");
  return from_result(log.result_tags.back(), log.results.back(), logpath);
}

bool ShotRecord::has(const std::string &name) const
{
  return values_.count(name) || texts_.count(name);
}

double ShotRecord::value(const std::string &name) const
{
  if (shot_field(name).text) throw InputError("shot field '" + name + "' is text, not a number");
  const auto it = values_.find(name);
  return it == values_.end() ? std::nan("") : it->second;
}

std::string ShotRecord::text(const std::string &name) const
{
  if (!shot_field(name).text) throw InputError("shot field '" + name + "' is a number, not text");
  const auto it = texts_.find(name);
  return it == texts_.end() ? std::string() : it->second;
}

}    // namespace runwaydem::post
