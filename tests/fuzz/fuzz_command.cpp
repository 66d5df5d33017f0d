// The whole command line, as a user runs it (issue 20, item 16). The fuzz input encodes an argv
// (a command, then options and values drawn from a table of every command's real options,
// forms and frames) and a body: standard input, or the positional NUMBERs. It runs
// cli::run_command_line (what main() runs) with standard input through a real pipe, fed by a
// writer thread in small pieces so that reads return partial data, or a regular file, and
// standard output into a pipe or a file, and checks:
//   - an exit status of 0, 1 or 2; a non-zero status says why on standard error, an error
//     message makes the status non-zero, and every line there starts "rotconv: " and holds no
//     control byte or invalid UTF-8 (input bytes are escaped, 'x\xff');
//   - every number written to standard output is finite: no token inf or nan (unless the
//     input holds that word itself, which pass-through fields carry as written); JSON and
//     JSON lines output parses;
//   - the same standard output, standard error and status from a pipe as from a file;
//   - with -j 2 or -j 3 the same as with -j 1, on a regular file (where threads apply): convert
//     by its option, and compose, inverse, apply and diff (which share convert's runner but take
//     no -j) by setting Config::threads;
//   - a pipe closed early ends quietly (no message about the write, status 0, 1 or 2), and a
//     full disk (/dev/full) is an error that says so whenever there was output to write.
// The work per input is bounded: Config::sample_limit caps interp's and resample's samples,
// and the table's counts are small.
//
// Layout of the input:
//   byte 0   the command (the registry's order, cli::commands())
//   byte 1   the mode: bits 0-1 what is compared (0 pipe against file, 1 -j N against -j 1, 2 a
//            pipe closed early, 3 /dev/full); bit 2 the body as NUMBERs on the command line;
//            bits 3-5 growing the body past the buffers' sizes (5: a line of 70000 blanks put in
//            after the first line; 6: the body repeated to 280 KiB, past a 256 KiB read, or for -j
//            to 600 KiB, two of convert's chunks; 7: the second line repeated on itself to 70000
//            bytes, as many records or numbers on one line); bit 6 -j 3 (else -j 2); bit 7
//            the writer's pieces of one byte
//   byte 2   a parameter: the writer's piece size, the bytes read before a pipe is closed early
//   byte 3   -f (255: none)
//   byte 4   -t (0: none)
//   byte 5   the number of options (mod 16), then two bytes for each: which of the command's
//            options, which of its values
//   the rest is the body.
// FUZZ_COMMAND_SHOW=FILE in the environment prints each input's command line on standard error
// and writes its body to FILE, to turn a finding into a reproducer:
//   FUZZ_COMMAND_SHOW=/tmp/body fuzz_command crash-... ; rotconv ARGS... < /tmp/body
// FUZZ_COMMAND_IGNORE=finite,json,... turns the named checks off (finite, json, message, escape,
// pipe, threads, closed, full), to fuzz on past a known bug.
#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/command.hpp"
#include "cli/pipeline.hpp"
#include "core/form.hpp"

using namespace rotconv;

// The harness's own loops give the fuzzer no coverage to chase (and cost time on large outputs).
#define ROTCONV_NO_COVERAGE __attribute__((no_sanitize("coverage")))

namespace {

using cli::Command;

constexpr unsigned bit(Command c) { return 1u << static_cast<unsigned>(c); }
constexpr unsigned kSequences = bit(Command::Interp) | bit(Command::Resample);
constexpr unsigned kPerRecord =
    bit(Command::Convert) | bit(Command::Compose) | bit(Command::Inverse) | bit(Command::Apply) | bit(Command::Diff);
constexpr unsigned kReducers = bit(Command::Mean) | bit(Command::Align);
// Those with the shared options (kRotationCommands in cli/option_table.hpp): all but identify.
constexpr unsigned kCommon = kSequences | kPerRecord | kReducers | bit(Command::Random);
constexpr unsigned kReading = kCommon & ~bit(Command::Random);
constexpr unsigned kIdentify = bit(Command::Identify);
constexpr unsigned kAll = kCommon | kIdentify;

// One option with the values the fuzzer picks from (none: a flag). A name of two words
// ("--in-frame A --out-frame B") is split at its spaces into arguments.
struct Option {
  const char* name;
  std::vector<const char*> values;
  unsigned commands;
};

const std::vector<Option>& options() {
  static const std::vector<Option> table = {
      {"--format", {"text", "pretty", "csv", "json", "jsonl", "yaml"}, kCommon},
      {"--format", {"text", "json", "csv"}, kIdentify},
      {"--units", {"deg", "rad", "radians", ""}, kCommon},
      {"--in-units", {"deg", "rad"}, kAll},
      {"--out-units", {"deg", "rad"}, kCommon},
      {"frames",
       {"--in-frame enu/flu --out-frame ned/frd", "--in-frame ros --out-frame px4", "--in-frame unity --out-frame ros",
        "--in-frame opencv --out-frame flu", "--in-frame unreal --out-frame FLU", "--in-frame RUF --out-frame flu",
        "--in-frame NED --out-frame ENU", "--in-frame ros/opencv --out-frame ned", "--in-frame FLU/RUF --out-frame FLU",
        "--in-frame gltf", "--out-frame opengl"},
       kCommon},
      {"--precision", {"1", "3", "15", "17", "0", "18"}, kCommon},
      {"--lossless", {}, kCommon},
      {"--unwrap", {}, kCommon},
      {"--no-unwrap", {}, kCommon},
      {"-q", {}, kAll},
      {"--keep-going", {}, kAll},
      {"--keep-going", {}, kAll},  // twice as likely: it drives the most paths
      {"--strict", {}, kCommon},
      {"--orthonormalize", {}, kAll},
      {"--no-header", {}, kCommon},
      {"--tolerance", {"1e-6", "1e-3", "0.5", "1e-12", "0.1"}, kAll},
      {"--cols",
       {"qw,qx,qy,qz", "2-5", "1-4", "2-4", "2,3,4", "x,y,z", "roll,pitch,yaw", "a1,a2,a3,b1,b2,b3", "2-7", "1-6",
        "2-9", "qw,qx,qy,qz,rw,rx,ry,rz", "pose.orientation", "quat", "rotation", "3-", "1-3,5-7", "5,4,3,2",
        "u1,u2,u3,k1,k2,k3,k4", "2-8", "2-10", "2-17", "m00,m01,m02,m10,m11,m12,m20,m21,m22", "2-13", "a,b"},
       kAll},
      {"--delimiter", {"auto", "comma", "semicolon", "tab", "space", "any"}, kAll},
      {"--input-format", {"auto", "text", "json"}, kReading | kIdentify},
      {"-i", {"-", "/dev/null"}, kAll},
      {"--time-col", {"1", "2", "t", "time", "header.stamp"}, bit(Command::Resample)},
      {"--weight-col", {"1", "5", "7", "w", "weight"}, kReducers},
      {"--method",
       {"slerp", "nlerp", "squad", "bezier", "cubic", "cubic:symmetric", "channels:linear", "channels:cubic"},
       kSequences},
      {"--long-way", {}, kSequences},
      {"--steps", {"2", "5", "50", "1", "99999999"}, bit(Command::Interp)},
      {"--at", {"0,0.5,1", "0.25", "1,0", "0.1, 0.2", "2"}, bit(Command::Interp)},
      {"--fps", {"10", "30", "1000", "0.5", "1e9"}, bit(Command::Resample)},
      {"--dt", {"0.1", "0.5", "1", "1e-9"}, bit(Command::Resample)},
      {"--count", {"2", "5", "40"}, bit(Command::Resample)},
      {"--times", {"0.5", "0,1,2", "-1.5", "0.25,0.75", "100"}, bit(Command::Resample)},
      {"--key-fps", {"24", "60", "1"}, bit(Command::Resample)},
      {"--clamp", {}, bit(Command::Resample)},
      {"--left", {"euler:ZYX 90 0 0", "quat 0 1 0 0", "matrix4 1 0 0 5 0 1 0 0 0 0 1 0 0 0 0 1", "rotvec 1e308 0 0"},
       bit(Command::Compose)},
      {"--right", {"euler:ZYX 0 -30 0", "quat 1 0 0 0", "matrix4 1 0 0 1e308 0 1 0 0 0 0 1 0 0 0 0 1", "ypr 90"},
       bit(Command::Compose)},
      {"--running", {}, bit(Command::Compose)},
      {"--vector", {"1,0,0", "0,0,1", "1.7e308,1.7e308,0", "1,2"}, bit(Command::Apply)},
      {"--direction", {}, bit(Command::Apply)},
      {"--consecutive", {}, bit(Command::Diff)},
      {"-j", {"1", "2", "3", "0"}, bit(Command::Convert)},
      {"-k", {"quat", "euler:ZYX", "matrix", "rotvec", "axisangle", "rpy", "quat:xyzw", "angle"}, kIdentify},
      {"--frames", {}, kIdentify},
      {"-n", {"1", "3", "20", "0"}, bit(Command::Random)},
      {"--seed", {"1", "42", "18446744073709551615"}, bit(Command::Random)},
      {"--help", {}, kAll},
      // CLI.md's "Times" (third release): until they are in, an unknown option (exit 2).
      {"--time-unit", {"s", "ms", "us", "ns"}, bit(Command::Resample)},
      {"--max-samples", {"10", "1000"}, bit(Command::Resample)},
  };
  return table;
}

// -f: every form's spelling, and the lists that compose and diff take.
const std::vector<std::string>& from_values() {
  static const std::vector<std::string> values = [] {
    std::vector<std::string> v = core::form_spellings();
    for (const char* more : {"quat,quat", "quat,euler:ZYX", "matrix4,matrix4", "rotvec,quat", "euler:ZYX,ypr,quat",
                             "matrix,matrix:col", "quat,quat,quat,quat", "", "bogus"})
      v.emplace_back(more);
    return v;
  }();
  return values;
}
const std::vector<std::string> kFamilies = {"euler", "quat", "axisangle", "rotvec", "matrix"};

// -t: forms, pseudo-forms and lists.
const std::vector<std::string>& to_values() {
  static const std::vector<std::string> values = [] {
    std::vector<std::string> v = core::form_spellings();
    for (const char* more : {"angle", "vector", "angvel", "angvel:body", "angacc", "angacc:body", "quat,rpy",
                             "matrix4,angle", "ypr,quat:xyzw,rotvec", "vector,quat", "angvel,quat,angacc:body"})
      v.emplace_back(more);
    return v;
  }();
  return values;
}

// Whether the check `name` is on (FUZZ_COMMAND_IGNORE does not name it).
bool checking(std::string_view name) {
  static const std::string ignored = [] {
    const char* e = std::getenv("FUZZ_COMMAND_IGNORE");
    return "," + std::string(e ? e : "") + ",";
  }();
  return ignored.find("," + std::string(name) + ",") == std::string::npos;
}

[[noreturn]] void fail(const std::vector<std::string>& args, const char* what, const std::string& detail = {}) {
  std::fprintf(stderr, "fuzz_command: %s\n  command:", what);
  for (const std::string& a : args) std::fprintf(stderr, " '%s'", a.c_str());
  std::fprintf(stderr, "\n%s\n", detail.c_str());
  std::abort();
}

// An anonymous memory file holding `bytes`, positioned at its start.
int memory_file(std::string_view bytes) {
  const int fd = ::memfd_create("fuzz_command", 0);
  if (fd < 0) std::abort();
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n <= 0) std::abort();
    done += static_cast<std::size_t>(n);
  }
  ::lseek(fd, 0, SEEK_SET);
  return fd;
}

ROTCONV_NO_COVERAGE std::string file_text(int fd) {
  std::string text;
  ::lseek(fd, 0, SEEK_SET);
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return text;
    text.append(buffer, static_cast<std::size_t>(n));
  }
}

enum class In { Pipe, File };
enum class Out { Pipe, File, ClosedEarly, Full };

struct Result {
  int status = 0;
  std::string out, err;
};

// One run of the command line. `threads` (if not 0) is set in the Config of commands that
// share convert's runner but take no -j.
Result run_once(const std::vector<std::string>& args, const std::string& body, In in, Out out, std::size_t piece,
                std::size_t early, int threads) {
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  argv.push_back(nullptr);

  int in_fd = -1, feed = -1;
  if (in == In::File) {
    in_fd = memory_file(body);
  } else {
    int p[2];
    if (::pipe2(p, O_CLOEXEC) != 0) std::abort();
    in_fd = p[0];
    feed = p[1];
  }
  std::thread writer;
  if (feed >= 0)
    writer = std::thread([feed, &body, piece] {
      std::size_t done = 0;
      while (done < body.size()) {
        const ssize_t n = ::write(feed, body.data() + done, std::min(piece, body.size() - done));
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) break;  // the run is over and closed its end
        done += static_cast<std::size_t>(n);
      }
      ::close(feed);
    });

  int out_fd = -1, drain = -1;
  if (out == Out::File) {
    out_fd = memory_file({});
  } else if (out == Out::Full) {
    out_fd = ::open("/dev/full", O_WRONLY | O_CLOEXEC);
    if (out_fd < 0) std::abort();
  } else {
    int p[2];
    if (::pipe2(p, O_CLOEXEC) != 0) std::abort();
    drain = p[0];
    out_fd = p[1];
  }
  Result r;
  std::thread reader;
  if (drain >= 0)
    reader = std::thread([drain, &r, out, early] {
      char buffer[4096];
      for (;;) {
        std::size_t want = sizeof buffer;
        if (out == Out::ClosedEarly) {
          if (r.out.size() >= early) break;
          want = std::min(want, early - r.out.size());
        }
        const ssize_t n = ::read(drain, buffer, want);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) break;
        r.out.append(buffer, static_cast<std::size_t>(n));
      }
      ::close(drain);
    });

  const int err_fd = memory_file({});
  r.status = cli::run_command_line(static_cast<int>(args.size()), argv.data(), in_fd, out_fd, err_fd,
                                   [threads](cli::Config& c) {
                                     c.sample_limit = 2000;
                                     if (threads != 0 && c.command != Command::Convert) c.threads = threads;
                                   });
  ::close(in_fd);  // a writer still writing gets EPIPE
  if (writer.joinable()) writer.join();
  if (out == Out::File) r.out = file_text(out_fd);
  ::close(out_fd);
  if (reader.joinable()) reader.join();
  r.err = file_text(err_fd);
  ::close(err_fd);
  return r;
}

ROTCONV_NO_COVERAGE std::string lower(std::string_view s) {
  std::string l(s);
  for (char& c : l) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  return l;
}

// The first word of the output that names a non-finite number ("inf", "-nan", as the number
// formatting would write one) and is not in `input` (lower case, all the words of the input and
// the command line), or empty.
ROTCONV_NO_COVERAGE std::string non_finite(std::string_view out, const std::string& input) {
  auto word_char = [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '_';
  };
  for (const std::string_view name : {"inf", "nan"}) {
    for (std::size_t at = out.find(name); at != std::string_view::npos; at = out.find(name, at + 1)) {
      std::size_t begin = at, end = at + name.size();
      while (begin > 0 && word_char(out[begin - 1])) --begin;
      while (end < out.size() && word_char(out[end])) ++end;
      const std::string word = lower(out.substr(begin, end - begin));
      if (word != "inf" && word != "infinity" && !word.starts_with("nan")) continue;
      if (input.find(word) == std::string::npos) return word;
    }
  }
  return {};
}

// Whether a message line is text a terminal shows as it is: no control byte (tab aside), valid
// UTF-8 (the messages escape input bytes as 'x\xff', issue 20 item 14).
ROTCONV_NO_COVERAGE bool printable(std::string_view line) {
  for (std::size_t i = 0; i < line.size();) {
    const auto c = static_cast<unsigned char>(line[i]);
    if (c < 0x80) {
      if ((c < 0x20 && c != '\t') || c == 0x7f) return false;
      ++i;
      continue;
    }
    // A lead byte and its continuation bytes: 2 to 4 bytes, no overlong form, no surrogate, at
    // most U+10FFFF.
    const int n = c >= 0xf0 ? 4 : c >= 0xe0 ? 3 : c >= 0xc2 ? 2 : 0;
    if (n == 0 || c > 0xf4 || i + static_cast<std::size_t>(n) > line.size()) return false;
    for (int k = 1; k < n; ++k)
      if ((static_cast<unsigned char>(line[i + static_cast<std::size_t>(k)]) & 0xc0) != 0x80) return false;
    const auto c1 = static_cast<unsigned char>(line[i + 1]);
    if ((c == 0xe0 && c1 < 0xa0) || (c == 0xed && c1 >= 0xa0) || (c == 0xf0 && c1 < 0x90) || (c == 0xf4 && c1 >= 0x90))
      return false;
    i += static_cast<std::size_t>(n);
  }
  return true;
}

// The checks of every run on its own.
ROTCONV_NO_COVERAGE void check(const std::vector<std::string>& args, const Result& r, bool whole_output,
                               const std::string& input, std::string_view format) {
  const std::string detail = "status " + std::to_string(r.status) + "\nstderr:\n" + r.err + "stdout:\n" +
                             r.out.substr(0, 2000);
  if (r.status != 0 && r.status != 1 && r.status != 2) fail(args, "exit status not 0, 1 or 2", detail);
  if (r.status != 0 && r.err.empty() && checking("message")) fail(args, "a failure without a message", detail);
  std::string_view err = r.err;
  bool error_said = false;
  while (!err.empty()) {
    const std::size_t nl = err.find('\n');
    const std::string_view line = err.substr(0, nl);
    if (nl == std::string_view::npos) fail(args, "standard error does not end with a line end", detail);
    if (!line.starts_with("rotconv: ") && checking("message")) fail(args, "a message not starting 'rotconv: '", detail);
    if (line.starts_with("rotconv: error: ")) error_said = true;
    if (checking("escape") && !printable(line))
      fail(args, "a message with a control byte or invalid UTF-8 in it (not escaped)", detail);
    err.remove_prefix(nl + 1);
  }
  if (error_said && r.status == 0 && checking("message")) fail(args, "an error message with exit status 0", detail);
  if (!whole_output) return;
  const std::string bad = non_finite(r.out, input);
  if (!bad.empty() && checking("finite")) fail(args, "a number that is not finite in the output", "'" + bad + "'\n" + detail);
  // (JSON with a non-finite number in it does not parse: the check above says so first.)
  // Nor is the help text JSON.
  const bool help = std::find(args.begin(), args.end(), "--help") != args.end();
  if (r.status == 2 || r.out.empty() || !bad.empty() || help || !checking("json")) return;
  if (format == "json" && !nlohmann::json::accept(r.out)) fail(args, "JSON output that does not parse", detail);
  if (format == "jsonl") {
    std::string_view rest = r.out;
    while (!rest.empty()) {
      const std::size_t nl = rest.find('\n');
      const std::string_view line = rest.substr(0, nl);
      if (!line.empty() && !nlohmann::json::accept(line)) fail(args, "a JSON line that does not parse", detail);
      rest.remove_prefix(nl == std::string_view::npos ? rest.size() : nl + 1);
    }
  }
}

ROTCONV_NO_COVERAGE void same(const std::vector<std::string>& args, const char* what, const Result& a, const Result& b) {
  if (a.status == b.status && a.out == b.out && a.err == b.err) return;
  std::string detail = "status " + std::to_string(a.status) + " / " + std::to_string(b.status);
  if (a.err != b.err) detail += "\nstderr:\n" + a.err + "---\n" + b.err;
  if (a.out != b.out) {
    std::size_t at = 0;
    while (at < a.out.size() && at < b.out.size() && a.out[at] == b.out[at]) ++at;
    const std::size_t from = at < 200 ? 0 : at - 200;
    detail += "\nstdout differs at byte " + std::to_string(at) + " (sizes " + std::to_string(a.out.size()) + ", " +
              std::to_string(b.out.size()) + "):\n" + a.out.substr(from, 400) + "\n---\n" + b.out.substr(from, 400);
  }
  fail(args, what, detail);
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  std::signal(SIGPIPE, SIG_IGN);  // as main() does
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 6) return 0;
  const auto commands = cli::commands();
  const cli::CommandSpec& spec = *commands[data[0] % commands.size()];
  const unsigned mode = data[1];
  const unsigned compare = mode & 3;
  const bool positional = mode & 4;
  const unsigned grow = (mode >> 3) & 7;
  const int threads = mode & 0x40 ? 3 : 2;
  const std::size_t piece = mode & 0x80 ? 1 : 1 + data[2] % 251;
  const std::size_t early = static_cast<std::size_t>(data[2]) * 37;

  std::vector<std::string> args = {"rotconv", std::string(spec.name)};
  const bool identify = spec.id == Command::Identify;
  if (data[3] != 255) {
    const auto& from = identify ? kFamilies : from_values();
    args.push_back("-f");
    args.push_back(from[data[3] % from.size()]);
  }
  if (data[4] != 0) {
    args.push_back("-t");
    args.push_back(to_values()[(data[4] - 1) % to_values().size()]);
  }
  std::vector<const Option*> own;
  for (const Option& o : options())
    if (o.commands & bit(spec.id)) own.push_back(&o);
  std::size_t at = 6;
  std::string format;
  for (unsigned k = 0, n = data[5] % 16; k < n && at + 2 <= size; ++k, at += 2) {
    const Option& o = *own[data[at] % own.size()];
    const std::string value = o.values.empty() ? std::string() : o.values[data[at + 1] % o.values.size()];
    if (o.name == std::string_view("frames")) {  // "--in-frame A --out-frame B": a word each
      std::size_t from = 0;
      for (std::size_t space; (space = value.find(' ', from)) != std::string::npos; from = space + 1)
        args.push_back(value.substr(from, space - from));
      args.push_back(value.substr(from));
      continue;
    }
    args.push_back(o.name);
    if (!o.values.empty()) args.push_back(value);
    if (o.name == std::string_view("--format")) format = value;
  }
  at = std::min(at, size);
  std::string body(reinterpret_cast<const char*>(data + at), size - at);

  if (!positional && grow == 5) {
    const std::size_t nl = body.find('\n');
    body.insert(nl == std::string::npos ? body.size() : nl + 1, std::string(70000, ' '));
  }
  if (!positional && grow == 6 && !body.empty()) {
    const std::size_t target = compare == 1 ? (600u << 10) : (280u << 10);
    const std::string once = body.back() == '\n' ? body : body + "\n";
    body.clear();
    while (body.size() < target) body += once;
  }
  if (!positional && grow == 7) {
    const std::size_t first = body.find('\n');
    const std::size_t begin = first == std::string::npos ? 0 : first + 1;
    const std::size_t end = std::min(body.find('\n', begin), body.size());
    const std::string line = body.substr(begin, end - begin);
    if (!line.empty()) {
      std::string long_line;
      while (long_line.size() < 70000) long_line += line;
      body.replace(begin, end - begin, long_line);
    }
  }
  if (positional) {
    std::size_t i = 0;
    int words = 0;
    while (i < body.size() && words < 256) {
      while (i < body.size() && (body[i] == ' ' || body[i] == '\n' || body[i] == '\t')) ++i;
      std::size_t j = i;
      while (j < body.size() && body[j] != ' ' && body[j] != '\n' && body[j] != '\t') ++j;
      if (j > i) {
        args.push_back(body.substr(i, j - i));
        ++words;
      }
      i = j;
    }
    body.clear();
  }
  // The input as the output may carry it (pass-through fields, JSON members): every word.
  std::string input = lower(body);
  for (const std::string& a : args) input += " " + lower(a);

  if (const char* show = std::getenv("FUZZ_COMMAND_SHOW")) {
    std::string line = "rotconv";
    for (std::size_t k = 1; k < args.size(); ++k) line += " '" + args[k] + "'";
    std::fprintf(stderr, "%s < %s  (mode: compare %u, %s, pieces of %zu, grow %u, -j %d, close after %zu)\n",
                 line.c_str(), show, compare, positional ? "NUMBERs" : "stdin", piece, grow, threads, early);
    if (FILE* f = std::fopen(show, "wb")) {
      std::fwrite(body.data(), 1, body.size(), f);
      std::fclose(f);
    }
  }

  const bool threaded = !positional && compare == 1 && (kPerRecord & bit(spec.id));
  std::vector<std::string> one = args;
  if (threaded && spec.id == Command::Convert) {
    // The -j as the last option (the last of an option is the one taken), before any NUMBERs.
    one.push_back("-j");
    one.push_back("1");
  }
  const Result file = run_once(one, body, In::File, Out::File, piece, early, threaded ? 1 : 0);
  check(one, file, true, input, format);
  // random without --seed draws other rotations each time: nothing to compare.
  const bool drawn = spec.id == Command::Random && std::find(args.begin(), args.end(), "--seed") == args.end();
  switch (drawn && compare <= 1 ? 4 : compare) {
    case 0: {
      const Result pipe = run_once(args, body, In::Pipe, Out::Pipe, piece, early, 0);
      check(args, pipe, true, input, format);
      if (checking("pipe")) same(args, "a pipe read otherwise than a file", file, pipe);
      break;
    }
    case 1: {
      if (!threaded) break;
      std::vector<std::string> many = args;
      if (spec.id == Command::Convert) {
        many.push_back("-j");
        many.push_back(std::to_string(threads));
      }
      const Result parallel = run_once(many, body, In::File, Out::File, piece, early, threads);
      check(many, parallel, true, input, format);
      if (checking("threads")) same(many, "-j N written otherwise than -j 1", file, parallel);
      break;
    }
    case 2: {
      const Result closed = run_once(args, body, In::Pipe, Out::ClosedEarly, piece, early, 0);
      check(args, closed, false, input, format);
      if (closed.err.find("writing output") != std::string::npos && checking("closed"))
        fail(args, "a closed pipe reported", closed.err);
      break;
    }
    case 3: {
      const Result full = run_once(args, body, In::Pipe, Out::Full, piece, early, 0);
      check(args, full, false, input, format);
      if (checking("full") && !file.out.empty() && (full.status == 0 || full.err.find("No space left on device") == std::string::npos))
        fail(args, "a failed write not reported", "status " + std::to_string(full.status) + "\n" + full.err);
      break;
    }
  }
  return 0;
}
