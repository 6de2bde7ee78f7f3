// Importing delimited text logs (a header row; comma, semicolon, tab or
// whitespace separated) into the recording layout (docs/formats.md,
// Recordings), streaming: the input is read in fixed blocks, a line may be at
// most `max_line_bytes` long, and the rows go out in bounded blocks, so memory
// stays at the block buffers whatever the file size or shape.
#pragma once

#include <cstddef>
#include <istream>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "lib/error.h"

namespace sn {

/// A line longer than this is an input error (a binary file or a log without line breaks).
inline constexpr std::size_t kCsvMaxLineBytes = std::size_t{1} << 20;
/// A header with more fields than this is an input error (the field table is bounded too).
inline constexpr std::size_t kCsvMaxFields = 4096;
/// Units written when none are given: dimensionless, so the default signal selection still finds the data.
inline constexpr const char* kCsvDefaultUnits = "1";

struct CsvImportOptions {
  std::optional<double> rate_hz;     ///< --rate; finite and > 0, else a usage error
  std::string time_column;           ///< "" = the first of time, t, timestamp, time_s, "time [s]" (any case)
  std::vector<std::string> columns;  ///< data columns in order; empty = every column but the time
  std::string units;                 ///< "" = kCsvDefaultUnits
  std::string dataset;               ///< "" = gyro for rate units, accel for acceleration units, else signal
  std::size_t max_line_bytes = kCsvMaxLineBytes;
};

/// What the header row resolved to, for the receiver of the rows.
struct CsvLayout {
  std::string dataset_path;       ///< "/gyro"
  std::string time_path;          ///< "/time" beside the dataset; "" without a time column
  std::vector<std::string> axes;  ///< names of the data columns, in order
  std::string units;
};

/// Receives what ParseCsv reads: the layout once, then the rows block by block.
class CsvSink {
 public:
  virtual ~CsvSink() = default;
  virtual Status Begin(const CsvLayout& layout) = 0;
  /// `rows` is row-major (count x axes); `times` has count values, or none without a time column.
  virtual Status Rows(std::span<const double> rows, std::span<const double> times) = 0;
};

/// Parses a log from `in`, named `source` in the messages. Input errors (one
/// line each, user text quoted to at most ~60 characters with control
/// characters escaped): over-long lines, no header, unknown or unnamed columns,
/// rows with the wrong field count, fields that are not finite numbers (NaN and
/// Inf text included, naming the line and column), no data rows. A leading
/// UTF-8 byte order mark is skipped. Usage errors: a --rate that is not finite
/// and > 0, a --dataset that collides with the time dataset.
Status ParseCsv(std::istream& in, const std::string& source, const CsvImportOptions& options, CsvSink& sink);

/// ParseCsv from the file `input`, written as a recording to `output` (under a
/// temporary name, renamed into place on success; an existing output is
/// replaced only when `overwrite`). The data dataset carries `units` and
/// `axes`, the time dataset (a float64 vector beside it) none, so the default
/// signal selection of the reader picks the data; --rate becomes the root
/// attribute `sample_rate_hz`, the input path the root attribute `source`.
Status ImportCsv(const std::string& input, const std::string& output, bool overwrite, const CsvImportOptions& options);

/// The same from a stream already open (a pipe whose first bytes were read
/// to tell its format), named `input` in the messages and the recording.
Status ImportCsv(std::istream& in, const std::string& input, const std::string& output, bool overwrite,
                 const CsvImportOptions& options);

}  // namespace sn
