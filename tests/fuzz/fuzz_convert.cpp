// The whole convert pipeline over every input form: the first bytes choose the form, the output
// forms, the format and a few options; the rest is the input file.
#include <cstdint>
#include <string>
#include <vector>

#include "core/form.hpp"
#include "fuzz_support.hpp"

using namespace rotconv;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 4) return 0;
  static const std::vector<std::string> spellings = core::form_spellings();
  cli::Config c;
  c.from = *core::parse_form(spellings[data[0] % spellings.size()]);
  if (data[1] & 1) c.to.push_back({cli::OutputItem::Kind::Form, *core::parse_form(spellings[(data[1] >> 1) % spellings.size()])});
  if (data[1] & 0x80) c.to.push_back({cli::OutputItem::Kind::Form, *core::parse_form("euler:ZYX")});
  const io::Format formats[] = {io::Format::Text, io::Format::Pretty, io::Format::Csv, io::Format::Json, io::Format::Jsonl};
  c.format = formats[data[2] % 5];
  c.unwrap = data[2] & 0x08;
  c.keep_going = data[2] & 0x10;
  c.policy.strict = data[2] & 0x20;
  c.policy.orthonormalize = data[2] & 0x40;
  c.policy.unit = data[2] & 0x80 ? core::AngleUnit::Radians : core::AngleUnit::Degrees;
  c.number.precision = 1 + data[3] % 17;
  c.number.lossless = data[3] & 0x80;
  if (data[3] & 0x40) c.cols = "2-" + std::to_string(1 + c.from.size());
  if (data[3] & 0x20) c.quiet = true;
  const io::Delimiter delimiters[] = {io::Delimiter::Auto, io::Delimiter::Comma, io::Delimiter::Semicolon,
                                      io::Delimiter::Tab, io::Delimiter::Space, io::Delimiter::Any};
  c.delimiter = delimiters[(data[0] / spellings.size()) % 6];
  fuzz::run(c, data + 4, size - 4);
  return 0;
}
