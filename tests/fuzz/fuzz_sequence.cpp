// interp and resample on fuzzed keys: the first bytes choose the command, the form, the method
// and the sampling; the rest is the key file.
#include <cstdint>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "core/form.hpp"
#include "core/interpolation.hpp"
#include "fuzz_support.hpp"

using namespace rotconv;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 4) return 0;
  static const std::vector<std::string> spellings = core::form_spellings();
  cli::Config c;
  c.command = data[0] & 1 ? cli::Command::Resample : cli::Command::Interp;
  c.from = *core::parse_form(spellings[(data[0] >> 1) % spellings.size()]);
  const core::Method methods[] = {core::Method::Slerp,  core::Method::Nlerp,          core::Method::Squad,
                                  core::Method::Bezier, core::Method::Cubic,          core::Method::CubicSymmetric,
                                  core::Method::ChannelsLinear, core::Method::ChannelsCubic};
  c.method = methods[data[1] % 8];
  // As build_sequence validates: the channel methods take an Euler input and no --long-way.
  if (core::channels(c.method) && c.from.kind != core::FormKind::Euler) c.method = core::Method::Cubic;
  c.long_way = !core::channels(c.method) && (data[1] & 0x08);
  c.unwrap = !(data[1] & 0x10);
  c.keep_going = data[1] & 0x20;
  c.clamp = data[1] & 0x40;
  c.format = data[1] & 0x80 ? io::Format::Json : io::Format::Text;
  if (data[2] & 1) c.to.push_back({cli::OutputItem::Kind::Form, *core::parse_form(spellings[(data[2] >> 1) % spellings.size()])});
  c.sample_limit = 2000;
  const double value = 0.25 + data[3];
  if (c.command == cli::Command::Interp) {
    c.sampling = data[3] & 1 ? cli::Config::Sampling::Steps : cli::Config::Sampling::At;
    c.steps = 2 + data[3] % 50;
    c.at = {0, 0.5, 1, 0.125};
  } else {
    const cli::Config::Sampling modes[] = {cli::Config::Sampling::Fps, cli::Config::Sampling::Dt,
                                           cli::Config::Sampling::Count, cli::Config::Sampling::Times};
    c.sampling = modes[data[3] % 4];
    c.step = c.sampling == cli::Config::Sampling::Dt ? 1 / value : value;
    c.steps = 2 + data[3] % 50;
    c.at = {-1, 0, 0.5, 1e6, 3};
    c.at_text = {"-1", "0", "0.5", "1e6", "3"};
    if (data[3] & 0x80) c.step_text = fmt::format("{}", c.step);  // the exact grid (else doubles)
    if (data[3] & 0x40) {  // --key-fps 24 (with the exact grid, exactly)
      c.key_fps = 24;
      c.key_fps_text = "24";
    } else {  // --time-unit s, ms, us or ns
      c.time_exponent = 3 * ((data[2] >> 6) & 3);
    }
    if (data[2] & 0x20) c.max_samples = 100;  // the sample guard within reach of short inputs
  }
  fuzz::run(c, data + 4, size - 4);
  return 0;
}
