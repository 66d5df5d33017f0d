// random: -n N rotations drawn uniformly on SO(3) (the Haar measure; Shoemake's method, Graphics
// Gems III), from xoshiro256** seeded through SplitMix64 (core/random.hpp): --seed S gives the
// same rotations on every machine and build. Without --seed the seed is drawn from the system
// (std::random_device and the clock) and said on standard error, so a run can be repeated.
#include <chrono>
#include <random>

#include <fmt/format.h>

#include "cli/command.hpp"
#include "cli/emitter.hpp"
#include "core/random.hpp"

namespace rotconv::cli {

namespace {

// The most rotations -n asks for: far more than anyone waits for.
constexpr std::uint64_t kMostRotations = 1'000'000'000'000ULL;

int run_random(const Config& c, int, io::Output& out, Diagnostics& diag) {
  Emitter emitter(c, out, diag, c.to, io::IndexKind::None);
  emitter.set_field_names({});
  std::uint64_t seed = c.seed;
  if (!c.seeded) {
    std::random_device device;
    seed = (static_cast<std::uint64_t>(device()) << 32) ^ device() ^
           static_cast<std::uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count());
    diag.note("random", fmt::format("--seed {}", seed));
  }
  core::Xoshiro256StarStar generator(seed);
  for (std::uint64_t k = 0; k < c.count && !out.failed(); ++k) {
    const core::Rotation rotation = core::Rotation::from_quaternion(core::random_rotation(generator));
    const auto e = emitter.emit({.rotation = rotation});
    if (e == Emitter::Emitted::Refused) {
      diag.error(fmt::format("rotation {}", k + 1), emitter.refusal());
      if (!c.keep_going) break;
    }
    if (e == Emitter::Emitted::GimbalLock) emitter.warn(fmt::format("rotation {}", k + 1));
  }
  emitter.finish();
  return conclude(out, diag, 0);
}


std::optional<std::string> configure_random(const Options& raw, Config& c) {
  if (!c.positional.empty())
    return "random reads no records: -n N says how many rotations to draw";
  c.from = *core::parse_form("quat");
  c.count = 1;
  if (!raw.count_n.empty())
    if (auto err = whole_u64("-n", raw.count_n, 0, kMostRotations, c.count)) return err;
  if (!raw.seed.empty()) {
    if (auto err = whole_u64("--seed", raw.seed, 0, UINT64_MAX, c.seed)) return err;
    c.seeded = true;
  }
  return std::nullopt;
}

}  // namespace

const CommandSpec kRandomCommand = {
    .name = "random",
    .id = Command::Random,
    .summary = "rotations drawn uniformly (-n N, --seed S)",
    .description = "Draw rotations uniformly at random (Haar measure; Shoemake's method), reproducibly with --seed",
    .usage = "[-n N] [--seed S] [-t FORM[,FORM...]] [options]",
    .configure = configure_random,
    .run = run_random,
    .reads_form = false,
};

}  // namespace rotconv::cli
