// The loops that read records (cli/records.hpp): the lines of a file, the JSON values, the
// positional NUMBERs, each handing its records to a RecordSink.
#include <cstring>
#include <new>

#include "cli/command.hpp"
#include "cli/records.hpp"

namespace rotconv::cli {

SourceLoop::SourceLoop(const Config& c, Diagnostics& diag, RecordReader& reader, RecordSink& sink,
                       io::RecordSource& source)
    : c_(c), diag_(diag), reader_(reader), sink_(sink), source_(source) {
  if (source.json()) reader.set_json();  // the fields are the record's numbers, not columns
  source.set_fast(
      [](void* loop, std::string_view line, long number) {
        auto* self = static_cast<SourceLoop*>(loop);
        const int taken = self->sink_.fast(line, number);
        if (taken != 0) self->records_ = true;
        return taken;
      },
      this);
}

SourceLoop::Step SourceLoop::step() {
  io::SourceRecord r;
  io::SourceProblem problem;
  const auto status = source_.next(r, problem);
  reader_.set_delimiter(source_.delimiter());
  switch (status) {
    case io::RecordSource::Status::End:
      return Step::End;
    case io::RecordSource::Status::Taken:
      return Step::More;
    case io::RecordSource::Status::Halt:
      return Step::Stopped;
    case io::RecordSource::Status::Bad:
    case io::RecordSource::Status::Stop:
      if (source_.json()) {
        // Text lines in braces ("{1, 0, 0, 0}", as Python prints a set; "{1, 0, 0, 0]") start
        // like JSON: the first message of an input taken for JSON by its first byte, when its
        // bytes are not JSON (not a record cut short, which JSON lines may have), says so.
        const bool syntax = problem.kind == io::InputErrorKind::Syntax;
        if (!records_ && syntax && c_.input_format == Config::InputFormat::Auto)
          problem.what += " (the input is read as JSON, as it starts with '{' or '[{'; --input-format text reads "
                          "it as text lines)";
        records_ = true;
      }
      if (problem.kind == io::InputErrorKind::DecimalComma)
        problem.what += ": --decimal-comma reads it so (or --delimiter any splits at every comma)";
      diag_.error(problem.at.text(), problem.what);
      return status == io::RecordSource::Status::Stop || !c_.keep_going ? Step::Stopped : Step::More;
    case io::RecordSource::Status::Header: {
      std::vector<std::string> names;
      for (std::size_t f = 0; f < r.count; ++f) names.emplace_back(r.fields[f].text);
      reader_.set_columns(&names, r.line);
      header_line_ = r.line;
      return Step::More;
    }
    case io::RecordSource::Status::Record:
      break;
  }
  if (r.split > r.count) {  // more fields than tokenize keeps
    reader_.too_many_fields(r.split, r.line);
    return c_.keep_going ? Step::More : Step::Stopped;
  }
  if (r.first) reader_.set_columns(nullptr);
  records_ = true;
  Location where;
  where.line = r.line;
  where.json = r.json;
  if (c_.format == io::Format::Pretty) label_ = fmt::format("line {}", r.line);
  if (r.json) reader_.set_json_record(r.json);
  const bool go_on = sink_.fields(r.fields, r.count, where, std::string_view(label_));
  if (r.json) reader_.set_json_record(nullptr);
  return go_on ? Step::More : Step::Stopped;
}

int SourceLoop::run() {
  Step s = Step::More;
  try {
    while (s == Step::More) s = step();
  } catch (const std::bad_alloc&) {  // a line too long for the memory, or too many records kept
    if (source_.json()) throw;
    throw OutOfMemory{fmt::format("line {}", source_.line_at())};
  }
  report_input_end(c_, diag_, source_.error(), source_.too_long(), source_.line_at());
  if (!started()) reader_.set_columns(nullptr);  // no data: still check --cols
  if (s != Step::Stopped) finish();
  return 0;
}

void SourceLoop::finish() {
  if (header_line_ > 0 && !records_)
    diag_.warning(fmt::format("line {}", header_line_),
                  "read as a header (no field is a number), and no record follows it");
}

int read_positional(const Config& c, Diagnostics& diag, RecordReader& reader, RecordSink& sink) {
  std::vector<io::Field> fields;
  std::vector<int> arg_of;
  std::vector<std::pair<std::size_t, int>> empty_args;  // (fields before it, argument)
  std::vector<io::Field> one;
  std::vector<std::string> scratches(c.positional.size());
  for (std::size_t a = 0; a < c.positional.size(); ++a) {
    io::tokenize(c.positional[a], one, scratches[a], false);
    if (one.empty()) empty_args.emplace_back(fields.size(), static_cast<int>(a));
    for (const auto& f : one) {
      fields.push_back(f);
      arg_of.push_back(static_cast<int>(a));
    }
  }
  const bool timed = command_spec(c.command).timed;
  const bool weighted = !c.weight_col.empty();
  const RecordSchema schema = schema_of(c);
  const std::size_t size = static_cast<std::size_t>(schema.size()) + (timed || weighted ? 1 : 0);
  if (fields.size() % size != 0) {
    // "1,,2,3": the empty field is what is wrong, not the count.
    std::size_t empty = 0, first_empty = fields.size();
    for (std::size_t f = 0; f < fields.size(); ++f)
      if (fields[f].text.empty() && !fields[f].quoted && empty++ == 0) first_empty = f;
    if (empty > 0 && (fields.size() - empty) % size == 0) {
      diag.error(fmt::format("argument {}", arg_of[first_empty] + 1), "two commas in a row, with no number between them");
      return 1;
    }
    const std::string per = timed      ? fmt::format("a time and {} numbers", size - 1)
                            : weighted ? fmt::format("{} numbers and a weight", size - 1)
                                       : fmt::format("{} numbers", size);
    diag.error(fmt::format("argument {}", c.positional.size()),
               fmt::format("{} takes {} per record, found {} number{} in all (the last record is incomplete)",
                           schema.describe(), per, fields.size(), fields.size() == 1 ? "" : "s"));
    return 2;
  }
  reader.set_columns(nullptr);
  const std::size_t records = fields.size() / size;
  std::size_t next_empty = 0;
  // The empty arguments that stand before field `upto`; false to stop.
  auto report_empty = [&](std::size_t upto) {
    for (; next_empty < empty_args.size() && empty_args[next_empty].first < upto; ++next_empty) {
      diag.error(fmt::format("argument {}", empty_args[next_empty].second + 1), "no numbers in this argument");
      if (!c.keep_going) return false;
    }
    return true;
  };
  for (std::size_t r = 0; r < records; ++r) {
    if (!report_empty(r * size + size)) return 0;
    const Location where{true, 0, &arg_of, r * size};
    const std::string label = records > 1 && c.format == io::Format::Pretty ? fmt::format("record {}", r + 1) : "";
    if (!sink.fields(fields.data() + r * size, size, where, std::string_view(label))) return 0;
  }
  report_empty(fields.size() + 1);
  return 0;
}

std::unique_ptr<io::RecordSource> make_source(const Config& c, InputStart start) {
  io::SourceOptions options;
  options.delimiter = c.delimiter;
  options.decimal_comma = c.decimal_comma;
  if (start.format == io::InputFormat::Json) options.json = json_query(c);
  return io::make_record_source(start.format, std::move(start.bytes), start.blank_lines, options);
}

int read_input(const Config& c, InputStart start, io::Output& out, Diagnostics& diag, RecordReader& reader,
               RecordSink& sink) {
  const auto source = make_source(c, std::move(start));
  // Flush before each read that may wait: a terminal or a slow pipe sees each result at once.
  source->set_refill_hook([](void* o) { static_cast<io::Output*>(o)->flush(); }, &out);
  SourceLoop loop(c, diag, reader, sink, *source);
  return loop.run();
}

int read_records(const Config& c, int in_fd, io::Output& out, Diagnostics& diag, RecordReader& reader, RecordSink& sink) {
  if (!c.positional.empty()) return read_positional(c, diag, reader, sink);
  const auto input = open_input(c, in_fd, diag);
  if (!input) return 1;
  return read_input(c, start_input(c, input->fd()), out, diag, reader, sink);
}

}  // namespace rotconv::cli
