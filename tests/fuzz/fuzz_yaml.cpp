// YAML documents on any bytes: cut at their --- lines (io::YamlDocuments), each converted to JSON
// (io::yaml_to_json), checking what must hold: a converted document is valid JSON (nlohmann's
// parser, exponents aside), its marks lie within it in increasing order with places from line 1 and column 1; a
// problem has a message; nothing crashes or loops, however deep or strange the YAML.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "io/yaml_document.hpp"

using namespace rotconv;

namespace {

// The JSON with every exponent outside strings made 0: numbers beyond the doubles are valid
// JSON that nlohmann's parser refuses (the walk says "out of range" of them).
std::string small_exponents(std::string_view json) {
  std::string out;
  bool in_string = false;
  for (std::size_t i = 0; i < json.size(); ++i) {
    const char c = json[i];
    out += c;
    if (in_string) {
      if (c == '\\' && i + 1 < json.size()) out += json[++i];
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if ((c == 'e' || c == 'E') && i > 0 && ((json[i - 1] >= '0' && json[i - 1] <= '9') || json[i - 1] == '.')) {
      if (i + 1 < json.size() && (json[i + 1] == '-' || json[i + 1] == '+')) out += json[++i];
      while (i + 1 < json.size() && json[i + 1] >= '0' && json[i + 1] <= '9') ++i;
      out += '0';
    }
  }
  return out;
}

void check(const io::YamlDocuments::Document& d) {
  io::YamlJson out;
  io::YamlProblem problem;
  if (!io::yaml_to_json(d.text, out, problem)) {
    if (problem.message.empty() || problem.place.line < 1 || problem.place.column < 1) std::abort();
    return;
  }
  if (out.empty) return;
  if (!nlohmann::json::accept(small_exponents(out.text))) std::abort();
  std::size_t last = 0;
  for (const auto& m : out.marks) {
    if (m.offset < last || m.offset >= out.text.size() || m.place.line < 1 || m.place.column < 1) std::abort();
    last = m.offset;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  io::YamlDocuments docs;
  io::YamlDocuments::Document d;
  long number = 0;
  for (std::size_t at = 0; at <= text.size();) {
    const std::size_t end = std::min(text.find('\n', at), text.size());
    if (docs.line(text.substr(at, end - at), ++number, d)) check(d);
    at = end + 1;
  }
  if (docs.finish(d)) check(d);
  return 0;
}
