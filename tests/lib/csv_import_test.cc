// The CSV importer's parser (lib/csv_import.h) on hostile and odd inputs:
// bounded lines and reads, the byte order mark, non-finite text, bounded and
// one-line messages, and the layout that the reader's default selection accepts.
#include "lib/csv_import.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <streambuf>
#include <string>
#include <vector>

#include "lib/recording.h"
#include "tests/support/h5_fixture.h"

namespace sn {
namespace {

// Keeps what ParseCsv delivers.
class Collect final : public CsvSink {
 public:
  Status Begin(const CsvLayout& l) override {
    layout = l;
    ++begins;
    return {};
  }
  Status Rows(std::span<const double> r, std::span<const double> t) override {
    rows.insert(rows.end(), r.begin(), r.end());
    times.insert(times.end(), t.begin(), t.end());
    ++blocks;
    return {};
  }
  CsvLayout layout;
  std::vector<double> rows, times;
  int begins = 0, blocks = 0;
};

Status Parse(const std::string& text, const CsvImportOptions& options, Collect& sink) {
  std::istringstream in(text);
  return ParseCsv(in, "log.csv", options, sink);
}

Error ParseError(const std::string& text, const CsvImportOptions& options = {}) {
  Collect sink;
  const Status s = Parse(text, options, sink);
  EXPECT_FALSE(s.has_value()) << text.substr(0, 80);
  return s ? Error{} : s.error();
}

void ExpectOneShortLine(const Error& e) {
  EXPECT_EQ(e.message.find('\n'), std::string::npos) << e.message;
  EXPECT_EQ(e.message.find('\r'), std::string::npos) << e.message;
  EXPECT_LT(e.message.size(), 300u) << e.message.substr(0, 400);
}

// An endless newline-free stream that counts what was taken from it.
class EndlessBytes final : public std::streambuf {
 public:
  explicit EndlessBytes(char c) : block_(1 << 16, c) {}
  std::size_t served = 0;

 protected:
  int_type underflow() override {
    if (served >= (std::size_t{2} << 30)) return traits_type::eof();  // a 2 GB file
    setg(block_.data(), block_.data(), block_.data() + block_.size());
    served += block_.size();
    return traits_type::to_int_type(block_[0]);
  }

 private:
  std::string block_;
};

TEST(CsvImport, ALineWithoutBreaksStopsAtTheLimitAfterReadingLittleMoreThanIt) {
  EndlessBytes bytes('7');
  std::istream in(&bytes);
  Collect sink;
  CsvImportOptions o;
  o.rate_hz = 100.0;
  const Status s = ParseCsv(in, "big.csv", o, sink);
  ASSERT_FALSE(s.has_value());
  EXPECT_EQ(s.error().code, ErrorCode::kInput);
  EXPECT_NE(s.error().message.find("big.csv: line 1 is longer than 1048576 bytes"), std::string::npos)
      << s.error().message;
  ExpectOneShortLine(s.error());
  EXPECT_LE(bytes.served, kCsvMaxLineBytes + (std::size_t{2} << 16)) << "read past the limit";
  EXPECT_EQ(sink.begins, 0);
}

TEST(CsvImport, TheLimitCountsTheLineNumberAndLetsShorterLinesThrough) {
  CsvImportOptions o;
  o.max_line_bytes = 16;
  Collect ok;
  ASSERT_TRUE(Parse("time,gx\n0,1\n0.5,2\n", o, ok).has_value());
  const Error e = ParseError("time,gx\n0,1\n0.5,2\n" + std::string(40, '1') + "\n", o);
  EXPECT_NE(e.message.find("line 4 is longer than 16 bytes"), std::string::npos) << e.message;
}

TEST(CsvImport, AByteOrderMarkDoesNotHideTheTimeColumn) {
  Collect sink;
  ASSERT_TRUE(Parse("\xEF\xBB\xBFtime,gx,gy\n0,1,2\n0.01,3,4\n", {}, sink).has_value());
  EXPECT_EQ(sink.layout.time_path, "/time");
  EXPECT_EQ(sink.layout.axes, (std::vector<std::string>{"gx", "gy"}));
  EXPECT_EQ(sink.times, (std::vector<double>{0.0, 0.01}));
  // Only at the start of the file: elsewhere the bytes are data, and not a number.
  const Error e = ParseError(
      "time,gx\n0,\xEF\xBB\xBF"
      "1\n");
  EXPECT_NE(e.message.find("line 2"), std::string::npos) << e.message;
}

TEST(CsvImport, NanAndInfTextAreInputErrorsNamingLineAndColumn) {
  for (const char* word : {"nan", "NaN", "-nan", "+nan", "inf", "-inf", "Infinity", "nan(0x1)"}) {
    const Error e = ParseError(std::string("time,gx,gy\n0,1,2\n0.01,3,") + word + "\n");
    EXPECT_EQ(e.code, ErrorCode::kInput) << word;
    EXPECT_NE(e.message.find("line 3, column 3 'gy'"), std::string::npos) << e.message;
    EXPECT_NE(e.message.find("not a finite number"), std::string::npos) << e.message;
  }
  const Error t = ParseError("time,gx\nnan,1\n");
  EXPECT_NE(t.message.find("line 2, column 1 'time'"), std::string::npos) << t.message;
  const Error big = ParseError("time,gx\n0,1e999\n");
  EXPECT_NE(big.message.find("out of the float64 range"), std::string::npos) << big.message;
}

TEST(CsvImport, ARateThatIsNotFiniteAndPositiveIsAUsageError) {
  for (double rate : {std::nan(""), HUGE_VAL, -HUGE_VAL, 0.0, -10.0}) {
    CsvImportOptions o;
    o.rate_hz = rate;
    const Error e = ParseError("gx\n1\n2\n", o);
    EXPECT_EQ(e.code, ErrorCode::kUsage) << rate << ": " << e.message;
  }
}

TEST(CsvImport, UserTextInMessagesIsCutAndEscaped) {
  const std::string huge((1 << 20) - 100, 'x');  // 1 MB, within the line limit
  // A 1 MB field that is not a number.
  Error e = ParseError("time,gx\n0," + huge + "\n");
  ExpectOneShortLine(e);
  EXPECT_NE(e.message.find(std::string(60, 'x') + "...'"), std::string::npos) << e.message;
  // A 1 MB column name asked for, with a line break in it.
  CsvImportOptions o;
  o.columns = {"a\nb" + huge};
  e = ParseError("time,gx\n0,1\n", o);
  ExpectOneShortLine(e);
  EXPECT_NE(e.message.find("'a\\nb"), std::string::npos) << e.message;
  // Carriage returns, tabs and other control bytes inside a field.
  e = ParseError(std::string("time,gx\n0,1\r2\x01\x7f\n"));
  ExpectOneShortLine(e);
  EXPECT_NE(e.message.find("'1\\r2\\x01\\x7f'"), std::string::npos) << e.message;
  // A cut never splits a UTF-8 character.
  std::string accents;
  for (int i = 0; i < 20; ++i) accents += "\xC3\xA9";  // é
  e = ParseError("time,gx\n0,1" + std::string(30, 'x') + accents + "\n");
  EXPECT_NE(e.message.find("\xC3\xA9...'"), std::string::npos) << e.message;
  // A file name with a line break.
  std::istringstream in("time,gx\n0,oops\n");
  Collect sink;
  const Status s = ParseCsv(in, "bad\nname.csv", {}, sink);
  ASSERT_FALSE(s.has_value());
  EXPECT_NE(s.error().message.find("bad\\nname.csv"), std::string::npos) << s.error().message;
}

TEST(CsvImport, WideHeadersAndRowsAreBounded) {
  std::string wide = "t";
  for (std::size_t i = 0; i <= kCsvMaxFields; ++i) wide += ",c";
  Error e = ParseError(wide + "\n");
  EXPECT_NE(e.message.find("at most 4096"), std::string::npos) << e.message;
  e = ParseError("time,gx\n0," + std::string(500000, ',') + "\n");
  EXPECT_NE(e.message.find("line 2 has 500002 fields, the header 2"), std::string::npos) << e.message;
}

TEST(CsvImport, ColumnsThatCannotBeAxisNamesAreInputErrors) {
  EXPECT_NE(ParseError("time;g,x;gy\n0;1;2\n").message.find("comma"), std::string::npos);
  EXPECT_NE(ParseError("time,,gy\n0,1,2\n").message.find("column 2 of the header has no name"), std::string::npos);
  EXPECT_NE(ParseError("time," + std::string(300, 'g') + "\n0,1\n").message.find("longer than 256"), std::string::npos);
}

TEST(CsvImport, RowsArriveInBoundedBlocks) {
  std::string text = "time,gx\n";
  const int n = 150000;
  for (int i = 0; i < n; ++i) text += std::to_string(i) + "," + std::to_string(i % 7) + "\n";
  Collect sink;
  ASSERT_TRUE(Parse(text, {}, sink).has_value());
  EXPECT_EQ(sink.rows.size(), static_cast<std::size_t>(n));
  EXPECT_EQ(sink.times.size(), static_cast<std::size_t>(n));
  EXPECT_EQ(sink.blocks, 3) << "65536 rows per block";
  EXPECT_EQ(sink.rows[149999], 149999 % 7);
}

TEST(CsvImport, WithoutUnitsTheDataAreDimensionlessAndTheTimeSitsBesideThem) {
  Collect sink;
  ASSERT_TRUE(Parse("time,a\n0,1\n", {}, sink).has_value());
  EXPECT_EQ(sink.layout.units, "1");
  EXPECT_EQ(sink.layout.dataset_path, "/signal");
  CsvImportOptions o;
  o.dataset = "/imu/gyro";
  o.units = "rad/s";
  ASSERT_TRUE(Parse("time,a\n0,1\n", o, sink).has_value());
  EXPECT_EQ(sink.layout.dataset_path, "/imu/gyro");
  EXPECT_EQ(sink.layout.time_path, "/imu/time");
  o.dataset = "time";
  EXPECT_EQ(ParseError("time,a\n0,1\n", o).code, ErrorCode::kUsage);
}

TEST(CsvImport, ADefaultImportIsARecordingTheReaderSelects) {
  const auto dir = test::ScratchDir("csv_import_default");
  const std::string csv = (dir / "plain.csv").string(), rec = (dir / "plain.h5").string();
  {
    std::ofstream out(csv);
    out << "time,x,y\n";
    for (int i = 0; i < 50; ++i) out << i * 0.02 << "," << i << "," << -i << "\n";
  }
  ASSERT_TRUE(ImportCsv(csv, rec, false, {}).has_value());
  auto info = InspectRecording(rec);
  ASSERT_TRUE(info.has_value()) << info.error().message;
  ASSERT_EQ(info->signals.size(), 1u);
  EXPECT_EQ(info->signals[0].path, "/signal");
  EXPECT_EQ(info->signals[0].units, "1");
  EXPECT_NEAR(info->signals[0].sample_rate_hz, 50.0, 1e-9);
  EXPECT_TRUE(info->signals[0].time.present);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace sn
