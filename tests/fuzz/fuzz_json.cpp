// The JSON record source on any bytes: the stream (io::JsonRecordStream) with a query the first
// bytes choose, checking what must hold of every record it gives (the numbers' and members'
// text lie within the record's, where their offsets say, each number is a JSON number, the
// records come in order), then the whole pipeline with --input-format json over the same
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
#include "io/json_input.hpp"

using namespace rotconv;

namespace {

void stream(const io::JsonQuery& query, const std::uint8_t* data, std::size_t size, std::size_t split) {
  // The first `split` bytes as the detection's prefix, the rest from the descriptor.
  const int fd = fuzz::input_fd(data + split, size - split);
  io::JsonRecordStream s(fd, std::string(reinterpret_cast<const char*>(data), split), query);
  io::JsonRecord r;
  io::JsonProblem problem;
  io::TextPosition previous{0, 0};
  for (int guard = 0;; ++guard) {
    if (guard > 1 << 20) std::abort();  // no record or problem without progress
    const auto status = s.next(r, problem);
    if (status == io::JsonRecordStream::Status::End) break;
    if (status == io::JsonRecordStream::Status::Stop) break;
    if (status == io::JsonRecordStream::Status::Bad) {
      if (problem.what.empty() || problem.at.line < 1 || problem.at.column < 1) std::abort();
      continue;
    }
    if (r.text.empty() || r.text.front() != '{' || r.text.back() != '}') std::abort();
    if (r.at.line < previous.line || (r.at.line == previous.line && r.at.column <= previous.column)) std::abort();
    previous = r.at;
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
  }
  ::close(fd);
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
  stream(q, data, size, more % 8 == 0 ? 0 : std::min<std::size_t>(size, more % 64));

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
