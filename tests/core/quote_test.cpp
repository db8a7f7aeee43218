// String quoting (core/quote.hpp): each escape, control characters as \u00XX, UTF-8 unchanged;
// the result parses back to the same string as JSON (nlohmann-json, an independent parser).
#include "core/quote.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

using namespace bs;

TEST(Quote, EscapesAndControlCharacters) {
  EXPECT_EQ(quote_string(""), "\"\"");
  EXPECT_EQ(quote_string("plain"), "\"plain\"");
  EXPECT_EQ(quote_string("a\"b\\c"), "\"a\\\"b\\\\c\"");
  EXPECT_EQ(quote_string("l1\nl2\tt\rr"), "\"l1\\nl2\\tt\\rr\"");
  EXPECT_EQ(quote_string(std::string("\x01\x1f", 2)), "\"\\u0001\\u001f\"");
  EXPECT_EQ(quote_string("Bretl \xc3\xa9t\xc3\xa9 \xe2\x80\x94 \xce\xb7"),
            "\"Bretl \xc3\xa9t\xc3\xa9 \xe2\x80\x94 \xce\xb7\"");  // UTF-8 as it is
}

TEST(Quote, ParsesBackAsJson) {
  std::string all;
  for (int c = 1; c < 128; ++c) all += static_cast<char>(c);
  all += "\xc3\xa9\xe2\x80\x94";
  for (const std::string& s : {all, std::string("\"\\\"\\\\"), std::string("\\u0041")}) {
    const std::string q = quote_string(s);
    EXPECT_EQ(nlohmann::json::parse(q).get<std::string>(), s) << q;
  }
}
