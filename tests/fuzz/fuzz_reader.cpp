// The record reader: splitting lines into fields, the fast path for plain numbers, and the
// number parser, on any bytes. Beyond "no crash", it checks what must hold: every field lies
// within the line (or the scratch buffer), and the fast path agrees with the general one.
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "io/number.hpp"
#include "io/tokenizer.hpp"

using namespace rotconv::io;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view line(reinterpret_cast<const char*>(data), size);
  std::vector<Field> fields;
  std::string scratch;
  (void)detect_delimiter(line);
  for (int mode = 0; mode < 6; ++mode) {
    // The mixture on the command line (csv false) and in files, then each one-separator mode.
    static const Delimiter kModes[] = {Delimiter::Any, Delimiter::Any, Delimiter::Comma, Delimiter::Semicolon,
                                       Delimiter::Tab, Delimiter::Space};
    const bool csv = mode != 0;
    const Delimiter d = kModes[mode];
    const TokenizeResult r = tokenize(line, fields, scratch, csv, d);
    if (!r.ok) continue;
    for (const Field& f : fields) {
      const bool in_line = f.text.data() >= line.data() && f.text.data() + f.text.size() <= line.data() + line.size();
      const bool in_scratch = f.text.data() >= scratch.data() && f.text.data() + f.text.size() <= scratch.data() + scratch.size();
      if (!in_line && !in_scratch && !f.text.empty()) std::abort();
      double a = 0;
      (void)parse_number(f.text, a);
    }
    // The fast path takes a line only if the general path reads the same numbers from it.
    if (csv)
      for (int n = 1; n <= 16; ++n) {
        double v[16];
        if (!simple_numbers(line, n, v, d)) continue;
        if (fields.size() != static_cast<std::size_t>(n)) std::abort();
        for (int k = 0; k < n; ++k) {
          double w;
          if (parse_number(fields[static_cast<std::size_t>(k)].text, w) != NumberError::None) std::abort();
          if (std::memcmp(&w, &v[k], sizeof w) != 0) std::abort();
        }
      }
  }
  return 0;
}
