// The shot record (tools/lib/record.h): the RESULT line of the shot decks
// read into named fields with units, on hand-written lines and on the
// fixture logs that the decks' shape of line came from.
#include "input_error.h"
#include "record.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace runwaydem::post;

#ifndef FIXTURES
#error "FIXTURES must point at tests/fixtures"
#endif

namespace {
template <class F> void expect_error(F f, const std::string &message)
{
  EXPECT_EQ(error_of(f), message);
}

// a runway line as decks/common/result.in prints it
const std::map<std::string, std::string> RUNWAY = {
    {"mass_kg", "13"},          {"striking_velocity_m_s", "200"}, {"slab_thickness_m", "0.30"},
    {"dop_m", "0.663386"},      {"com_depth_m", "0.40"},          {"peak_deceleration_G", "12103.1"},
    {"broken_tension", "10249"}, {"broken_shear", "9241"},        {"bottomed", "0"},
    {"natoms", "31878"},        {"ejected", "0"},                 {"time_s", "0.00862956"},
    {"gravity_m_s2", "9.80665"}, {"settle_support", "0.9532"},     {"sand_thickness_m", "0.60"},
    {"residual_velocity_m_s", "0"}, {"perforated", "0"},          {"crater", "bulge"}};
}    // namespace

TEST(ShotRecord, KeysAreNameAndUnit)
{
  EXPECT_EQ(shot_field("striking_velocity").key(), "striking_velocity_m_s");
  EXPECT_EQ(shot_field("striking_velocity").unit_label(), "m/s");
  EXPECT_EQ(shot_field("gravity").unit_label(), "m/s^2");
  EXPECT_EQ(shot_field("peak_deceleration").key(), "peak_deceleration_G");
  EXPECT_EQ(shot_field("broken_tension").key(), "broken_tension");
  EXPECT_EQ(shot_field("broken_tension").unit_label(), "-");
  // every key of the schema is distinct
  std::map<std::string, int> seen;
  for (const auto &f : shot_fields()) EXPECT_EQ(++seen[f.key()], 1) << f.key();
  expect_error([] { shot_field("velocity"); }, "no shot field named 'velocity'");
}

TEST(ShotRecord, RunwayLineReadByName)
{
  const ShotRecord r = ShotRecord::from_result("runway", RUNWAY, "log.lammps");
  EXPECT_EQ(r.tag(), "runway");
  EXPECT_DOUBLE_EQ(r.value("mass"), 13.0);
  EXPECT_DOUBLE_EQ(r.value("striking_velocity"), 200.0);
  EXPECT_DOUBLE_EQ(r.value("dop"), 0.663386);
  EXPECT_DOUBLE_EQ(r.value("gravity"), 9.80665);
  EXPECT_EQ(r.text("crater"), "bulge");
  EXPECT_TRUE(r.has("perforated"));
  // a validation field the runway line lacks
  EXPECT_FALSE(r.has("radius"));
  EXPECT_TRUE(std::isnan(r.value("radius")));
  EXPECT_EQ(r.text("target"), "");
  EXPECT_TRUE(r.extras().empty());
  expect_error([&] { r.value("crater"); }, "shot field 'crater' is text, not a number");
  expect_error([&] { r.text("dop"); }, "shot field 'dop' is a number, not text");
}

TEST(ShotRecord, ValidationLineKeepsItsOwnKeys)
{
  auto kv = RUNWAY;
  kv.erase("crater");
  kv.erase("sand_thickness_m");
  kv["target"] = "concrete";
  kv["radius_m"] = "0.6";
  kv["symmetry"] = "quarter";
  const ShotRecord r = ShotRecord::from_result("validation", kv, "v/log.lammps");
  EXPECT_EQ(r.text("target"), "concrete");
  EXPECT_DOUBLE_EQ(r.value("radius"), 0.6);
  EXPECT_EQ(r.extras().at("symmetry"), "quarter");
  EXPECT_FALSE(r.has("crater"));
}

TEST(ShotRecord, BadLinesRefusedByKey)
{
  auto kv = RUNWAY;
  kv.erase("slab_thickness_m");
  expect_error([&] { ShotRecord::from_result("runway", kv, "a/log.lammps"); },
               "a/log.lammps: RESULT line has no slab_thickness_m");
  kv = RUNWAY;
  kv["time_s"] = "8.6ms";
  expect_error([&] { ShotRecord::from_result("runway", kv, "b/log.lammps"); },
               "b/log.lammps: RESULT time_s=8.6ms is not a number");
  kv = RUNWAY;
  kv["crater"] = "crack";
  expect_error([&] { ShotRecord::from_result("runway", kv, "c/log.lammps"); },
               "c/log.lammps: RESULT crater=crack is not open, bulge or hidden");
}

TEST(ShotRecord, FromTheLastResultOfALog)
{
  const ShotRecord r = ShotRecord::from_log(std::string(FIXTURES) + "/runs/run_a/log.lammps");
  EXPECT_EQ(r.tag(), "runway");
  EXPECT_DOUBLE_EQ(r.value("striking_velocity"), 250.0);
  EXPECT_DOUBLE_EQ(r.value("residual_velocity"), 120.5);
  EXPECT_EQ(r.text("crater"), "bulge");
}
