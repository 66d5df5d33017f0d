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

// A stream of YAML documents cut at their `---` lines, a line at a time (as ros2 topic echo
// prints messages, each followed by `---`), so that a document is read as soon as its end is
// seen and a bad one can be skipped to the next `---`. A line that is `---`, alone or followed by
// white space and more (`--- # comment`, `--- {w: 1}`), starts a document (what follows it on
// the line is the document's first text); a line `...` ends one (the lines after it, up to the
// next `---`, are directives or comments, and are dropped); every other line belongs to the
// document being read.
class YamlDocuments {
 public:
  struct Document {
    std::string text;
    long first_line = 1;  // the input line of the text's line 1
    long first_column = 1;  // the column of its first byte on that line (after "--- ")
  };

  // The next line of the input (without its line end), its number. True: `done` holds the
  // document that the line ended (then the line itself is the next one's start).
  bool line(std::string_view text, long number, Document& done);
  // At the end of the input: the last document, if any text was read.
  bool finish(Document& done);
  // The bytes of the document being read (for the input's size limit).
  std::size_t pending() const { return current_.text.size(); }

 private:
  Document current_;
  bool started_ = false;  // current_ has a line (or a `---` started it)
  bool ended_ = false;    // a `...` line ended it: drop lines until the next `---`
};

}  // namespace rotconv::io
