#include "cli/options.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <deque>
#include <optional>

#include "cli/command.hpp"
#include "cli/diagnostics.hpp"
#include "cli/generate.hpp"
#include "cli/option_table.hpp"
#include "core/form.hpp"
#include "io/number.hpp"
#include "io/tokenizer.hpp"

namespace rotconv::cli {

namespace {

const char* const kFooter = "\nForms, formats, conventions and examples: man rotconv";

// An option the command takes only to refuse (option_table.hpp's Refusal): hidden from its --help.
struct Refused {
  CLI::Option* option;
  const char* message;
};

// The command's rows of the option table as CLI11 options (each value taken as written, the last
// one winning when given twice), in the table's order: the order of its --help.
void add_options(CLI::App* app, Options& raw, const CommandSpec& spec, std::vector<Refused>& refused) {
  for (const OptionSpec& o : option_table()) {
    if (o.commands == kTopLevel || !takes(o.commands, spec.id)) continue;
    const std::string help = help_for(o, spec.id);
    const char* refusing = refusal(o, spec.id);
    if (o.text != nullptr) {
      CLI::Option* option = app->add_option(o.names, raw.*o.text, help)
                                ->type_name(o.value)
                                ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
      if (o.given != nullptr) option->each([&raw, given = o.given](const std::string&) { raw.*given = true; });
      if (refusing != nullptr) refused.push_back({option->group(""), refusing});
    } else if (o.flag != nullptr) {
      CLI::Option* option = app->add_flag(o.names, raw.*o.flag, help);
      if (refusing != nullptr) refused.push_back({option->group(""), refusing});
    } else {
      app->set_help_flag(o.names, help);
    }
  }
  app->footer(spec.footer != nullptr ? spec.footer : kFooter);
}

// The message of the first refused option given ("-f quat: random reads nothing ..."), if any.
std::optional<std::string> refused_given(const std::vector<Refused>& refused) {
  for (const Refused& r : refused) {
    if (r.option->count() == 0) continue;
    const std::string& names = r.option->get_snames().empty() ? r.option->get_lnames()[0] : r.option->get_snames()[0];
    std::string given = (r.option->get_snames().empty() ? "--" : "-") + names;
    if (r.option->get_items_expected_min() > 0 && !r.option->results().empty())
      given += " " + quote_value(r.option->results().back());
    return fmt::format(fmt::runtime(r.message), given);
  }
  return std::nullopt;
}

// The top-level help: the usage lines and the command list come from the registry.
std::string top_help() {
  std::string text =
      "rotconv: convert 3D rotations between forms, and interpolate between them\n"
      "\n"
      "Usage:\n";
  for (const CommandSpec* c : commands()) text += usage_lines(*c, UsageFor::List) + '\n';
  text +=
      "  rotconv --help | --version | --list-forms | --list-commands\n"
      "\n"
      "Commands:\n";
  for (const CommandSpec* c : commands()) text += fmt::format("  {:<10}{}\n", c->name, c->summary);
  text +=
      "\n"
      "Forms: quat (w x y z), quat:xyzw, euler:SEQ (SEQ of x y z; upper case intrinsic, lower case\n"
      "extrinsic; e.g. euler:ZYX), euler:unity, euler:unreal, rpy, ypr, axisangle, rotvec, mrp,\n"
      "gibbs, matrix, matrix:col, matrix4, matrix4:col ('rotconv --list-forms' lists every\n"
      "spelling). Angles are in degrees unless --units rad. --in-frame and --out-frame re-express\n"
      "rotations in other axes (flu, enu, ned, frd, opencv, opengl, gltf, unity, unreal, letters\n"
      "such as FLU, or a world/body pair: enu/flu, or ros = enu/flu, px4 = ned/frd).\n"
      "\n"
      "Records come from the NUMBERs, or else one per line from -i FILE or standard input.\n"
      "\n"
      "Examples:\n"
      "  rotconv -f euler:ZYX -t quat 90 0 0\n"
      "  rotconv -f quat:xyzw -t rpy --format csv < poses.txt\n"
      "  rotconv resample -f euler:ZYX --fps 30 --method squad < keys.csv\n"
      "\n"
      "Run 'rotconv help COMMAND' (or 'rotconv COMMAND --help') for its options; 'man rotconv' has everything else.\n";
  return text;
}

std::string command_names() {
  std::string names;
  for (const CommandSpec* c : commands()) names += (names.empty() ? "" : ", ") + std::string(c->name);
  return names;
}

// Whether an argument is meant as numbers rather than a word: it starts like a number or an
// array ("-90", ".5", "+1", "[1,0]").
bool looks_numeric(std::string_view s) {
  std::size_t i = 0;
  while (i < s.size() && (s[i] == '[' || s[i] == '(' || s[i] == '{' || s[i] == ' ')) ++i;
  if (i < s.size() && (s[i] == '-' || s[i] == '+')) ++i;
  return i < s.size() && ((s[i] >= '0' && s[i] <= '9') || s[i] == '.');
}


// Prepares the arguments after the command for CLI11, which would read some NUMBERs as
// options: -inf, -nan and the like are NUMBERs (bad ones, said so later), not the option -i with
// the value "nf", so they are wrapped in parentheses (which the tokenizer treats as space) and
// CLI11 sees a positional argument; everything after "--" is a NUMBER whatever it looks like,
// moved to `after_dashes` and cut off. A command name after options means it was not put first:
// the message says so. `wrapped` holds the texts args now points into.
std::optional<std::string> protect_numbers(std::vector<const char*>& args, const CLI::App* target, bool defaulted,
                                           std::vector<std::string>& wrapped, std::vector<std::string>& after_dashes) {
  // Whether an argument is the value of the option before it (as a word of its own).
  auto is_value = [&](std::size_t i) {
    const std::string_view before = args[i - 1];
    if (!before.starts_with('-') || before.find('=') != std::string_view::npos) return false;
    const CLI::Option* o = target->get_option_no_throw(std::string(before));
    return o != nullptr && o->get_items_expected_min() > 0;
  };
  wrapped.reserve(args.size());  // no reallocation: args points into it
  for (std::size_t i = 2; i < args.size(); ++i) {
    const std::string_view a = args[i];
    if (a == "--") break;
    if (is_value(i)) continue;
    if (defaulted && find_command(a))
      return fmt::format("'{}' is a command: put it first ('rotconv {} -f FORM ...')", a, a);
    std::string lower(a);
    for (char& ch : lower) ch = static_cast<char>(ch >= 'A' && ch <= 'Z' ? ch - 'A' + 'a' : ch);
    if (lower == "-inf" || lower == "-infinity" || lower == "-nan") {
      wrapped.push_back("(" + std::string(a) + ")");
      args[i] = wrapped.back().c_str();
    }
  }
  for (std::size_t i = 2; i < args.size(); ++i)
    if (std::string_view(args[i]) == "--") {
      after_dashes.assign(args.begin() + static_cast<long>(i) + 1, args.end());
      args.resize(i);
      break;
    }
  return std::nullopt;
}

// The answers to a first argument that is not a command: the top-level help, the version and
// the lists. Nothing for anything else.
std::optional<std::string> top_level_answer(std::string_view first) {
  if (first == "-h" || first == "--help" || first == "help") return top_help();
  if (first == "--version" || first == "-V") return fmt::format("rotconv {}\n", ROTCONV_VERSION);
  std::string out;
  if (first == "--list-forms") {
    for (const std::string& f : core::form_spellings()) out += f + "\n";
    return out;
  }
  if (first == "--list-commands") {
    for (const CommandSpec* c : commands()) out += std::string(c->name) + "\n";
    return out;
  }
  return std::nullopt;
}

// The checks between options and the record source: NUMBERs on the command line exclude -i,
// --delimiter, --cols, --time-col and --weight-col. A message on error.
std::optional<std::string> check_record_source(const Options& raw, const Config& c) {
  if (c.positional.empty()) return std::nullopt;
  if (!c.input.empty()) return "both NUMBERs and -i " + c.input + " given: records come from one or the other";
  if (c.input_format == Config::InputFormat::Json)
    return "--input-format json reads -i FILE or standard input; NUMBERs on the command line are read as text";
  if (!raw.delimiter.empty())
    return "--delimiter says how input lines split; NUMBERs on the command line always split at white space, "
           "commas and semicolons";
  if (raw.decimal_comma)
    return "--decimal-comma reads input lines; NUMBERs on the command line split at commas: write them with a "
           "decimal point";
  if (!c.cols.empty() || !c.time_col.empty() || !c.weight_col.empty())
    return std::string(!c.cols.empty() ? "--cols" : !c.time_col.empty() ? "--time-col" : "--weight-col") +
           " picks fields of input lines; with NUMBERs on the command line there are none to pick";
  return std::nullopt;
}

// An option's name as messages give it: "-t/--to", "--cols", "-n/--count".
std::string option_name(const CLI::Option& o) {
  const auto& shorts = o.get_snames();
  const auto& longs = o.get_lnames();
  std::string name = shorts.empty() ? "" : "-" + shorts[0];
  if (!longs.empty()) name += (name.empty() ? "--" : "/--") + longs[0];
  return name;
}

// An empty value of any option that takes one (an unset shell variable: --weight-col "$COL") is
// a usage error, never "not given": the one check every value option passes through, so that a
// new option gets it too. A value of white space alone is empty as well, but for a FILE (a file
// may be named " ").
std::optional<std::string> empty_value(const CLI::App& target) {
  for (const CLI::Option* o : target.get_options()) {
    if (o->get_items_expected_min() == 0 || o->count() == 0) continue;  // a flag, or not given
    const bool file = o->get_type_name() == "FILE";
    for (const std::string& value : o->results())
      if (file ? value.empty() : io::trim_blanks(value).empty())
        return fmt::format("{} {}: an empty value (an unset shell variable?): give {}", option_name(*o),
                           quote_value(value), o->get_type_name());
  }
  return std::nullopt;
}

// The usage message of CLI11's help with our Usage: line (CLI11's knows nothing of NUMBERs or
// the required choices).
std::string command_help(CLI::App* target, const CommandSpec& spec) {
  std::string text = target->help("rotconv");
  const std::size_t at = text.find("Usage:");
  const std::size_t line_end = text.find('\n', at);
  if (at != std::string::npos && line_end != std::string::npos) text.replace(at, line_end - at, usage_lines(spec, UsageFor::Help));
  return text;
}

}  // namespace

ParseOutcome parse_command_line(int argc, const char* const* argv) {
  ParseOutcome outcome;
  std::vector<const char*> args;
  args.reserve(static_cast<std::size_t>(argc) + 1);
  for (int i = 0; i < argc; ++i) args.push_back(argv[i]);
  if (args.size() < 2) {
    outcome.status = 2;
    outcome.err = "no arguments: try 'rotconv -f euler:ZYX -t quat 90 0 0', or see 'rotconv --help'";
    return outcome;
  }
  const std::string_view first = args[1];
  // rotconv --generate WHAT: a completion script or the man page's OPTIONS (cli/generate.hpp).
  if (first == "--generate" || first.starts_with("--generate=")) {
    const bool glued = first.size() > 10;
    std::optional<std::string> text;
    if (args.size() == (glued ? 2u : 3u)) text = generate(glued ? first.substr(11) : std::string_view(args[2]));
    if (!text) {
      outcome.status = 2;
      outcome.err = fmt::format("--generate WHAT: WHAT is one of {}", kGenerateWhat);
      return outcome;
    }
    outcome.out = std::move(*text);
    return outcome;
  }
  // rotconv help COMMAND: that command's --help (rotconv help alone: the top-level help).
  if (first == "help" && args.size() > 2 && std::string_view(args[2]) != "-h" && std::string_view(args[2]) != "--help") {
    const std::string_view name = args[2];
    if (find_command(name) == nullptr || args.size() > 3) {
      outcome.status = 2;
      outcome.err = args.size() > 3 ? fmt::format("help takes one command: 'rotconv help {}'", io::escaped(name))
                                    : fmt::format("help: unknown command '{}' (commands: {})", io::escaped(name),
                                                  command_names());
      return outcome;
    }
    args = {args[0], args[2], "--help"};
  }
  const std::string_view first_word = args[1];
  if (auto answer = top_level_answer(first_word)) {
    outcome.out = std::move(*answer);
    return outcome;
  }
  // `convert` is the default command: insert it unless a command comes first.
  const bool defaulted = find_command(first_word) == nullptr;
  if (defaulted) {
    if (!first_word.starts_with('-') && !looks_numeric(first_word)) {
      outcome.status = 2;
      outcome.err = fmt::format("unknown command '{}' (commands: {})", io::escaped(first_word), command_names());
      return outcome;
    }
    args.push_back(nullptr);
    for (std::size_t i = args.size() - 1; i > 1; --i) args[i] = args[i - 1];
    args[1] = commands()[0]->name.data();  // the default command (names are literals)
  }
  // Only the command given is set up (the others' options would only cost start-up time).
  const CommandSpec& spec = *find_command(args[1]);
  CLI::App app{"rotconv", "rotconv"};
  app.set_help_flag();  // the top-level help is ours (top_help)
  app.require_subcommand(1);
  Options raw;
  CLI::App* target = app.add_subcommand(std::string(spec.name), spec.description);
  std::vector<Refused> refused;
  add_options(target, raw, spec, refused);
  target->allow_extras();
  std::vector<std::string> wrapped, after_dashes;
  if (auto err = protect_numbers(args, target, defaulted, wrapped, after_dashes)) {
    outcome.status = 2;
    outcome.err = *err;
    return outcome;
  }

  // "--cols=" is "--cols ''" (CLI11 would call the value missing): an empty value, said below.
  static const char* const kEmpty = "";
  std::deque<std::string> names;  // (a deque: args points into its strings as it grows)
  for (std::size_t i = 2; i < args.size(); ++i) {
    const std::string_view a = args[i];
    if (a.size() > 3 && a.starts_with("--") && a.back() == '=' && a.find('=') == a.size() - 1) {
      names.emplace_back(a.substr(0, a.size() - 1));
      args[i] = names.back().c_str();
      args.insert(args.begin() + static_cast<long>(i) + 1, kEmpty);
      ++i;
    }
  }
  try {
    app.parse(static_cast<int>(args.size()), args.data());
  } catch (const CLI::CallForHelp&) {
    outcome.out = command_help(target, spec);
    return outcome;
  } catch (const CLI::ParseError& e) {
    outcome.status = 2;
    outcome.err = e.what();  // CLI11's words, which may hold an argument's bytes: escaped by run_command_line
    return outcome;
  }

  if (auto err = empty_value(*target); err || (err = refused_given(refused))) {
    outcome.status = 2;
    outcome.err = *err;
    return outcome;
  }
  CLI::App* sub = target;
  Config& c = outcome.config;
  c.command = spec.id;
  // Extras are the positional numbers (CLI11 keeps their order) and unknown options.
  for (const std::string& a : sub->remaining()) {
    if (a.starts_with('-') && !looks_numeric(a) && a != "-") {
      outcome.status = 2;
      outcome.err = fmt::format("unknown option '{}' (see 'rotconv {} --help')", io::escaped(a), sub->get_name());
      return outcome;
    }
    c.positional.push_back(a);
  }
  c.positional.insert(c.positional.end(), after_dashes.begin(), after_dashes.end());
  auto err = build_common(raw, spec, c);
  if (!err && spec.configure != nullptr) err = spec.configure(raw, c);
  if (!err) default_output(spec, c);
  if (!err) err = check_record_source(raw, c);
  if (err) {
    outcome.status = 2;
    outcome.err = *err;
    return outcome;
  }
  outcome.run = true;
  return outcome;
}

}  // namespace rotconv::cli
