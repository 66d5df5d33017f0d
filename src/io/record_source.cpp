#include "io/record_source.hpp"

#include <fmt/format.h>

namespace rotconv::io {

std::string SourcePlace::text() const {
  if (argument > 0) return fmt::format("argument {}", argument);
  if (column > 0) return fmt::format("line {}, column {}", line, column);
  if (field > 0) return fmt::format("line {}, field {}", line, field);
  return fmt::format("line {}", line);
}

std::unique_ptr<RecordSource> make_record_source(InputFormat format, InputBuffer in, long lines_before,
                                                 const SourceOptions& options) {
  switch (format) {
    case InputFormat::Text: return make_text_source(std::move(in), lines_before, options);
    case InputFormat::Json: return make_json_source(std::move(in), lines_before, options);
  }
  return nullptr;
}

}  // namespace rotconv::io
