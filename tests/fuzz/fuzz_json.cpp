// The JSON record source on any bytes: the stream (io::JsonRecordStream) with a query the first
// bytes choose, checking what must hold of every record it gives (the numbers' and members'
// text lie within the record's, where their offsets say, each number is a JSON number or a ROS
// stamp's exact seconds, the records come in order, no message holds a control byte), the
// same with sniff_input first (the same records and problems), then the whole pipeline with --input-format json over the same
// bytes (convert, resample, compose with --cols paths), which must end with a status the
// contract allows.
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "cli/options.hpp"
#include "core/form.hpp"
#include "fuzz_support.hpp"
#include "io/input_buffer.hpp"
#include "io/json_input.hpp"

using namespace rotconv;

namespace {

// What the stream gave, in order: each record's place and text, or each problem's.
struct Seen {
  io::JsonRecordStream::Status status;
  long line, column;
  std::string text;
  bool operator==(const Seen&) const = default;
};

std::vector<Seen> stream(const io::JsonQuery& query, const std::uint8_t* data, std::size_t size, std::size_t split,
                         bool sniffed) {
  // The first `split` bytes as bytes read before, the rest from the descriptor; with `sniffed`,
  // after sniff_input has looked at them and consumed the blank lines before the first byte.
  const int fd = fuzz::input_fd(data + split, size - split);
  io::InputBuffer in(fd, std::size_t{1} << 18, io::JsonRecordStream::kPadding);
  in.prefill(std::string_view(reinterpret_cast<const char*>(data), split));
  long blank_lines = 0;
  if (sniffed) {
    const io::Sniffed look = io::sniff_input(in);
    blank_lines = look.blank_lines;
    // What it consumed is the whole blank lines: so many line ends, nothing else.
    std::size_t newlines = 0;
    for (std::size_t k = 0; k < in.consumed(); ++k) {
      const std::uint8_t ch = data[k];
      if (ch == '\n') ++newlines;
      else if (ch != ' ' && ch != '\t' && ch != '\r' && !(k < 3 && data[0] == 0xEF)) std::abort();
    }
    if (newlines != static_cast<std::size_t>(blank_lines)) std::abort();
    if (in.consumed() > 0 && data[in.consumed() - 1] != '\n') std::abort();
  }
  io::JsonRecordStream s(std::move(in), blank_lines, query);
  io::JsonRecord r;
  io::JsonProblem problem;
  io::TextPosition previous{0, 0};
  std::vector<Seen> seen;
  for (int guard = 0;; ++guard) {
    if (guard > 1 << 20) std::abort();  // no record or problem without progress
    const auto status = s.next(r, problem);
    if (status == io::JsonRecordStream::Status::End) break;
    if (status != io::JsonRecordStream::Status::Record) {
      if (problem.what.empty() || problem.at.line < 1 || problem.at.column < 1) std::abort();
      seen.push_back({status, problem.at.line, problem.at.column, problem.what});
      if (status == io::JsonRecordStream::Status::Stop) break;
      continue;
    }
    if (r.text.empty() || r.text.front() != '{' || r.text.back() != '}') std::abort();
    if (r.at.line < previous.line || (r.at.line == previous.line && r.at.column <= previous.column)) std::abort();
    previous = r.at;
    seen.push_back({status, r.at.line, r.at.column, std::string(r.text)});
    if (r.numbers.size() != r.offsets.size()) std::abort();
    for (std::size_t k = 0; k < r.numbers.size(); ++k) {
      if (k == 0 && r.stamp) {
        // A ROS stamp's time: exact seconds S.NNNNNNNNN, at the stamp object's place.
        const std::string_view t = r.numbers[0];
        const std::size_t dot = t.find('.');
        if (r.text[r.offsets[0]] != '{' || dot == std::string_view::npos || t.size() - dot != 10) std::abort();
        if (!io::is_json_number(t)) std::abort();
        continue;
      }
      if (r.offsets[k] + r.numbers[k].size() > r.text.size()) std::abort();
      if (r.text.substr(r.offsets[k], r.numbers[k].size()) != r.numbers[k]) std::abort();
      if (!io::is_json_number(r.numbers[k])) std::abort();
      const io::TextPosition p = r.position(r.offsets[k]);
      if (p.line < r.at.line || (p.line == r.at.line && p.column <= r.at.column)) std::abort();
    }
    for (const auto& m : r.members) {
      if (m.text.data() < r.text.data() || m.text.data() + m.text.size() > r.text.data() + r.text.size()) std::abort();
      if (m.text.empty() || m.text.front() != '"') std::abort();
    }
    // No message holds a raw control byte or DEL (issue 20, item 14).
  }
  for (const auto& x : seen)
    if (x.status != io::JsonRecordStream::Status::Record)
      for (unsigned char ch : x.text)
        if (ch < 0x20 || ch == 0x7F) std::abort();
  ::close(fd);
  return seen;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 3) return 0;
  static const std::vector<std::string> spellings = core::form_spellings();
  const core::Form form = *core::parse_form(spellings[data[0] % spellings.size()]);
  const std::uint8_t mode = data[1], more = data[2];
  data += 3;
  size -= 3;

  // The stream alone.
  io::JsonQuery q;
  io::JsonSlot slot;
  slot.form = form;
  slot.count = form.size();
  if (mode & 1) {
    slot.path = {"pose", "orientation"};
    slot.spelled = "pose.orientation";
  }
  q.slots.push_back(slot);
  if (mode & 2) {
    io::JsonSlot vector;
    vector.kind = io::JsonSlot::Kind::Vector;
    vector.count = 3;
    if (mode & 1) {
      vector.path = {"v"};
      vector.spelled = "v";
    }
    q.slots.push_back(vector);
  }
  if (mode & 4) {
    q.extra = mode & 8 ? std::vector<std::string>{"t"} : std::vector<std::string>{"header", "stamp"};
    q.extra_option = "--time-col";
    q.extra_default = mode & 8;
    q.stamps = true;
  }
  q.carry = mode & 16;
  // The same records and problems whether sniff_input looked first or not (it consumes blank
  // lines alone, and the line numbers go on after them).
  const std::size_t split = more % 8 == 0 ? 0 : std::min<std::size_t>(size, more % 64);
  if (stream(q, data, size, split, false) != stream(q, data, size, split, true)) std::abort();

  // The pipeline: a command line of the commands that read records, with a few options.
  const std::string& f = spellings[data[-3] % spellings.size()];
  const std::string ff = f + "," + f;
  static const char* const formats[] = {"text", "csv", "json", "jsonl"};
  std::vector<std::string> words = {"rotconv"};
  auto add = [&](std::initializer_list<std::string> w) { words.insert(words.end(), w); };
  switch (more % 10) {
    case 0: add({"-f", f, "-t", "quat,rpy,matrix4"}); break;
    case 1: add({"-f", f, "--cols", "pose.orientation"}); break;
    case 2: add({"resample", "-f", f, "--fps", "10"}); break;
    case 3:
      add({"resample", "-f", f, "--fps", "10", "--time-col", "header.stamp", "--cols", "pose.orientation"});
      break;
    case 4: add({"compose", "-f", ff, "--cols", "a,b.c"}); break;
    case 5: add({"apply", "-f", f}); break;
    case 6: add({"mean", "-f", f, "--weight-col", "k"}); break;
    case 7: add({"identify", "-f", "euler", "-k", "quat", "--cols", "a,b"}); break;
    case 8: add({"align", "--cols", "a,b", "--weight-col", "k"}); break;
    default: add({"diff", "-f", ff, "--cols", "a,b", "-t", "angle"}); break;
  }
  add({"--input-format", "json", "--format", formats[(mode >> 5) & 3]});
  if (mode & 0x80) add({"--keep-going"});
  if (more & 0x40) add({"--lossless"});
  if (more & 0x80) add({"--in-units", "rad"});
  std::vector<const char*> argv;
  for (const auto& w : words) argv.push_back(w.c_str());
  cli::ParseOutcome outcome = cli::parse_command_line(static_cast<int>(argv.size()), argv.data());
  if (!outcome.run) return 0;  // a usage error of the query (two operands reading "quat", say)
  outcome.config.sample_limit = 2000;
  fuzz::run(outcome.config, data, size);
  return 0;
}
