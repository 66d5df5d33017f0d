#include "cli/option_groups.hpp"

#include <fmt/format.h>

#include <cmath>

#include "cli/command.hpp"
#include "cli/diagnostics.hpp"
#include "cli/records.hpp"
#include "core/form.hpp"
#include "io/number.hpp"
#include "io/tokenizer.hpp"

namespace rotconv::cli {

namespace {

// The words an option takes, each with its value: one table per option, from which both the
// parsing and the message that lists the choices come. (CLI11's CheckedTransformer does the same
// but words its message its own way, prefixed "--format: ", and the messages are part of the
// contract.) Synonyms are not listed in the message.
template <class T>
struct Choice {
  const char* word;
  T value;
  bool listed = true;
  const char* about = "";  // what it means, for completions
};

constexpr Choice<io::Format> kFormats[] = {{"text", io::Format::Text},
                                           {"pretty", io::Format::Pretty},
                                           {"csv", io::Format::Csv},
                                           {"json", io::Format::Json},
                                           {"jsonl", io::Format::Jsonl}};
constexpr Choice<core::AngleUnit> kUnits[] = {{"deg", core::AngleUnit::Degrees},
                                              {"rad", core::AngleUnit::Radians},
                                              {"degrees", core::AngleUnit::Degrees, false},
                                              {"radians", core::AngleUnit::Radians, false}};
constexpr Choice<io::Delimiter> kDelimiters[] = {{"auto", io::Delimiter::Auto},   {"comma", io::Delimiter::Comma},
                                                 {"semicolon", io::Delimiter::Semicolon}, {"tab", io::Delimiter::Tab},
                                                 {"space", io::Delimiter::Space}, {"any", io::Delimiter::Any}};
constexpr Choice<Config::InputFormat> kInputFormats[] = {
    {"auto", Config::InputFormat::Auto}, {"text", Config::InputFormat::Text}, {"json", Config::InputFormat::Json}};
constexpr Choice<core::Method> kMethods[] = {
    {"slerp", core::Method::Slerp, true, "great arc, constant angular speed (default)"},
    {"nlerp", core::Method::Nlerp, true, "normalized linear"},
    {"squad", core::Method::Squad, true, "Shoemake's spherical quadrangle"},
    {"bezier", core::Method::Bezier, true, "Shoemake's quaternion Bezier curves"},
    {"cubic", core::Method::Cubic, true, "C2 rotation spline, as scipy RotationSpline"},
    {"cubic:symmetric", core::Method::CubicSymmetric, true, "C2 rotation spline, symmetric under reversal"},
    {"channels:linear", core::Method::ChannelsLinear, true, "each Euler angle linearly, as a number"},
    {"channels:cubic", core::Method::ChannelsCubic, true, "each Euler angle by a natural cubic spline"}};
// --time-unit: the power of ten of a second that the keys' times count.
constexpr Choice<int> kTimeUnits[] = {
    {"s", 0, true, "seconds (default)"}, {"ms", 3, true, "milliseconds"}, {"us", 6, true, "microseconds"},
    {"ns", 9, true, "nanoseconds"}};

// The listed words of a table (for completions).
template <auto& Table>
std::span<const Word> listed_words() {
  static const std::vector<Word> words = [] {
    std::vector<Word> w;
    for (const auto& c : Table)
      if (c.listed) w.push_back({c.word, c.about});
    return w;
  }();
  return words;
}

// The value of `text` in the table, or the message "NAME TEXT: expected a, b or c" (TEXT
// quoted where it needs to be, given `quote`).
template <class T, std::size_t N>
std::optional<std::string> choose(const char* name, const std::string& text, const Choice<T> (&table)[N], T& out,
                                  bool quote = false) {
  for (const Choice<T>& c : table)
    if (text == c.word) {
      out = c.value;
      return std::nullopt;
    }
  // The words as the help lists them, then the other spellings accepted ("expected deg or rad
  // (also degrees, radians)"), so that a message never hides a word that works.
  std::vector<const char*> listed, also;
  for (const Choice<T>& c : table) (c.listed ? listed : also).push_back(c.word);
  std::string words;
  for (std::size_t i = 0; i < listed.size(); ++i)
    words.append(i == 0 ? "" : i + 1 == listed.size() ? " or " : ", ").append(listed[i]);
  for (std::size_t i = 0; i < also.size(); ++i) words.append(i == 0 ? " (also " : ", ").append(also[i]);
  if (!also.empty()) words.append(")");
  return fmt::format("{} {}: expected {}", name, quote ? quote_value(text) : text, words);
}

// The rates' pseudo-forms of -t (interp and resample).
std::optional<OutputItem::Kind> rate_kind(std::string_view name) {
  if (name == "angvel") return OutputItem::Kind::Velocity;
  if (name == "angvel:body") return OutputItem::Kind::BodyVelocity;
  if (name == "angacc") return OutputItem::Kind::Acceleration;
  if (name == "angacc:body") return OutputItem::Kind::BodyAcceleration;
  return std::nullopt;
}

// The largest --steps or --count: far more samples than anyone waits for, well inside a long.
constexpr long kMost = 1'000'000'000'000L;

// A number option: positive (and finite), or a whole number in a range.
std::optional<std::string> positive(const char* name, const std::string& text, double& v) {
  const io::NumberError e = io::parse_number(text, v);
  if (e != io::NumberError::None) return fmt::format("{} {}: {}", name, text, io::describe(e, text));
  if (!(v > 0)) return fmt::format("{} {}: expected a positive number", name, text);
  return std::nullopt;
}


// The comma-separated items of an option's value, each without the white space around it
// ("--at '0.1, 0.2'", "-t 'quat, rpy'").
std::vector<std::string_view> list_items(std::string_view text) {
  std::vector<std::string_view> items;
  for (;;) {
    const std::size_t comma = text.find(',');
    items.push_back(io::trim_blanks(text.substr(0, comma)));
    if (comma == std::string_view::npos) return items;
    text.remove_prefix(comma + 1);
  }
}

// The numbers of a list option (and, given `texts`, each item as written).
std::optional<std::string> number_list(const char* name, const std::string& text, std::vector<double>& out,
                                       std::vector<std::string>* texts = nullptr) {
  for (const std::string_view item : list_items(text)) {
    double v;
    const io::NumberError e = io::parse_number(item, v);
    if (e != io::NumberError::None) return fmt::format("{} {}: {}", name, quote_value(text), io::describe(e, item));
    out.push_back(v);
    if (texts) texts->emplace_back(item);
  }
  return std::nullopt;
}

}  // namespace

std::span<const Word> format_words() { return listed_words<kFormats>(); }
std::span<const Word> unit_words() { return listed_words<kUnits>(); }
std::span<const Word> delimiter_words() { return listed_words<kDelimiters>(); }
std::span<const Word> input_format_words() { return listed_words<kInputFormats>(); }
std::span<const Word> method_words() { return listed_words<kMethods>(); }
std::span<const Word> time_unit_words() { return listed_words<kTimeUnits>(); }

std::optional<std::string> whole_u64(const char* name, const std::string& text, std::uint64_t lo, std::uint64_t hi,
                                     std::uint64_t& n) {
  const std::string_view t = io::trim_blanks(text);
  std::uint64_t v = 0;
  bool digits = !t.empty(), fits = true;
  for (const char ch : t) {
    if (ch < '0' || ch > '9') {
      digits = false;
      break;
    }
    const auto d = static_cast<std::uint64_t>(ch - '0');
    if (v > (UINT64_MAX - d) / 10) fits = false;
    if (fits) v = v * 10 + d;
  }
  if (digits && fits && v >= lo && v <= hi) {
    n = v;
    return std::nullopt;
  }
  // A number in another spelling (1e1, +3, 3.0) that would be in range: say how to write it.
  std::string hint;
  double x = 0;
  if (!digits && io::parse_number(t, x) == io::NumberError::None && x == std::floor(x) &&
      x >= static_cast<double>(lo) && x <= static_cast<double>(hi))
    hint = fmt::format(", written in decimal digits alone ({:.0f})", x);
  return fmt::format("{} {}: expected a whole number from {} to {}{}", name, quote_value(text), lo, hi, hint);
}

std::optional<std::string> whole(const char* name, const std::string& text, long lo, long hi, long& n) {
  std::uint64_t v = 0;
  if (auto err = whole_u64(name, text, static_cast<std::uint64_t>(lo), static_cast<std::uint64_t>(hi), v)) return err;
  n = static_cast<long>(v);
  return std::nullopt;
}

namespace {

// --in-frame and --out-frame: both or neither, each a FRAME[/BODY], world and body changing
// hand alike.
std::optional<std::string> build_frames(const Options& raw, Config& c) {
  if (!raw.in_frame_given && !raw.out_frame_given) return std::nullopt;
  if (raw.in_frame.empty() || raw.out_frame.empty())
    return fmt::format("{} needs {} too: the frames the input is written in and those to write it in (a plain FRAME "
                       "is world and body; --in-frame F --out-frame F changes nothing)",
                       raw.in_frame.empty() ? "--out-frame" : "--in-frame",
                       raw.in_frame.empty() ? "--in-frame" : "--out-frame");
  const auto in = core::parse_frame_spec(raw.in_frame);
  if (!in) return "--in-frame " + quote_value(raw.in_frame) + ": " + shown(in.error());
  const auto out = core::parse_frame_spec(raw.out_frame);
  if (!out) return "--out-frame " + quote_value(raw.out_frame) + ": " + shown(out.error());
  const auto change = core::frame_change(*in, *out);
  if (!change)
    return "--in-frame " + quote_value(raw.in_frame) + " --out-frame " + quote_value(raw.out_frame) + ": " +
           shown(change.error());
  c.transform = Transform(*change);
  return std::nullopt;
}

}  // namespace

std::optional<std::string> build_common(const Options& raw, const CommandSpec& spec, Config& c) {
  const bool sequence = spec.sequence;
  if (!raw.threads.empty()) {  // the commands that take -j (option_table.cpp)
    long n = 1;
    if (auto err = whole("--threads", raw.threads, 0, 64, n)) return err;
    c.threads = static_cast<int>(n);
  }
  if (spec.reads_form) {
    if (raw.from.empty()) return "-f/--from is missing: name the input's form, e.g. -f quat or -f euler:ZYX";
    // -f FORM, or -f FORM,FORM,... for the commands that take several rotations a record (each
    // command's configure says how many it takes).
    for (const std::string_view name : raw.from.find(',') == std::string::npos ? std::vector<std::string_view>{raw.from}
                                                                             : list_items(raw.from)) {
      if (name.empty()) return "-f " + quote_value(raw.from) + ": an empty form name";
      auto from = core::parse_form(name);
      if (!from) return "-f " + quote_value(raw.from) + ": " + shown(from.error());
      const core::Role role = c.schema.slots.empty() ? core::Role::Orientation : spec.later_rotations;
      c.schema.slots.push_back({Slot::Kind::Rotation, role, *from});
    }
    c.from = c.schema.slots[0].form;
  }
  for (const CommandSpec::Operand& o : spec.operands) c.schema.slots.push_back({o.kind, o.role, {}});
  if (!raw.to.empty()) {
    for (const std::string_view name : list_items(raw.to)) {
      if (name.empty()) return "-t " + quote_value(raw.to) + ": an empty form name";
      if (name == "angle") {
        c.to.push_back({OutputItem::Kind::Angle, {}});
        continue;
      }
      if (const auto rate = rate_kind(name)) {
        if (!sequence)
          return "-t " + quote_value(raw.to) + ": " + std::string(name) +
                 " is a rate of a sequence's curve: only interp and resample write rates";
        c.to.push_back({*rate, {}});
        continue;
      }
      if (name == "vector") {
        if (!spec.writes_vector)
          return "-t " + quote_value(raw.to) + ": only apply writes a vector (-t vector: the rotated vector)";
        c.to.push_back({OutputItem::Kind::Vector, {}});
        continue;
      }
      auto f = core::parse_form(name);
      if (!f) return "-t " + quote_value(raw.to) + ": " + shown(f.error());
      c.to.push_back({OutputItem::Kind::Form, *f});
    }
  }
  const std::string& f = raw.format;
  if (f.empty()) {
    c.format = c.to.empty() ? spec.bare_format : io::Format::Text;
  } else if (auto err = choose("--format", f, kFormats, c.format)) {
    return err;
  }
  core::AngleUnit in = core::AngleUnit::Degrees, out = core::AngleUnit::Degrees;
  struct UnitOption {
    const char* name;
    const std::string* value;
    core::AngleUnit* in;
    core::AngleUnit* out;
  } units[] = {{"--units", &raw.units, &in, &out}, {"--in-units", &raw.in_units, &in, nullptr},
               {"--out-units", &raw.out_units, nullptr, &out}};
  for (const auto& u : units) {
    if (u.value->empty()) continue;
    core::AngleUnit unit = core::AngleUnit::Degrees;
    if (auto err = choose(u.name, *u.value, kUnits, unit)) return err;
    if (u.in) *u.in = unit;
    if (u.out) *u.out = unit;
  }
  c.policy.unit = in;
  c.out_unit = out;
  if (auto err = build_frames(raw, c)) return err;
  c.policy.strict = raw.strict;
  c.policy.orthonormalize = raw.orthonormalize;
  if (!raw.tolerance.empty())
    if (auto err = positive("--tolerance", raw.tolerance, c.policy.tolerance)) return err;
  if (!raw.precision.empty()) {
    long p = 15;
    if (auto err = whole("--precision", raw.precision, 1, 17, p)) return err;
    c.number.precision = static_cast<int>(p);
  }
  c.number.lossless = raw.lossless;
  c.csv_header = !raw.no_header;
  if (raw.unwrap && raw.no_unwrap) return "--unwrap and --no-unwrap contradict each other";
  c.unwrap = sequence ? !raw.no_unwrap : raw.unwrap;
  c.quiet = raw.quiet;
  c.keep_going = raw.keep_going;
  c.delimiter = io::Delimiter::Auto;
  if (!raw.delimiter.empty())
    if (auto err = choose("--delimiter", raw.delimiter, kDelimiters, c.delimiter, true)) return err;
  c.decimal_comma = raw.decimal_comma;
  if (c.decimal_comma && (c.delimiter == io::Delimiter::Comma || c.delimiter == io::Delimiter::Any))
    return "--delimiter " + quote_value(raw.delimiter) +
           " splits at commas, and with --decimal-comma a comma is a number's decimal point: give semicolon, tab, "
           "space or auto";
  c.input_format = Config::InputFormat::Auto;
  if (!raw.input_format.empty())
    if (auto err = choose("--input-format", raw.input_format, kInputFormats, c.input_format, true)) return err;
  if (c.decimal_comma && c.input_format == Config::InputFormat::Json)
    return "--decimal-comma reads text lines; JSON numbers are written with a decimal point";
  c.input = raw.input;
  c.cols = raw.cols;
  c.time_col = raw.time_col;
  c.weight_col = raw.weight_col;
  // The commands that read one rotation a record (after every other shared option's check).
  if (spec.reads_form && spec.rotations == CommandSpec::Rotations::One &&
      c.schema.slots.size() > spec.operands.size() + 1)
    return fmt::format("-f {}: {} reads one rotation a record: give one form", quote_value(raw.from), spec.name);
  return std::nullopt;
}

void default_output(const CommandSpec& spec, Config& c) {
  if (!c.to.empty() || spec.default_output == CommandSpec::Output::Every) return;
  if (spec.default_output == CommandSpec::Output::Vector)
    c.to.push_back({OutputItem::Kind::Vector, {}});
  else
    c.to.push_back({OutputItem::Kind::Form, c.from});
}

std::optional<std::string> fixed_rotation(const char* name, const std::string& text, const Config& c,
                                          core::Role role, std::optional<core::Rotation>& out) {
  const std::string_view t = io::trim_blanks(text);
  const std::size_t space = t.find_first_of(" \t");
  const std::string example = fmt::format("expected 'FORM NUMBER...', e.g. {} 'euler:ZYX 90 0 0'", name);
  if (t.empty()) return fmt::format("{} {}: {}", name, quote_value(text), example);
  const std::string_view form_text = t.substr(0, space);
  const auto form = core::parse_form(form_text);
  if (!form) return fmt::format("{} {}: {} ({})", name, quote_value(text), shown(form.error()), example);
  std::vector<io::Field> fields;
  std::string scratch;
  io::tokenize(space == std::string_view::npos ? std::string_view{} : t.substr(space), fields, scratch, false);
  if (fields.size() != static_cast<std::size_t>(form->size()))
    return fmt::format("{} {}: {} takes {} numbers, found {} ({})", name, quote_value(text), form->name(), form->size(),
                       fields.size(), example);
  double numbers[16];
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const io::NumberError e = io::parse_number(fields[i].text, numbers[i]);
    if (e != io::NumberError::None)
      return fmt::format("{} {}: {}", name, quote_value(text), io::describe(e, fields[i].text));
  }
  auto r = decode_rotation(c, *form, numbers, c.policy, role);
  if (!r) return fmt::format("{} {}: {}", name, quote_value(text), shown(r.error()));
  out = *r;
  return std::nullopt;
}

std::optional<std::string> vector_option(const char* name, const std::string& text, core::Vec3& out) {
  std::vector<double> v;
  if (auto err = number_list(name, text, v)) return err;
  if (v.size() != 3) return fmt::format("{} {}: expected three numbers X,Y,Z, found {}", name, quote_value(text), v.size());
  for (double x : v)
    if (!std::isfinite(x)) return fmt::format("{} {}: expected finite numbers", name, quote_value(text));
  out = {v[0], v[1], v[2]};
  return std::nullopt;
}

std::optional<std::string> build_sequence(const Options& raw, const CommandSpec& spec, Config& c) {
  c.method = core::Method::Slerp;
  if (!raw.method.empty())
    if (auto err = choose("--method", raw.method, kMethods, c.method)) return err;
  if (core::channels(c.method)) {
    if (c.from.kind != core::FormKind::Euler)
      return fmt::format("--method {}: interpolates each Euler angle as a number of its own, so it needs an Euler "
                         "input form ({}), not -f {}",
                         raw.method, core::form_list(core::FormKind::Euler), c.from.name());
    if (raw.long_way)
      return fmt::format("--method {} and --long-way: the channels go from key to key as the angles are written, "
                         "with no choice of q or -q to make (keys 0 and 270 turn three quarters)",
                         raw.method);
  }
  c.long_way = raw.long_way;
  c.clamp = raw.clamp;
  if (!raw.key_fps.empty()) {
    c.key_fps_text = raw.key_fps;
    if (auto err = positive("--key-fps", raw.key_fps, c.key_fps)) return err;
  }
  if (!raw.time_unit.empty()) {
    if (!raw.key_fps.empty())
      return fmt::format("--time-unit {} and --key-fps {}: with --key-fps the keys' times are frame numbers: give one",
                         raw.time_unit, raw.key_fps);
    if (auto err = choose("--time-unit", raw.time_unit, kTimeUnits, c.time_exponent)) return err;
    c.time_unit_given = true;
  }
  if (!raw.start_frame.empty()) {
    if (raw.key_fps.empty() || raw.fps.empty())
      return fmt::format("--start-frame {}: numbers output frames, so it needs --key-fps F and --fps G", raw.start_frame);
    const io::NumberError e = io::parse_number(raw.start_frame, c.start_frame);
    if (e != io::NumberError::None) return fmt::format("--start-frame {}: {}", raw.start_frame, io::describe(e, raw.start_frame));
    if (!std::isfinite(c.start_frame)) return fmt::format("--start-frame {}: expected a finite number", raw.start_frame);
    c.start_frame_text = raw.start_frame;
  }
  if (!raw.max_samples.empty())
    if (auto err = whole("--max-samples", raw.max_samples, 1, kMost, c.max_samples)) return err;
  // Exactly one way of choosing the samples.
  std::vector<std::string> given;
  for (const auto& [name, value] : {std::pair{"--steps", &raw.steps}, std::pair{"--at", &raw.at},
                                    std::pair{"--fps", &raw.fps}, std::pair{"--dt", &raw.dt},
                                    std::pair{"--count", &raw.count}, std::pair{"--times", &raw.times}})
    if (!value->empty()) given.emplace_back(name);
  if (given.empty())
    return fmt::format("say where to sample: {}", spec.sample_choices);
  if (given.size() > 1) return given[0] + " and " + given[1] + " both choose the samples: give one";
  if (!raw.steps.empty()) {
    c.sampling = Config::Sampling::Steps;
    return whole("--steps", raw.steps, 2, kMost, c.steps);
  }
  if (!raw.count.empty()) {
    c.sampling = Config::Sampling::Count;
    return whole("--count", raw.count, 2, kMost, c.steps);
  }
  if (!raw.fps.empty()) {
    c.sampling = Config::Sampling::Fps;
    c.step_text = raw.fps;
    return positive("--fps", raw.fps, c.step);
  }
  if (!raw.dt.empty()) {
    c.sampling = Config::Sampling::Dt;
    c.step_text = raw.dt;
    return positive("--dt", raw.dt, c.step);
  }
  if (!raw.at.empty()) {
    c.sampling = Config::Sampling::At;
    if (auto err = number_list("--at", raw.at, c.at)) return err;
    for (double u : c.at)
      if (u < 0 || u > 1) return fmt::format("--at {}: u must be in [0, 1], found {}", quote_value(raw.at), u);
    return std::nullopt;
  }
  c.sampling = Config::Sampling::Times;
  return number_list("--times", raw.times, c.at, &c.at_text);
}


}  // namespace rotconv::cli
