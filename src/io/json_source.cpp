// JSON input as a RecordSource: io::JsonRecordStream's records, their numbers as fields.
#include <vector>

#include "io/json_input.hpp"
#include "io/record_source.hpp"

namespace rotconv::io {

namespace {

class JsonSource final : public RecordSource {
 public:
  JsonSource(InputBuffer in, long lines_before, JsonQuery query)
      : stream_(std::move(in), lines_before, query) {
    for (const JsonSlot& s : query.slots) forms_.push_back(s.form);
  }

  Status next(SourceRecord& record, SourceProblem& problem) override {
    JsonProblem p;
    const auto status = stream_.next(record_, p);
    switch (status) {
      case JsonRecordStream::Status::End:
        return Status::End;
      case JsonRecordStream::Status::Bad:
      case JsonRecordStream::Status::Stop:
        problem.at = SourcePlace{p.at.line, 0, p.at.column};
        problem.what = std::move(p.what);
        problem.kind = p.kind;
        return status == JsonRecordStream::Status::Stop ? Status::Stop : Status::Bad;
      case JsonRecordStream::Status::Record:
        break;
    }
    fields_.resize(record_.numbers.size());
    for (std::size_t k = 0; k < fields_.size(); ++k) fields_[k] = Field{record_.numbers[k], false};
    record.fields = fields_.data();
    record.count = record.split = fields_.size();
    record.line = record_.at.line;
    record.json = &record_;
    record.first = false;
    line_ = record_.at.line;
    if (!found_) {  // the first record says which forms the input names by their own members
      found_.emplace();
      for (std::size_t s = 0; s < forms_.size(); ++s)
        found_->forms.push_back(stream_.own_member(s) ? std::optional<core::Form>(forms_[s]) : std::nullopt);
    }
    return Status::Record;
  }

  void set_refill_hook(InputBuffer::RefillHook hook, void* context) override { stream_.set_refill_hook(hook, context); }
  // A JSON record names a slot's form by the form's own member ("quat": {...}); the plan reads
  // the member of the form configured (-f), so the form found is that one, said explicitly.
  std::optional<FoundSchema> found_schema() const override { return found_; }
  bool json() const override { return true; }
  long line_at() const override { return line_; }
  int error() const override { return stream_.error(); }

 private:
  JsonRecordStream stream_;
  JsonRecord record_;
  std::vector<Field> fields_;
  long line_ = 0;
  std::vector<core::Form> forms_;       // each slot's form, as the query asks for it
  std::optional<FoundSchema> found_;    // after the first record
};

}  // namespace

std::unique_ptr<RecordSource> make_json_source(InputBuffer in, long lines_before, const SourceOptions& options) {
  return std::make_unique<JsonSource>(std::move(in), lines_before, options.json);
}

}  // namespace rotconv::io
