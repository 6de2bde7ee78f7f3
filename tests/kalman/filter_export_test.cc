#include "lib/kalman/filter_export.h"

#include <cmath>
#include <cstdlib>
#include <optional>
#include <vector>
#include <string>

#include <gtest/gtest.h>

namespace sn {
namespace {

// Hand-computed constants (independent of the code's table).
constexpr double kDegToRad = 0.017453292519943295;  // pi / 180
constexpr double kG = 9.80665;                      // standard gravity, m/s^2

// Value after "key" followed by ':' or ' ' or '>' in the rendered text; NaN when absent.
double ValueOf(const std::string& text, const std::string& key) {
  std::size_t pos = 0;
  while ((pos = text.find(key, pos)) != std::string::npos) {
    const std::size_t after = pos + key.size();
    // skip comment mentions: the key must start a line (after optional "param set " / "  <")
    const std::size_t line_start = text.rfind('\n', pos) == std::string::npos ? 0 : text.rfind('\n', pos) + 1;
    const std::string prefix = text.substr(line_start, pos - line_start);
    if ((prefix.empty() || prefix == "param set " || prefix == "  <") && after < text.size() &&
        (text[after] == ':' || text[after] == ' ' || text[after] == '>'))
      return std::strtod(text.c_str() + after + 1, nullptr);
    pos = after;
  }
  return std::nan("");
}

ExportChannel Gyro(const std::string& axis, double n_deg, double gm_sigma_deg, double gm_t) {
  ExportChannel c;
  c.name = "gyro/" + axis;
  c.units = "deg/s";
  c.model.white = Parameter{n_deg};
  c.model.gauss_markov.push_back(GaussMarkovTerm{Parameter{gm_sigma_deg}, Parameter{gm_t}});
  c.model.bias = Parameter{0.2};
  return c;
}

ExportChannel Accel(const std::string& axis, double n_g, double k_g) {
  ExportChannel c;
  c.name = "accel/" + axis;
  c.units = "g";
  c.model.white = Parameter{n_g};
  c.model.random_walk = Parameter{k_g};
  return c;
}

ExportOptions Options() {
  ExportOptions o;
  o.sample_rate_hz = 200.0;
  o.filter_rate_hz = 100.0;
  return o;
}

// Gyro: N = 0.005 deg/s/sqrt(Hz) = 8.726646e-5 rad/s/sqrt(Hz); GM sigma = 0.01 deg/s,
// T = 100 s -> K = sigma sqrt(2/T) = 1.745329e-4 * 0.1414214 = 2.468268e-5 rad/s^2/sqrt(Hz).
// Accel: N = 1e-4 g/sqrt(Hz) = 9.80665e-4 m/s^2/sqrt(Hz); K = 2e-5 g/sqrt(s) = 1.96133e-4.
const double kGyroN = 0.005 * kDegToRad;
const double kGyroK = 0.01 * kDegToRad * std::sqrt(2.0 / 100.0);
const double kAccN = 1e-4 * kG;
const double kAccK = 2e-5 * kG;

std::vector<ExportChannel> Imu() { return {Gyro("x", 0.005, 0.01, 100.0), Accel("x", 1e-4, 2e-5)}; }

TEST(FilterExport, KalibrWritesContinuousDensitiesInSi) {
  auto text = RenderFilterExport(ExportFormat::kKalibr, Imu(), Options());
  ASSERT_TRUE(text) << text.error().message;
  // %.6g output: 6 significant digits -> 1e-5 relative.
  EXPECT_NEAR(ValueOf(*text, "gyroscope_noise_density") / kGyroN, 1.0, 1e-5) << *text;
  EXPECT_NEAR(ValueOf(*text, "gyroscope_random_walk") / kGyroK, 1.0, 1e-5);
  EXPECT_NEAR(ValueOf(*text, "accelerometer_noise_density") / kAccN, 1.0, 1e-5);
  EXPECT_NEAR(ValueOf(*text, "accelerometer_random_walk") / kAccK, 1.0, 1e-5);
  EXPECT_EQ(ValueOf(*text, "update_rate"), 200.0);
  EXPECT_NE(text->find("rostopic: /imu0"), std::string::npos);
  EXPECT_NE(text->find("sigma*sqrt(2/T)"), std::string::npos);  // says how the GM was mapped
  EXPECT_NE(text->find("TWO-sided"), std::string::npos);
}

TEST(FilterExport, Px4AndArduPilotUseDiscreteValuesAtTheFilterRate) {
  ExportOptions o = Options();
  auto px4 = RenderFilterExport(ExportFormat::kPx4, Imu(), o);
  ASSERT_TRUE(px4);
  // sqrt(100 Hz) = 10.
  EXPECT_NEAR(ValueOf(*px4, "EKF2_GYR_NOISE") / (kGyroN * 10.0), 1.0, 1e-5) << *px4;
  EXPECT_NEAR(ValueOf(*px4, "EKF2_GYR_B_NOISE") / (kGyroK * 10.0), 1.0, 1e-5);
  EXPECT_NEAR(ValueOf(*px4, "EKF2_ACC_NOISE") / (kAccN * 10.0), 1.0, 1e-5);
  EXPECT_NEAR(ValueOf(*px4, "EKF2_ACC_B_NOISE") / (kAccK * 10.0), 1.0, 1e-5);
  o.filter_rate_hz = 400.0;  // sqrt(400) = 20
  auto ap = RenderFilterExport(ExportFormat::kArduPilot, Imu(), o);
  ASSERT_TRUE(ap);
  EXPECT_NEAR(ValueOf(*ap, "EK3_GYRO_P_NSE") / (kGyroN * 20.0), 1.0, 1e-5) << *ap;
  EXPECT_NEAR(ValueOf(*ap, "EK3_GBIAS_P_NSE") / (kGyroK * 20.0), 1.0, 1e-5);
  EXPECT_NEAR(ValueOf(*ap, "EK3_ACC_P_NSE") / (kAccN * 20.0), 1.0, 1e-5);
  EXPECT_NEAR(ValueOf(*ap, "EK3_ABIAS_P_NSE") / (kAccK * 20.0), 1.0, 1e-5);
}

TEST(FilterExport, GazeboCarriesTheGaussMarkovCorrelationTime) {
  auto text = RenderFilterExport(ExportFormat::kGazebo, Imu(), Options());
  ASSERT_TRUE(text);
  EXPECT_NEAR(ValueOf(*text, "gyroscopeNoiseDensity") / kGyroN, 1.0, 1e-5) << *text;
  EXPECT_NEAR(ValueOf(*text, "gyroscopeRandomWalk") / kGyroK, 1.0, 1e-5);
  EXPECT_EQ(ValueOf(*text, "gyroscopeBiasCorrelationTime"), 100.0);
  EXPECT_NEAR(ValueOf(*text, "gyroscopeTurnOnBiasSigma") / (0.2 * kDegToRad), 1.0, 1e-5);
  EXPECT_NE(text->find("gyroscope_bias_correlation_time"), std::string::npos);
  // The accelerometer has a pure random walk: a very long T, and the file says why.
  EXPECT_GE(ValueOf(*text, "accelerometerBiasCorrelationTime"), 1e6);
  EXPECT_NE(text->find("no slow Gauss-Markov term"), std::string::npos);
}

TEST(FilterExport, AxisPoliciesTakeWorstOrRmsMean) {
  const std::vector<ExportChannel> three = {Gyro("x", 0.003, 0.01, 100.0), Gyro("y", 0.004, 0.01, 100.0),
                                            Gyro("z", 0.012, 0.01, 100.0)};
  ExportOptions o = Options();
  o.axis_policy = AxisPolicy::kWorst;
  auto worst = RenderFilterExport(ExportFormat::kKalibr, three, o);
  ASSERT_TRUE(worst);
  EXPECT_NEAR(ValueOf(*worst, "gyroscope_noise_density") / (0.012 * kDegToRad), 1.0, 1e-5);
  o.axis_policy = AxisPolicy::kMean;
  auto mean = RenderFilterExport(ExportFormat::kKalibr, three, o);
  ASSERT_TRUE(mean);
  // sqrt((9 + 16 + 144) / 3) = sqrt(56.333) = 7.505553 (x 1e-3 deg/s/sqrt(Hz)).
  EXPECT_NEAR(ValueOf(*mean, "gyroscope_noise_density") / (7.505553e-3 * kDegToRad), 1.0, 1e-5);  // %.6g
  EXPECT_NE(mean->find("Axis policy: mean"), std::string::npos);
  o.axis_policy = AxisPolicy::kPerAxis;
  auto per_axis = RenderFilterExport(ExportFormat::kKalibr, three, o);
  ASSERT_FALSE(per_axis);
  EXPECT_EQ(per_axis.error().code, ErrorCode::kUsage);
  auto json = RenderFilterExport(ExportFormat::kJson, three, o);
  ASSERT_TRUE(json) << json.error().message;
  EXPECT_NE(json->find("\"name\": \"gyro/z\""), std::string::npos);
}

TEST(FilterExport, FoldsQuantizationShortGmAndFlickerAsDocumented) {
  ExportChannel c;
  c.name = "gyro/x";
  c.units = "rad/s";
  c.model.white = Parameter{1e-3};
  c.model.quantization = Parameter{1e-5};                                          // -> N^2 += 2 Q^2 fs
  c.model.gauss_markov.push_back(GaussMarkovTerm{Parameter{2e-3}, Parameter{0.01}});  // 2 samples: white-like
  c.model.bias_instability = Parameter{1e-4};                                        // -> K at tau = 100 s
  ExportOptions o = Options();  // fs = 200 Hz
  auto r = ReduceChannels({c}, o);
  ASSERT_TRUE(r);
  // N^2 = 1e-6 + 2e-10 * 200 + the GM's sampled white equivalent: the AR(1)
  // sequence's zero-frequency level tau0 sigma^2 (1 + phi)/(1 - phi) =
  // tau0 sigma^2 coth(tau0 / 2T) = 0.005 * 4e-6 * coth(0.25) = 8.16599e-8
  // (2 sigma^2 T = 8e-8 is its continuous-time limit).
  const double n2 = 1e-6 + 4e-8 + 0.005 * 4e-6 / std::tanh(0.25);
  EXPECT_NEAR((*r)[0].noise_density / std::sqrt(n2), 1.0, 1e-12);
  // K^2 = 3 (2 ln2 / pi) B^2 / 100 = 3 * 0.4412712 * 1e-8 / 100 = 1.3238136e-10.
  EXPECT_NEAR((*r)[0].random_walk / std::sqrt(1.3238136e-10), 1.0, 1e-6);
  EXPECT_EQ((*r)[0].bias_correlation_time_s, 0.0);  // the only GM went to white
}

TEST(FilterExport, RefusesUnknownUnitsAndFormats) {
  std::vector<ExportChannel> ch = Imu();
  ch[0].units = "furlong/fortnight";
  auto text = RenderFilterExport(ExportFormat::kKalibr, ch, Options());
  ASSERT_FALSE(text);
  EXPECT_EQ(text.error().code, ErrorCode::kInput);
  EXPECT_NE(text.error().message.find("gyro/x"), std::string::npos);
  ch[0].units = "";
  EXPECT_FALSE(RenderFilterExport(ExportFormat::kKalibr, ch, Options()));
  EXPECT_EQ(ParseExportFormat("matlab").error().code, ErrorCode::kUsage);
  EXPECT_EQ(*ParseExportFormat("ardupilot"), ExportFormat::kArduPilot);
  EXPECT_EQ(*ParseAxisPolicy("per_axis"), AxisPolicy::kPerAxis);
  ExportOptions o;  // no sample rate: the params file's, so an input error
  EXPECT_EQ(RenderFilterExport(ExportFormat::kJson, Imu(), o).error().code, ErrorCode::kInput);
}

// A noise density of 0 is every consumer's measurement noise of 0: a singular filter.
TEST(FilterExport, RefusesAZeroWhiteNoiseInEveryFormat) {
  for (const bool absent : {false, true}) {
    std::vector<ExportChannel> ch = Imu();
    ch[1].model.white = absent ? std::nullopt : std::optional<Parameter>(Parameter{0.0});
    ch[1].model.gauss_markov.clear();
    ch[1].model.random_walk = Parameter{1e-4};
    for (ExportFormat f : {ExportFormat::kKalibr, ExportFormat::kPx4, ExportFormat::kArduPilot, ExportFormat::kGazebo,
                           ExportFormat::kJson}) {
      auto text = RenderFilterExport(f, ch, Options());
      ASSERT_FALSE(text) << ExportFormatName(f);
      EXPECT_EQ(text.error().code, ErrorCode::kInput);
      EXPECT_NE(text.error().message.find(ch[1].name), std::string::npos) << text.error().message;
    }
  }
}

// Comments end at a newline, so a name holding one must not start a new line.
TEST(FilterExport, EscapesControlCharactersOfNamesInComments) {
  std::vector<ExportChannel> ch = Imu();
  ch[0].name = "gyro/x\nrostopic: /evil --";
  ExportOptions o = Options();
  o.source = "p.yaml\n# x";
  o.rostopic = "/imu0: #x";
  for (ExportFormat f : {ExportFormat::kKalibr, ExportFormat::kPx4, ExportFormat::kArduPilot, ExportFormat::kGazebo}) {
    auto text = RenderFilterExport(f, ch, o);
    ASSERT_TRUE(text) << text.error().message;
    EXPECT_EQ(text->find("\nrostopic: /evil"), std::string::npos) << *text;
    EXPECT_NE(text->find("gyro/x\\nrostopic"), std::string::npos) << *text;
    if (f == ExportFormat::kGazebo) {
      EXPECT_EQ(text->find("/evil --"), std::string::npos) << *text;
    }
    if (f == ExportFormat::kKalibr) {
      EXPECT_NE(text->find("rostopic: \"/imu0: #x\"\n"), std::string::npos) << *text;
    }
  }
  // A topic YAML would read as a boolean or null is quoted; a plain one is not.
  o.rostopic = "Null";
  EXPECT_NE(RenderFilterExport(ExportFormat::kKalibr, ch, o)->find("rostopic: \"Null\"\n"), std::string::npos);
  o.rostopic = "/imu0";
  EXPECT_NE(RenderFilterExport(ExportFormat::kKalibr, ch, o)->find("rostopic: /imu0\n"), std::string::npos);
}

}  // namespace
}  // namespace sn
