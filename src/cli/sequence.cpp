#include "cli/sequence.hpp"

#include "cli/command.hpp"
#include "cli/records.hpp"
#include "io/number.hpp"

namespace rotconv::cli {

const char* const kCubicUnsolved =
    "the cubic spline has no solution for these keys (its key rates do not settle: large rotations between keys "
    "whose time steps differ greatly); slerp, squad or bezier interpolate them";

const char* const kChannelsNotFinite =
    "the channels' values here are not finite numbers (the spline through these keys goes beyond the largest "
    "double)";

bool enough_keys(const Config& c, Diagnostics& diag, std::string_view command, std::size_t keys) {
  if (keys >= 2) return true;
  const std::string where = !c.positional.empty() ? fmt::format("argument {}", c.positional.size())
                            : !c.input.empty() && c.input != "-" ? c.input : std::string("standard input");
  diag.error(where, fmt::format("{} needs at least 2 keys, found {}", command, keys));
  return false;
}

void warn_half_turn(const Config& c, Diagnostics& diag, const std::string& where, const std::string& previous) {
  diag.warning(where,
               fmt::format("this key and the one before it ({}) are exactly a half turn apart (q . q_prev = 0): "
                           "neither way round is {}, and the way taken is that of the keys' own signs",
                           previous, c.long_way ? "longer" : "shorter"),
               "half-turn");
}

std::string SampleWriter::where(double index, std::string_view index_text) const {
  return index_text.empty() ? fmt::format("sample {} ({} {})", written_, index_name_, io::number_string(index, c_.number))
                            : fmt::format("sample {} ({} {})", written_, index_name_, index_text);
}

bool SampleWriter::write(const core::Rotation& rotation, double index, std::string_view index_text,
                         const double* as_read, const core::Rates* rates) {
  if (full()) {
    stopped_ = true;
    return false;
  }
  ++written_;
  const auto e = emitter_.emit(
      {.rotation = rotation, .index = index, .index_text = index_text, .as_read = as_read, .rates = rates});
  if (e != Emitter::Emitted::Written) {
    const std::string at = where(index, index_text);
    if (e == Emitter::Emitted::GimbalLock) emitter_.warn(at);
    if (e == Emitter::Emitted::Refused) {
      diag_.error(at, emitter_.refusal());
      if (!c_.keep_going) stopped_ = true;
    }
  }
  if (out_.failed()) stopped_ = true;
  return !stopped_;
}

std::optional<core::Rotation> SampleWriter::decode_channels(const core::Angles3& values) const {
  auto r = decode_orientation(c_, values.data(), c_.policy);
  if (!r) return std::nullopt;
  return *r;
}

}  // namespace rotconv::cli
