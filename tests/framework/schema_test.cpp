// Message schemas from descriptors (abi/schema.h): the host's checks of a
// descriptor, the layout a recording stores and reads back, and, through the
// `pelorus` binary, message types declared by a plain-C plugin with growable
// descriptors of a newer and an older minor, and libraries whose descriptors
// are malformed (refused naming library, plugin, schema and field; no crash).
#include "schema.hpp"

#include <gtest/gtest.h>
#include <pelorus/abi/messages.h>

#include <cstddef>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "process.hpp"

namespace {

using namespace pelorus::host;
using pelorus_test::bin;
using pelorus_test::has;
using pelorus_test::Result;
using pelorus_test::run;

struct Msg {
  pel_header_t header;
  double a;
  uint32_t n;
  char name[12];
  pel_span_t items;
};
static_assert(sizeof(Msg) == 56, "the expected messages below assume this layout");
struct Item {
  double x;
  int32_t k;
};

// A descriptor under test: fields edited per case.
struct Desc {
  std::vector<pel_field_descriptor_t> item{PEL_FIELD(Item, x, PEL_FIELD_F64, "m", ""),
                                           PEL_FIELD(Item, k, PEL_FIELD_I32, "", "")};
  std::vector<pel_field_descriptor_t> fields{
      PEL_FIELD_STAMP(Msg), PEL_FIELD(Msg, a, PEL_FIELD_F64, "m", "north"),
      PEL_FIELD(Msg, n, PEL_FIELD_U32, "", ""), PEL_FIELD_CHARS(Msg, name, ""),
      PEL_FIELD_ENTRY_(Msg, items, PEL_FIELD_SPAN, 0, "", "", sizeof(Item), 2, nullptr)};
  pel_schema_descriptor_t d{
      sizeof(pel_schema_descriptor_t), 1, "test.Msg", sizeof(Msg), 0, nullptr, ""};
  std::string check() {
    fields.back().item_fields = item.data();
    fields.back().item_field_count = uint32_t(item.size());
    d.fields = fields.data();
    d.field_count = uint32_t(fields.size());
    Schema s;
    return schema_from_descriptor(&d, s);
  }
};

TEST(SchemaDescriptor, AGoodOneIsRead) {
  Desc t;
  ASSERT_EQ(t.check(), "");
  Schema s;
  ASSERT_EQ(schema_from_descriptor(&t.d, s), "");
  EXPECT_EQ(s.fields.size(), 4u);
  ASSERT_EQ(s.spans.size(), 1u);
  EXPECT_EQ(s.spans[0].item_fields.size(), 2u);
  EXPECT_EQ(s.fields[1].unit, "m");
  EXPECT_EQ(s.fields[1].doc, "north");
}

TEST(SchemaDescriptor, MalformedOnesNameSchemaFieldAndReason) {
  struct Case {
    const char* what;
    void (*edit)(Desc&);
    const char* expect;
  };
  const Case cases[] = {
      {"offset beyond the struct", [](Desc& t) { t.fields[2].offset = sizeof(Msg) - 2; },
       "schema 'test.Msg/1' field 'n': offset 54 + 4 bytes lies beyond the struct size 56"},
      {"unknown type", [](Desc& t) { t.fields[1].type = 77; },
       "schema 'test.Msg/1' field 'a': unknown field type 77"},
      {"duplicate name", [](Desc& t) { t.fields[2].name = "a"; },
       "schema 'test.Msg/1' field 'a': the name is used twice"},
      {"overlap", [](Desc& t) { t.fields[2].offset = offsetof(Msg, a) + 4; },
       "field 'n': bytes 20..24 overlap field 'a' (bytes 16..24)"},
      {"over the header's struct_size", [](Desc& t) { t.fields[1].offset = 0; },
       "field 'a': offset 0 overlaps the header's struct_size/flags"},
      {"item field beyond the item", [](Desc& t) { t.item[1].offset = sizeof(Item); },
       "schema 'test.Msg/1' span 'items' item field 'k': offset 16 + 4 bytes lies beyond the "
       "struct size 16"},
      {"span in a span item", [](Desc& t) { t.item[1].type = PEL_FIELD_SPAN; },
       "field 'items' item field 'k': a span inside a span item"},
      {"chars without length", [](Desc& t) { t.fields[3].count = 0; },
       "field 'name': a chars field needs its length in count"},
      {"no name", [](Desc& t) { t.fields[2].name = nullptr; }, "field '': a name must be"},
      {"bad name", [](Desc& t) { t.fields[2].name = "a b"; }, "field 'a b': a name must be"},
      {"schema name with a slash", [](Desc& t) { t.d.name = "test/Msg"; }, "a schema name must be"},
      {"version 0", [](Desc& t) { t.d.version = 0; }, "version must be >= 1"},
      {"smaller than a header", [](Desc& t) { t.d.size = 8; }, "struct size 8"},
      {"descriptor too small", [](Desc& t) { t.d.struct_size = 8; }, "smaller than the 1.1 layout"},
  };
  for (const auto& c : cases) {
    Desc t;
    c.edit(t);
    std::string e = t.check();
    EXPECT_NE(e.find(c.expect), std::string::npos) << c.what << ": " << e;
  }
  Schema s;
  EXPECT_NE(schema_from_descriptor(nullptr, s), "");
  Desc t;
  t.check();
  t.d.field_count = 3;
  t.d.fields = nullptr;
  EXPECT_NE(schema_from_descriptor(&t.d, s).find("fields is NULL"), std::string::npos);
}

// What a recording stores is enough to read the messages back, for every built-in schema.
TEST(SchemaDescription, RoundTripsEveryBuiltin) {
  for (const auto& s : all_schemas()) {
    Schema back;
    std::string e;
    ASSERT_TRUE(parse_schema_description(describe_schema(s), back, &e)) << s.name << ": " << e;
    EXPECT_TRUE(same_layout(s, back)) << describe_schema(s) << describe_schema(back);
    EXPECT_EQ(check_schema(s), "") << s.name;
  }
  Desc t;
  ASSERT_EQ(t.check(), "");
  Schema s, back;
  schema_from_descriptor(&t.d, s);
  ASSERT_TRUE(parse_schema_description(describe_schema(s), back, nullptr));
  EXPECT_TRUE(same_layout(s, back));
}

TEST(SchemaDescription, GarbageIsRefusedNotTrusted) {
  const char* bad[] = {"",
                       "x",
                       "t.M/1 size 64\n  a @60 f64x1\n",  // beyond the struct
                       "t.M/1 size 64\n  a @16 zz9x1\n",
                       "t.M/1 size 64\n  a @16 f64x1\n  a @24 f64x1\n",
                       "t.M/1 size 64\n    a @16 f64x1\n",
                       "t.M/1 size 99999999999\n",
                       "t.M/1 size 64\n  span s @16 item 0\n",
                       "t.M/1 size 64\n  a @16 f64x99999999\n"};
  for (const char* text : bad) {
    Schema s;
    std::string e;
    EXPECT_FALSE(parse_schema_description(text, s, &e)) << text;
    EXPECT_FALSE(e.empty());
  }
}

TEST(SchemaRegistry, SameLayoutTwiceIsFineAnotherIsAConflict) {
  Desc t;
  t.d.name = "test.Registry";
  ASSERT_EQ(t.check(), "");
  Schema s;
  ASSERT_EQ(schema_from_descriptor(&t.d, s), "");
  s.origin = "first.so";
  ASSERT_EQ(can_register(s), "");
  register_schema(s);
  ASSERT_NE(find_schema("test.Registry"), nullptr);
  EXPECT_EQ(can_register(s), "");
  Schema other = s;
  other.fields.pop_back();
  std::string e = can_register(other);
  EXPECT_NE(e.find("already known (first.so)"), std::string::npos) << e;
  // A built-in type declared again with its own layout is accepted.
  Schema nav;
  ASSERT_EQ(schema_from_descriptor(pel_schema_nav_state(), nav), "");
  EXPECT_EQ(can_register(nav), "");
}

// ---- through the binary ---------------------------------------------------

std::string plugin_dir(const std::string& name) {
  return std::string(PELORUS_BINARY_DIR) + "/" + name;
}

std::vector<nlohmann::json> jsonl(const std::string& text) {
  std::vector<nlohmann::json> v;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] == '{') v.push_back(nlohmann::json::parse(line));
  return v;
}

// Descriptors of a newer minor (larger struct_size) and an older one (smaller)
// are read, the types recorded, and exported with every value.
TEST(SchemaPlugin, GrownDescriptorsOfNewerAndOlderMinorsRecordAndExport) {
  auto d = pelorus_test::scratch_dir("pelorus_schema", "grown");
  auto g = pelorus_test::write_file(
      d, "g.yaml", "nodes:\n  src: {plugin: org.pelorus.test.schema_source, rate_hz: 10}\n");
  Result r = run(bin() + " run " + g + " --duration 0.5 --record " + d + "/r.mcap --plugin-path " +
                 plugin_dir("test-plugins-schema"));
  ASSERT_EQ(r.code, 0) << r.out;
  Result list = run(bin() + " export " + d + "/r.mcap --list");
  EXPECT_TRUE(has(list, "/src/future  org.pelorus.test.FutureMsg/1")) << list.out;
  EXPECT_TRUE(has(list, "/src/old  org.pelorus.test.OldMsg/1")) << list.out;

  Result f = run(bin() + " export " + d + "/r.mcap --topic /src/future --format jsonl");
  ASSERT_EQ(f.code, 0) << f.out;
  auto fut = jsonl(f.out);
  ASSERT_GE(fut.size(), 4u) << f.out;
  for (size_t i = 0; i < fut.size(); ++i) {
    const auto& m = fut[i];
    const int k = int(i) + 1;
    EXPECT_EQ(m["value"].get<double>(), 0.5 * k);
    EXPECT_EQ(m["count"].get<int>(), k);
    EXPECT_EQ(m["small"].get<int>(), -k);
    EXPECT_EQ(m["tiny"].get<int>(), k);
    EXPECT_EQ(m["tag"].get<std::string>(), "t" + std::to_string(k));
    ASSERT_EQ(m["items"].size(), 2u);
    EXPECT_EQ(m["items"][1]["x"].get<double>(), k + 0.25);
    EXPECT_EQ(m["items"][1]["k"].get<int>(), -1);
  }
  Result o = run(bin() + " export " + d + "/r.mcap --topic /src/old --format csv");
  ASSERT_EQ(o.code, 0) << o.out;
  EXPECT_TRUE(has(o, "log_time_ns,header.stamp_ns,a,b\n")) << o.out;
  EXPECT_TRUE(has(o, ",1.5,-1000\n")) << o.out;
  EXPECT_TRUE(has(o, ",3,-2000\n")) << o.out;
}

TEST(SchemaPlugin, MalformedDescriptorsAreRefusedNamingPluginSchemaAndField) {
  const std::pair<int, const char*> cases[] = {
      {1, "field 'b': offset 40 + 8 bytes lies beyond the struct size 32"},
      {2, "field 'b': unknown field type 99"},
      {3, "field 'a': the name is used twice"},
      {4, "field 'b': bytes 20..28 overlap field 'a' (bytes 16..24)"}};
  auto d = pelorus_test::scratch_dir("pelorus_schema", "bad");
  auto g = pelorus_test::write_file(
      d, "g.yaml", "nodes:\n  bad: {plugin: org.pelorus.test.bad_schema, rate_hz: 10}\n");
  for (const auto& [n, why] : cases) {
    const std::string dir = plugin_dir("test-plugins-schema-bad" + std::to_string(n));
    const std::string lib = dir + "/pelorus_test_bad_schema" + std::to_string(n) + ".so";
    const std::string expect = lib +
                               ": plugin 'org.pelorus.test.bad_schema': message schema 0: "
                               "schema 'org.pelorus.test.BadMsg/1' " +
                               std::string(why);
    Result p = run(bin() + " plugins --path " + dir);
    EXPECT_EQ(p.code, 3) << p.out;  // a plugin library failed to load
    EXPECT_TRUE(has(p, expect)) << n << ":\n" << p.out;
    Result r = run(bin() + " run " + g + " --duration 1 --no-record --plugin-path " + dir);
    EXPECT_EQ(r.code, 3) << r.out;
    EXPECT_TRUE(has(r, expect)) << n << ":\n" << r.out;
  }
}

}  // namespace
