#include "lib/csv_import.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string_view>

#include "lib/atomic_file.h"
#include "lib/recording_writer.h"

namespace sn {
namespace {

constexpr std::size_t kReadBlockBytes = std::size_t{1} << 16;
constexpr std::size_t kBlockRows = std::size_t{1} << 16;
constexpr std::size_t kMaxAxes = 16;         // docs/formats.md, Recordings
constexpr std::size_t kMaxQuotedChars = 60;  // of user text in one message
constexpr std::size_t kMaxAxisNameBytes = 256;

// Control characters escaped, so that a message is always one line.
std::string Escaped(char c) {
  const auto u = static_cast<unsigned char>(c);
  if (c == '\n') return "\\n";
  if (c == '\r') return "\\r";
  if (c == '\t') return "\\t";
  if (u < 0x20 || u == 0x7f) {
    char buf[8];
    std::snprintf(buf, sizeof buf, "\\x%02x", u);
    return buf;
  }
  return std::string(1, c);
}

void AppendEscaped(std::string& out, std::string_view text) {
  for (const char c : text) out += Escaped(c);
}

bool IsContinuation(char c) { return (static_cast<unsigned char>(c) & 0xC0) == 0x80; }

// User text in a message, in single quotes: at most kMaxQuotedChars characters
// as printed (escapes count), cut on a UTF-8 character boundary and marked "...".
std::string Quote(std::string_view text) {
  std::string body;
  std::size_t i = 0;
  for (; i < text.size(); ++i) {
    const std::string piece = Escaped(text[i]);
    if (body.size() + piece.size() > kMaxQuotedChars) break;
    body += piece;
  }
  const bool cut = i < text.size();
  // Bytes >= 0x80 are copied as they are, one for one, so the incomplete
  // character's bytes are the last ones of `body`.
  while (cut && i > 0 && IsContinuation(text[i]) && static_cast<unsigned char>(text[i - 1]) >= 0x80) {
    --i;
    body.pop_back();
  }
  return "'" + body + (cut ? "..." : "") + "'";
}

// File names are shown whole (the user must recognise them), but escaped.
std::string Printable(std::string_view text) {
  std::string out;
  AppendEscaped(out, text);
  return out;
}

// Lines from a stream by fixed blocks; a line longer than the limit is an
// error before it is held, so a file without line breaks costs one block and
// one limit-sized line, not its size.
class LineReader {
 public:
  LineReader(std::istream& in, std::string source, std::size_t max_line_bytes)
      : in_(in), source_(std::move(source)), max_line_(max_line_bytes), block_(kReadBlockBytes) {}

  /// The next line without its terminator ("\n" or "\r\n"); false at the end.
  Expected<bool> Next(std::string& line) {
    line.clear();
    bool any = false;
    for (;;) {
      if (pos_ == end_) {
        if (eof_) break;
        in_.read(block_.data(), static_cast<std::streamsize>(block_.size()));
        const auto got = static_cast<std::size_t>(in_.gcount());
        if (in_.bad()) return InputError(source_ + ": read failed after line " + std::to_string(line_number_));
        eof_ = got < block_.size();
        pos_ = 0;
        end_ = got;
        if (got == 0) break;
      }
      any = true;
      const char* begin = block_.data() + pos_;
      const auto* newline = static_cast<const char*>(std::memchr(begin, '\n', end_ - pos_));
      const std::size_t take = newline ? static_cast<std::size_t>(newline - begin) : end_ - pos_;
      if (line.size() + take > max_line_)
        return InputError(source_ + ": line " + std::to_string(line_number_ + 1) + " is longer than " +
                          std::to_string(max_line_) + " bytes (a binary file, or no line breaks?)");
      line.append(begin, take);
      pos_ += take;
      if (newline) {
        ++pos_;
        break;
      }
    }
    if (!any) return false;
    ++line_number_;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return true;
  }
  [[nodiscard]] long long line_number() const { return line_number_; }

 private:
  std::istream& in_;
  std::string source_;
  std::size_t max_line_;
  std::vector<char> block_;
  std::size_t pos_ = 0, end_ = 0;
  bool eof_ = false;
  long long line_number_ = 0;
};

enum class Delimiter { kComma, kSemicolon, kTab, kWhitespace };

Delimiter Detect(std::string_view header) {
  const auto count = [&](char c) { return std::count(header.begin(), header.end(), c); };
  const long commas = count(','), semis = count(';'), tabs = count('\t');
  if (commas == 0 && semis == 0 && tabs == 0) return Delimiter::kWhitespace;
  if (tabs >= commas && tabs >= semis) return Delimiter::kTab;
  return semis > commas ? Delimiter::kSemicolon : Delimiter::kComma;
}

bool IsSpace(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }

std::string_view Trim(std::string_view s) {
  while (!s.empty() && (IsSpace(s.front()) || s.front() == '"')) s.remove_prefix(1);
  while (!s.empty() && (IsSpace(s.back()) || s.back() == '"')) s.remove_suffix(1);
  return s;
}

bool Blank(std::string_view line) { return Trim(line).empty(); }

// Splits into at most `keep` fields in `out` and returns how many there are,
// so that a line of a million separators costs no million-entry table.
std::size_t Split(std::string_view line, Delimiter d, std::size_t keep, std::vector<std::string_view>& out) {
  out.clear();
  std::size_t count = 0;
  auto add = [&](std::string_view field) {
    if (count++ < keep) out.push_back(field);
  };
  if (d == Delimiter::kWhitespace) {
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && IsSpace(line[i])) ++i;
      if (i >= line.size()) break;
      std::size_t j = i;
      while (j < line.size() && !IsSpace(line[j])) ++j;
      add(line.substr(i, j - i));
      i = j;
    }
    return count;
  }
  const char sep = d == Delimiter::kComma ? ',' : d == Delimiter::kSemicolon ? ';' : '\t';
  std::size_t start = 0;
  for (;;) {
    const std::size_t end = line.find(sep, start);
    add(Trim(line.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start)));
    if (end == std::string_view::npos) break;
    start = end + 1;
  }
  return count;
}

std::string Lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::string DefaultDatasetName(const std::string& units) {
  static const char* kRate[] = {"rad/s", "deg/s", "deg/h", "dps", "rad/sec"};
  static const char* kAccel[] = {"m/s^2", "m/s2", "g", "mg", "ug"};
  for (const char* u : kRate)
    if (units == u) return "gyro";
  for (const char* u : kAccel)
    if (units == u) return "accel";
  return "signal";
}

// The axes attribute is a comma-separated list read back by name (docs/formats.md).
std::optional<std::string> AxisNameProblem(std::string_view name) {
  if (name.empty()) return "has no name";
  if (name.size() > kMaxAxisNameBytes) return "has a name longer than " + std::to_string(kMaxAxisNameBytes) + " bytes";
  for (const char c : name) {
    const auto u = static_cast<unsigned char>(c);
    if (c == ',') return "has a comma in its name";
    if (u < 0x20 || u == 0x7f) return "has a control character in its name";
  }
  return std::nullopt;
}

enum class NumberProblem { kNone, kNotANumber, kNotFinite, kOutOfRange };

NumberProblem ParseNumber(std::string_view text, double& value) {
  text = Trim(text);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text.empty()) return NumberProblem::kNotANumber;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec == std::errc::result_out_of_range && ptr == text.data() + text.size()) return NumberProblem::kOutOfRange;
  if (ec != std::errc() || ptr != text.data() + text.size()) return NumberProblem::kNotANumber;
  // from_chars reads nan and inf text; a recording must hold finite samples.
  if (!std::isfinite(value)) return NumberProblem::kNotFinite;
  return NumberProblem::kNone;
}

const char* Describe(NumberProblem p) {
  switch (p) {
    case NumberProblem::kNotFinite:
      return "is not a finite number (NaN and Inf are not samples)";
    case NumberProblem::kOutOfRange:
      return "is out of the float64 range";
    default:
      return "is not a number";
  }
}

std::string ParentOf(const std::string& path) {
  const auto slash = path.rfind('/');
  return slash == 0 || slash == std::string::npos ? "" : path.substr(0, slash);
}

class WriterSink final : public CsvSink {
 public:
  WriterSink(std::string input, std::string output, bool overwrite, std::optional<double> rate_hz)
      : input_(std::move(input)), output_(std::move(output)), overwrite_(overwrite), rate_hz_(rate_hz) {}

  Status Begin(const CsvLayout& layout) override {
    auto writer = RecordingWriter::Create(output_, overwrite_, {input_});
    if (!writer) return std::unexpected(writer.error());
    writer_.emplace(std::move(*writer));
    axes_ = layout.axes.size();
    auto data = writer_->AddSignal(layout.dataset_path, 0, layout.axes, layout.units);
    if (!data) return std::unexpected(data.error());
    data_id_ = *data;
    if (!layout.time_path.empty()) {
      // No units on the time: the default selection takes every dataset with units as a signal.
      auto time = writer_->AddSignal(layout.time_path, 0, {"t"}, "", true);
      if (!time) return std::unexpected(time.error());
      time_id_ = *time;
    }
    if (rate_hz_)
      if (auto ok = writer_->SetAttribute("/", "sample_rate_hz", *rate_hz_); !ok) return ok;
    return writer_->SetAttribute("/", "source", input_);
  }

  Status Rows(std::span<const double> rows, std::span<const double> times) override {
    if (auto ok = writer_->WriteRows(data_id_, written_, rows); !ok) return ok;
    if (time_id_)
      if (auto ok = writer_->WriteRows(*time_id_, written_, times); !ok) return ok;
    written_ += static_cast<long long>(rows.size() / axes_);
    return {};
  }

  Status Commit() { return writer_->Commit(); }

 private:
  std::string input_, output_;
  bool overwrite_;
  std::optional<double> rate_hz_;
  std::optional<RecordingWriter> writer_;
  std::size_t axes_ = 1;
  int data_id_ = -1;
  std::optional<int> time_id_;
  long long written_ = 0;
};

}  // namespace

Status ParseCsv(std::istream& in, const std::string& source_name, const CsvImportOptions& o, CsvSink& sink) {
  const std::string source = Printable(source_name);
  if (o.rate_hz && !(std::isfinite(*o.rate_hz) && *o.rate_hz > 0.0))
    return UsageError("--rate " + std::to_string(*o.rate_hz) + ": the sample rate must be finite and > 0 Hz");
  LineReader reader(in, source, o.max_line_bytes);
  std::string line;
  // Header: the first non-blank line not starting with '#'.
  bool have_header = false;
  for (;;) {
    auto more = reader.Next(line);
    if (!more) return std::unexpected(more.error());
    if (!*more) break;
    if (reader.line_number() == 1 && line.starts_with("\xEF\xBB\xBF")) line.erase(0, 3);
    if (!Blank(line) && line[0] != '#') {
      have_header = true;
      break;
    }
  }
  if (!have_header) return InputError(source + ": empty file (no header row)");
  const long long header_line = reader.line_number();
  const Delimiter delimiter = Detect(line);
  std::vector<std::string_view> fields;
  const std::size_t header_fields = Split(line, delimiter, kCsvMaxFields, fields);
  if (header_fields > kCsvMaxFields)
    return InputError(source + ": the header (line " + std::to_string(header_line) + ") has " +
                      std::to_string(header_fields) + " fields; at most " + std::to_string(kCsvMaxFields));
  const std::vector<std::string> names(fields.begin(), fields.end());
  auto find = [&](std::string_view name) -> int {
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == name) return static_cast<int>(i);
    return -1;
  };

  int time_index = -1;
  if (!o.time_column.empty()) {
    time_index = find(Trim(o.time_column));
    if (time_index < 0) return InputError(source + ": no column named " + Quote(o.time_column) + " in the header");
  } else {
    for (std::size_t i = 0; i < names.size() && time_index < 0; ++i) {
      const std::string l = Lower(names[i]);
      if (l == "time" || l == "t" || l == "timestamp" || l == "time_s" || l == "time [s]")
        time_index = static_cast<int>(i);
    }
  }
  if (time_index < 0 && !o.rate_hz)
    return InputError(source +
                      ": no time column (time, t, timestamp) and no --rate; give one of --time-column or --rate");

  std::vector<int> selected;
  CsvLayout layout;
  if (!o.columns.empty()) {
    for (const std::string& wanted : o.columns) {
      const int index = find(Trim(wanted));
      if (index < 0) return InputError(source + ": no column named " + Quote(wanted) + " in the header");
      selected.push_back(index);
    }
  } else {
    for (std::size_t i = 0; i < names.size(); ++i)
      if (static_cast<int>(i) != time_index) selected.push_back(static_cast<int>(i));
  }
  if (selected.empty()) return InputError(source + ": no data column to import");
  if (selected.size() > kMaxAxes)
    return InputError(source + ": " + std::to_string(selected.size()) + " columns; at most " +
                      std::to_string(kMaxAxes) + " axes per signal (use --columns)");
  for (int index : selected) {
    const std::string& name = names[static_cast<std::size_t>(index)];
    if (auto problem = AxisNameProblem(name))
      return InputError(source + ": column " + std::to_string(index + 1) + (name.empty() ? "" : " " + Quote(name)) +
                        " of the header " + *problem);
    layout.axes.push_back(name);
  }

  std::string dataset = o.dataset;
  while (!dataset.empty() && dataset.front() == '/') dataset.erase(0, 1);
  layout.units = o.units.empty() ? kCsvDefaultUnits : o.units;
  layout.dataset_path = "/" + (dataset.empty() ? DefaultDatasetName(o.units) : dataset);
  if (time_index >= 0) {
    layout.time_path = ParentOf(layout.dataset_path) + "/time";
    if (layout.time_path == layout.dataset_path)
      return UsageError("--dataset " + Quote(o.dataset) + ": the time column is written there; choose another name");
  }
  if (auto ok = sink.Begin(layout); !ok) return ok;

  const std::size_t k = selected.size();
  // Grown as rows come (short logs stay small), flushed at kBlockRows rows.
  std::vector<double> rows, times;
  long long row_count = 0;
  auto flush = [&]() -> Status {
    if (auto ok = sink.Rows(rows, times); !ok) return ok;
    row_count += static_cast<long long>(rows.size() / k);
    rows.clear();
    times.clear();
    return {};
  };
  auto bad_field = [&](int index, NumberProblem problem) {
    const auto i = static_cast<std::size_t>(index);
    return InputError(source + ": line " + std::to_string(reader.line_number()) + ", column " +
                      std::to_string(index + 1) + " " + Quote(names[i]) + ": " + Quote(fields[i]) + " " +
                      Describe(problem));
  };
  for (;;) {
    auto more = reader.Next(line);
    if (!more) return std::unexpected(more.error());
    if (!*more) break;
    if (Blank(line) || line[0] == '#') continue;
    const std::size_t count = Split(line, delimiter, names.size(), fields);
    if (count != names.size())
      return InputError(source + ": line " + std::to_string(reader.line_number()) + " has " + std::to_string(count) +
                        " fields, the header " + std::to_string(names.size()));
    for (int index : selected) {
      double v = 0.0;
      if (const NumberProblem p = ParseNumber(fields[static_cast<std::size_t>(index)], v); p != NumberProblem::kNone)
        return bad_field(index, p);
      rows.push_back(v);
    }
    if (time_index >= 0) {
      double t = 0.0;
      if (const NumberProblem p = ParseNumber(fields[static_cast<std::size_t>(time_index)], t);
          p != NumberProblem::kNone)
        return bad_field(time_index, p);
      times.push_back(t);
    }
    if (rows.size() >= kBlockRows * k)
      if (auto ok = flush(); !ok) return ok;
  }
  if (!rows.empty())
    if (auto ok = flush(); !ok) return ok;
  if (row_count == 0)
    return InputError(source + ": no data rows after the header (line " + std::to_string(header_line) + ")");
  return {};
}

Status ImportCsv(const std::string& input, const std::string& output, bool overwrite, const CsvImportOptions& options) {
  std::error_code ec;
  if (std::filesystem::is_directory(input, ec))
    return InputError(Printable(input) + ": is a directory, not a text log");
  std::ifstream in(input, std::ios::binary);
  if (!in) return InputError(Printable(input) + ": cannot open");
  return ImportCsv(in, input, output, overwrite, options);
}

Status ImportCsv(std::istream& in, const std::string& input, const std::string& output, bool overwrite,
                 const CsvImportOptions& options) {
  // Before reading a line: an empty name, an existing file, the log itself.
  if (auto ok = CheckOutputPath(output, overwrite, {input}); !ok) return ok;
  WriterSink sink(input, output, overwrite, options.rate_hz);
  if (auto ok = ParseCsv(in, input, options, sink); !ok) return ok;
  return sink.Commit();
}

}  // namespace sn
