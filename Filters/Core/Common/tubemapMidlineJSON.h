// SPDX-License-Identifier: BSD-3-Clause
// Reader and writer for the GCA midline format (GCA-Models, e.g. large_intestine_path.json):
//   {"n": 1375, "points": [[x,y,z], ...], "tangents": [[...], ...], "normals": [[...], ...]}
//
// The JSON grammar (RFC 8259) is nlohmann-json's, driven through its SAX interface (no document
// tree: memory follows the points); the midline's structure is checked on its events. Fuzzed
// (Testing/Fuzz/FuzzMidlineJSON.cxx): it never reads outside [data, data + size), does not need
// a terminating NUL, limits nesting to MidlineJSONMaxDepth, and reports every problem as
// tubemap::Error with the byte offset and line:column, e.g. "midline JSON: line 3, column 14
// (offset 40): entry 2 of "points" has 2 numbers; 3 are needed".
//
// Accepted document: one JSON object (surrounding whitespace and a leading UTF-8 byte order
// mark allowed, nothing else) with
//   - "points" (required): an array of arrays of exactly 3 finite numbers;
//   - "n" (optional): a non-negative integer that must equal the number of points;
//   - "tangents", "normals" (optional): like "points", with the same count (null = absent);
//   - any other key: any valid JSON value, ignored (forward compatibility).
// Refused: duplicate keys (of the document object), wrong types, n mismatch, numbers that do
// not fit a double (1e999, 1e-400) or are not JSON numbers (NaN, Infinity, 01, 1., .5, +1),
// invalid escapes, control characters or ill-formed UTF-8 in strings, truncated text, trailing
// garbage, nesting deeper than the limit.
#ifndef tubemapMidlineJSON_h
#define tubemapMidlineJSON_h

#include "tubemapTypes.h"

#include <cstddef>
#include <string>

namespace tubemap
{
struct Midline
{
  Polyline3 Points;
  Polyline3 Tangents; // empty when absent
  Polyline3 Normals;  // empty when absent
};

constexpr int MidlineJSONMaxDepth = 64;

Midline ParseMidlineJSON(const char* data, std::size_t size);
Midline ParseMidlineJSON(const std::string& text);

// Reads and parses a file. Throws tubemap::Error when it cannot be opened or read, is larger
// than 1 GiB, or does not parse.
Midline ReadMidlineJSON(const std::string& path);

// Writes the format above (with "n"; tangents and normals only when non-empty), numbers in
// the shortest form that reads back to the same double, so Parse(Write(m)) == m exactly.
// Throws tubemap::Error for a non-finite value or tangents/normals whose count differs from
// the points'.
std::string WriteMidlineJSON(const Midline& midline);
void WriteMidlineJSONFile(const Midline& midline, const std::string& path);
}

#endif
