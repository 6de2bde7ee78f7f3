// `run` and `analyze` on a recording that does not fit --max-memory
// (docs/streaming.md), forced on a small record with a tiny budget: the
// streamed results against the in-memory run of the same record, where the
// streamed path is exact (OADEV up to the exact limit, the PSD, the
// screening) within 1e-12; the strided taus with their own term counts; the
// refusals (other statistics, the smoother) as one line and exit 2. And the
// streamed validation against the in-memory one for the same model, which it
// equals within 1e-12 (NIS, whiteness, both ADEV curves, the truth).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "lib/kalman/validate_channel.h"
#include "lib/recording.h"
#include "tests/support/run_command.h"
#include "workbench/channel_runner.h"
#include "workbench/streamed_channels.h"
#include "workbench/truth.h"
#include "workbench/validation_step.h"

namespace sn {
namespace {

namespace fs = std::filesystem;

class Streaming : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("sn-streaming-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    rec_ = (dir_ / "mems.h5").string();
    // 2e5 samples x 6 channels: 9.6 MB of buffers in memory; 0.5 MB streams.
    ASSERT_EQ(
        test::RunSensornoise("simulate --preset mems --duration 2000 --rate 100 --seed 3 --quiet -o " + rec_).exit_code,
        0);
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }

  static nlohmann::json Results(const std::string& name) {
    return nlohmann::json::parse(test::Slurp(dir_ / name / "results.json"));
  }
  static inline fs::path dir_;
  static inline std::string rec_;
};

const nlohmann::json& Oadev(const nlohmann::json& channel) {
  return channel["allan"].is_array() ? channel["allan"][0] : channel["allan"];
}

TEST_F(Streaming, RunStreamsAndIsExactWhereItSaysSo) {
  const auto memory = test::RunSensornoise("run " + rec_ + " --quiet -o " + (dir_ / "memory").string());
  ASSERT_EQ(memory.exit_code, 0) << memory.err;
  const auto streamed =
      test::RunSensornoise("run " + rec_ + " --quiet --max-memory 0.0005 -o " + (dir_ / "streamed").string());
  ASSERT_EQ(streamed.exit_code, 0) << streamed.err;
  const nlohmann::json a = Results("memory"), b = Results("streamed");
  EXPECT_TRUE(a["provenance"]["options"]["streamed"].is_null());
  const nlohmann::json& plan = b["provenance"]["options"]["streamed"];
  ASSERT_TRUE(plan.is_object()) << b["provenance"].dump();
  const long long exact = plan["exact_oadev_up_to_m"], stride = plan["stride_above"];
  EXPECT_GT(stride, 1);
  ASSERT_EQ(a["channels"].size(), 6u);
  ASSERT_EQ(b["channels"].size(), 6u);
  int exact_points = 0, strided_points = 0;
  for (std::size_t c = 0; c < 6; ++c) {
    const nlohmann::json &ca = a["channels"][c], &cb = b["channels"][c];
    const nlohmann::json &A = Oadev(ca), &B = Oadev(cb);
    ASSERT_EQ(A["m"], B["m"]);  // octave factors are powers of two: multiples of the stride
    const long long n_pts = static_cast<long long>(ca["samples"]) + 1;
    for (std::size_t k = 0; k < A["m"].size(); ++k) {
      const long long m = A["m"][k];
      if (m <= exact) {
        ++exact_points;
        EXPECT_NEAR(B["adev"][k].get<double>(), A["adev"][k].get<double>(), 1e-12 * A["adev"][k].get<double>()) << m;
        EXPECT_NEAR(B["edf"][k].get<double>(), A["edf"][k].get<double>(), 1e-12 * A["edf"][k].get<double>()) << m;
        EXPECT_EQ(B["term_count"][k], A["term_count"][k]);
      } else {
        ++strided_points;
        EXPECT_EQ(B["term_count"][k].get<long long>(), (n_pts - 1 - 2 * m) / stride + 1) << m;
        // A different estimator of the same variance: within the intervals.
        EXPECT_LT(std::abs(std::log(B["adev"][k].get<double>() / A["adev"][k].get<double>())),
                  3.0 * std::log(A["adev_high"][k].get<double>() / A["adev"][k].get<double>()))
            << m;
        // No more EDF than the full estimator, up to Greenhall-Riley's term
        // count M = 1 + floor((N - L)/d), which rounds up by less than d/m.
        EXPECT_LE(B["edf"][k].get<double>(), A["edf"][k].get<double>() * (1.0 + 2.0 * static_cast<double>(stride) / m))
            << m;
      }
    }
    const auto &pa = ca["psd"]["density"], &pb = cb["psd"]["density"];
    ASSERT_EQ(pa.size(), pb.size());
    for (std::size_t k = 0; k < pa.size(); ++k)
      EXPECT_NEAR(pb[k].get<double>(), pa[k].get<double>(), 1e-12 * pa[k].get<double>());
    EXPECT_DOUBLE_EQ(cb["mean"].get<double>(), ca["mean"].get<double>());
    EXPECT_NE(cb.dump().find("streamed (a channel does not fit --max-memory"), std::string::npos);
    EXPECT_TRUE(cb["validation"].contains("verdict"));
  }
  EXPECT_GT(exact_points, 30);
  EXPECT_GT(strided_points, 6);
  EXPECT_NE(streamed.out.find("gyro/x:"), std::string::npos);
}

TEST_F(Streaming, AnalyzeStreamsToo) {
  const std::string out = (dir_ / "analysis.json").string();
  const auto r = test::RunSensornoise("analyze " + rec_ + " --quiet --max-memory 0.0005 -o " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(test::Slurp(out));
  ASSERT_EQ(j["channels"].size(), 6u);
  EXPECT_NE(j.dump().find("streamed (a channel does not fit"), std::string::npos);
}

TEST_F(Streaming, RefusesWhatStreamingDoesNotDoInOneLine) {
  for (const std::string& flags : {std::string("--stats oadev,mdev"), std::string("--smoother")}) {
    const auto r = test::RunSensornoise("run " + rec_ + " --quiet --max-memory 0.0005 " + flags + " -o " +
                                        (dir_ / "refused").string());
    EXPECT_EQ(r.exit_code, 2) << flags << ": " << r.err;
    EXPECT_EQ(r.ErrLines(), 1) << r.err;
    EXPECT_NE(r.err.find("streamed"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "refused" / "results.json"));
  }
}

TEST_F(Streaming, TheValidationEqualsTheInMemoryOneForTheSameModel) {
  auto rec = InspectRecording(rec_);
  ASSERT_TRUE(rec.has_value()) << rec.error().message;
  const std::vector<ChannelRef> refs = ListChannels(*rec);
  // A model every channel is validated with: white noise at the gyro level.
  NoiseModel model;
  model.white = Parameter{2.0e-4};
  model.random_walk = Parameter{1.0e-6};
  std::vector<std::optional<NoiseModel>> models(refs.size());
  models[0] = model;
  models[2] = model;
  AnalysisOptions options;
  options.robust = RobustMode::kOff;
  StreamPlan plan;
  plan.block = 4096;
  plan.exact_limit = 1LL << 20;  // every octave factor exact
  plan.stride = 1;
  plan.head = 10000;  // the filter then runs across many pieces
  plan.threads = 2;
  StreamedAnalysis analysis;
  for (const ChannelRef& r : refs) {
    ChannelAnalysis a;
    a.name = r.name();
    a.samples = r.signal->samples;
    analysis.channels.push_back(a);
    analysis.cleaning.push_back({});
  }
  auto streamed = ValidateRecordingStreamed(*rec, models, analysis, options, plan);
  ASSERT_TRUE(streamed.has_value()) << streamed.error().message;
  for (std::size_t c : {std::size_t{0}, std::size_t{2}}) {
    WorkerBuffers buffers;
    ASSERT_TRUE(ReadFiniteChannel(*rec, *refs[c].signal, refs[c].axis, buffers.samples).has_value());
    auto memory = ValidateOneChannel(*rec, refs[c], model, buffers, false);
    ASSERT_TRUE(memory.has_value()) << memory.error().message;
    ASSERT_TRUE((*streamed)[c].has_value());
    const ChannelValidation &m = *memory, &s = *(*streamed)[c];
    EXPECT_NEAR(s.result.nis.mean, m.result.nis.mean, 1e-12 * m.result.nis.mean);
    ASSERT_EQ(s.result.whiteness.autocorrelation.size(), m.result.whiteness.autocorrelation.size());
    for (std::size_t k = 0; k < m.result.whiteness.autocorrelation.size(); ++k)
      EXPECT_NEAR(s.result.whiteness.autocorrelation[k], m.result.whiteness.autocorrelation[k], 1e-12);
    ASSERT_EQ(s.corrected_adev.m, m.corrected_adev.m);
    for (std::size_t k = 0; k < m.corrected_adev.size(); ++k) {
      EXPECT_NEAR(s.corrected_adev.deviation[k], m.corrected_adev.deviation[k], 1e-12 * m.corrected_adev.deviation[k]);
      EXPECT_NEAR(s.corrected_adev.edf[k], m.corrected_adev.edf[k], 1e-12 * m.corrected_adev.edf[k]);
    }
    ASSERT_EQ(s.innovation_adev.m, m.innovation_adev.m);
    for (std::size_t k = 0; k < m.innovation_adev.size(); ++k)
      EXPECT_NEAR(s.innovation_adev.deviation[k], m.innovation_adev.deviation[k],
                  1e-12 * m.innovation_adev.deviation[k]);
    ASSERT_EQ(s.result.truth.has_value(), m.result.truth.has_value());
    ASSERT_TRUE(m.result.truth.has_value());
    EXPECT_NEAR(s.result.truth->bias_rmse, m.result.truth->bias_rmse, 1e-12 * m.result.truth->bias_rmse);
    EXPECT_NEAR(s.result.truth->nees_mean, m.result.truth->nees_mean, 1e-12 * m.result.truth->nees_mean);
    EXPECT_EQ(s.result.pass, m.result.pass);
    EXPECT_EQ(s.result.reasons, m.result.reasons);
    EXPECT_NEAR(s.final_bias, m.final_bias, 1e-12 * std::abs(m.final_bias) + 1e-15);
  }
  EXPECT_FALSE((*streamed)[1].has_value());  // no model: not validated
}

}  // namespace
}  // namespace sn
