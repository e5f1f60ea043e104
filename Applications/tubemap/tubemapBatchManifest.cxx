// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapBatchManifest.h"

#include "tubemapCommandLine.h"
#include "tubemapCommands.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace tubemap
{
namespace cli
{
namespace
{
namespace fs = std::filesystem;

// The batch decides these for every study.
const std::set<std::string> kBatchOwned = { "out", "quiet" };
const std::set<std::string> kPathOptions = { "mesh", "centerline", "dicom", "volume" };
// Names the batch writes into --out itself: a study may not be called so.
const std::set<std::string> kReservedIds = { "summary.csv", "summary.json" };

std::string Trim(const std::string& s)
{
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos)
  {
    return std::string();
  }
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

std::string Lower(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

// One raw study: (column, value) in the manifest's order; an empty value is "not given".
struct Row
{
  int Line = 0;
  std::vector<std::pair<std::string, std::string>> Cells;
};

// CSV (RFC 4180: quoted fields with "" for a quote may hold commas and line breaks); blank lines
// and lines starting with '#' are skipped. Returns the rows with their first line number.
std::vector<std::pair<int, std::vector<std::string>>> ParseCSV(
  const std::string& text, const std::string& where)
{
  std::vector<std::pair<int, std::vector<std::string>>> rows;
  std::vector<std::string> fields;
  std::string field;
  bool quoted = false, fieldWasQuoted = false, rowHasContent = false;
  int line = 1, rowLine = 1;
  auto endField = [&]() {
    fields.push_back(fieldWasQuoted ? field : Trim(field));
    field.clear();
    fieldWasQuoted = false;
  };
  auto endRow = [&]() {
    endField();
    const bool comment = !fields.empty() && !fields[0].empty() && fields[0][0] == '#' ;
    if (rowHasContent && !comment)
    {
      rows.emplace_back(rowLine, fields);
    }
    fields.clear();
    rowHasContent = false;
  };
  for (std::size_t i = 0; i < text.size(); ++i)
  {
    const char c = text[i];
    if (quoted)
    {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"')
      {
        field += '"';
        ++i;
      }
      else if (c == '"')
      {
        quoted = false;
      }
      else
      {
        line += c == '\n';
        field += c;
      }
      continue;
    }
    if (c == '"' && Trim(field).empty())
    {
      quoted = fieldWasQuoted = rowHasContent = true;
      field.clear();
    }
    else if (c == ',')
    {
      rowHasContent = true;
      endField();
    }
    else if (c == '\n')
    {
      endRow();
      rowLine = ++line;
    }
    else if (c != '\r')
    {
      rowHasContent = rowHasContent || !std::isspace(static_cast<unsigned char>(c));
      field += c;
    }
  }
  if (quoted)
  {
    throw UsageError(where + ": line " + std::to_string(rowLine) + ": a quoted field is not closed");
  }
  endRow();
  return rows;
}

std::vector<Row> ReadCSVRows(
  const std::string& text, const std::string& where, std::vector<std::string>* columns)
{
  const auto rows = ParseCSV(text, where);
  if (rows.empty())
  {
    throw UsageError(where + " is empty (a header row with 'id' and one row per study expected)");
  }
  const std::vector<std::string>& header = rows[0].second;
  *columns = header;
  std::set<std::string> seen;
  for (const std::string& h : header)
  {
    if (h.empty())
    {
      throw UsageError(where + ": line " + std::to_string(rows[0].first) + ": a column has no name");
    }
    if (!seen.insert(h).second)
    {
      throw UsageError(where + ": column '" + h + "' appears twice");
    }
  }
  std::vector<Row> out;
  for (std::size_t r = 1; r < rows.size(); ++r)
  {
    const auto& fields = rows[r].second;
    if (fields.size() != header.size())
    {
      throw UsageError(where + ": line " + std::to_string(rows[r].first) + " has " +
        std::to_string(fields.size()) + " fields, the header has " + std::to_string(header.size()));
    }
    Row row;
    row.Line = rows[r].first;
    for (std::size_t k = 0; k < header.size(); ++k)
    {
      row.Cells.emplace_back(header[k], fields[k]);
    }
    out.push_back(std::move(row));
  }
  if (seen.count("id") == 0)
  {
    throw UsageError(where + ": no 'id' column (the header row names the columns: id and the "
                             "options of tubemap map)");
  }
  return out;
}

// A JSON value as the option's text: numbers as written by the JSON library (shortest round
// trip), arrays of numbers joined by commas (--seed, --view), booleans as 1/0.
std::string JsonText(const nlohmann::json& v, const std::string& where)
{
  if (v.is_null())
  {
    return std::string();
  }
  if (v.is_string())
  {
    return v.get<std::string>();
  }
  if (v.is_boolean())
  {
    return v.get<bool>() ? "1" : "0";
  }
  if (v.is_number())
  {
    return v.dump();
  }
  if (v.is_array())
  {
    std::string s;
    for (const auto& x : v)
    {
      if (!x.is_number())
      {
        throw UsageError(where + ": an array value must hold numbers only");
      }
      s += (s.empty() ? "" : ",") + x.dump();
    }
    return s;
  }
  throw UsageError(where + ": a value must be a string, a number, a boolean, an array of numbers or null");
}

std::vector<Row> ReadJSONRows(const std::string& text, const std::string& where)
{
  nlohmann::json j;
  try
  {
    j = nlohmann::json::parse(text);
  }
  catch (const nlohmann::json::exception& e)
  {
    std::string what = e.what();
    const auto colon = what.find("] ");
    throw UsageError(where + " is not valid JSON (" +
      (colon == std::string::npos ? what : what.substr(colon + 2)) + ")");
  }
  if (j.is_object())
  {
    if (!j.contains("studies") || j.size() != 1)
    {
      throw UsageError(where + ": a JSON manifest is an array of studies or an object with the "
                               "one key \"studies\"");
    }
    j = j["studies"];
  }
  if (!j.is_array())
  {
    throw UsageError(where + ": the studies must be a JSON array of objects");
  }
  if (j.empty())
  {
    throw UsageError(where + " lists no study");
  }
  std::vector<Row> out;
  int index = 0;
  for (const auto& s : j)
  {
    ++index;
    const std::string at = where + ": study " + std::to_string(index);
    if (!s.is_object())
    {
      throw UsageError(at + " is not a JSON object");
    }
    if (!s.contains("id"))
    {
      throw UsageError(at + " has no \"id\"");
    }
    Row row;
    row.Line = index;
    for (const auto& kv : s.items())
    {
      if (kv.key() == "id" && !(kv.value().is_string() || kv.value().is_number_integer()))
      {
        throw UsageError(at + ": \"id\" must be a string");
      }
      row.Cells.emplace_back(kv.key(), JsonText(kv.value(), at + " (\"" + kv.key() + "\")"));
    }
    out.push_back(std::move(row));
  }
  return out;
}

bool FlagValue(const std::string& value, bool* on)
{
  const std::string v = Lower(value);
  if (v == "1" || v == "true" || v == "yes" || v == "on")
  {
    *on = true;
    return true;
  }
  if (v == "0" || v == "false" || v == "no" || v == "off")
  {
    *on = false;
    return true;
  }
  return false;
}

bool ValidId(const std::string& id)
{
  if (id.empty() || id.size() > 128 || id[0] == '.' || id[0] == '-')
  {
    return false;
  }
  return std::all_of(id.begin(), id.end(), [](unsigned char c) {
    return std::isalnum(c) || c == '.' || c == '_' || c == '-';
  });
}

std::string ColumnList(const Arguments& map)
{
  std::string s = "id";
  for (const std::string& n : map.Names())
  {
    if (!kBatchOwned.count(n))
    {
      s += ", " + n;
    }
  }
  return s;
}
}

bool IsStudyInputOption(const std::string& name)
{
  return kPathOptions.count(name) > 0 || name == "series";
}

std::vector<BatchStudy> ReadBatchManifest(const std::string& path,
  const std::vector<std::pair<std::string, std::string>>& defaults)
{
  const std::string where = "manifest '" + path + "'";
  std::error_code ec;
  if (!fs::exists(path, ec))
  {
    throw UsageError(where + " does not exist");
  }
  if (fs::is_directory(path, ec))
  {
    throw UsageError(where + " is a folder, not a CSV or JSON file");
  }
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  if (!in.good() && !in.eof())
  {
    throw UsageError(where + " cannot be read");
  }
  const std::string text = buffer.str();
  if (Trim(text).empty())
  {
    throw UsageError(where + " is empty");
  }
  const std::string lower = Lower(path);
  const bool json = (lower.size() >= 5 && lower.compare(lower.size() - 5, 5, ".json") == 0) ||
    (!(lower.size() >= 4 && lower.compare(lower.size() - 4, 4, ".csv") == 0) &&
      (Trim(text)[0] == '[' || Trim(text)[0] == '{'));
  std::vector<std::string> columns;
  const std::vector<Row> rows = json ? ReadJSONRows(text, where) : ReadCSVRows(text, where, &columns);
  const Arguments map = MapArguments();
  const std::vector<std::string> names = map.Names();
  auto checkColumn = [&](const std::string& column) {
    if (column != "id" &&
      (kBatchOwned.count(column) || std::find(names.begin(), names.end(), column) == names.end()))
    {
      throw UsageError(where + ": unknown column '" + column + "' (the columns are " +
        ColumnList(map) + ")");
    }
  };
  for (const std::string& c : columns)
  {
    checkColumn(c);
  }
  if (rows.empty())
  {
    throw UsageError(where + " lists no study");
  }

  const fs::path base = fs::absolute(fs::path(path), ec).parent_path();
  std::vector<BatchStudy> studies;
  std::map<std::string, int> lineOfId;
  for (const Row& row : rows)
  {
    const std::string at = where + (json ? ": study " : ": line ") + std::to_string(row.Line);
    BatchStudy study;
    study.Line = row.Line;
    std::set<std::string> given;
    for (const auto& cell : row.Cells)
    {
      const std::string& column = cell.first;
      const std::string& value = cell.second;
      if (column == "id")
      {
        study.Id = value;
        continue;
      }
      checkColumn(column);
      if (value.empty())
      {
        continue;
      }
      given.insert(column);
      if (map.IsFlagOption(column))
      {
        bool on = false;
        if (!FlagValue(value, &on))
        {
          throw UsageError(at + ": column '" + column + "' is a flag: 1/0, true/false or yes/no, got '" +
            value + "'");
        }
        if (on)
        {
          study.MapArgs.push_back("--" + column);
        }
        continue;
      }
      std::string v = value;
      if (kPathOptions.count(column) && fs::path(v).is_relative())
      {
        v = (base / v).lexically_normal().string();
      }
      study.MapArgs.push_back("--" + column);
      study.MapArgs.push_back(v);
    }
    if (study.Id.empty())
    {
      throw UsageError(at + ": the study has no id");
    }
    if (!ValidId(study.Id) || kReservedIds.count(study.Id))
    {
      throw UsageError(at + ": invalid id '" + study.Id +
        "' (letters, digits, '.', '_' and '-', not starting with '.' or '-', at most 128 "
        "characters; not summary.csv or summary.json)");
    }
    const auto dup = lineOfId.find(study.Id);
    if (dup != lineOfId.end())
    {
      throw UsageError(where + ": duplicate id '" + study.Id + "' (" + (json ? "studies " : "lines ") +
        std::to_string(dup->second) + " and " + std::to_string(row.Line) + ")");
    }
    lineOfId[study.Id] = row.Line;
    for (const auto& d : defaults)
    {
      if (given.count(d.first))
      {
        continue;
      }
      study.MapArgs.push_back("--" + d.first);
      if (!map.IsFlagOption(d.first))
      {
        study.MapArgs.push_back(d.second);
      }
    }
    // The study's command line, checked as `tubemap map` checks it (a placeholder --out).
    Arguments check = MapArguments();
    std::vector<std::string> words = study.MapArgs;
    words.insert(words.end(), { "--out", "study" });
    try
    {
      check.Parse(words);
      CheckMapCommandLine(check);
    }
    catch (const UsageError& e)
    {
      throw UsageError(at + " (study '" + study.Id + "'): " + e.what());
    }
    studies.push_back(std::move(study));
  }
  return studies;
}
}
}
