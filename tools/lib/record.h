// One shot's record: the RESULT line that decks/common/result.in prints at
// the end of every shot deck (decks/runway/runway.in, decks/validation/
// concrete.in and sand.in), read into named fields that carry their units.
// A RESULT key is the field's name and its unit joined by '_'
// (striking_velocity_m_s: name striking_velocity, unit m_s, i.e. m/s); a
// count or a flag has no unit (broken_tension). doc/dem_collect.md lists
// the schema.
#ifndef RUNWAYDEM_TOOLS_RECORD_H
#define RUNWAYDEM_TOOLS_RECORD_H

#include <map>
#include <string>
#include <vector>

namespace runwaydem::post {

struct FieldSpec {
  std::string name;     // striking_velocity
  std::string unit;     // as the key writes it: m_s; empty for a count or a flag
  bool required;        // a record without it is refused
  bool text = false;    // a word (crater, target), not a number
  // the RESULT key: name_unit, or the name alone
  std::string key() const { return unit.empty() ? name : name + "_" + unit; }
  // the unit for people: m/s, m/s^2, kg, G, ... ("-" for none)
  std::string unit_label() const;
};

// the shot schema, in the order result.in prints it
const std::vector<FieldSpec> &shot_fields();
// a field of the schema by name; InputError for a name outside it
const FieldSpec &shot_field(const std::string &name);

class ShotRecord {
 public:
  // from one RESULT line: its tag (runway, validation) and key=value map;
  // where names the line in errors (the log's path). InputError for a
  // missing required field, a number that is not one, a crater other than
  // open, bulge or hidden. Keys outside the schema are kept as extras.
  static ShotRecord from_result(const std::string &tag, const std::map<std::string, std::string> &kv,
                                const std::string &where);
  // the last RESULT line of a LAMMPS log
  static ShotRecord from_log(const std::string &logpath);

  const std::string &tag() const { return tag_; }
  bool has(const std::string &name) const;
  // a numeric field by name (NaN where the line has none)
  double value(const std::string &name) const;
  // a text field by name ("" where the line has none)
  std::string text(const std::string &name) const;
  // keys the line has beyond the schema
  const std::map<std::string, std::string> &extras() const { return extras_; }

 private:
  std::string tag_;
  std::map<std::string, double> values_;
  std::map<std::string, std::string> texts_, extras_;
};

}    // namespace runwaydem::post

#endif
