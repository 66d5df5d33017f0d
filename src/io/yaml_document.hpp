// One YAML document as the JSON text that the JSON input's walk reads (shared/CLI.md, "More of
// what people paste": YAML documents are records read by the JSON input's rules), with where in
// the YAML each of its values was, so that a message about a value names the YAML's line and
// column, not the JSON's.
//
// Read by yaml-cpp's event parser (no node tree): mappings become objects, sequences arrays,
// plain scalars are resolved by the YAML 1.2 core schema (null, true/false, decimal integers and
// floats: numbers, written in JSON's grammar, "+1" as 1, ".5" as 0.5, "1." as 1.0; .inf and
// .nan stay text, as a string: a number must be finite), quoted scalars are strings. Aliases,
// and mapping keys that are not scalars, are problems (no ROS message has them).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace rotconv::io {

struct YamlPlace {
  long line = 1;    // 1-based, within the document's text
  long column = 1;  // 1-based, in bytes
};

struct YamlJson {
  bool empty = true;  // the document holds nothing (comments, blank lines): no record
  std::string text;   // one JSON value, on one line
  // Where each value and key of `text` starts (in increasing order of offset), and where in the
  // YAML it was.
  struct Mark {
    std::size_t offset;
    YamlPlace place;
  };
  std::vector<Mark> marks;

  // The YAML place of the value or key at or before a JSON offset.
  YamlPlace place_of(std::size_t offset) const;
};

struct YamlProblem {
  std::string message;  // what is wrong ("illegal map value", "an alias (*a): rotconv reads no aliases")
  YamlPlace place;
};

// The document's JSON, or false with `problem` set.
bool yaml_to_json(std::string_view document, YamlJson& out, YamlProblem& problem);

}  // namespace rotconv::io
