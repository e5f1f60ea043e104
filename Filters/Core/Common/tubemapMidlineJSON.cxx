// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapMidlineJSON.h"

#include "tubemapError.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <system_error>

namespace tubemap
{
namespace
{
class Parser
{
public:
  Parser(const char* data, std::size_t size)
    : D(data)
    , N(data ? size : 0)
  {
  }

  Midline ParseDocument()
  {
    Midline m;
    bool haveN = false, havePoints = false;
    double n = 0.0;
    std::size_t nOffset = 0;
    std::set<std::string> keys;
    // A UTF-8 byte order mark, which Windows editors write, is skipped (RFC 8259 section 8.1
    // allows a parser to ignore it); error offsets still count its three bytes.
    const unsigned char* u = reinterpret_cast<const unsigned char*>(this->D);
    if (this->N >= 3 && u[0] == 0xEF && u[1] == 0xBB && u[2] == 0xBF)
    {
      this->Pos = 3;
    }
    this->SkipWs();
    if (this->AtEnd())
    {
      this->Fail("empty document; expected an object");
    }
    if (this->Peek() != '{')
    {
      const unsigned char c = static_cast<unsigned char>(this->Peek());
      if (c == 0xFE || c == 0xFF || c == 0x00)
      {
        this->Fail("the document must be UTF-8 JSON (it starts like UTF-16 or UTF-32 text)");
      }
      this->Fail("the document must be a JSON object");
    }
    ++this->Pos;
    this->SkipWs();
    if (this->Has('}'))
    {
      ++this->Pos;
      this->Fail("the object has no \"points\"");
    }
    while (true)
    {
      this->SkipWs();
      if (this->AtEnd() || this->Peek() != '"')
      {
        this->FailHere("expected a key (a string)");
      }
      const std::size_t keyOffset = this->Pos;
      const std::string key = this->ParseString();
      if (!keys.insert(key).second)
      {
        this->FailAt(keyOffset, "duplicate key \"" + Printable(key) + "\"");
      }
      this->SkipWs();
      this->Expect(':', "expected ':' after a key");
      this->SkipWs();
      if (key == "n")
      {
        nOffset = this->Pos;
        if (this->AtEnd() || !(this->Peek() == '-' || (this->Peek() >= '0' && this->Peek() <= '9')))
        {
          this->FailHere("\"n\" must be a number");
        }
        n = this->ParseNumber();
        if (!(n >= 0.0) || n != std::floor(n) || n > 9007199254740992.0)
        {
          this->FailAt(nOffset, "\"n\" must be a non-negative integer");
        }
        haveN = true;
      }
      else if (key == "points")
      {
        m.Points = this->ParseVec3Array("points", 2, false);
        havePoints = true;
      }
      else if (key == "tangents")
      {
        m.Tangents = this->ParseVec3Array("tangents", 2, true);
      }
      else if (key == "normals")
      {
        m.Normals = this->ParseVec3Array("normals", 2, true);
      }
      else
      {
        this->SkipValue(2);
      }
      this->SkipWs();
      if (this->AtEnd())
      {
        this->FailHere("unexpected end of input in the object; expected ',' or '}'");
      }
      if (this->Peek() == ',')
      {
        ++this->Pos;
        continue;
      }
      if (this->Peek() == '}')
      {
        ++this->Pos;
        break;
      }
      this->FailHere("expected ',' or '}' in the object");
    }
    this->SkipWs();
    if (!this->AtEnd())
    {
      this->FailHere("unexpected text after the object");
    }
    if (!havePoints)
    {
      this->FailAt(0, "the object has no \"points\"");
    }
    if (haveN && static_cast<std::size_t>(n) != m.Points.size())
    {
      std::ostringstream os;
      os << "\"n\" is " << static_cast<std::size_t>(n) << " but \"points\" has "
         << m.Points.size() << " entries";
      this->FailAt(nOffset, os.str());
    }
    if (!m.Tangents.empty() && m.Tangents.size() != m.Points.size())
    {
      this->FailAt(0, "\"tangents\" has " + std::to_string(m.Tangents.size()) +
          " entries but \"points\" has " + std::to_string(m.Points.size()));
    }
    if (!m.Normals.empty() && m.Normals.size() != m.Points.size())
    {
      this->FailAt(0, "\"normals\" has " + std::to_string(m.Normals.size()) +
          " entries but \"points\" has " + std::to_string(m.Points.size()));
    }
    return m;
  }

private:
  static std::string Printable(const std::string& s)
  {
    std::string out;
    for (char c : s.substr(0, 40))
    {
      out += (c >= 0x20 && c < 0x7f) ? c : '?';
    }
    return s.size() > 40 ? out + "..." : out;
  }

  [[noreturn]] void FailAt(std::size_t offset, const std::string& message) const
  {
    offset = std::min(offset, this->N);
    std::size_t line = 1, column = 1;
    for (std::size_t i = 0; i < offset; ++i)
    {
      if (this->D[i] == '\n')
      {
        ++line;
        column = 1;
      }
      else
      {
        ++column;
      }
    }
    std::ostringstream os;
    os << "midline JSON: line " << line << ", column " << column << " (offset " << offset
       << "): " << message;
    throw Error(os.str());
  }
  [[noreturn]] void FailHere(const std::string& message) const
  {
    if (this->AtEnd())
    {
      this->FailAt(this->Pos, "unexpected end of input (truncated?): " + message);
    }
    this->FailAt(this->Pos, message);
  }
  [[noreturn]] void Fail(const std::string& message) const { this->FailAt(this->Pos, message); }

  bool AtEnd() const { return this->Pos >= this->N; }
  char Peek() const { return this->D[this->Pos]; }
  bool Has(char c) const { return !this->AtEnd() && this->D[this->Pos] == c; }

  void SkipWs()
  {
    while (!this->AtEnd())
    {
      const char c = this->Peek();
      if (c == ' ' || c == '\t' || c == '\n' || c == '\r')
      {
        ++this->Pos;
      }
      else
      {
        break;
      }
    }
  }

  void Expect(char c, const char* message)
  {
    if (!this->Has(c))
    {
      this->FailHere(message);
    }
    ++this->Pos;
  }

  static int Hex(char c)
  {
    if (c >= '0' && c <= '9')
    {
      return c - '0';
    }
    if (c >= 'a' && c <= 'f')
    {
      return c - 'a' + 10;
    }
    if (c >= 'A' && c <= 'F')
    {
      return c - 'A' + 10;
    }
    return -1;
  }

  unsigned ParseHex4()
  {
    if (this->N - this->Pos < 4)
    {
      this->Pos = this->N;
      this->FailHere("incomplete \\u escape");
    }
    unsigned v = 0;
    for (int i = 0; i < 4; ++i)
    {
      const int h = Hex(this->D[this->Pos + i]);
      if (h < 0)
      {
        this->FailAt(this->Pos + i, "invalid hex digit in \\u escape");
      }
      v = v * 16 + static_cast<unsigned>(h);
    }
    this->Pos += 4;
    return v;
  }

  static void AppendUtf8(std::string& s, unsigned cp)
  {
    if (cp < 0x80)
    {
      s += static_cast<char>(cp);
    }
    else if (cp < 0x800)
    {
      s += static_cast<char>(0xC0 | (cp >> 6));
      s += static_cast<char>(0x80 | (cp & 0x3F));
    }
    else if (cp < 0x10000)
    {
      s += static_cast<char>(0xE0 | (cp >> 12));
      s += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      s += static_cast<char>(0x80 | (cp & 0x3F));
    }
    else
    {
      s += static_cast<char>(0xF0 | (cp >> 18));
      s += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
      s += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      s += static_cast<char>(0x80 | (cp & 0x3F));
    }
  }

  // At '"'.
  std::string ParseString()
  {
    ++this->Pos;
    std::string s;
    while (true)
    {
      if (this->AtEnd())
      {
        this->FailHere("unterminated string");
      }
      const char c = this->D[this->Pos];
      if (c == '"')
      {
        ++this->Pos;
        return s;
      }
      if (static_cast<unsigned char>(c) < 0x20)
      {
        this->Fail("control character in a string");
      }
      if (c != '\\')
      {
        s += c;
        ++this->Pos;
        continue;
      }
      ++this->Pos;
      if (this->AtEnd())
      {
        this->FailHere("unterminated escape in a string");
      }
      const char e = this->D[this->Pos++];
      switch (e)
      {
        case '"':
          s += '"';
          break;
        case '\\':
          s += '\\';
          break;
        case '/':
          s += '/';
          break;
        case 'b':
          s += '\b';
          break;
        case 'f':
          s += '\f';
          break;
        case 'n':
          s += '\n';
          break;
        case 'r':
          s += '\r';
          break;
        case 't':
          s += '\t';
          break;
        case 'u':
        {
          unsigned cp = this->ParseHex4();
          if (cp >= 0xD800 && cp <= 0xDBFF)
          {
            if (this->N - this->Pos < 2 || this->D[this->Pos] != '\\' ||
              this->D[this->Pos + 1] != 'u')
            {
              this->Fail("unpaired surrogate in \\u escape");
            }
            this->Pos += 2;
            const unsigned lo = this->ParseHex4();
            if (lo < 0xDC00 || lo > 0xDFFF)
            {
              this->Fail("invalid low surrogate in \\u escape");
            }
            cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
          }
          else if (cp >= 0xDC00 && cp <= 0xDFFF)
          {
            this->Fail("unpaired surrogate in \\u escape");
          }
          AppendUtf8(s, cp);
          break;
        }
        default:
          this->FailAt(this->Pos - 1, "invalid escape in a string");
      }
    }
  }

  bool IsDigit(std::size_t i) const { return i < this->N && this->D[i] >= '0' && this->D[i] <= '9'; }

  // A JSON number, validated by the grammar, converted exactly (locale-independent).
  double ParseNumber()
  {
    const std::size_t start = this->Pos;
    std::size_t i = this->Pos;
    if (i < this->N && this->D[i] == '-')
    {
      ++i;
    }
    if (!this->IsDigit(i))
    {
      this->FailAt(i, i >= this->N ? "unexpected end of input in a number" : "invalid number");
    }
    if (this->D[i] == '0')
    {
      ++i;
      if (this->IsDigit(i))
      {
        this->FailAt(i, "invalid number (leading zero)");
      }
    }
    else
    {
      while (this->IsDigit(i))
      {
        ++i;
      }
    }
    if (i < this->N && this->D[i] == '.')
    {
      ++i;
      if (!this->IsDigit(i))
      {
        this->FailAt(i, "invalid number (no digit after '.')");
      }
      while (this->IsDigit(i))
      {
        ++i;
      }
    }
    if (i < this->N && (this->D[i] == 'e' || this->D[i] == 'E'))
    {
      ++i;
      if (i < this->N && (this->D[i] == '+' || this->D[i] == '-'))
      {
        ++i;
      }
      if (!this->IsDigit(i))
      {
        this->FailAt(i, "invalid number (no digit in the exponent)");
      }
      while (this->IsDigit(i))
      {
        ++i;
      }
    }
    double v = 0.0;
    const auto res = std::from_chars(this->D + start, this->D + i, v);
    if (res.ec == std::errc::result_out_of_range || !std::isfinite(v))
    {
      this->FailAt(start, "number out of the range of a double");
    }
    if (res.ec != std::errc() || res.ptr != this->D + i)
    {
      this->FailAt(start, "invalid number");
    }
    this->Pos = i;
    return v;
  }

  void ParseLiteral(const char* literal)
  {
    const std::size_t len = std::char_traits<char>::length(literal);
    for (std::size_t k = 0; k < len; ++k)
    {
      if (this->Pos + k >= this->N)
      {
        this->Pos = this->N;
        this->FailHere("truncated literal");
      }
      if (this->D[this->Pos + k] != literal[k])
      {
        this->FailAt(this->Pos, "invalid value");
      }
    }
    this->Pos += len;
  }

  void CheckDepth(int depth) const
  {
    if (depth > MidlineJSONMaxDepth)
    {
      this->Fail("nesting deeper than " + std::to_string(MidlineJSONMaxDepth) + " levels");
    }
  }

  // Any JSON value, validated and discarded. `depth` is the nesting level of the value.
  void SkipValue(int depth)
  {
    this->SkipWs();
    if (this->AtEnd())
    {
      this->FailHere("expected a value");
    }
    const char c = this->Peek();
    if (c == '{' || c == '[')
    {
      this->CheckDepth(depth);
      const char close = c == '{' ? '}' : ']';
      ++this->Pos;
      this->SkipWs();
      if (this->Has(close))
      {
        ++this->Pos;
        return;
      }
      while (true)
      {
        this->SkipWs();
        if (c == '{')
        {
          if (!this->Has('"'))
          {
            this->FailHere("expected a key (a string)");
          }
          this->ParseString();
          this->SkipWs();
          this->Expect(':', "expected ':' after a key");
        }
        this->SkipValue(depth + 1);
        this->SkipWs();
        if (this->Has(','))
        {
          ++this->Pos;
          continue;
        }
        if (this->Has(close))
        {
          ++this->Pos;
          return;
        }
        this->FailHere(c == '{' ? "expected ',' or '}' in an object" : "expected ',' or ']' in an array");
      }
    }
    if (c == '"')
    {
      this->ParseString();
      return;
    }
    if (c == '-' || (c >= '0' && c <= '9'))
    {
      this->ParseNumber();
      return;
    }
    if (c == 't')
    {
      this->ParseLiteral("true");
      return;
    }
    if (c == 'f')
    {
      this->ParseLiteral("false");
      return;
    }
    if (c == 'n')
    {
      this->ParseLiteral("null");
      return;
    }
    this->Fail("invalid value");
  }

  // [[x,y,z], ...] (or null when allowNull).
  Polyline3 ParseVec3Array(const char* key, int depth, bool allowNull)
  {
    Polyline3 out;
    this->SkipWs();
    if (this->AtEnd())
    {
      this->FailHere(std::string("expected an array for \"") + key + "\"");
    }
    if (allowNull && this->Peek() == 'n')
    {
      this->ParseLiteral("null");
      return out;
    }
    if (this->Peek() != '[')
    {
      this->Fail(std::string("\"") + key + "\" must be an array of [x, y, z] arrays");
    }
    this->CheckDepth(depth);
    ++this->Pos;
    this->SkipWs();
    if (this->Has(']'))
    {
      ++this->Pos;
      return out;
    }
    while (true)
    {
      this->SkipWs();
      if (!this->Has('['))
      {
        this->FailHere(std::string("entry ") + std::to_string(out.size()) + " of \"" + key +
          "\" must be an array of 3 numbers");
      }
      this->CheckDepth(depth + 1);
      ++this->Pos;
      Vec3 v;
      for (int k = 0; k < 3; ++k)
      {
        this->SkipWs();
        if (this->AtEnd())
        {
          this->FailHere(std::string("in entry ") + std::to_string(out.size()) + " of \"" + key + "\"");
        }
        const char c = this->Peek();
        if (!(c == '-' || (c >= '0' && c <= '9')))
        {
          if (c == ']')
          {
            this->Fail(std::string("entry ") + std::to_string(out.size()) + " of \"" + key +
              "\" has " + std::to_string(k) + " numbers; 3 are needed");
          }
          this->Fail(std::string("entry ") + std::to_string(out.size()) + " of \"" + key +
            "\" must contain numbers only");
        }
        v[k] = this->ParseNumber();
        this->SkipWs();
        if (k < 2)
        {
          if (this->Has(']'))
          {
            this->Fail(std::string("entry ") + std::to_string(out.size()) + " of \"" + key +
              "\" has " + std::to_string(k + 1) + " numbers; 3 are needed");
          }
          this->Expect(',', "expected ',' between coordinates");
        }
      }
      this->SkipWs();
      if (this->Has(','))
      {
        this->Fail(std::string("entry ") + std::to_string(out.size()) + " of \"" + key +
          "\" has more than 3 numbers");
      }
      this->Expect(']', "expected ']' after 3 coordinates");
      out.push_back(v);
      this->SkipWs();
      if (this->Has(','))
      {
        ++this->Pos;
        continue;
      }
      if (this->Has(']'))
      {
        ++this->Pos;
        return out;
      }
      this->FailHere(std::string("expected ',' or ']' in \"") + key + "\"");
    }
  }

  const char* D;
  std::size_t N;
  std::size_t Pos = 0;
};

void AppendNumber(std::string& s, double v)
{
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof(buf), v);
  s.append(buf, res.ptr);
}

void AppendArray(std::string& s, const char* key, const Polyline3& a, bool last)
{
  s += "  \"";
  s += key;
  s += "\": [";
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    s += i == 0 ? "\n    [" : ",\n    [";
    for (int k = 0; k < 3; ++k)
    {
      if (k)
      {
        s += ", ";
      }
      AppendNumber(s, a[i][k]);
    }
    s += ']';
  }
  s += a.empty() ? "]" : "\n  ]";
  s += last ? "\n" : ",\n";
}

void CheckFinite(const Polyline3& a, const char* key)
{
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    if (!a[i].allFinite())
    {
      throw Error(std::string("midline JSON writer: ") + key + " entry " + std::to_string(i) +
        " is not finite (JSON has no NaN or infinity)");
    }
  }
}
}

Midline ParseMidlineJSON(const char* data, std::size_t size)
{
  return Parser(data, size).ParseDocument();
}

Midline ParseMidlineJSON(const std::string& text)
{
  return ParseMidlineJSON(text.data(), text.size());
}

Midline ReadMidlineJSON(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    throw Error("cannot open midline JSON file '" + path + "'");
  }
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0)
  {
    throw Error("cannot read midline JSON file '" + path + "'");
  }
  if (size > (std::streamoff(1) << 30))
  {
    throw Error("midline JSON file '" + path + "' is larger than 1 GiB");
  }
  in.seekg(0, std::ios::beg);
  std::string text(static_cast<std::size_t>(size), '\0');
  if (size > 0 && !in.read(&text[0], size))
  {
    throw Error("cannot read midline JSON file '" + path + "'");
  }
  try
  {
    return ParseMidlineJSON(text);
  }
  catch (const Error& e)
  {
    throw Error(path + ": " + e.what());
  }
}

std::string WriteMidlineJSON(const Midline& m)
{
  CheckFinite(m.Points, "points");
  CheckFinite(m.Tangents, "tangents");
  CheckFinite(m.Normals, "normals");
  if (!m.Tangents.empty() && m.Tangents.size() != m.Points.size())
  {
    throw Error("midline JSON writer: tangents and points counts differ");
  }
  if (!m.Normals.empty() && m.Normals.size() != m.Points.size())
  {
    throw Error("midline JSON writer: normals and points counts differ");
  }
  std::string s = "{\n  \"n\": " + std::to_string(m.Points.size()) + ",\n";
  const bool hasT = !m.Tangents.empty(), hasN = !m.Normals.empty();
  AppendArray(s, "points", m.Points, !hasT && !hasN);
  if (hasT)
  {
    AppendArray(s, "tangents", m.Tangents, !hasN);
  }
  if (hasN)
  {
    AppendArray(s, "normals", m.Normals, true);
  }
  s += "}\n";
  return s;
}

void WriteMidlineJSONFile(const Midline& midline, const std::string& path)
{
  const std::string text = WriteMidlineJSON(midline);
  std::ofstream out(path, std::ios::binary);
  if (!out || !out.write(text.data(), static_cast<std::streamsize>(text.size())))
  {
    throw Error("cannot write midline JSON file '" + path + "'");
  }
}
}
