# Writes tubemap/arraynames.py from Filters/Core/Common/tubemapArrayNames.h, so Python scripts
# use the same array names as the C++ filters without repeating them.
file(STRINGS "${INPUT}" _lines REGEX "constexpr const char\\* [A-Za-z0-9_]+ = \"[^\"]*\";")
set(_text "\"\"\"Array and field-data names used by TubeMap (generated from tubemapArrayNames.h).\"\"\"\n")
foreach(_line IN LISTS _lines)
  string(REGEX REPLACE ".*constexpr const char\\* ([A-Za-z0-9_]+) = \"([^\"]*)\";.*" "\\1 = \"\\2\"" _py "${_line}")
  string(APPEND _text "${_py}\n")
endforeach()
file(WRITE "${OUTPUT}" "${_text}")
