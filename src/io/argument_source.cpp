// The command line's positional NUMBERs as a RecordSource (io/record_source.hpp): each argument
// split as text of the mixture (io::tokenize, where a comma at an argument's start or end is a
// mere separator), the fields cut into records of the layout's size. An empty field ("1,,2")
// is a field, read as any bad number is; an argument with no number at all ("") is said where
// it stands, before the record it comes in. A count that is not a multiple of the record's
// size is said before any record (then nothing is read).
#include <fmt/format.h>

#include "io/record_source.hpp"

namespace rotconv::io {

namespace {

class ArgumentSource final : public RecordSource {
 public:
  ArgumentSource(std::vector<std::string> args, ArgumentRecords records)
      : args_(std::move(args)), records_(std::move(records)), scratches_(args_.size()) {}

  Status next(SourceRecord& record, SourceProblem& problem) override {
    const std::size_t size = records_.size;
    if (!split_) {
      split_ = true;
      if (!split(problem)) return Status::Stop;
      started_ = true;
      return Status::Columns;
    }
    const std::size_t count = fields_.size() / size;
    // The empty arguments that stand before the end of the next record (after the last: all).
    const std::size_t upto = next_ < count ? next_ * size + size : fields_.size() + 1;
    if (next_empty_ < empty_args_.size() && empty_args_[next_empty_].first < upto) {
      problem = {SourcePlace{}, "no numbers in this argument", InputErrorKind::Record};
      problem.at.argument = empty_args_[next_empty_++].second + 1;
      return Status::Bad;
    }
    if (next_ >= count) return Status::End;
    record = SourceRecord{};
    record.fields = fields_.data() + next_ * size;
    record.count = record.split = size;
    record.args = &arg_of_;
    record.first_field = next_ * size;
    record.index = static_cast<long>(++next_);
    return Status::Record;
  }

  void set_refill_hook(InputBuffer::RefillHook, void*) override {}
  bool positional() const override { return true; }
  bool started() const override { return started_; }
  long records() const override { return static_cast<long>(fields_.size() / records_.size); }
  long line_at() const override { return 0; }
  int error() const override { return 0; }

 private:
  // The arguments' fields; false (and what is wrong) if they make no whole records.
  bool split(SourceProblem& problem) {
    std::vector<Field> one;
    for (std::size_t a = 0; a < args_.size(); ++a) {
      tokenize(args_[a], one, scratches_[a], false);
      if (one.empty()) empty_args_.emplace_back(fields_.size(), static_cast<int>(a));
      for (const auto& f : one) {
        fields_.push_back(f);
        arg_of_.push_back(static_cast<int>(a));
      }
    }
    const std::size_t size = records_.size;
    if (fields_.size() % size == 0) return true;
    // "1,,2,3": the empty field is what is wrong, not the count.
    std::size_t empty = 0, first_empty = fields_.size();
    for (std::size_t f = 0; f < fields_.size(); ++f)
      if (fields_[f].text.empty() && !fields_[f].quoted && empty++ == 0) first_empty = f;
    if (empty > 0 && (fields_.size() - empty) % size == 0) {
      problem = {SourcePlace{}, "two commas in a row, with no number between them", InputErrorKind::Syntax};
      problem.at.argument = arg_of_[first_empty] + 1;
      return false;
    }
    problem = {SourcePlace{},
               fmt::format("{} takes {} per record, found {} number{} in all (the last record is incomplete)",
                           records_.describe, records_.per_record, fields_.size(), fields_.size() == 1 ? "" : "s"),
               InputErrorKind::Count};
    problem.at.argument = static_cast<long>(args_.size());
    return false;
  }

  std::vector<std::string> args_;
  ArgumentRecords records_;
  std::vector<std::string> scratches_;  // of each argument's quoted fields
  std::vector<Field> fields_;
  std::vector<int> arg_of_;                             // the argument of each field
  std::vector<std::pair<std::size_t, int>> empty_args_;  // (fields before it, argument)
  std::size_t next_empty_ = 0;
  std::size_t next_ = 0;  // the next record
  bool split_ = false;
  bool started_ = false;
};

}  // namespace

std::unique_ptr<RecordSource> make_argument_source(std::vector<std::string> args, ArgumentRecords records) {
  return std::make_unique<ArgumentSource>(std::move(args), std::move(records));
}

}  // namespace rotconv::io
