// The JSON text of the program's files (core/json): the layout on a worked example, numbers as
// %.10g for the summary's rounded values and exact otherwise, bytes that are not UTF-8 replaced,
// parse errors naming the file, and a property test: random
// documents (strings with quotes, backslashes, control characters and UTF-8, numbers of every
// magnitude, nested objects, arrays and tables) written as a document and as a line parse with
// nlohmann to the same value, which dumps and parses to it again.
#include "core/json.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "common/errors.hpp"

using namespace bs;

TEST(Json, DocumentLayout) {
  const Json parts = {{"drag", {{"applied", true}, {"x_n", 0.5}}},
                      {"fk", {{"applied", false}, {"x_n", -1}}}};
  const Json doc = {{"name", "a \"b\" \\ c\n"},
                    {"window", {{"t0_s", 30}, {"p", {1, 2.5, nullptr}}}},
                    {"load_means", {{"t_s", 1}, {"parts", parts}, {"sum_n", 2}, {"e_n", 3}}},
                    {"empty", Json::array()},
                    {"matrix", {{1, 2}, {3, 4}}},
                    {"last", "caf\xc3\xa9"}};
  EXPECT_EQ(json_document(doc),
            "{\n"
            "  \"name\": \"a \\\"b\\\" \\\\ c\\n\",\n"
            "  \"window\": {\"t0_s\": 30, \"p\": [1, 2.5, null]},\n"
            "  \"load_means\": {\"t_s\": 1, \"parts\": {\n"
            "    \"drag\": {\"applied\": true, \"x_n\": 0.5},\n"
            "    \"fk\": {\"applied\": false, \"x_n\": -1}},\n"
            "    \"sum_n\": 2, \"e_n\": 3},\n"
            "  \"empty\": [],\n"
            "  \"matrix\": [\n"
            "    [1, 2],\n"
            "    [3, 4]],\n"
            "  \"last\": \"caf\xc3\xa9\"\n"
            "}\n");
  EXPECT_EQ(json_line({{"case", "c0000"}, {"exit_code", 2}}),
            "{\"case\": \"c0000\", \"exit_code\": 2}");
}

TEST(Json, Numbers) {
  // The summary's numbers: rounded to 10 digits, written as %.10g writes them.
  for (double x : {0.1 + 0.2, 1.0 / 3, 60.0, 1e10, 123456789012.0, 1e-5, -2.5e-300, 6.02e23}) {
    char want[40];
    std::snprintf(want, sizeof want, "%.10g", x);
    EXPECT_EQ(json_scalar_text(json_number(x)), want) << x;
  }
  EXPECT_EQ(json_scalar_text(json_number(-0.0)), "0");
  // Another count of digits (the commands that print 8 or 6): as %.8g or %.6g writes them.
  for (double x : {123456789.0, 56548668.4, 0.25, 1.0 / 3, -2.0074822e-08})
    for (int digits : {6, 8}) {
      char want[40];
      std::snprintf(want, sizeof want, "%.*g", digits, x);
      EXPECT_EQ(json_scalar_text(json_number(x, digits), digits), want) << x;
    }
  EXPECT_EQ(json_line({{"a", json_number(1.0 / 3, 6)}}, 6), "{\"a\": 0.333333}");
  EXPECT_TRUE(json_number(std::nan("")).is_null());
  EXPECT_TRUE(json_number(-INFINITY).is_null());
  EXPECT_EQ(json_scalar_text(Json(INFINITY)), "null");
  // Any other double: the fewest digits (10 to 17) that read back as it.
  EXPECT_EQ(json_scalar_text(Json(0.1)), "0.1");
  EXPECT_EQ(json_scalar_text(Json(0.1 + 0.2)), "0.30000000000000004");
  EXPECT_EQ(json_scalar_text(Json(1.0 / 3)), "0.3333333333333333");
  EXPECT_EQ(json_scalar_text(Json(std::int64_t{-9007199254740993})), "-9007199254740993");
  EXPECT_EQ(json_scalar_text(Json(std::uint64_t{18446744073709551615u})), "18446744073709551615");
}

TEST(Json, BytesThatAreNotUtf8AreReplaced) {
  // A file name in Latin-1: the text stays JSON (U+FFFD for the byte), nothing throws.
  const std::string text = json_line({{"file", "caf\xe9.csv"}});
  EXPECT_EQ(text, "{\"file\": \"caf\xef\xbf\xbd.csv\"}");
  EXPECT_EQ(Json::parse(text)["file"], "caf\xef\xbf\xbd.csv");
}

TEST(Json, ParseErrorsNameTheSource) {
  const std::string e = bs::test::error_of([] { parse_json("{\"a\": 1", "x/done.json"); });
  EXPECT_EQ(e.rfind("x/done.json: not valid JSON (", 0), 0u) << e;
  EXPECT_EQ(parse_json("{\"a\": [1, \"\\u00e9\"]}", "t")["a"][1], "\xc3\xa9");
}

namespace {

class RandomJson {
 public:
  explicit RandomJson(unsigned seed) : rng_(seed) {}

  Json value(int depth) {
    const int kind = pick(depth > 0 ? 9 : 6);
    switch (kind) {
      case 0:
        return nullptr;
      case 1:
        return pick(2) == 1;
      case 2:
        return text();
      case 3:
        return number();
      case 4:
        return static_cast<std::int64_t>(rng_());
      case 5:
        return json_number(number());
      case 6:
      case 7:
        return object(depth - 1, kind == 7);
      default: {
        Json a = Json::array();
        for (int n = pick(4); n > 0; --n) a.push_back(value(depth - 1));
        return a;
      }
    }
  }
  Json object(int depth, bool table) {
    Json o = Json::object();
    for (int n = pick(5); n > 0; --n)
      o[text()] = table && depth > 0 ? object(depth - 1, false) : value(depth);
    return o;
  }

 private:
  int pick(int n) { return static_cast<int>(rng_() % static_cast<unsigned>(n)); }
  std::string text() {
    static const char* const pieces[] = {"a",
                                         "Z",
                                         " ",
                                         "\"",
                                         "\\",
                                         "/",
                                         "\n",
                                         "\t",
                                         "\r",
                                         "\b",
                                         "\f",
                                         "\x01",
                                         "\x1f",
                                         "\x7f",
                                         "caf\xc3\xa9",
                                         "\xe6\xb3\xa2",
                                         "\xf0\x9f\x8c\x8a",
                                         "{",
                                         "}",
                                         ":",
                                         ","};
    std::string s;
    for (int n = pick(8); n > 0; --n) s += pieces[pick(sizeof pieces / sizeof *pieces)];
    return s;
  }
  double number() {
    // Random bits (every magnitude, subnormals) or a short decimal.
    double x;
    if (pick(2)) {
      const std::uint64_t bits = (static_cast<std::uint64_t>(rng_()) << 32) | rng_();
      std::memcpy(&x, &bits, sizeof x);
      return std::isfinite(x) ? x : 1.5;
    }
    return (static_cast<double>(pick(2000001)) - 1e6) / std::pow(10.0, pick(12));
  }
  std::mt19937 rng_;
};

}  // namespace

TEST(Json, RandomDocumentsParseAndRoundTrip) {
  RandomJson gen(20240611);
  int tables = 0;
  for (int i = 0; i < 400; ++i) {
    const Json doc = gen.object(3, i % 3 == 0);
    tables += json_document(doc).find("\n    ") != std::string::npos;
    for (const std::string& text : {json_document(doc), json_line(doc)}) {
      Json back;
      ASSERT_NO_THROW(back = Json::parse(text)) << text;
      EXPECT_EQ(back, doc) << text;
      EXPECT_EQ(Json::parse(back.dump()), back) << text;
      EXPECT_EQ(json_document(back), json_document(doc)) << text;
    }
  }
  EXPECT_GT(tables, 20);  // the line-per-member layout was exercised
}
