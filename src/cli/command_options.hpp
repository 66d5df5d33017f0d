// Each command's own options, beside the shared ones: as written (the ...Options parts of
// Options, which the option table binds) and validated (the ...Config parts of Config, which the
// command's configure fills and its run reads). Options and Config are the shared values plus
// these parts (cli/option_groups.hpp, cli/config.hpp); a command with options of its own adds
// its pair here.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/identify.hpp"
#include "core/interpolation.hpp"
#include "core/form.hpp"
#include "core/vector.hpp"

namespace rotconv::cli {

// interp and resample: the curve and where to sample it (build_sequence, cli/option_groups.hpp).
struct SequenceOptions {
  std::string method, at, times, steps, count, fps, dt, key_fps, time_unit, max_samples, start_frame;
  bool long_way = false, clamp = false;
};

// resample's limit of samples between two keys unless --max-samples is given (CLI.md, "Times").
inline constexpr long kDefaultMaxSamples = 100'000'000;

struct SequenceConfig {
  core::Method method = core::Method::Slerp;
  bool long_way = false;
  enum class Sampling { None, Steps, At, Fps, Dt, Count, Times } sampling = Sampling::None;
  long steps = 0;              // --steps, --count
  double step = 0;             // --fps (as a rate) or --dt
  std::string step_text;       // --fps or --dt as written
  std::vector<double> at;      // --at, --times
  std::vector<std::string> at_text;  // --times as written, item by item
  bool clamp = false;
  // resample --key-fps: the keys' times are frame numbers at this rate (0: times in seconds),
  // as written in key_fps_text.
  double key_fps = 0;
  std::string key_fps_text;
  // resample --start-frame (with --key-fps and --fps): the first output frame's number, as
  // written (empty: the first key's frame number).
  double start_frame = 0;
  std::string start_frame_text;
  // resample --time-unit: the keys' times count 10^-time_exponent seconds (s 0, ms 3, us 6,
  // ns 9); time_unit_given: said on the command line (the sample guard's hint is for when not).
  int time_exponent = 0;
  bool time_unit_given = false;
  // resample --max-samples: the most samples one segment (key to key) may get before the run is
  // refused (resample.cpp's SampleGuard).
  long max_samples = kDefaultMaxSamples;

  // Not an option: the most samples interp and resample write (negative: no limit). The fuzz
  // targets set it, so that an input asking for 10^12 samples does not look like a hang.
  long sample_limit = -1;
};

// compose: the fixed rotations on either side of each record's product, and the running product.
struct ComposeOptions {
  std::string left, right;
  bool left_given = false, right_given = false;  // (an empty value is not no value)
  bool running = false;
};
struct ComposeConfig {
  std::optional<core::Rotation> left, right;  // --left, --right
  bool running = false;                       // --running
};

// apply: the vector (else each record's) and whether it is a direction (no translation).
struct ApplyOptions {
  std::string vector;
  bool direction = false;
};
struct ApplyConfig {
  std::optional<core::Vec3> vector;  // --vector
  bool direction = false;            // --direction
};

// diff: the rotation between consecutive records rather than each record's two.
struct DiffOptions {
  bool consecutive = false;
};
struct DiffConfig {
  bool consecutive = false;  // --consecutive
};

// random: how many rotations, from which seed.
struct RandomOptions {
  std::string count_n, seed;
};
struct RandomConfig {
  std::uint64_t count = 1;  // -n
  std::uint64_t seed = 0;   // --seed
  bool seeded = false;
};

// identify: the known rotation's form (-k) and the family of the unknown numbers (its -f,
// read by its configure); whether to try the 48 frames; the largest worst error (radians) of a
// reading that explains the data.
struct IdentifyOptions {
  std::string known;
  bool frames = false;
};
struct IdentifyConfig {
  core::Family family = core::Family::Euler;
  bool frames = false;
  double fit_tolerance = core::kIdentifyDefaultTolerance;
};

}  // namespace rotconv::cli
