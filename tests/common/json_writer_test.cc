// common::JsonWriter: the bytes of nlohmann::json::dump for the same
// document, streamed through a small buffer, and its own rules (U+FFFD for
// bytes that are not UTF-8, errors of the stream).
#include "common/json_writer.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace roadtest::common {
namespace {

using nlohmann::json;

// A document with every kind of value and the layouts nlohmann treats
// apart: empty containers, nesting, escapes, numbers in both notations.
json Tricky() {
  return json::parse(R"({
    "a": [],
    "b": {},
    "c": [1, -2, 18446744073709551615, 0.0, -0.0, 0.1, 1e-05, 1.5e+20, 123456.789,
          3.0, 1e300, 5e-324],
    "d": {"nested": [{"x": null, "y": true, "z": false}, [[]], {}]},
    "e": "quote \" backslash \\ tab \t newline \n cr \r bs \b ff \f ctl \u0001 \u001f del \u007f",
    "f": "Ålesund – 北 😀",
    "g": ""
  })");
}

std::string Streamed(const json& j, int indent) {
  std::ostringstream out;
  JsonWriter w(out, indent);
  w.Value(j);
  w.Finish();
  return out.str();
}

TEST(JsonWriter, BytesAreNlohmannsDumpIndented) {
  EXPECT_EQ(Streamed(Tricky(), 2), Tricky().dump(2));
  EXPECT_EQ(Streamed(Tricky(), 4), Tricky().dump(4));
}

TEST(JsonWriter, BytesAreNlohmannsDumpOnOneLine) {
  EXPECT_EQ(Streamed(Tricky(), -1), Tricky().dump());
}

TEST(JsonWriter, MemberByMemberWithLayoutWorkedByHand) {
  std::ostringstream out;
  JsonWriter w(out, 2);
  w.BeginObject();
  w.Key("empty");
  w.BeginArray();
  w.EndArray();
  w.Key("list");
  w.StringArray({"x", "y"});
  w.Key("n");
  w.OptionalNumber(std::nullopt);
  w.Key("r");
  w.Number(2.5);
  w.Key("v");
  w.Number(std::numeric_limits<double>::quiet_NaN());  // null, as nlohmann
  w.EndObject();
  w.Finish();
  EXPECT_EQ(out.str(),
            "{\n  \"empty\": [],\n  \"list\": [\n    \"x\",\n    \"y\"\n  ],\n  \"n\": null,\n"
            "  \"r\": 2.5,\n  \"v\": null\n}");
}

TEST(JsonWriter, LargeDocumentsCrossTheBufferUnchanged) {
  // 20000 elements of ~30 bytes: 600 kB through the 64 KiB buffer, and one
  // string longer than the buffer.
  json j = json::array();
  for (int i = 0; i < 20000; ++i) j.push_back({{"i", i}, {"v", i * 0.25}});
  j.push_back(std::string(100000, 'x'));
  EXPECT_EQ(Streamed(j, 2), j.dump(2));
}

TEST(JsonWriter, BytesThatAreNotUtf8BecomeReplacementCharacters) {
  // "a", a lone continuation byte, "b", a truncated 3-byte sequence, an
  // overlong "/" (C0 AF), a UTF-16 surrogate (ED A0 80): each bad byte is
  // one U+FFFD (EF BF BD).
  std::ostringstream out;
  JsonWriter w(out, -1);
  w.String(
      "a\x80"
      "b\xE2\x82"
      "\xC0\xAF"
      "\xED\xA0\x80");
  w.Finish();
  const std::string r = "\xEF\xBF\xBD";
  EXPECT_EQ(out.str(), "\"a" + r + "b" + r + r + r + r + r + r + r + "\"");
  EXPECT_EQ(json::parse(out.str()).get<std::string>().size(), 2 + 8 * r.size());  // 8 bad bytes
}

TEST(JsonWriter, FinishThrowsWhenTheStreamFails) {
  std::ofstream out("/nonexistent-dir/x.json");  // never opened
  JsonWriter w(out, 2);
  w.BeginArray();
  w.Int(1);
  w.EndArray();
  EXPECT_THROW(w.Finish(), std::ios_base::failure);
}

TEST(JsonWriter, ElementsOfAContinuingArrayWriterJoinTheArray) {
  // Confirms an array written in two parts, its first 3 elements by one
  // writer and the other 7 by a ContinuingArray writer whose text is handed
  // to the first's Elements, is the bytes of the whole array written by one
  // writer: as the document itself (depth 1) and as a member of the top
  // object (depth 2), indented by 2 and 4 and on one line.
  json elements = json::array();
  for (int i = 0; i < 10; ++i) elements.push_back({{"i", i}, {"s", std::string(i, 'x')}});
  for (int indent : {2, 4, -1})
    for (bool in_object : {false, true}) {
      SCOPED_TRACE("indent " + std::to_string(indent) + (in_object ? ", in an object" : ""));
      std::ostringstream rest;
      {
        JsonWriter w(rest, indent, JsonWriter::ContinuingArray{in_object ? 2u : 1u});
        for (int i = 3; i < 10; ++i) w.Value(elements[static_cast<std::size_t>(i)]);
        w.Finish();
      }
      std::ostringstream out;
      JsonWriter w(out, indent);
      if (in_object) {
        w.BeginObject();
        w.Key("list");
      }
      w.BeginArray();
      for (int i = 0; i < 3; ++i) w.Value(elements[static_cast<std::size_t>(i)]);
      EXPECT_EQ(w.depth(), in_object ? 2u : 1u);
      w.Elements(rest.str(), 7);
      w.EndArray();
      if (in_object) w.EndObject();
      w.Finish();
      const json whole = in_object ? json{{"list", elements}} : elements;
      EXPECT_EQ(out.str(), whole.dump(indent));
    }
}

}  // namespace
}  // namespace roadtest::common
