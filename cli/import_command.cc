// sensornoise import LOG.csv [--rate HZ] [--time-column NAME] [--columns A,B,C] [--units U] -o REC.h5
//
// Converts a delimited text log (header row; comma, semicolon, tab or
// whitespace separated) to the contract's layout, streaming: memory is the
// block buffers only, whatever the file size.
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cli/command.h"
#include "lib/recording_writer.h"

namespace sn::cli {
namespace {

struct ImportOptions {
  std::string input;
  std::optional<double> rate_hz;
  std::string time_column;
  std::string columns;
  std::string units;
  std::string dataset;
  std::string output;
  bool force = false;
};

enum class Delimiter { kComma, kSemicolon, kTab, kWhitespace };

Delimiter Detect(const std::string& header) {
  const auto count = [&](char c) { return std::count(header.begin(), header.end(), c); };
  const long commas = count(','), semis = count(';'), tabs = count('\t');
  if (commas == 0 && semis == 0 && tabs == 0) return Delimiter::kWhitespace;
  if (tabs >= commas && tabs >= semis) return Delimiter::kTab;
  return semis > commas ? Delimiter::kSemicolon : Delimiter::kComma;
}

std::string_view Trim(std::string_view s) {
  while (!s.empty() && (std::isspace(static_cast<unsigned char>(s.front())) || s.front() == '"')) s.remove_prefix(1);
  while (!s.empty() && (std::isspace(static_cast<unsigned char>(s.back())) || s.back() == '"')) s.remove_suffix(1);
  return s;
}

void Split(std::string_view line, Delimiter d, std::vector<std::string_view>& out) {
  out.clear();
  if (d == Delimiter::kWhitespace) {
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
      if (i >= line.size()) break;
      std::size_t j = i;
      while (j < line.size() && !std::isspace(static_cast<unsigned char>(line[j]))) ++j;
      out.push_back(line.substr(i, j - i));
      i = j;
    }
    return;
  }
  const char sep = d == Delimiter::kComma ? ',' : d == Delimiter::kSemicolon ? ';' : '\t';
  std::size_t start = 0;
  for (;;) {
    const std::size_t end = line.find(sep, start);
    out.push_back(Trim(line.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start)));
    if (end == std::string_view::npos) break;
    start = end + 1;
  }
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

Status Run(const ImportOptions& o) {
  std::ifstream in(o.input, std::ios::binary);
  if (!in) return InputError(o.input + ": cannot open");
  std::string line;
  long long line_number = 0;
  // Header: the first non-empty line not starting with '#'.
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (!Trim(line).empty() && line[0] != '#') break;
  }
  if (Trim(line).empty()) return InputError(o.input + ": empty file (no header row)");
  const Delimiter delimiter = Detect(line);
  std::vector<std::string_view> fields;
  Split(line, delimiter, fields);
  std::vector<std::string> names(fields.begin(), fields.end());
  auto find = [&](const std::string& name) -> int {
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == name) return static_cast<int>(i);
    return -1;
  };
  int time_index = -1;
  if (!o.time_column.empty()) {
    time_index = find(o.time_column);
    if (time_index < 0) return InputError(o.input + ": no column named '" + o.time_column + "' in the header");
  } else {
    for (std::size_t i = 0; i < names.size(); ++i) {
      const std::string l = Lower(names[i]);
      if (l == "time" || l == "t" || l == "timestamp" || l == "time_s" || l == "time [s]") time_index = static_cast<int>(i);
    }
  }
  if (time_index < 0 && !o.rate_hz)
    return InputError(o.input + ": no time column (time, t, timestamp) and no --rate; give one of --time-column or --rate");
  std::vector<int> selected;
  std::vector<std::string> axes;
  if (!o.columns.empty()) {
    std::vector<std::string_view> wanted;
    Split(o.columns, Delimiter::kComma, wanted);
    for (std::string_view w : wanted) {
      const int index = find(std::string(w));
      if (index < 0) return InputError(o.input + ": no column named '" + std::string(w) + "' in the header");
      selected.push_back(index);
      axes.emplace_back(w);
    }
  } else {
    for (std::size_t i = 0; i < names.size(); ++i)
      if (static_cast<int>(i) != time_index) {
        selected.push_back(static_cast<int>(i));
        axes.push_back(names[i]);
      }
  }
  if (selected.empty()) return InputError(o.input + ": no data column to import");
  if (selected.size() > 16) return InputError(o.input + ": " + std::to_string(selected.size()) + " columns; at most 16 axes per signal (use --columns)");

  auto writer = RecordingWriter::Create(o.output, o.force);
  if (!writer) return std::unexpected(writer.error());
  const std::string dataset = "/" + (o.dataset.empty() ? DefaultDatasetName(o.units) : o.dataset);
  auto data_id = writer->AddSignal(dataset, 0, axes, o.units);
  if (!data_id) return std::unexpected(data_id.error());
  std::optional<int> time_id;
  if (time_index >= 0) {
    auto id = writer->AddSignal("/time", 0, {"t"}, "s", true);
    if (!id) return std::unexpected(id.error());
    time_id = *id;
  }
  if (o.rate_hz)
    if (auto ok = writer->SetAttribute("/", "sample_rate_hz", *o.rate_hz); !ok) return ok;
  if (auto ok = writer->SetAttribute("/", "source", o.input); !ok) return ok;

  constexpr std::size_t kBlockRows = 1 << 16;
  const std::size_t k = selected.size();
  std::vector<double> rows, times;
  rows.reserve(kBlockRows * k);
  times.reserve(kBlockRows);
  long long written = 0;
  const std::size_t expected_fields = names.size();
  auto flush = [&]() -> Status {
    if (auto ok = writer->WriteRows(*data_id, written, rows); !ok) return ok;
    if (time_id)
      if (auto ok = writer->WriteRows(*time_id, written, times); !ok) return ok;
    written += static_cast<long long>(rows.size() / k);
    rows.clear();
    times.clear();
    return {};
  };
  auto parse = [&](std::string_view text, double& value) {
    text = Trim(text);
    if (!text.empty() && text.front() == '+') text.remove_prefix(1);
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    return ec == std::errc() && ptr == text.data() + text.size() && !text.empty();
  };
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (Trim(line).empty() || line[0] == '#') continue;
    Split(line, delimiter, fields);
    if (fields.size() != expected_fields)
      return InputError(o.input + ": line " + std::to_string(line_number) + " has " + std::to_string(fields.size()) +
                        " fields, the header " + std::to_string(expected_fields));
    for (int index : selected) {
      double v = 0.0;
      if (!parse(fields[static_cast<std::size_t>(index)], v))
        return InputError(o.input + ": line " + std::to_string(line_number) + ", column '" + names[static_cast<std::size_t>(index)] +
                          "': '" + std::string(fields[static_cast<std::size_t>(index)]) + "' is not a number");
      rows.push_back(v);
    }
    if (time_id) {
      double t = 0.0;
      if (!parse(fields[static_cast<std::size_t>(time_index)], t))
        return InputError(o.input + ": line " + std::to_string(line_number) + ": time '" +
                          std::string(fields[static_cast<std::size_t>(time_index)]) + "' is not a number");
      times.push_back(t);
    }
    if (rows.size() >= kBlockRows * k)
      if (auto ok = flush(); !ok) return ok;
  }
  if (!rows.empty())
    if (auto ok = flush(); !ok) return ok;
  if (written == 0) return InputError(o.input + ": no data rows after the header");
  return writer->Commit();
}

}  // namespace

void RegisterImportCommand(CLI::App& root, std::vector<Command>& commands, const CommonFlags&) {
  auto options = std::make_shared<ImportOptions>();
  CLI::App* app = root.add_subcommand("import", "convert a delimited text log (CSV) to an HDF5 recording");
  app->add_option("input", options->input, "text log with a header row")->required();
  app->add_option("--rate", options->rate_hz, "sample rate [Hz] (else from the time column)")->check(CLI::PositiveNumber);
  app->add_option("--time-column", options->time_column, "name of the time column [s] (default: time, t or timestamp)");
  app->add_option("--columns", options->columns, "data columns to import, comma separated (default: all but time)");
  app->add_option("--units", options->units, "units of the data columns (rad/s, deg/s, m/s^2, g, ...)");
  app->add_option("--dataset", options->dataset, "dataset name (default: gyro for rate units, accel for acceleration units)");
  app->add_option("-o,--output", options->output, "output recording (.h5)")->required();
  app->add_flag("--force", options->force, "replace an existing output file");
  commands.push_back({app, [options] { return Run(*options); }});
}

}  // namespace sn::cli
