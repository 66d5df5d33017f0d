// The record sources (io/record_source.hpp) made by the format factory: what each gives a
// record (its fields and place), the header, the delimiter rule, problems as statuses, the
// fast path, and a source over bytes alone (a worker thread's chunk).
#include <doctest/doctest.h>

#include <string>
#include <string_view>
#include <vector>

#include "io/record_source.hpp"
#include "io/text_source.hpp"

using namespace rotconv;
using namespace rotconv::io;

namespace {

using Status = RecordSource::Status;

InputBuffer bytes_of(std::string_view text) {
  InputBuffer in(-1);  // no descriptor: only these bytes
  in.prefill(text);
  return in;
}

std::vector<std::string> texts(const SourceRecord& r) {
  std::vector<std::string> t;
  for (std::size_t f = 0; f < r.count; ++f) t.emplace_back(r.fields[f].text);
  return t;
}

using S = std::vector<std::string>;

}  // namespace

TEST_SUITE("record_source") {
  TEST_CASE("text: the header, then records split by the first line's delimiter") {
    auto source = make_record_source(InputFormat::Text, bytes_of("# a comment\nw, x,y,z\n\n1,0, 0,0\n"), 0, {});
    SourceRecord r;
    SourceProblem p;
    REQUIRE(source->next(r, p) == Status::Header);
    CHECK(texts(r) == S{"w", "x", "y", "z"});
    CHECK(r.line == 2);
    CHECK(source->delimiter() == Delimiter::Comma);
    REQUIRE(source->next(r, p) == Status::Record);
    CHECK(texts(r) == S{"1", "0", "0", "0"});
    CHECK(r.line == 4);
    CHECK(!r.first);  // a header came before it
    CHECK(source->next(r, p) == Status::End);
    CHECK(source->error() == 0);
    CHECK(!source->too_long());
  }

  TEST_CASE("text: problems are statuses with their place") {
    auto source = make_record_source(InputFormat::Text, bytes_of("1 0 0 0\n1 \"0 0 0\n1 0\r0 0\n"), 4, {});
    SourceRecord r;
    SourceProblem p;
    REQUIRE(source->next(r, p) == Status::Record);
    CHECK(r.first);
    CHECK(r.line == 5);  // after the 4 lines before
    REQUIRE(source->next(r, p) == Status::Bad);
    CHECK(p.at.text() == "line 6, field 2");
    CHECK(p.what == "a quoted field has no closing quote");
    REQUIRE(source->next(r, p) == Status::Bad);
    CHECK(p.at.text() == "line 7");
    CHECK(source->next(r, p) == Status::End);
  }

  TEST_CASE("text: a bad sep= line stops the input") {
    auto source = make_record_source(InputFormat::Text, bytes_of("sep=|\n1|0|0|0\n"), 0, {});
    SourceRecord r;
    SourceProblem p;
    REQUIRE(source->next(r, p) == Status::Stop);
    CHECK(p.at.text() == "line 1");
  }

  TEST_CASE("text: the fast path sees the lines after the first record") {
    auto source = make_record_source(InputFormat::Text, bytes_of("1 0 0 0\n0 1 0 0\nskip\n0 0 1 0\n"), 0, {});
    std::vector<std::string> seen;
    struct Fast {
      std::vector<std::string>* seen;
      static int take(void* self, std::string_view line, long) {
        auto& s = *static_cast<Fast*>(self)->seen;
        s.emplace_back(line);
        if (line == "skip") return 0;
        return s.size() == 3 ? -1 : 1;
      }
    } fast{&seen};
    source->set_fast(&Fast::take, &fast);
    SourceRecord r;
    SourceProblem p;
    REQUIRE(source->next(r, p) == Status::Record);  // the first: not offered
    CHECK(source->next(r, p) == Status::Taken);
    REQUIRE(source->next(r, p) == Status::Record);  // refused: split the general way
    CHECK(texts(r) == S{"skip"});
    CHECK(source->next(r, p) == Status::Halt);
    CHECK(seen == S{"0 1 0 0", "skip", "0 0 1 0"});
  }

  TEST_CASE("text: a chunk after the first record keeps its delimiter and its byte order mark") {
    TextSource source(bytes_of("\xEF\xBB\xBF" "1;0;0;0\n0;1;0;0"), 9, Delimiter::Auto, false);
    source.set_started(Delimiter::Semicolon);
    SourceRecord r;
    SourceProblem p;
    REQUIRE(source.next(r, p) == Status::Record);
    CHECK(texts(r) == S{"\xEF\xBB\xBF" "1", "0", "0", "0"});
    CHECK(r.line == 10);
    REQUIRE(source.next(r, p) == Status::Record);  // the last line needs no newline
    CHECK(texts(r) == S{"0", "1", "0", "0"});
    CHECK(source.next(r, p) == Status::End);
    CHECK(source.line_number() == 11);
  }

  TEST_CASE("JSON: a record's fields are its numbers, at their place") {
    SourceOptions options;
    JsonSlot slot;
    slot.form = *core::parse_form("quat");
    slot.count = 4;
    options.json.slots.push_back(slot);
    auto source = make_record_source(InputFormat::Json,
                                     bytes_of("{\"quat\": [1, 0, 0, 0]}\n{\"quat\": [1, 0]}\n{\"w\": 0, \"x\": 1, "
                                              "\"y\": 0, \"z\": 0}\n"),
                                     2, options);
    CHECK(source->json());
    SourceRecord r;
    SourceProblem p;
    REQUIRE(source->next(r, p) == Status::Record);
    CHECK(texts(r) == S{"1", "0", "0", "0"});
    CHECK(r.line == 3);
    REQUIRE(r.json != nullptr);
    REQUIRE(source->next(r, p) == Status::Bad);
    CHECK(p.at.line == 4);
    CHECK(p.at.column > 0);
    REQUIRE(source->next(r, p) == Status::Record);
    CHECK(texts(r) == S{"0", "1", "0", "0"});
    CHECK(source->next(r, p) == Status::End);
  }
}

TEST_SUITE("record_source") {
  TEST_CASE("a source tells the schema it found: a JSON record's form member names the form, text none") {
    JsonQuery q;
    JsonSlot slot;
    slot.form = *core::parse_form("quat");
    slot.count = 4;
    q.slots.push_back(slot);
    SourceOptions options;
    options.json = q;
    SourceRecord r;
    SourceProblem p;
    auto json = make_record_source(InputFormat::Json, bytes_of("{\"quat\": [1, 0, 0, 0]}\n"), 0, options);
    CHECK_FALSE(json->found_schema());  // nothing read yet
    REQUIRE(json->next(r, p) == Status::Record);
    const auto found = json->found_schema();
    REQUIRE(found);
    REQUIRE(found->forms.size() == 1);
    REQUIRE(found->forms[0]);
    CHECK(found->forms[0]->name() == "quat");
    auto bare = make_record_source(InputFormat::Json, bytes_of("{\"w\": 1, \"x\": 0, \"y\": 0, \"z\": 0}\n"), 0, options);
    REQUIRE(bare->next(r, p) == Status::Record);
    REQUIRE(bare->found_schema());
    CHECK_FALSE(bare->found_schema()->forms[0]);  // bare members name no form
    auto text = make_record_source(InputFormat::Text, bytes_of("1 0 0 0\n"), 0, {});
    REQUIRE(text->next(r, p) == Status::Record);
    CHECK_FALSE(text->found_schema());
  }

  TEST_CASE("positional arguments: records of the layout's size, an empty argument said where it stands") {
    auto source = make_argument_source({"1 0", "0 0", "", "0,1,0,0"}, {4, "quat", "4 numbers"});
    CHECK(source->positional());
    SourceRecord r;
    SourceProblem p;
    CHECK(source->next(r, p) == Status::Columns);
    CHECK(source->records() == 2);
    REQUIRE(source->next(r, p) == Status::Record);
    CHECK(texts(r) == S{"1", "0", "0", "0"});
    CHECK(r.index == 1);
    CHECK((*r.args)[r.first_field + 2] == 1);  // its third field is the second argument's
    REQUIRE(source->next(r, p) == Status::Bad);
    CHECK(p.at.text() == "argument 3");
    CHECK(p.what == "no numbers in this argument");
    REQUIRE(source->next(r, p) == Status::Record);
    CHECK(texts(r) == S{"0", "1", "0", "0"});
    CHECK(source->next(r, p) == Status::End);
  }

  TEST_CASE("positional arguments that make no whole records: said before any record") {
    SourceRecord r;
    SourceProblem p;
    auto short_one = make_argument_source({"1 0 0 0", "1"}, {4, "quat", "4 numbers"});
    REQUIRE(short_one->next(r, p) == Status::Stop);
    CHECK(p.kind == InputErrorKind::Count);
    CHECK(p.at.text() == "argument 2");
    CHECK(p.what == "quat takes 4 numbers per record, found 5 numbers in all (the last record is incomplete)");
    auto commas = make_argument_source({"1,,0,0,0"}, {4, "quat", "4 numbers"});
    REQUIRE(commas->next(r, p) == Status::Stop);
    CHECK(p.kind == InputErrorKind::Syntax);
    CHECK(p.what == "two commas in a row, with no number between them");
  }
}
