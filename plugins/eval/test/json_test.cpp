#include "pelorus/eval/json.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace pelorus::eval {
namespace {

TEST(eval_json, ParsesExportLine) {
  Json j = Json::parse(
      R"({"log_time_ns": 100000000, "header.stamp_ns": 100000000, "vessels": [{"id": 0, "flags": 1,)"
      R"( "north_m": -1.5e2, "name": "own \"ship\"\u00e6"}], "x": null, "b": true})");
  EXPECT_DOUBLE_EQ(j.find("header.stamp_ns")->number(), 1e8);
  const auto& v = j.find("vessels")->items();
  ASSERT_EQ(v.size(), 1u);
  EXPECT_DOUBLE_EQ(v[0].find("north_m")->number(), -150);
  EXPECT_EQ(v[0].find("name")->str(), "own \"ship\"\xc3\xa6");
  EXPECT_TRUE(j.find("x")->is_null());
  EXPECT_TRUE(j.find("b")->boolean());
  EXPECT_EQ(j.find("missing"), nullptr);
  EXPECT_DOUBLE_EQ(j.num_or("x", 7), 7);
}

TEST(eval_json, ReportsErrorOffset) {
  try {
    Json::parse(R"({"a": 1, "b": tru})");
    FAIL() << "accepted malformed JSON";
  } catch (const JsonError& e) {
    // nlohmann-json names the byte where it stopped reading: the '}' that ends "tru".
    EXPECT_EQ(e.offset(), 17u);
  }
  EXPECT_THROW(Json::parse("[1, 2"), JsonError);
  EXPECT_THROW(Json::parse("{\"a\": 1} x"), JsonError);
  EXPECT_THROW(Json::parse("01x"), JsonError);
  EXPECT_THROW(Json::parse(std::string(100, '[')), JsonError);
}

TEST(eval_json, DumpKeepsOrderAndNullsNonFinite) {
  Json o = Json::object();
  o.set("z", 1);
  o.set("a", std::nan(""));
  o.set("m", 0.25);
  o.set("z", 2);  // replaced in place, order kept
  EXPECT_EQ(o.dump(), R"({"z":2,"a":null,"m":0.25})");
}

}  // namespace
}  // namespace pelorus::eval
