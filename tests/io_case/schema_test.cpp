// The generic schema engine on a small schema of its own: every problem kind, defaults, Markdown.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "engine/core/error.hpp"
#include "io/case/schema.hpp"

namespace mtsflow::io::schema {
namespace {

Key demo_schema() {
  // clang-format off
  return table("", "", {
    table("run", "Run settings.", {
      string("title", "Title.").not_empty().required(),
      integer("count", "", "How many.").at_least(1).required(),
      floating("length_m", "m", "A length.").above(0.0).at_most(10.0).default_to(1.0),
      boolean("verbose", "Talk a lot.").default_to(false),
      one_of("shape", {"box", "ball"}, "The shape.").default_to("box"),
      float_array("corner_m", 3, "m", "A corner.").when("shape", {"box"}).required(),
      integer_array("cells", 2, "", "Cells.")
          .at_least(1).default_to(std::vector<std::int64_t>{2, 2}),
    }).required(),
    table_array("item", "Items.", {
      string("name", "Name.").required(),
    }).at_least_count(1).required(),
  });
  // clang-format on
}

/// The problems of `text` against the demo schema, formatted as in an InputError.
std::string problems_of(const std::string& text) {
  Problems problems;
  const toml::table doc = toml::parse(text, std::string_view("demo.toml"));
  validate(demo_schema(), doc, problems);
  return problems.format("demo.toml");
}

TEST(CaseSchemaLevenshtein, Distances) {
  EXPECT_EQ(levenshtein("", ""), 0u);
  EXPECT_EQ(levenshtein("abc", ""), 3u);
  EXPECT_EQ(levenshtein("", "abc"), 3u);
  EXPECT_EQ(levenshtein("kitten", "sitting"), 3u);
  EXPECT_EQ(levenshtein("stpe_s", "step_s"), 2u);
  EXPECT_EQ(levenshtein("sise_m", "size_m"), 1u);
  EXPECT_EQ(levenshtein("flaw", "lawn"), 2u);
  EXPECT_EQ(levenshtein("same", "same"), 0u);
}

TEST(CaseSchemaLevenshtein, ClosestMatchOnlyWhenClose) {
  const std::vector<std::string> keys{"step_s", "steps", "size_m"};
  EXPECT_EQ(closest_match("stpe_s", keys), "step_s");
  EXPECT_EQ(closest_match("step", keys), "steps");
  EXPECT_EQ(closest_match("sise_m", keys), "size_m");
  EXPECT_EQ(closest_match("velocity", keys), "");
  EXPECT_EQ(closest_match("x", {}), "");
}

TEST(CaseSchemaEngine, ValidDocumentHasNoProblems) {
  EXPECT_EQ(problems_of("[run]\ntitle = \"t\"\ncount = 3\ncorner_m = [0, 1, 2.5]\n"
                        "[[item]]\nname = \"a\"\n"),
            "");
}

TEST(CaseSchemaEngine, IntegerAcceptedForFloatButNotTheReverse) {
  const std::string p = problems_of(
      "[run]\ntitle = \"t\"\ncount = 2.5\nlength_m = 3\ncorner_m = [0, 0, 0]\n"
      "[[item]]\nname = \"a\"\n");
  EXPECT_EQ(p, "demo.toml:3:9: key 'run.count': expected an integer >= 1, found a float 2.5");
}

TEST(CaseSchemaEngine, EveryKindOfProblemReported) {
  const std::string p = problems_of(R"([run]
titel = "t"
count = 0
length_m = 10.5
verbose = "yes"
shape = "bal"
cells = [1, 0]
[[item]]
nam = "a"
)");
  EXPECT_NE(p.find("demo.toml:1:1: key 'run.title' is missing: expected a non-empty string "
                   "(required)"),
            std::string::npos)
      << p;
  EXPECT_NE(p.find("demo.toml:2:1: unknown key 'run.titel'; did you mean 'title'?"),
            std::string::npos)
      << p;
  EXPECT_NE(p.find("demo.toml:3:9: key 'run.count': expected an integer >= 1, found 0"),
            std::string::npos)
      << p;
  EXPECT_NE(p.find("demo.toml:4:12: key 'run.length_m': expected a float in (0, 10], found 10.5"),
            std::string::npos)
      << p;
  EXPECT_NE(p.find("demo.toml:5:11: key 'run.verbose': expected a boolean, found a string "
                   "\"yes\""),
            std::string::npos)
      << p;
  EXPECT_NE(p.find("demo.toml:6:9: key 'run.shape': expected one of 'box', 'ball', found "
                   "\"bal\"; did you mean 'ball'?"),
            std::string::npos)
      << p;
  EXPECT_NE(p.find("demo.toml:7:9: key 'run.cells': expected an array of 2 integers >= 1, "
                   "found [1, 0]"),
            std::string::npos)
      << p;
  EXPECT_NE(p.find("demo.toml:8:1: key 'item[0].name' is missing"), std::string::npos) << p;
  EXPECT_NE(p.find("demo.toml:9:1: unknown key 'item[0].nam'; did you mean 'name'?"),
            std::string::npos)
      << p;
  // shape is invalid, so whether corner_m applies is unknown and it is not reported.
  EXPECT_EQ(p.find("corner_m"), std::string::npos) << p;
  EXPECT_EQ(std::count(p.begin(), p.end(), '\n'), 8) << p;
}

TEST(CaseSchemaEngine, ConditionalKeys) {
  const std::string unused = problems_of(
      "[run]\ntitle = \"t\"\ncount = 1\nshape = \"ball\"\ncorner_m = [0, 0, 0]\n"
      "[[item]]\nname = \"a\"\n");
  EXPECT_EQ(unused, "demo.toml:5:1: key 'run.corner_m' is not used when shape = 'ball'");
  const std::string missing =
      problems_of("[run]\ntitle = \"t\"\ncount = 1\n[[item]]\nname = \"a\"\n");
  EXPECT_EQ(missing,
            "demo.toml:1:1: key 'run.corner_m' is missing: expected an array of 3 floats "
            "(required when shape = 'box')");
}

TEST(CaseSchemaEngine, TablesAndArraysOfTables) {
  EXPECT_EQ(problems_of("run = 3\nitem = []\n"),
            "demo.toml:1:7: key 'run': expected a table, found an integer 3\n"
            "demo.toml:2:8: key 'item': expected an array of at least 1 tables [[item]], "
            "found an empty array");
  const std::string p = problems_of("");
  EXPECT_NE(p.find("key 'run' is missing: expected a table (required)"), std::string::npos) << p;
  EXPECT_NE(p.find("key 'item' is missing"), std::string::npos) << p;
}

TEST(CaseSchemaEngine, DefaultsFilledIn) {
  toml::table doc = toml::parse(
      "[run]\ntitle = \"t\"\ncount = 1\ncorner_m = [0, 0, 0]\n"
      "[[item]]\nname = \"a\"\n");
  apply_defaults(demo_schema(), doc);
  EXPECT_EQ(doc["run"]["length_m"].value<double>(), 1.0);
  EXPECT_EQ(doc["run"]["verbose"].value<bool>(), false);
  EXPECT_EQ(doc["run"]["shape"].value<std::string>(), "box");
  EXPECT_EQ(doc["run"]["cells"][1].value<std::int64_t>(), 2);
}

TEST(CaseSchemaEngine, DescribesExpectedValues) {
  EXPECT_EQ(describe_expected(floating("x", "m", "").above(0.0)), "a float > 0");
  EXPECT_EQ(describe_expected(floating("x", "", "").in_range(0.0, 0.3)), "a float in [0, 0.3]");
  EXPECT_EQ(describe_expected(integer("x", "", "").at_least(0)), "an integer >= 0");
  EXPECT_EQ(describe_expected(floating("x", "", "").below(1.0)), "a float < 1");
  EXPECT_EQ(describe_expected(one_of("x", {"a", "b"}, "")), "one of 'a', 'b'");
  EXPECT_EQ(describe_expected(float_array("x", 3, "m", "")), "an array of 3 floats");
}

TEST(CaseSchemaMarkdown, RendersTablesWithEveryColumn) {
  const std::string md = render_markdown(demo_schema());
  EXPECT_NE(md.find("### `[run]`\n\nRun settings. Required.\n"), std::string::npos) << md;
  EXPECT_NE(md.find("| Key | Type | Unit | Default | Allowed | Description |"), std::string::npos);
  EXPECT_NE(md.find("| `length_m` | float | m | `1` | in (0, 10] | A length. |"), std::string::npos)
      << md;
  EXPECT_NE(md.find("| `corner_m` | float[3] | m | required if `shape` = `\"box\"` | — | A "
                    "corner. |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| `shape` | string | — | `\"box\"` | `\"box\"`, `\"ball\"` | The shape. |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("### `[[item]]`\n\nItems. Required; at least 1.\n"), std::string::npos) << md;
}

TEST(CaseSchemaMarkdown, SpliceAndExtract) {
  const std::string doc = "intro\n<!-- BEGIN GENERATED -->\nold\n<!-- END GENERATED -->\nend\n";
  const std::string spliced = splice_generated(doc, "new\ntext\n");
  EXPECT_EQ(spliced, "intro\n<!-- BEGIN GENERATED -->\nnew\ntext\n<!-- END GENERATED -->\nend\n");
  EXPECT_EQ(extract_generated(spliced), "new\ntext\n");
  EXPECT_EQ(extract_generated("no markers"), std::nullopt);
  EXPECT_THROW(splice_generated("no markers", "x"), InputError);
}

}  // namespace
}  // namespace mtsflow::io::schema
