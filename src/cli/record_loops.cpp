// The loop that reads records (cli/records.hpp): the records of a RecordSource (the lines of a
// file, the JSON values, the positional NUMBERs), each handed to a RecordSink.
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
    case io::RecordSource::Status::Columns:
      reader_.set_columns(nullptr);
      return Step::More;
    case io::RecordSource::Status::Bad:
    case io::RecordSource::Status::Stop:
      // The arguments make no records: nothing more is done (a count that is no whole records is
      // a usage error).
      if (source_.positional() && status == io::RecordSource::Status::Stop)
        stop_status_ = problem.kind == io::InputErrorKind::Count ? 2 : 1;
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
  if (r.args) {
    where.positional = true;
    where.args = r.args;
    where.first_field = r.first_field;
    if (source_.records() > 1 && c_.format == io::Format::Pretty) label_ = fmt::format("record {}", r.index);
  } else if (c_.format == io::Format::Pretty) {
    label_ = fmt::format("line {}", r.line);
  }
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
    if (source_.json() || source_.positional()) throw;
    throw OutOfMemory{fmt::format("line {}", source_.line_at())};
  }
  if (stop_status_ != 0) return stop_status_;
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
  const auto source = io::make_argument_source(c.positional, reader.argument_records());
  SourceLoop loop(c, diag, reader, sink, *source);
  return loop.run();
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
