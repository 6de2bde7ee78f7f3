// libFuzzer target: the CSV importer's parser (lib/csv_import.h). The first
// byte picks the options (--rate, --columns, --time-column, a small line
// limit), the rest is the log. Checks what the importer promises: the layout
// before any row, whole rows of finite values, and errors of one short line.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "lib/csv_import.h"
#include "tests/fuzz/fuzz_check.h"

namespace {

using sn::fuzz::Check;

class CheckingSink final : public sn::CsvSink {
 public:
  sn::Status Begin(const sn::CsvLayout& layout) override {
    Check(!begun_, "Begin called twice");
    begun_ = true;
    axes_ = layout.axes.size();
    has_time_ = !layout.time_path.empty();
    Check(axes_ >= 1 && axes_ <= 16, "axis count outside 1..16");
    Check(!layout.units.empty(), "no units in the layout");
    Check(layout.dataset_path.size() > 1 && layout.dataset_path[0] == '/', "dataset path", layout.dataset_path);
    for (const std::string& a : layout.axes)
      Check(!a.empty() && a.find(',') == std::string::npos, "axis name unusable in the axes attribute", a);
    return {};
  }
  sn::Status Rows(std::span<const double> rows, std::span<const double> times) override {
    Check(begun_, "Rows before Begin");
    Check(!rows.empty() && rows.size() % axes_ == 0, "a block of partial rows");
    Check(has_time_ ? times.size() * axes_ == rows.size() : times.empty(), "times do not match the rows");
    for (double v : rows) Check(std::isfinite(v), "a non-finite sample");
    for (double t : times) Check(std::isfinite(t), "a non-finite time");
    return {};
  }

 private:
  bool begun_ = false;
  bool has_time_ = false;
  std::size_t axes_ = 1;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::uint8_t mode = data[0];
  sn::CsvImportOptions options;
  if (mode & 1) options.rate_hz = 100.0;
  if (mode & 2) options.columns = {"a", "b"};
  if (mode & 4) options.time_column = "t";
  if (mode & 8) options.max_line_bytes = 64;
  if (mode & 16) options.units = "rad/s";
  std::istringstream in(std::string(reinterpret_cast<const char*>(data) + 1, size - 1));
  CheckingSink sink;
  const sn::Status status = sn::ParseCsv(in, "fuzz.csv", options, sink);
  if (!status) {
    const std::string& m = status.error().message;
    sn::fuzz::CheckOneLine(m);
    // User text is quoted to ~60 characters: two quotes and the fixed words stay far below this.
    Check(m.size() < 400, "an error message longer than 400 bytes", m);
    for (char c : m) Check(static_cast<unsigned char>(c) >= 0x20 && c != 0x7f, "a control character in a message", m);
  }
  return 0;
}
