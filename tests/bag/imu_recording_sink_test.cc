// ImuRecordingSink (lib/bag/imu_recording_sink.h) fed by hand: the input
// errors its Add and Commit promise (stamps not increasing, a field that
// starts or stops being present, non-finite values, both fields absent, no
// message at all), none of which leaves a file, and a recording of more rows
// than one block (65536) read back row for row with the HDF5 C API.
#include "lib/bag/imu_recording_sink.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "tests/bag/h5_read.h"
#include "tests/support/h5_fixture.h"

namespace sn {
namespace {

namespace fs = std::filesystem;

constexpr std::int64_t kEpoch = 1'700'000'000'000'000'000;  // ns
constexpr std::int64_t kPeriod = 5'000'000;                 // 5 ms

ImuMessage Message(long long i) {
  ImuMessage m;
  m.header_stamp_ns = kEpoch + i * kPeriod;
  m.receive_stamp_ns = m.header_stamp_ns + 2'000'000 + (i % 7);
  m.frame_id = "imu_link";
  const double x = static_cast<double>(i);
  m.angular_velocity = {1e-3 * x, -0.5 + 1e-6 * x, std::ldexp(x, -20)};
  m.linear_acceleration = {9.80665 - 1e-5 * x, 0.25 * x, -x};
  return m;
}

class ImuRecordingSinkTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::ScratchDir(std::string("sink-") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Out() const { return (dir_ / "rec.h5").string(); }
  bool FolderEmpty() const { return fs::directory_iterator(dir_) == fs::directory_iterator(); }

  // The error is an input error on one line naming the bag and the topic.
  static void ExpectInputError(const Status& s, const std::string& part) {
    ASSERT_FALSE(s);
    EXPECT_EQ(s.error().code, ErrorCode::kInput) << s.error().message;
    EXPECT_EQ(s.error().message.find('\n'), std::string::npos) << s.error().message;
    EXPECT_EQ(s.error().message.rfind("in.bag: topic '/imu'", 0), 0u) << s.error().message;
    EXPECT_NE(s.error().message.find(part), std::string::npos) << s.error().message;
  }

  fs::path dir_;
};

TEST_F(ImuRecordingSinkTest, AHeaderStampNotAfterThePreviousNamesTheMessageAndBothStamps) {
  {
    ImuRecordingSink sink("in.bag", Out(), false, "/imu", StampSource::kHeader);
    ASSERT_TRUE(sink.Add(Message(0)));
    ASSERT_TRUE(sink.Add(Message(1)));
    ImuMessage same = Message(2);
    same.header_stamp_ns = Message(1).header_stamp_ns;  // equal is not after
    ExpectInputError(sink.Add(same),
                     "message 3: header.stamp 1700000000.005000000 s is not after the previous "
                     "1700000000.005000000 s (--stamp receive");
    EXPECT_EQ(sink.messages(), 2);
  }
  EXPECT_TRUE(FolderEmpty()) << "the temporary file is removed without Commit";
}

TEST_F(ImuRecordingSinkTest, ARecordTimeGoingBackwardsWithStampReceive) {
  ImuRecordingSink sink("in.bag", Out(), false, "/imu", StampSource::kReceive);
  ASSERT_TRUE(sink.Add(Message(0)));
  ImuMessage back = Message(1);
  back.receive_stamp_ns = Message(0).receive_stamp_ns - 1;
  ExpectInputError(sink.Add(back),
                   "message 2: record time 1700000000.001999999 s is not after the previous "
                   "1700000000.002000000 s");
}

TEST_F(ImuRecordingSinkTest, AFieldPresentThenAbsent) {
  {
    ImuRecordingSink sink("in.bag", Out(), false, "/imu", StampSource::kHeader);
    ASSERT_TRUE(sink.Add(Message(0)));
    ImuMessage absent = Message(1);
    absent.has_linear_acceleration = false;
    ExpectInputError(sink.Add(absent), "message 2: linear_acceleration is marked absent");
  }
  EXPECT_TRUE(FolderEmpty());
}

TEST_F(ImuRecordingSinkTest, AFieldAbsentThenPresent) {
  ImuRecordingSink sink("in.bag", Out(), false, "/imu", StampSource::kHeader);
  ImuMessage first = Message(0);
  first.has_angular_velocity = false;
  ASSERT_TRUE(sink.Add(first));
  ExpectInputError(sink.Add(Message(1)), "message 2: angular_velocity is present, absent in the first message");
}

TEST_F(ImuRecordingSinkTest, NonFiniteValuesAreInputErrors) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (int field = 0; field < 2; ++field)
    for (double bad : {nan, inf, -inf}) {
      SCOPED_TRACE(std::to_string(field) + " " + std::to_string(bad));
      {
        ImuRecordingSink sink("in.bag", Out(), false, "/imu", StampSource::kHeader);
        ASSERT_TRUE(sink.Add(Message(0)));
        ASSERT_TRUE(sink.Add(Message(1)));
        ImuMessage m = Message(2);
        (field == 0 ? m.angular_velocity : m.linear_acceleration)[1] = bad;
        ExpectInputError(sink.Add(m), "message 3: a non-finite");
      }
      EXPECT_TRUE(FolderEmpty());
    }
}

TEST_F(ImuRecordingSinkTest, NonFiniteValuesOfAnAbsentFieldAreNotRead) {
  // The field is not imported, so what it holds does not matter (drivers
  // often fill an absent field with NaN).
  ImuRecordingSink sink("in.bag", Out(), false, "/imu", StampSource::kHeader);
  for (int i = 0; i < 3; ++i) {
    ImuMessage m = Message(i);
    m.has_linear_acceleration = false;
    m.linear_acceleration = {std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0};
    ASSERT_TRUE(sink.Add(m));
  }
  ASSERT_TRUE(sink.Commit());
  const test::H5Reader h5(Out());
  ASSERT_TRUE(h5.ok());
  EXPECT_TRUE(h5.Exists("/gyro"));
  EXPECT_FALSE(h5.Exists("/accel"));
}

TEST_F(ImuRecordingSinkTest, BothFieldsAbsentIsNothingToImport) {
  {
    ImuRecordingSink sink("in.bag", Out(), false, "/imu", StampSource::kHeader);
    ImuMessage m = Message(0);
    m.has_angular_velocity = false;
    m.has_linear_acceleration = false;
    ExpectInputError(sink.Add(m), "nothing to import");
    ExpectInputError(sink.Commit(), "has no messages");
  }
  EXPECT_TRUE(FolderEmpty());
}

TEST_F(ImuRecordingSinkTest, ZeroMessagesCreateNoFile) {
  {
    ImuRecordingSink sink("in.bag", Out(), false, "/imu", StampSource::kHeader);
    ExpectInputError(sink.Commit(), "in.bag: topic '/imu' has no messages");
  }
  EXPECT_TRUE(FolderEmpty());
}

TEST_F(ImuRecordingSinkTest, MoreRowsThanABlockAreWrittenAndReadBackExactly) {
  // Two whole blocks of 65536 rows and part of a third: the block boundary
  // falls inside the recording and the last flush is a partial block.
  constexpr long long kRows = 2 * 65536 + 3;
  ImuRecordingSink sink("in.bag", Out(), false, "/imu", StampSource::kHeader);
  for (long long i = 0; i < kRows; ++i) ASSERT_TRUE(sink.Add(Message(i))) << i;
  EXPECT_EQ(sink.messages(), kRows);
  const Status ok = sink.Commit();
  ASSERT_TRUE(ok) << ok.error().message;
  const test::H5Reader h5(Out());
  ASSERT_TRUE(h5.ok());
  const auto gyro = h5.Doubles("/gyro");
  const auto accel = h5.Doubles("/accel");
  const auto time = h5.Doubles("/time");
  ASSERT_EQ(gyro.dims, (std::vector<hsize_t>{kRows, 3}));
  ASSERT_EQ(accel.dims, (std::vector<hsize_t>{kRows, 3}));
  ASSERT_EQ(time.dims, (std::vector<hsize_t>{kRows}));
  long long wrong = 0;  // rows that differ; the first few are reported in full
  for (long long i = 0; i < kRows; ++i) {
    const ImuMessage m = Message(i);
    const auto r = static_cast<std::size_t>(i);
    bool same = true;
    for (std::size_t k = 0; k < 3; ++k)
      same = same && gyro.values[3 * r + k] == m.angular_velocity[k] &&
             accel.values[3 * r + k] == m.linear_acceleration[k];
    // 5 ms steps: i / 200 s rounded once (docs/formats.md: exact to double precision).
    const double t = static_cast<double>(i) / 200.0;
    same = same && time.values[r] == t;
    if (!same && ++wrong <= 3)
      ADD_FAILURE() << "row " << i << ": time " << std::hexfloat << time.values[r] << " want " << t << ", gyro[0] "
                    << gyro.values[3 * r] << " want " << m.angular_velocity[0];
  }
  EXPECT_EQ(wrong, 0);
  std::string value;
  ASSERT_TRUE(h5.RootAttribute("time_origin_ns", value));
  EXPECT_EQ(value, std::to_string(kEpoch));
  ASSERT_TRUE(h5.RootAttribute("frame_id", value));
  EXPECT_EQ(value, "imu_link");
  ASSERT_TRUE(h5.RootAttribute("source", value));
  EXPECT_EQ(value, "in.bag");
}

}  // namespace
}  // namespace sn
