// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapMidlineJSON.h"

#include "SkeletonTestUtils.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <string>

using namespace tubemap;

namespace
{
std::string ParseError(const std::string& text)
{
  try
  {
    ParseMidlineJSON(text);
  }
  catch (const Error& e)
  {
    return e.what();
  }
  return "(no error)";
}
}

TEST(SkeletonMidlineJSON, RoundTripIsExact)
{
  skeltest::Random rng(1);
  Midline m;
  for (int i = 0; i < 500; ++i)
  {
    m.Points.push_back(Vec3(rng.Normal() * 1e3, rng.Uniform(), -rng.Uniform() * 1e-7));
    m.Tangents.push_back(Vec3(rng.Normal(), rng.Normal(), rng.Normal()).normalized());
  }
  m.Points[3] = Vec3(std::numeric_limits<double>::min(), std::numeric_limits<double>::max(), -0.0);
  m.Points[4] = Vec3(std::numeric_limits<double>::denorm_min(), 0.1, 1.0 / 3.0);
  const std::string text = WriteMidlineJSON(m);
  const Midline back = ParseMidlineJSON(text);
  ASSERT_EQ(back.Points.size(), m.Points.size());
  EXPECT_EQ(back.Points, m.Points);
  EXPECT_EQ(back.Tangents, m.Tangents);
  EXPECT_TRUE(back.Normals.empty());
  // And again through the parsed copy: identical text.
  EXPECT_EQ(WriteMidlineJSON(back), text);
  // An empty midline round-trips too.
  EXPECT_TRUE(ParseMidlineJSON(WriteMidlineJSON(Midline{})).Points.empty());
  // The writer refuses NaN.
  Midline bad;
  bad.Points.push_back(Vec3(0, std::nan(""), 0));
  EXPECT_THROW(WriteMidlineJSON(bad), Error);
}

TEST(SkeletonMidlineJSON, ReadsTheRealFile)
{
  const std::string path = skeltest::DataFile("gca-colon/large_intestine_path.json");
  if (!std::ifstream(path))
  {
    GTEST_SKIP() << "real data not found: " << path;
  }
  const Midline m = ReadMidlineJSON(path);
  ASSERT_EQ(m.Points.size(), 1375u);
  ASSERT_EQ(m.Tangents.size(), 1375u);
  ASSERT_EQ(m.Normals.size(), 1375u);
  EXPECT_EQ(m.Points[0], Vec3(262.733, 323.566, 63.0947));
  EXPECT_NEAR(PolylineLength(m.Points), 1391.5, 0.05);
  EXPECT_NEAR(m.Tangents[100].norm(), 1.0, 1e-6);
  // Written and read back: the same.
  const Midline back = ParseMidlineJSON(WriteMidlineJSON(m));
  EXPECT_EQ(back.Points, m.Points);
  EXPECT_EQ(back.Normals, m.Normals);
}

TEST(SkeletonMidlineJSON, AcceptsValidVariants)
{
  // Whitespace everywhere, no "n", unknown keys with any value, null tangents, escapes.
  const Midline m = ParseMidlineJSON(
    " \r\n\t{ \"comment\" : {\"a\": [1, 2.5e-3, true, false, null, \"x\\u00e9\\n\"]},"
    " \"points\" : [ [ 1 , -2.5 , 3E2 ] , [0,0,-0.0] ], \"tangents\": null } \n");
  ASSERT_EQ(m.Points.size(), 2u);
  EXPECT_EQ(m.Points[0], Vec3(1, -2.5, 300));
  EXPECT_TRUE(m.Tangents.empty());
  EXPECT_EQ(ParseMidlineJSON("{\"n\": 0, \"points\": []}").Points.size(), 0u);
  EXPECT_EQ(ParseMidlineJSON("{\"n\": 1.0, \"points\": [[1,2,3]]}").Points.size(), 1u);
}

TEST(SkeletonMidlineJSON, AcceptsAUTF8ByteOrderMark)
{
  // Windows editors save JSON with a UTF-8 byte order mark (issue 16); it is skipped.
  const std::string bom = "\xEF\xBB\xBF";
  const Midline m = ParseMidlineJSON(bom + "{\"n\": 2, \"points\": [[1,2,3],[4,5,6]]}");
  ASSERT_EQ(m.Points.size(), 2u);
  EXPECT_EQ(m.Points[1], Vec3(4, 5, 6));
  EXPECT_EQ(ParseMidlineJSON(bom + " \n{\"points\": []}").Points.size(), 0u);
  // Only at the very start, once, and whole: anything else is still not a JSON object.
  const std::string notObject = "must be a JSON object";
  EXPECT_NE(ParseError(" " + bom + "{\"points\": []}").find(notObject), std::string::npos);
  EXPECT_NE(ParseError(bom + bom + "{\"points\": []}").find(notObject), std::string::npos);
  EXPECT_NE(ParseError("\xEF\xBB{\"points\": []}").find(notObject), std::string::npos);
  EXPECT_NE(ParseError(bom).find("empty document"), std::string::npos);
  // Error offsets count the mark's bytes: the bad value is at byte 3 + 11.
  EXPECT_NE(ParseError(bom + "{\"points\": 5}").find("(offset 14)"), std::string::npos)
    << ParseError(bom + "{\"points\": 5}");
  // UTF-16 text (a byte order mark FF FE) is named as such.
  EXPECT_NE(ParseError(std::string("\xFF\xFE{\0", 4)).find("UTF-16"), std::string::npos);
}

TEST(SkeletonMidlineJSON, MalformedInputsGiveClearErrors)
{
  struct Bad
  {
    const char* Text;
    const char* Expected;
  };
  const std::string deep = std::string(200, '[') + std::string(200, ']');
  const Bad cases[] = {
    { "", "empty document" },
    { "[1, 2, 3]", "must be a JSON object" },
    { "{\"n\": 2, \"points\": [[1,2,3]]}", "\"n\" is 2 but \"points\" has 1 entries" },
    { "{\"n\": -1, \"points\": []}", "non-negative integer" },
    { "{\"n\": 1.5, \"points\": [[1,2,3]]}", "non-negative integer" },
    { "{\"n\": \"3\", \"points\": []}", "\"n\" must be a number" },
    { "{\"points\": [[1,2,3],[4,5]]}", "entry 1 of \"points\" has 2 numbers; 3 are needed" },
    { "{\"points\": [[1,2,3,4]]}", "has more than 3 numbers" },
    { "{\"points\": [[1,NaN,3]]}", "must contain numbers only" },
    { "{\"points\": [[1,1e999,3]]}", "out of the range" },
    { "{\"points\": [[1,2,3]], \"tangents\": [[1,0,0],[0,1,0]]}", "\"tangents\" has 2 entries" },
    { "{\"points\": [[1,2,3]]", "unexpected end of input" },
    { "{\"points\": [[1,2,", "unexpected end of input" },
    { "{\"points\": [[1,2,3]]} x", "unexpected text after the object" },
    { "{\"points\": \"abc\"}", "\"points\" must be an array" },
    { "{\"points\": [1, 2, 3]}", "entry 0 of \"points\" must be an array of 3 numbers" },
    { "{\"points\": [], \"points\": []}", "duplicate key \"points\"" },
    { "{\"points\": [[01,2,3]]}", "leading zero" },
    { "{\"points\": [[1.,2,3]]}", "no digit after '.'" },
    { "{\"points\": [[+1,2,3]]}", "must contain numbers only" },
    { "{\"a\": \"tab\there\", \"points\": []}", "control character" },
    { "{\"a\": \"\\q\", \"points\": []}", "invalid escape" },
    { "{\"a\": \"\\ud800\", \"points\": []}", "surrogate" },
    { "{\"a\": tru, \"points\": []}", "invalid value" },
    { "{\"points\": [], }", "expected a key" },
    { "{}", "no \"points\"" },
  };
  for (const Bad& b : cases)
  {
    const std::string msg = ParseError(b.Text);
    EXPECT_NE(msg.find(b.Expected), std::string::npos) << "input: " << b.Text << "\nmessage: " << msg;
    EXPECT_NE(msg.find("midline JSON: line"), std::string::npos) << msg;
  }
  // Nesting too deep (inside an ignored key).
  const std::string msg = ParseError("{\"a\": " + deep + ", \"points\": []}");
  EXPECT_NE(msg.find("nesting deeper than 64"), std::string::npos) << msg;
  // Truncations of a valid document at every length give an error, never a crash.
  const std::string good = "{\"n\": 2, \"points\": [[1.5, -2e3, 3], [4, 5, 6]], \"normals\": [[0,0,1],[0,1,0]]}";
  for (std::size_t k = 0; k < good.size(); ++k)
  {
    EXPECT_THROW(ParseMidlineJSON(good.data(), k), Error) << "length " << k;
  }
  EXPECT_NO_THROW(ParseMidlineJSON(good));
  // Not NUL-terminated buffers: parse a prefix of a larger buffer.
  const std::string padded = good + "garbage";
  EXPECT_NO_THROW(ParseMidlineJSON(padded.data(), good.size()));
  EXPECT_THROW(ParseMidlineJSON(nullptr, 0), Error);
  EXPECT_THROW(ReadMidlineJSON("/nonexistent/file.json"), Error);
}

TEST(SkeletonMidlineJSON, MutatedDocumentsNeverCrash)
{
  // A cheap stand-in for the libFuzzer run: random byte edits of a valid document either parse
  // or throw tubemap::Error (run under ASan/UBSan to catch out-of-bounds reads).
  Midline m;
  skeltest::Random rng(42);
  for (int i = 0; i < 20; ++i)
  {
    m.Points.push_back(Vec3(rng.Normal(), rng.Normal(), rng.Normal()));
    m.Normals.push_back(Vec3(0, 0, 1));
  }
  const std::string good = WriteMidlineJSON(m);
  const char alphabet[] = "{}[],:\"\\0123456789.eE+-ntrufalsu \n";
  int parsed = 0, refused = 0;
  for (int trial = 0; trial < 20000; ++trial)
  {
    std::string s = good;
    const int edits = rng.Int(1, 4);
    for (int e = 0; e < edits; ++e)
    {
      const std::size_t at = static_cast<std::size_t>(rng.Uniform() * s.size());
      const int kind = rng.Int(0, 2);
      const char c = rng.Uniform() < 0.5 ? alphabet[rng.Int(0, sizeof(alphabet) - 2)]
                                         : static_cast<char>(rng.Int(0, 255));
      if (kind == 0 && at < s.size())
      {
        s[at] = c;
      }
      else if (kind == 1)
      {
        s.insert(s.begin() + static_cast<std::ptrdiff_t>(std::min(at, s.size())), c);
      }
      else if (!s.empty())
      {
        s.erase(s.begin() + static_cast<std::ptrdiff_t>(std::min(at, s.size() - 1)));
      }
    }
    try
    {
      const Midline back = ParseMidlineJSON(s.data(), s.size());
      ++parsed;
      for (const Vec3& p : back.Points)
      {
        ASSERT_TRUE(p.allFinite());
      }
    }
    catch (const Error&)
    {
      ++refused;
    }
  }
  EXPECT_GT(refused, 10000);
  EXPECT_GT(parsed, 10); // edits inside numbers or whitespace keep it valid
}

TEST(SkeletonMidlineJSON, ErrorsNameTheOffendingValue)
{
  // The reader is nlohmann-json's SAX parser plus the midline's checks; the offsets of the
  // checks' errors are those of the value they are about, whatever the lexer read past it.
  EXPECT_NE(ParseError("{\"points\": [[1,2,3]], \"n\":  7}").find("(offset 28)"), std::string::npos)
    << ParseError("{\"points\": [[1,2,3]], \"n\":  7}");
  EXPECT_NE(ParseError("{\"points\": [[1,2,3],\n  [4,5,\"6\"]]}").find("line 2, column 8"), std::string::npos)
    << ParseError("{\"points\": [[1,2,3],\n  [4,5,\"6\"]]}");
  EXPECT_NE(ParseError("{\"n\": null, \"points\": []}").find("\"n\" must be a number"), std::string::npos);
  EXPECT_NE(ParseError("{\"points\": NaN}").find("\"points\" must be an array"), std::string::npos);
  EXPECT_NE(ParseError("{\"points\": [[1,2,3], 5]}").find("entry 1 of \"points\" must be an array"),
    std::string::npos);
  EXPECT_NE(ParseError("{\"points\": [[1,[2],3]]}").find("must contain numbers only"), std::string::npos);
  // A truncation is named as one, whatever token it cut.
  for (const char* cut : { "{\"points\": [[1,2", "{\"points\": [[1.5", "{\"points\": [[1,2,3]" })
  {
    const std::string m = ParseError(cut);
    EXPECT_NE(m.find("unexpected end of input (truncated?): expected"), std::string::npos) << m;
    EXPECT_EQ(m.find("after the object"), std::string::npos) << m;
  }
  // Values a double does not hold, either way.
  EXPECT_NE(ParseError("{\"points\": [[1,1e-400,3]]}").find("out of the range"), std::string::npos);
  EXPECT_EQ(ParseMidlineJSON("{\"points\": [[0e-400,1,2]]}").Points[0][0], 0.0);
  // "-0" keeps its sign, like "-0.0".
  EXPECT_TRUE(std::signbit(ParseMidlineJSON("{\"points\": [[-0,1,2]]}").Points[0][0]));
  // Strings must be UTF-8 (nlohmann checks them).
  EXPECT_NE(ParseError("{\"a\": \"\xff\", \"points\": []}").find("UTF-8"), std::string::npos);
  // Duplicate keys are refused in the document object only; unknown values nest to the limit.
  EXPECT_NO_THROW(ParseMidlineJSON("{\"a\": {\"b\": 1, \"b\": 2}, \"points\": []}"));
  // (The document object is level 1, so a value may hold 63 levels.)
  const std::string ok = std::string(63, '[') + std::string(63, ']');
  EXPECT_NO_THROW(ParseMidlineJSON("{\"a\": " + ok + ", \"points\": []}"));
  EXPECT_NE(ParseError("{\"a\": [" + ok + "], \"points\": []}").find("nesting deeper than 64"),
    std::string::npos);
}
