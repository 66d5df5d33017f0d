// YAML documents on any bytes: cut at their --- lines (io::YamlDocuments), each converted to JSON
// (io::yaml_to_json), checking what must hold: a converted document is valid JSON (nlohmann's
// parser), its marks lie within it in increasing order with places from line 1 and column 1; a
// problem has a message; nothing crashes or loops, however deep or strange the YAML.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "io/yaml_document.hpp"

using namespace rotconv;

namespace {

void check(const io::YamlDocuments::Document& d) {
  io::YamlJson out;
  io::YamlProblem problem;
  if (!io::yaml_to_json(d.text, out, problem)) {
    if (problem.message.empty() || problem.place.line < 1 || problem.place.column < 1) std::abort();
    return;
  }
  if (out.empty) return;
  if (!nlohmann::json::accept(out.text)) std::abort();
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
