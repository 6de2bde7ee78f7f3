// The reader against hand-made files of every layout and failure in
// docs/formats.md, Recordings (written with the raw HDF5 API, not our writer).
#include "lib/recording.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "lib/recording_writer.h"
#include "tests/support/h5_fixture.h"

namespace sn {
namespace {

using test::H5Fixture;

class RecordingReader : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::ScratchDir(::testing::UnitTest::GetInstance()->current_test_info()->name()); }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  std::filesystem::path dir_;
};

std::vector<double> Ramp(std::size_t n, double scale = 1.0) {
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = scale * static_cast<double>(i);
  return v;
}

TEST_F(RecordingReader, ReadsRowMajorNByK) {
  const std::string path = Path("nk.h5");
  {
    H5Fixture f(path);
    std::vector<double> v(100 * 3);
    for (int i = 0; i < 100; ++i)
      for (int a = 0; a < 3; ++a) v[i * 3 + a] = 10.0 * a + i;
    f.Doubles("/gyro", {100, 3}, v);
    f.Attribute("/gyro", "units", "rad/s");
    f.Attribute("/", "sample_rate_hz", 200.0);
  }
  auto rec = InspectRecording(path);
  ASSERT_TRUE(rec.has_value()) << rec.error().message;
  ASSERT_EQ(rec->signals.size(), 1u);
  const SignalInfo& s = rec->signals[0];
  EXPECT_EQ(s.samples, 100);
  EXPECT_EQ(s.axis_count(), 3);
  EXPECT_EQ(s.ChannelName(1), "gyro/y");
  EXPECT_EQ(s.units, "rad/s");
  EXPECT_DOUBLE_EQ(s.sample_rate_hz, 200.0);
  EXPECT_FALSE(s.axes_first);
  SampleBuffer buf;
  ASSERT_TRUE(ReadChannel(*rec, s, 2, buf).has_value());
  ASSERT_EQ(buf.size(), 100u);
  for (int i = 0; i < 100; ++i) EXPECT_DOUBLE_EQ(buf[i], 20.0 + i);
}

TEST_F(RecordingReader, RecognisesAxesFirstLayoutByShapeAndByAttribute) {
  const std::string path = Path("kn.h5");
  {
    H5Fixture f(path);
    std::vector<double> v(2 * 50);
    for (int a = 0; a < 2; ++a)
      for (int i = 0; i < 50; ++i) v[a * 50 + i] = 100.0 * a + i;
    f.Doubles("/gyro", {2, 50}, v);
    f.Attribute("/gyro", "axes", "p,q");
    f.Attribute("/gyro", "sample_rate_hz", 10.0);
    // 5 x 4: not recognised by shape (the first dimension is the larger), but by the attribute.
    f.Doubles("/accel", {5, 4}, Ramp(5 * 4));
    f.Attribute("/accel", "layout", "axes_first");
    f.Attribute("/accel", "sample_rate_hz", 10.0);
  }
  auto rec = InspectRecording(path);
  ASSERT_TRUE(rec.has_value()) << rec.error().message;
  const SignalInfo& g = rec->signals[0];
  EXPECT_TRUE(g.axes_first);
  EXPECT_EQ(g.samples, 50);
  EXPECT_EQ(g.ChannelName(1), "gyro/q");
  SampleBuffer buf;
  ASSERT_TRUE(ReadChannel(*rec, g, 1, buf).has_value());
  EXPECT_DOUBLE_EQ(buf[7], 107.0);
  const SignalInfo& a = rec->signals[1];
  EXPECT_TRUE(a.axes_first);
  EXPECT_EQ(a.samples, 4);
  EXPECT_EQ(a.axis_count(), 5);
  ASSERT_TRUE(ReadChannel(*rec, a, 2, buf).has_value());
  EXPECT_DOUBLE_EQ(buf[3], 11.0);  // row 2, column 3 of the stored 5 x 4 array
  // 20 axes > 16: an input error, and it says so.
  const std::string path2 = Path("kn2.h5");
  {
    H5Fixture f(path2);
    f.Doubles("/accel", {20, 17}, Ramp(20 * 17));
    f.Attribute("/accel", "layout", "axes_first");
    f.Attribute("/accel", "sample_rate_hz", 10.0);
  }
  auto bad = InspectRecording(path2);
  ASSERT_FALSE(bad.has_value());
  EXPECT_NE(bad.error().message.find("at most 16"), std::string::npos) << bad.error().message;
}

TEST_F(RecordingReader, ConvertsIntegerCountsWithScaleAndOffset) {
  const std::string path = Path("int.h5");
  {
    H5Fixture f(path);
    f.Int16("/gyro", {4}, {-2, -1, 0, 1000});
    f.Attribute("/gyro", "scale_factor", 0.5);
    f.Attribute("/gyro", "offset", 1.0);
    f.Attribute("/gyro", "sample_rate_hz", 1.0);
  }
  auto rec = InspectRecording(path);
  ASSERT_TRUE(rec.has_value()) << rec.error().message;
  EXPECT_EQ(rec->signals[0].element_type, "int16");
  SampleBuffer buf;
  ASSERT_TRUE(ReadChannel(*rec, rec->signals[0], 0, buf).has_value());
  EXPECT_DOUBLE_EQ(buf[0], 0.0);
  EXPECT_DOUBLE_EQ(buf[3], 501.0);
}

TEST_F(RecordingReader, ReadsFloat32) {
  const std::string path = Path("f32.h5");
  {
    H5Fixture f(path);
    f.Floats("/gyro", {3}, {0.5f, 0.25f, -1.0f});
    f.Attribute("/gyro", "sample_rate_hz", 1.0);
  }
  auto rec = InspectRecording(path);
  ASSERT_TRUE(rec.has_value());
  EXPECT_EQ(rec->signals[0].element_type, "float32");
  SampleBuffer buf;
  ASSERT_TRUE(ReadChannel(*rec, rec->signals[0], 0, buf).has_value());
  EXPECT_DOUBLE_EQ(buf[1], 0.25);
}

TEST_F(RecordingReader, TakesRateFromGroupThenRootThenTimeThenOption) {
  const std::string path = Path("rates.h5");
  {
    H5Fixture f(path);
    f.Doubles("/imu/gyro", {10}, Ramp(10));
    f.Attribute("/imu/gyro", "units", "rad/s");
    f.Attribute("/imu", "sample_rate_hz", 50.0);
    f.Attribute("/", "sample_rate_hz", 25.0);
    f.Doubles("/other/accel", {10}, Ramp(10));
    f.Attribute("/other/accel", "units", "m/s^2");
    f.Doubles("/other/time", {10}, Ramp(10, 0.125));
  }
  auto rec = InspectRecording(path);
  ASSERT_TRUE(rec.has_value()) << rec.error().message;
  ASSERT_EQ(rec->signals.size(), 2u);                      // no /gyro or /accel at the root: every dataset with units
  EXPECT_DOUBLE_EQ(rec->signals[0].sample_rate_hz, 50.0);  // /imu group wins over the root
  EXPECT_DOUBLE_EQ(rec->signals[1].sample_rate_hz, 25.0);  // root attribute before the time dataset
  const std::string path2 = Path("rates2.h5");
  {
    H5Fixture f(path2);
    f.Doubles("/gyro", {10}, Ramp(10));
    f.Doubles("/time", {10}, Ramp(10, 0.125));
  }
  auto rec2 = InspectRecording(path2);
  ASSERT_TRUE(rec2.has_value()) << rec2.error().message;
  EXPECT_DOUBLE_EQ(rec2->signals[0].sample_rate_hz, 8.0);
  EXPECT_TRUE(rec2->signals[0].time.present);
  const std::string path3 = Path("rates3.h5");
  {
    H5Fixture f(path3);
    f.Doubles("/gyro", {10}, Ramp(10));
  }
  auto none = InspectRecording(path3);
  ASSERT_FALSE(none.has_value());
  EXPECT_NE(none.error().message.find("no sample rate"), std::string::npos);
  RecordingOptions with_rate;
  with_rate.rate_hz = 400.0;
  auto rec3 = InspectRecording(path3, with_rate);
  ASSERT_TRUE(rec3.has_value());
  EXPECT_DOUBLE_EQ(rec3->signals[0].sample_rate_hz, 400.0);
}

TEST_F(RecordingReader, TimeStampsGiveTheNominalRateAndTheMeasuredOneBesideIt) {
  // Stamps of a 200 Hz device whose clock runs 25 ppm slow (a mean step of
  // 1/199.995 s): analysed at 200 Hz, 199.995 measured. At 196.1 Hz (1.95 %
  // off) the measured rate is used and the error noted; an attribute of 200 Hz
  // with such stamps stays the rate, the disagreement noted.
  auto stamps = [](double rate) {
    std::vector<double> t(1000);
    for (std::size_t i = 0; i < t.size(); ++i) t[i] = static_cast<double>(i) / rate;
    return t;
  };
  const std::string slow = Path("slow.h5"), drift = Path("drift.h5"), stated = Path("stated.h5");
  {
    H5Fixture f(slow);
    f.Doubles("/gyro", {1000}, Ramp(1000));
    f.Doubles("/time", {1000}, stamps(199.995));
  }
  {
    H5Fixture f(drift);
    f.Doubles("/gyro", {1000}, Ramp(1000));
    f.Doubles("/time", {1000}, stamps(196.1));
  }
  {
    H5Fixture f(stated);
    f.Doubles("/gyro", {1000}, Ramp(1000));
    f.Attribute("/gyro", "sample_rate_hz", 200.0);
    f.Doubles("/time", {1000}, stamps(196.1));
  }
  auto a = InspectRecording(slow);
  ASSERT_TRUE(a.has_value()) << a.error().message;
  EXPECT_EQ(a->signals[0].sample_rate_hz, 200.0);
  EXPECT_NEAR(a->signals[0].measured_rate_hz, 199.995, 1e-9);
  EXPECT_TRUE(a->signals[0].rate_note.empty());
  EXPECT_NE(a->signals[0].rate_source.find("nominal 200 Hz"), std::string::npos) << a->signals[0].rate_source;
  auto b = InspectRecording(drift);
  ASSERT_TRUE(b.has_value()) << b.error().message;
  EXPECT_NEAR(b->signals[0].sample_rate_hz, 196.1, 1e-9);
  EXPECT_NE(b->signals[0].rate_note.find("1.95 % below 200 Hz"), std::string::npos) << b->signals[0].rate_note;
  auto c = InspectRecording(stated);
  ASSERT_TRUE(c.has_value()) << c.error().message;
  EXPECT_EQ(c->signals[0].sample_rate_hz, 200.0);
  EXPECT_NEAR(c->signals[0].measured_rate_hz, 196.1, 1e-9);
  EXPECT_NE(c->signals[0].rate_note.find("1.95 % below the attribute"), std::string::npos) << c->signals[0].rate_note;
}

TEST_F(RecordingReader, ReportsAndRejectsTimestampProblems) {
  const std::string path = Path("time.h5");
  {
    H5Fixture f(path);
    f.Doubles("/gyro", {10}, Ramp(10));
    f.Doubles("/time", {10}, {0.0, 0.1, 0.2, 0.3, 0.7, 0.8, 0.9, 1.0, 1.1, 1.2});  // one gap at index 4
  }
  RecordingOptions facts;
  facts.check_timestamps = false;
  auto rec = InspectRecording(path, facts);
  ASSERT_TRUE(rec.has_value()) << rec.error().message;
  EXPECT_EQ(rec->signals[0].time.gaps, 1);
  EXPECT_EQ(rec->signals[0].time.first_gap, 4);
  auto strict = InspectRecording(path);
  ASSERT_FALSE(strict.has_value());
  EXPECT_NE(strict.error().message.find("gaps"), std::string::npos);
  RecordingOptions allow;
  allow.allow_gaps = true;
  EXPECT_TRUE(InspectRecording(path, allow).has_value());

  const std::string path2 = Path("time2.h5");
  {
    H5Fixture f(path2);
    f.Doubles("/gyro", {6}, Ramp(6));
    f.Doubles("/time", {6}, {0.0, 0.1, 0.1, 0.3, 0.2, 0.5});
  }
  auto rec2 = InspectRecording(path2, facts);
  ASSERT_TRUE(rec2.has_value());
  EXPECT_EQ(rec2->signals[0].time.duplicates, 1);
  EXPECT_EQ(rec2->signals[0].time.first_duplicate, 2);
  EXPECT_EQ(rec2->signals[0].time.out_of_order, 1);
  EXPECT_EQ(rec2->signals[0].time.first_out_of_order, 4);
  auto bad = InspectRecording(path2, allow);
  ASSERT_FALSE(bad.has_value());
  EXPECT_NE(bad.error().message.find("not increasing"), std::string::npos) << bad.error().message;
}

TEST_F(RecordingReader, CountsNonFiniteSamples) {
  const std::string path = Path("nan.h5");
  {
    H5Fixture f(path);
    f.Doubles("/gyro", {6}, {0.0, NAN, 1.0, INFINITY, NAN, 2.0});
    f.Attribute("/", "sample_rate_hz", 1.0);
  }
  auto rec = InspectRecording(path);
  ASSERT_TRUE(rec.has_value());
  SampleBuffer buf;
  auto scan = ReadChannel(*rec, rec->signals[0], 0, buf);
  ASSERT_TRUE(scan.has_value());
  EXPECT_EQ(scan->nan_count, 2);
  EXPECT_EQ(scan->first_nan, 1);
  EXPECT_EQ(scan->inf_count, 1);
  EXPECT_EQ(scan->first_inf, 3);
  auto refused = ReadFiniteChannel(*rec, rec->signals[0], 0, buf);
  ASSERT_FALSE(refused.has_value());
  EXPECT_NE(refused.error().message.find("2 NaN samples, first at index 1"), std::string::npos);
}

struct BadCase {
  const char* name;
  const char* expected_words;
};

TEST_F(RecordingReader, BadFilesGiveInputErrorsThatNameTheProblem) {
  auto expect_error = [&](const std::string& path, const std::string& words, RecordingOptions options = {}) {
    auto rec = InspectRecording(path, options);
    ASSERT_FALSE(rec.has_value()) << path;
    EXPECT_EQ(rec.error().code, ErrorCode::kInput);
    EXPECT_NE(rec.error().message.find(words), std::string::npos) << rec.error().message;
    EXPECT_NE(rec.error().message.find(path), std::string::npos) << "names the file: " << rec.error().message;
  };
  expect_error(Path("missing.h5"), "no such file");
  { std::ofstream(Path("text.h5")) << "time,gx\n0,1\n"; }
  expect_error(Path("text.h5"), "not an HDF5 file");
  {
    H5Fixture f(Path("strings.h5"));
    f.Strings("/gyro", 4);
    f.Attribute("/", "sample_rate_hz", 1.0);
  }
  expect_error(Path("strings.h5"), "string");
  {
    H5Fixture f(Path("rank3.h5"));
    f.Doubles("/gyro", {2, 3, 4}, Ramp(24));
    f.Attribute("/", "sample_rate_hz", 1.0);
  }
  expect_error(Path("rank3.h5"), "rank 3");
  {
    H5Fixture f(Path("empty.h5"));
    f.Doubles("/gyro", {0}, {});
    f.Attribute("/", "sample_rate_hz", 1.0);
  }
  expect_error(Path("empty.h5"), "zero samples");
  {
    H5Fixture f(Path("noscale.h5"));
    f.Int16("/gyro", {3}, {1, 2, 3});
    f.Attribute("/", "sample_rate_hz", 1.0);
  }
  expect_error(Path("noscale.h5"), "scale_factor");
  {
    H5Fixture f(Path("nosignal.h5"));
    f.Doubles("/something", {3}, Ramp(3));
  }
  expect_error(Path("nosignal.h5"), "no signal found");
  RecordingOptions select;
  select.datasets = {"/imu/gyro"};
  expect_error(Path("nosignal.h5"), "no dataset /imu/gyro", select);
}

TEST_F(RecordingReader, TruncatedFileIsAnInputErrorNotACrash) {
  const std::string path = Path("good.h5");
  {
    auto writer = RecordingWriter::Create(path, false);
    ASSERT_TRUE(writer.has_value());
    auto id = writer->AddSignal("/gyro", 100000, {"x", "y", "z"}, "rad/s");
    ASSERT_TRUE(id.has_value());
    std::vector<double> rows(300000, 1.0);
    ASSERT_TRUE(writer->WriteRows(*id, 0, rows).has_value());
    ASSERT_TRUE(writer->SetAttribute("/", "sample_rate_hz", 100.0).has_value());
    ASSERT_TRUE(writer->Commit().has_value());
  }
  const auto size = std::filesystem::file_size(path);
  for (double fraction : {0.9, 0.5, 0.01}) {
    const std::string cut = Path("cut.h5");
    std::filesystem::copy_file(path, cut, std::filesystem::copy_options::overwrite_existing);
    std::filesystem::resize_file(cut, static_cast<std::uintmax_t>(fraction * static_cast<double>(size)));
    auto rec = InspectRecording(cut);
    if (rec.has_value()) {
      SampleBuffer buf;
      auto read = ReadChannel(*rec, rec->signals[0], 0, buf);
      EXPECT_FALSE(read.has_value()) << "a truncated file must not read as good, fraction " << fraction;
    } else {
      EXPECT_EQ(rec.error().code, ErrorCode::kInput);
    }
  }
}

TEST_F(RecordingReader, WriterNeverOverwritesWithoutPermissionAndLeavesNoTempOnFailure) {
  const std::string path = Path("keep.h5");
  std::ofstream(path) << "precious";
  auto writer = RecordingWriter::Create(path, false);
  ASSERT_FALSE(writer.has_value());
  EXPECT_NE(writer.error().message.find("--force"), std::string::npos);
  {
    auto replacing = RecordingWriter::Create(path, true);
    ASSERT_TRUE(replacing.has_value());
    // Dropped without Commit(): the original stays, no temporary is left.
  }
  std::ifstream in(path);
  std::string text;
  in >> text;
  EXPECT_EQ(text, "precious");
  std::size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir_)) {
    (void)e;
    ++files;
  }
  EXPECT_EQ(files, 1u);
}

}  // namespace
}  // namespace sn
