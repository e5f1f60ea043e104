// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapMidlineJSON.h"

#include "tubemapError.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>

namespace tubemap
{
namespace
{
// Input iterator over the text that records how far nlohmann's lexer has read (`*Read`), so
// that the SAX events below can name the byte offset of the value they are about.
struct TrackingIterator
{
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;

  const char* P;
  const char** Read;
  reference operator*() const { return *this->P; }
  TrackingIterator& operator++()
  {
    *this->Read = ++this->P;
    return *this;
  }
  TrackingIterator operator++(int)
  {
    TrackingIterator old = *this;
    ++*this;
    return old;
  }
  bool operator==(const TrackingIterator& o) const { return this->P == o.P; }
  bool operator!=(const TrackingIterator& o) const { return this->P != o.P; }
};

// nlohmann's words for lexer errors that need no context, in the order they are tried, and the
// project's words for them; nullptr where none matches.
const char* LexerMessage(const std::string& what)
{
  static const char* const words[][2] = {
    { "expected digit after '.'", "invalid number (no digit after '.')" },
    { "after exponent", "invalid number (no digit in the exponent)" },
    { "invalid number", "invalid number" },
    { "control character", "control character in a string" },
    { "after backslash", "invalid escape in a string" },
    { "surrogate", "unpaired surrogate in \\u escape" },
    { "4 hex digits", "invalid hex digit in \\u escape" },
    { "missing closing quote", "unterminated string" },
    { "ill-formed UTF-8", "invalid UTF-8 in a string" },
    { "expected string literal", "expected a key (a string)" },
  };
  for (const auto& w : words)
  {
    if (what.find(w[0]) != std::string::npos)
    {
      return w[1];
    }
  }
  return nullptr;
}

// The midline's structure checked on nlohmann-json's SAX events (no document tree is built, so
// memory stays proportional to the points). nlohmann checks the JSON grammar (numbers, escapes,
// surrogates, UTF-8, control characters, trailing text); this checks nesting depth, duplicate
// keys, types and counts, and words every problem as the project's errors have always been
// worded, with line, column and byte offset.
class MidlineSax : public nlohmann::json_sax<nlohmann::json>
{
public:
  MidlineSax(const char* data, std::size_t size)
    : D(data)
    , N(size)
    , Read(data)
    , PrevEnd(data)
  {
  }

  Midline Parse()
  {
    // A UTF-8 byte order mark, which Windows editors write, is skipped (RFC 8259 section 8.1
    // allows a parser to ignore it); error offsets still count its three bytes. Checked here,
    // not left to nlohmann, so that a second mark or a broken one is "not an object".
    std::size_t pos = 0;
    const unsigned char* u = reinterpret_cast<const unsigned char*>(this->D);
    if (this->N >= 3 && u[0] == 0xEF && u[1] == 0xBB && u[2] == 0xBF)
    {
      pos = 3;
    }
    while (pos < this->N && IsSpace(this->D[pos]))
    {
      ++pos;
    }
    if (pos >= this->N)
    {
      this->FailAt(pos, "empty document; expected an object");
    }
    if (this->D[pos] != '{')
    {
      const unsigned char c = u[pos];
      if (c == 0xFE || c == 0xFF || c == 0x00)
      {
        this->FailAt(pos, "the document must be UTF-8 JSON (it starts like UTF-16 or UTF-32 text)");
      }
      this->FailAt(pos, "the document must be a JSON object");
    }
    this->Base = pos;
    this->Read = this->PrevEnd = this->D + pos;
    const TrackingIterator first{ this->D + pos, &this->Read };
    const TrackingIterator last{ this->D + this->N, &this->Read };
    nlohmann::json::sax_parse(first, last, this);
    return this->Finish();
  }

  bool null() override { return this->Scalar(Kind::Null, this->ValueStart()); }
  bool boolean(bool) override { return this->Scalar(Kind::Other, this->ValueStart()); }
  bool string(string_t&) override { return this->Scalar(Kind::Other, this->ValueStart()); }
  bool binary(binary_t&) override { return this->Scalar(Kind::Other, this->ValueStart()); }
  bool number_integer(number_integer_t v) override
  {
    const std::size_t at = this->ValueStart();
    // "-0" is an integer to nlohmann; keep its sign, as for "-0.0".
    return this->Number(v == 0 && this->D[at] == '-' ? -0.0 : static_cast<double>(v), at);
  }
  bool number_unsigned(number_unsigned_t v) override
  {
    return this->Number(static_cast<double>(v), this->ValueStart());
  }
  bool number_float(number_float_t v, const string_t& text) override
  {
    const std::size_t at = this->ValueStart();
    // strtod underflow (1e-400) gives 0: refused like overflow, as a value the text does not hold.
    if (v == 0.0 && text.substr(0, text.find_first_of("eE")).find_first_of("123456789") !=
          std::string::npos)
    {
      this->FailAt(at, "number out of the range of a double");
    }
    return this->Number(v, at);
  }

  bool start_object(std::size_t) override { return this->Open(Kind::Object); }
  bool start_array(std::size_t) override { return this->Open(Kind::Array); }
  bool end_object() override { return this->Close(); }
  bool end_array() override { return this->Close(); }

  bool key(string_t& key) override
  {
    const std::size_t at = this->ValueStart();
    if (this->Depth == 1)
    {
      if (!this->Keys.insert(key).second)
      {
        this->FailAt(at, "duplicate key \"" + Printable(key) + "\"");
      }
      this->Key = key == "n" ? Field::N
        : key == "points"    ? Field::Points
        : key == "tangents"  ? Field::Tangents
        : key == "normals"   ? Field::Normals
                             : Field::Ignored;
      this->Target = this->Key == Field::Points ? &this->M.Points
        : this->Key == Field::Tangents          ? &this->M.Tangents
        : this->Key == Field::Normals           ? &this->M.Normals
                                                : nullptr;
    }
    return true;
  }

  bool parse_error(std::size_t position, const std::string& lastToken,
    const nlohmann::detail::exception& ex) override
  {
    // nlohmann's position counts the characters its lexer read, the end of input included.
    const bool atEnd = this->Base + position > this->N;
    const std::size_t at = atEnd ? this->N : this->Base + (position > 0 ? position - 1 : 0);
    std::string what = ex.what();
    const std::size_t dash = what.find(" - ");
    std::string detail = what.substr(dash == std::string::npos ? what.rfind(": ") + 2 : dash + 3);
    std::string message;
    if (what.find("; expected end of input") != std::string::npos) // not "unexpected end of input"
    {
      message = "unexpected text after the object";
    }
    else if (what.find("number overflow") != std::string::npos)
    {
      message = "number out of the range of a double";
    }
    else if (what.find("unexpected number literal") != std::string::npos && this->LeadingZero(position, lastToken))
    {
      message = "invalid number (leading zero)";
    }
    else if (const char* lexer = LexerMessage(what))
    {
      message = lexer;
    }
    else if (what.find("invalid literal") != std::string::npos && this->Depth == 1 && this->Key == Field::N)
    {
      message = "\"n\" must be a number";
    }
    else if (what.find("invalid literal") != std::string::npos && this->Target && this->Depth == 1)
    {
      message = "\"" + this->KeyName() + "\" must be an array of [x, y, z] arrays";
    }
    else if (what.find("invalid literal") != std::string::npos && this->Target && this->Depth == 3)
    {
      message = this->Entry() + " must contain numbers only";
    }
    else if (what.find("invalid literal") != std::string::npos && this->Target && this->Depth == 2)
    {
      message = this->Entry() + " must be an array of 3 numbers";
    }
    else if (what.find("invalid literal") != std::string::npos)
    {
      message = "invalid value";
    }
    else if (what.find("; expected ':'") != std::string::npos)
    {
      message = "expected ':' after a key";
    }
    else if (what.find("; expected ']'") != std::string::npos && !atEnd)
    {
      message = !this->Target   ? std::string("expected ',' or ']' in an array")
        : this->Depth == 2      ? "expected ',' or ']' in \"" + this->KeyName() + "\""
        : this->Coordinate < 3 ? std::string("expected ',' between coordinates")
                                : std::string("expected ']' after 3 coordinates");
    }
    else if (what.find("; expected '}'") != std::string::npos && !atEnd)
    {
      message = this->Depth == 1 ? "expected ',' or '}' in the object" : "expected ',' or '}' in an object";
    }
    else if (what.find("; expected '[', '{', or a literal") != std::string::npos && !atEnd)
    {
      message = this->Depth == 1 && this->Key == Field::N ? std::string("\"n\" must be a number")
        : this->Target && this->Depth == 3 ? this->Entry() + " must contain numbers only"
                                           : std::string("expected a value");
    }
    else
    {
      // Anything else in nlohmann's words ("unexpected end of input; expected ']'").
      const std::size_t lastRead = detail.find("; last read");
      message = detail.substr(0, lastRead);
      const std::string end = "unexpected end of input; "; // said once, below
      if (message.rfind(end, 0) == 0)
      {
        message = message.substr(end.size());
      }
    }
    this->FailAt(at, atEnd ? "unexpected end of input (truncated?): " + message : message);
  }

private:
  enum class Kind
  {
    Null,
    Other,
    Object,
    Array
  };
  enum class Field
  {
    None,
    N,
    Points,
    Tangents,
    Normals,
    Ignored
  };

  static bool IsSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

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

  // Offset of the token an event is about: between two events there is whitespace and at most
  // one ',' or ':' (every other token raises an event), which a number's one-character
  // lookahead may already have consumed.
  std::size_t ValueStart()
  {
    const char* p = this->PrevEnd;
    const char* end = this->D + this->N;
    while (p < end && IsSpace(*p))
    {
      ++p;
    }
    if (p < end && (*p == ',' || *p == ':'))
    {
      ++p;
      while (p < end && IsSpace(*p))
      {
        ++p;
      }
    }
    this->PrevEnd = this->Read;
    return static_cast<std::size_t>(p - this->D);
  }

  // nlohmann reads "01" as the number 0 followed by the number 1.
  bool LeadingZero(std::size_t position, const std::string& token) const
  {
    const std::size_t end = this->Base + position;
    if (token.empty() || end < token.size() + 1 || end > this->N)
    {
      return false;
    }
    const std::size_t start = end - token.size();
    return this->D[start - 1] == '0' &&
      (start < 2 || !(std::isdigit(static_cast<unsigned char>(this->D[start - 2])) || this->D[start - 2] == '.'));
  }

  std::string KeyName() const
  {
    return this->Key == Field::Points ? "points" : this->Key == Field::Tangents ? "tangents" : "normals";
  }
  std::string Entry() const
  {
    return "entry " + std::to_string(this->Target->size()) + " of \"" + this->KeyName() + "\"";
  }

  // Depth: 1 inside the document's object; for "points" & co. 2 inside the list, 3 inside an entry.
  bool Open(Kind kind)
  {
    const std::size_t at = this->ValueStart();
    if (this->Depth + 1 > MidlineJSONMaxDepth)
    {
      this->FailAt(at, "nesting deeper than " + std::to_string(MidlineJSONMaxDepth) + " levels");
    }
    if (this->Depth == 1)
    {
      if (this->Key == Field::N)
      {
        this->FailAt(at, "\"n\" must be a number");
      }
      if (this->Target && kind != Kind::Array)
      {
        this->FailAt(at, "\"" + this->KeyName() + "\" must be an array of [x, y, z] arrays");
      }
      if (this->Key == Field::Points)
      {
        this->HavePoints = true;
      }
    }
    else if (this->Target && this->Depth == 2)
    {
      if (kind != Kind::Array)
      {
        this->FailAt(at, this->Entry() + " must be an array of 3 numbers");
      }
      this->Coordinate = 0;
    }
    else if (this->Target && this->Depth == 3)
    {
      this->FailAt(at, this->Entry() + " must contain numbers only");
    }
    ++this->Depth;
    return true;
  }

  bool Close()
  {
    const std::size_t at = this->ValueStart();
    if (this->Target && this->Depth == 3)
    {
      if (this->Coordinate < 3)
      {
        this->FailAt(at, this->Entry() + " has " + std::to_string(this->Coordinate) +
            " numbers; 3 are needed");
      }
      this->Target->push_back(this->Point);
    }
    --this->Depth;
    if (this->Depth == 1)
    {
      this->Key = Field::None;
      this->Target = nullptr;
    }
    return true;
  }

  bool Scalar(Kind kind, std::size_t at)
  {
    if (this->Depth == 1)
    {
      if (this->Key == Field::N)
      {
        this->FailAt(at, "\"n\" must be a number");
      }
      if (this->Target && !(kind == Kind::Null && this->Key != Field::Points))
      {
        this->FailAt(at, "\"" + this->KeyName() + "\" must be an array of [x, y, z] arrays");
      }
      this->Key = Field::None;
      this->Target = nullptr;
    }
    else if (this->Target && this->Depth == 2)
    {
      this->FailAt(at, this->Entry() + " must be an array of 3 numbers");
    }
    else if (this->Target && this->Depth == 3)
    {
      this->FailAt(at, this->Entry() + " must contain numbers only");
    }
    return true;
  }

  bool Number(double v, std::size_t at)
  {
    if (this->Depth == 1 && this->Key == Field::N)
    {
      if (!(v >= 0.0) || v != std::floor(v) || v > 9007199254740992.0)
      {
        this->FailAt(at, "\"n\" must be a non-negative integer");
      }
      this->HaveN = true;
      this->NValue = v;
      this->NOffset = at;
      this->Key = Field::None;
      return true;
    }
    else if (this->Target && this->Depth == 3)
    {
      if (this->Coordinate == 3)
      {
        this->FailAt(at, this->Entry() + " has more than 3 numbers");
      }
      this->Point[this->Coordinate++] = v;
      return true;
    }
    return this->Scalar(Kind::Other, at);
  }

  Midline Finish()
  {
    if (!this->HavePoints)
    {
      this->FailAt(0, "the object has no \"points\"");
    }
    const std::size_t n = this->M.Points.size();
    if (this->HaveN && static_cast<std::size_t>(this->NValue) != n)
    {
      std::ostringstream os;
      os << "\"n\" is " << static_cast<std::size_t>(this->NValue) << " but \"points\" has " << n
         << " entries";
      this->FailAt(this->NOffset, os.str());
    }
    if (!this->M.Tangents.empty() && this->M.Tangents.size() != n)
    {
      this->FailAt(0, "\"tangents\" has " + std::to_string(this->M.Tangents.size()) +
          " entries but \"points\" has " + std::to_string(n));
    }
    if (!this->M.Normals.empty() && this->M.Normals.size() != n)
    {
      this->FailAt(0, "\"normals\" has " + std::to_string(this->M.Normals.size()) +
          " entries but \"points\" has " + std::to_string(n));
    }
    return std::move(this->M);
  }

  const char* D;
  std::size_t N;
  std::size_t Base = 0;   // where nlohmann starts (after the byte order mark and whitespace)
  const char* Read;       // how far nlohmann's lexer has read
  const char* PrevEnd;    // Read at the previous event
  int Depth = 0;
  Field Key = Field::None;       // the document key whose value is being read
  Polyline3* Target = nullptr;   // where that key's [x, y, z] entries go
  int Coordinate = 0;
  Vec3 Point = Vec3::Zero();
  std::set<std::string> Keys;
  bool HaveN = false, HavePoints = false;
  double NValue = 0.0;
  std::size_t NOffset = 0;
  Midline M;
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
  return MidlineSax(data, data ? size : 0).Parse();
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
