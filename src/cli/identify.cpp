// identify: which convention are these numbers in? (shared/CLI.md, "identify")
//
// Each record holds numbers of a FAMILY in an unknown convention (euler 3, quat 4, axisangle 4,
// rotvec 3, matrix 9), then the same rotation in the known FORM of -k (--in-units is the
// known side's unit). Every reading of core/identify.hpp is tried; the error of a reading on a
// record is the angle of R_reading R_known^T (radians), and a reading explains the data when its
// worst error over all records is at most --tolerance (default 1e-3 rad: kIdentifyDefaultTolerance,
// core/tolerances.hpp, says why).
//
// Readings are scored group by group: core::group_readings puts the readings that are one and
// the same function of the numbers together (decided on probe numbers, without the data), and
// one member stands for its group. Pruning: every group is scored on the first record, and only
// those within the tolerance go on to the next (with --frames, the 27648 Euler readings make 864
// groups, of which a handful at most outlast a random first record).
//
// Output, text: one line per group that explains the data, best (smallest worst error) first,
// at most kShownGroups of them:
//
//   WORST_ERROR  COMMAND  # N equivalent spellings
//
// WORST_ERROR in radians (3 significant digits); COMMAND a complete rotconv command line that
// reads the unknown numbers that way from the same records (convert, or inverse for an inverse
// reading, with -f, --cols for their order, --in-units for their unit, -t the known form, and
// --in-frame T --out-frame FLU when a change of axes is part of it, and --orthonormalize for
// matrices further from orthonormal than convert's default --tolerance), so that what it writes is
// the known rotation; N the size of the group (this spelling included). The spelling shown is
// the group's best: no inverse, no frame change, degrees, the angles in the order listed,
// intrinsic (upper case). When more than one group fits, a last line starting with '#' says how
// many and that more (or more varied) records would tell them apart. When none fits: a line
// "# no reading explains the data within X rad; the 5 closest:", the kClosest closest groups
// in the same format, an error on standard error, and status 1. The --cols of a command are
// those of a file of the same records (NUMBERs on the command line: write them to a file, one
// record a line).
//
// JSON (--format json): an array of objects {"command": "...", "worst_error": x, "records": n,
// "equivalents": ["...", ...] (the group's other spellings), "fits": true|false} in that order
// (when none fits: the closest, with "fits": false).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "cli/collect.hpp"
#include "cli/command.hpp"
#include "core/algebra.hpp"
#include "core/identify.hpp"
#include "io/number.hpp"
#include "io/writer.hpp"

namespace rotconv::cli {

namespace {

// The most groups the text output lists (JSON lists them all), and the closest shown when none fits.
constexpr std::size_t kShownGroups = 20;
constexpr std::size_t kClosest = 5;

struct Sample {
  std::array<double, 9> numbers{};
  core::Quaternion known;
};

class IdentifyJob {
 public:
  IdentifyJob(const Config& c, Diagnostics& diag) : c_(c), diag_(diag), reader_(c, diag, false) {}

  RecordReader& reader() { return reader_; }
  const std::vector<Sample>& samples() const { return samples_; }
  // matrix: the largest |R^T R - I| of the unknown numbers (the command reading them says
  // --orthonormalize when it is over convert's default --tolerance).
  double most_off() const { return most_off_; }
  // Each matrix replaced by its nearest rotation, as convert --orthonormalize reads it (an
  // orthonormal one to double precision stays as it is), so that the errors are those of the
  // printed command.
  void orthonormalize() {
    for (Sample& s : samples_) {
      core::Matrix3 m;
      for (int i = 0; i < 9; ++i) m[i / 3][i % 3] = s.numbers[static_cast<std::size_t>(i)];
      if (core::orthonormality_error(m) <= core::kOrthonormalEnough) continue;
      const auto n = core::nearest_rotation(m);
      if (!n) continue;
      for (int i = 0; i < 9; ++i) s.numbers[static_cast<std::size_t>(i)] = (*n)[i / 3][i % 3];
    }
  }

  bool fields(const io::Field* fields, std::size_t count, const Location& where, std::string_view) {
    if (!reader_.parse(fields, count, where, record_)) return c_.keep_going;
    const int n = core::family_size(c_.family);
    Sample s;
    for (int k = 0; k < n; ++k) {
      if (!std::isfinite(record_.numbers[k])) {
        diag_.error(where.field(reader_.field_of_number(k)), "expected a finite number");
        return c_.keep_going;
      }
      s.numbers[static_cast<std::size_t>(k)] = record_.numbers[k];
    }
    if (c_.family == core::Family::Quaternion && s.numbers[0] == 0 && s.numbers[1] == 0 && s.numbers[2] == 0 &&
        s.numbers[3] == 0) {
      diag_.error(where.record(), "the 4 unknown numbers are all zero: no reading makes a rotation of them");
      return c_.keep_going;
    }
    if (c_.family == core::Family::Matrix) {
      core::Matrix3 m;
      for (int i = 0; i < 9; ++i) m[i / 3][i % 3] = s.numbers[static_cast<std::size_t>(i)];
      const double off = core::orthonormality_error(m);
      most_off_ = std::max(most_off_, off);
      if (core::determinant(m) < 0) {
        diag_.error(where.record(),
                    "the 9 unknown numbers are a reflection (determinant < 0), not a rotation, in "
                    "either order");
        return c_.keep_going;
      }
      if (off > c_.fit_tolerance) {
        diag_.error(where.record(),
                    fmt::format("the 9 unknown numbers are not a rotation matrix in either order: |R^T R - I| is {}, "
                                "more than --tolerance {}",
                                io::number_string(off, {3, false}), io::number_string(c_.fit_tolerance, {})));
        return c_.keep_going;
      }
    }
    auto known = rotation_of(c_, c_.policy, record_, reader_, where, diag_, 1);
    if (!known) return c_.keep_going;
    s.known = known->q();
    samples_.push_back(s);
    return true;
  }
  int fast(std::string_view, long) { return 0; }

 private:
  const Config& c_;
  Diagnostics& diag_;
  RecordReader reader_;
  Record record_;
  std::vector<Sample> samples_;
  double most_off_ = 0;
};

// The angle of R_reading R_known^T, radians (infinite when the reading makes no rotation).
double error_of(const core::Reading& r, const Sample& s) {
  const auto q = core::evaluate(r, s.numbers.data());
  if (!q) return std::numeric_limits<double>::infinity();
  return core::rotation_angle(*q * core::conjugate(s.known));
}

// The rotconv command line that reads the unknown numbers as `r` does (see the top).
std::string command_line(const core::Reading& r, const Config& c, const RecordReader& reader, bool orthonormalize) {
  core::Form form;
  std::array<int, 9> cols{0, 1, 2, 3, 4, 5, 6, 7, 8};
  switch (r.family) {
    case core::Family::Euler:
      form.kind = core::FormKind::Euler;
      form.sequence = r.sequence;
      for (std::size_t k = 0; k < 3; ++k) cols[k] = r.order[k];
      break;
    case core::Family::Quaternion: form.scalar_last = r.scalar_last; break;
    case core::Family::AxisAngle:
      form.kind = core::FormKind::AxisAngle;
      if (r.angle_first) cols = {1, 2, 3, 0};
      break;
    case core::Family::RotationVector: form.kind = core::FormKind::RotationVector; break;
    case core::Family::Matrix:
      form.kind = core::FormKind::Matrix;
      form.column_major = r.column_major;
      break;
  }
  std::string s = r.inverse ? "rotconv inverse -f " : "rotconv -f ";
  s += form.name();
  s += " --cols ";
  for (int k = 0; k < core::family_size(r.family); ++k)
    s += fmt::format("{}{}", k == 0 ? "" : ",", reader.field_of_number(cols[static_cast<std::size_t>(k)]) + 1);
  if (orthonormalize) s += " --orthonormalize";
  if (core::family_has_angles(r.family))
    s += r.unit == core::AngleUnit::Degrees ? " --in-units deg" : " --in-units rad";
  const core::Form& known = c.schema.slots[1].form;
  s += " -t " + known.name();
  if (known.has_angles() && c.policy.unit == core::AngleUnit::Radians) s += " --out-units rad";
  if (r.frame != 0) {
    const char* name = core::identify_frame_name(r.frame);
    s += " --in-frame " + (name != nullptr ? std::string(name) : core::identify_frames()[static_cast<std::size_t>(r.frame)].letters()) +
         " --out-frame FLU";
  }
  return s;
}

struct Scored {
  std::size_t group;
  double worst;
};

// Best first: the smaller worst error (differences below rounding do not count), then the
// better spelling.
void sort_scored(std::vector<Scored>& s, const std::vector<std::vector<core::Reading>>& groups) {
  std::stable_sort(s.begin(), s.end(), [&](const Scored& a, const Scored& b) {
    const double ea = std::max(a.worst, core::kIdentifyEquivalent), eb = std::max(b.worst, core::kIdentifyEquivalent);
    if (ea != eb) return ea < eb;
    return core::better_spelling(groups[a.group][0], groups[b.group][0]);
  });
}

// One line of the output: a group of readings that explains the data (or comes closest).
struct Row {
  std::string command;                   // its best spelling's command line
  double worst = 0;                      // the largest error over the records, radians
  std::size_t records = 0;
  std::size_t spellings = 0;             // in the group, this one included
  std::vector<std::string> equivalents;  // the group's other spellings' command lines (JSON only)
  bool fits = false;
};

std::vector<Row> rows_of(const std::vector<Scored>& shown, const std::vector<std::vector<core::Reading>>& groups,
                         const Config& c, const RecordReader& reader, bool orthonormalize, std::size_t records,
                         bool fits, std::size_t most, bool equivalents) {
  std::vector<Row> rows;
  for (std::size_t i = 0; i < shown.size() && i < most; ++i) {
    const auto& g = groups[shown[i].group];
    Row row{command_line(g[0], c, reader, orthonormalize), shown[i].worst, records, g.size(), {}, fits};
    for (std::size_t k = 1; equivalents && k < g.size(); ++k)
      row.equivalents.push_back(command_line(g[k], c, reader, orthonormalize));
    rows.push_back(std::move(row));
  }
  return rows;
}

void write_text(io::Output& out, const std::vector<Row>& rows) {
  for (const Row& row : rows) {
    out.put(fmt::format("{:.3g}  {}  # {} equivalent spelling{}\n", row.worst, row.command, row.spellings,
                        row.spellings == 1 ? "" : "s"));
  }
}

// The JSON members of a row, in their order: each a column of io::JsonRows.
using JsonColumn = void (*)(io::JsonRows& json, const Row& row, const Config& c);
constexpr JsonColumn kJsonColumns[] = {
    [](io::JsonRows& json, const Row& row, const Config&) { json.string("command", row.command); },
    [](io::JsonRows& json, const Row& row, const Config& c) { json.number("worst_error", row.worst, c.number); },
    [](io::JsonRows& json, const Row& row, const Config&) {
      json.integer("records", static_cast<long long>(row.records));
    },
    [](io::JsonRows& json, const Row& row, const Config&) { json.strings("equivalents", row.equivalents); },
    [](io::JsonRows& json, const Row& row, const Config&) { json.boolean("fits", row.fits); },
};

void write_json(io::Output& out, const std::vector<Row>& rows, const Config& c) {
  io::JsonRows json(out);
  for (const Row& row : rows) {
    json.row();
    for (JsonColumn column : kJsonColumns) column(json, row, c);
  }
  json.finish();
}

int run_identify(const Config& c, int in_fd, io::Output& out, Diagnostics& diag) {
  IdentifyJob job(c, diag);
  const int status = read_records(c, in_fd, out, diag, job.reader(), job);
  if (status != 0) return status;
  if (diag.errors() > 0 && !c.keep_going) return conclude(out, diag, 1);
  const bool orthonormalize = job.most_off() > core::kDefaultTolerance;
  if (orthonormalize) job.orthonormalize();
  const auto& samples = job.samples();
  if (samples.empty()) {
    diag.error(records_place(c), fmt::format("identify over no records: each record holds the {} numbers, then the "
                                             "known rotation in {}",
                                             core::family_name(c.family), c.schema.slots[1].form.name()));
    return conclude(out, diag, 1);
  }
  const auto groups = core::group_readings(c.family, c.frames);
  // Pruned: every group on the first record, only those still within the tolerance on the next.
  std::vector<Scored> alive;
  alive.reserve(groups.size());
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const double e = error_of(groups[g][0], samples[0]);
    if (e <= c.fit_tolerance) alive.push_back({g, e});
  }
  for (std::size_t r = 1; r < samples.size() && !alive.empty(); ++r) {
    std::size_t kept = 0;
    for (const Scored& s : alive) {
      const double e = std::max(s.worst, error_of(groups[s.group][0], samples[r]));
      if (e <= c.fit_tolerance) alive[kept++] = {s.group, e};
    }
    alive.resize(kept);
  }
  const bool fits = !alive.empty();
  if (!fits) {
    // The closest: every group over every record (only on this path).
    for (std::size_t g = 0; g < groups.size(); ++g) {
      double worst = 0;
      for (const Sample& s : samples) worst = std::max(worst, error_of(groups[g][0], s));
      alive.push_back({g, worst});
    }
  }
  sort_scored(alive, groups);
  if (!fits) alive.resize(std::min(alive.size(), kClosest));
  if (c.format == io::Format::Json) {
    write_json(out, rows_of(alive, groups, c, job.reader(), orthonormalize, samples.size(), fits, alive.size(), true), c);
  } else {
    if (!fits)
      out.put(fmt::format("# no reading explains the data within {} rad; the {} closest:\n",
                          io::number_string(c.fit_tolerance, {}), alive.size()));
    write_text(out, rows_of(alive, groups, c, job.reader(), orthonormalize, samples.size(), fits, kShownGroups, false));
    if (fits && alive.size() > kShownGroups)
      out.put(fmt::format("# and {} more (--format json lists them all)\n", alive.size() - kShownGroups));
    if (fits && alive.size() > 1)
      out.put(
          fmt::format("# {} groups of readings that are not equivalent explain {} record{}: more (or more varied) "
                      "records would tell them apart\n",
                      alive.size(), samples.size(), samples.size() == 1 ? "" : "s"));
  }
  out.flush();
  if (!fits)
    diag.error(records_place(c),
               fmt::format("no reading of the {} numbers explains the {} record{} within --tolerance {} rad; the {} "
                           "closest are listed",
                           core::family_name(c.family), samples.size(), samples.size() == 1 ? "" : "s",
                           io::number_string(c.fit_tolerance, {}), alive.size()));
  return conclude(out, diag, fits ? 0 : 1);
}


std::optional<std::string> configure_identify(const Options& raw, Config& c) {
  constexpr const char* kFamilies = "euler, quat, axisangle, rotvec or matrix";
  if (raw.from.empty())
    return fmt::format("-f/--from is missing: name the family of the unknown numbers: {}", kFamilies);
  const auto family = core::parse_family(raw.from);
  if (!family)
    return fmt::format("-f {}: expected a family of numbers, {} (identify finds their convention)",
                       quote_value(raw.from), kFamilies);
  c.family = *family;
  if (raw.known.empty()) return "-k/--known is missing: name the form of the known rotation, e.g. -k quat or -k matrix";
  if (raw.known == "angle" || raw.known == "vector")
    return fmt::format(
        "-k {}: the known side must be a rotation form (quat, euler:SEQ, axisangle, rotvec, matrix, "
        "...); {} is only an output",
        raw.known, raw.known);
  const auto known = core::parse_form(raw.known);
  if (!known) return "-k " + quote_value(raw.known) + ": " + shown(known.error());
  if (c.format != io::Format::Text && c.format != io::Format::Json)
    return fmt::format("--format {}: identify writes text or json", raw.format);
  c.frames = raw.frames;
  c.fit_tolerance = raw.tolerance.empty() ? core::kIdentifyDefaultTolerance : c.policy.tolerance;
  // The known side's matrices may be as rounded as the unknown numbers.
  c.policy.tolerance = c.fit_tolerance;
  const int n = core::family_size(c.family);
  Slot unknown{Slot::Kind::Numbers, core::Role::Orientation, {}, n, fmt::format("{} ({} numbers)", core::family_name(c.family), n)};
  Slot given{Slot::Kind::Rotation, core::Role::Orientation, *known, 0, fmt::format("{} ({})", known->name(), known->size())};
  c.schema.slots = {unknown, given};
  c.from = *known;
  return std::nullopt;
}

}  // namespace

const CommandSpec kIdentifyCommand = {
    .name = "identify",
    .id = Command::Identify,
    .summary = "which convention are these numbers in? (every reading, against known rotations)",
    .description = "Which convention the numbers of each record are in: every reading of the family, scored against the known "
    "rotation that follows them",
    .usage = "-f FAMILY -k FORM [--frames] [--tolerance X] [--format text|json] [options] [NUMBER...]",
    .configure = configure_identify,
    .run = run_identify,
    .footer = "\nOutput (text): one line per group of equivalent readings that explains every record, best first:\n"
    "  WORST_ERROR  COMMAND  # N equivalent spellings\n"
    "WORST_ERROR is the largest angle of R_reading R_known^T over the records (radians); COMMAND reads the\n"
    "unknown numbers of the same records that way and writes the known form; N counts the spellings of\n"
    "the same function of the numbers. A last '#' line says when several groups fit. When none fits, the\n"
    "5 closest are listed under a line saying so and the exit status is 1. COMMAND's --cols are those of a\n"
    "file of the same records (NUMBERs given as arguments: put them in one, a record a line).\n"
    "--format json: [{\"command\", \"worst_error\", \"records\", \"equivalents\", \"fits\"}, ...].\n\n"
    "Forms, formats, conventions and examples: man rotconv",
    .reads_form = false,
    .default_output = CommandSpec::Output::Every,
};

}  // namespace rotconv::cli
