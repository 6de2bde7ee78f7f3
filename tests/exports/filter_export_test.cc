#include "exports/filter_export.h"

#include <cmath>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "exports/export_text.h"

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
    if ((prefix.empty() || prefix == "  " || prefix == "  <") && after < text.size() &&
        (text[after] == ':' || text[after] == ' ' || text[after] == '>' || text[after] == ','))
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
  EXPECT_NEAR(ValueOf(text->text, "gyroscope_noise_density") / kGyroN, 1.0, 1e-5) << text->text;
  EXPECT_NEAR(ValueOf(text->text, "gyroscope_random_walk") / kGyroK, 1.0, 1e-5);
  EXPECT_NEAR(ValueOf(text->text, "accelerometer_noise_density") / kAccN, 1.0, 1e-5);
  EXPECT_NEAR(ValueOf(text->text, "accelerometer_random_walk") / kAccK, 1.0, 1e-5);
  EXPECT_EQ(ValueOf(text->text, "update_rate"), 200.0);
  EXPECT_NE(text->text.find("rostopic: \"/imu0\""), std::string::npos);
  EXPECT_NE(text->text.find("sigma*sqrt(2/T)"), std::string::npos);  // says how the GM was mapped
  EXPECT_NE(text->text.find("TWO-sided"), std::string::npos);
}

TEST(FilterExport, Px4AndArduPilotUseDiscreteValuesAtTheFilterRate) {
  ExportOptions o = Options();
  auto px4 = RenderFilterExport(ExportFormat::kPx4, Imu(), o);
  ASSERT_TRUE(px4);
  // sqrt(100 Hz) = 10.
  EXPECT_NEAR(ValueOf(px4->text, "EKF2_GYR_NOISE") / (kGyroN * 10.0), 1.0, 1e-5) << px4->text;
  EXPECT_NEAR(ValueOf(px4->text, "EKF2_GYR_B_NOISE") / (kGyroK * 10.0), 1.0, 1e-5);
  EXPECT_NEAR(ValueOf(px4->text, "EKF2_ACC_NOISE") / (kAccN * 10.0), 1.0, 1e-5);
  EXPECT_NEAR(ValueOf(px4->text, "EKF2_ACC_B_NOISE") / (kAccK * 10.0), 1.0, 1e-5);
  o.filter_rate_hz = 400.0;  // sqrt(400) = 20
  auto ap = RenderFilterExport(ExportFormat::kArduPilot, Imu(), o);
  ASSERT_TRUE(ap);
  EXPECT_NEAR(ValueOf(ap->text, "EK3_GYRO_P_NSE") / (kGyroN * 20.0), 1.0, 1e-5) << ap->text;
  EXPECT_NEAR(ValueOf(ap->text, "EK3_GBIAS_P_NSE") / (kGyroK * 20.0), 1.0, 1e-5);
  EXPECT_NEAR(ValueOf(ap->text, "EK3_ACC_P_NSE") / (kAccN * 20.0), 1.0, 1e-5);
  EXPECT_NEAR(ValueOf(ap->text, "EK3_ABIAS_P_NSE") / (kAccK * 20.0), 1.0, 1e-5);
}

TEST(FilterExport, GazeboCarriesTheGaussMarkovCorrelationTime) {
  auto text = RenderFilterExport(ExportFormat::kGazebo, Imu(), Options());
  ASSERT_TRUE(text);
  EXPECT_NEAR(ValueOf(text->text, "gyroscopeNoiseDensity") / kGyroN, 1.0, 1e-5) << text->text;
  EXPECT_NEAR(ValueOf(text->text, "gyroscopeBiasRandomWalk") / kGyroK, 1.0, 1e-5);
  EXPECT_NEAR(ValueOf(text->text, "accelerometerRandomWalk") / kAccK, 1.0, 1e-5);
  EXPECT_NE(text->text.find("<linkName>FILL_IN_imu_link</linkName>"), std::string::npos);
  EXPECT_NE(text->text.find("<robotNamespace>FILL_IN_robot_namespace</robotNamespace>"), std::string::npos);
  EXPECT_EQ(ValueOf(text->text, "gyroscopeBiasCorrelationTime"), 100.0);
  EXPECT_NEAR(ValueOf(text->text, "gyroscopeTurnOnBiasSigma") / (0.2 * kDegToRad), 1.0, 1e-5);
  EXPECT_NE(text->text.find("not its sigma"), std::string::npos);
  // The accelerometer has a pure random walk: a very long T, and the file says why.
  EXPECT_GE(ValueOf(text->text, "accelerometerBiasCorrelationTime"), 1e6);
  EXPECT_NE(text->text.find("no slow Gauss-Markov term"), std::string::npos);
}

TEST(FilterExport, AxisPoliciesTakeWorstOrRmsMean) {
  const std::vector<ExportChannel> three = {Gyro("x", 0.003, 0.01, 100.0), Gyro("y", 0.004, 0.01, 100.0),
                                            Gyro("z", 0.012, 0.01, 100.0)};
  ExportOptions o = Options();
  o.axis_policy = AxisPolicy::kWorst;
  auto worst = RenderFilterExport(ExportFormat::kPx4, three, o);
  ASSERT_TRUE(worst);
  EXPECT_NEAR(ValueOf(worst->text, "EKF2_GYR_NOISE") / (0.012 * kDegToRad * 10.0), 1.0, 1e-5);
  o.axis_policy = AxisPolicy::kMean;
  auto mean = RenderFilterExport(ExportFormat::kPx4, three, o);
  ASSERT_TRUE(mean);
  // sqrt((9 + 16 + 144) / 3) = sqrt(56.333) = 7.505553 (x 1e-3 deg/s/sqrt(Hz)).
  EXPECT_NEAR(ValueOf(mean->text, "EKF2_GYR_NOISE") / (7.505553e-3 * kDegToRad * 10.0), 1.0, 1e-5);  // %.6g
  EXPECT_NE(mean->text.find("Axis policy: mean"), std::string::npos);
  o.axis_policy = AxisPolicy::kPerAxis;
  auto per_axis = RenderFilterExport(ExportFormat::kPx4, three, o);
  ASSERT_FALSE(per_axis);
  EXPECT_EQ(per_axis.error().code, ErrorCode::kUsage);
  auto json = RenderFilterExport(ExportFormat::kJson, three, o);
  ASSERT_TRUE(json) << json.error().message;
  EXPECT_NE(json->text.find("\"name\": \"gyro/z\""), std::string::npos);
}

TEST(FilterExport, FoldsQuantizationShortGmAndFlickerAsDocumented) {
  ExportChannel c;
  c.name = "gyro/x";
  c.units = "rad/s";
  c.model.white = Parameter{1e-3};
  c.model.quantization = Parameter{1e-5};                                             // -> N^2 += 2 Q^2 fs
  c.model.gauss_markov.push_back(GaussMarkovTerm{Parameter{2e-3}, Parameter{0.01}});  // 2 samples: white-like
  c.model.bias_instability = Parameter{1e-4};                                         // -> K at tau = 100 s
  ExportOptions o = Options();                                                        // fs = 200 Hz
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
    for (ExportFormat f : {ExportFormat::kKalibr, ExportFormat::kOpenVins, ExportFormat::kPx4, ExportFormat::kArduPilot,
                           ExportFormat::kGazebo, ExportFormat::kSdf, ExportFormat::kJson}) {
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
  for (ExportFormat f : {ExportFormat::kKalibr, ExportFormat::kOpenVins, ExportFormat::kPx4, ExportFormat::kArduPilot,
                         ExportFormat::kGazebo, ExportFormat::kSdf}) {
    auto text = RenderFilterExport(f, ch, o);
    ASSERT_TRUE(text) << text.error().message;
    EXPECT_EQ(text->text.find("\nrostopic: /evil"), std::string::npos) << text->text;
    EXPECT_NE(text->text.find("gyro/x\\nrostopic"), std::string::npos) << text->text;
    if (f == ExportFormat::kGazebo || f == ExportFormat::kSdf) {
      EXPECT_EQ(text->text.find("/evil --"), std::string::npos) << text->text;
    }
    if (f == ExportFormat::kKalibr) {
      EXPECT_NE(text->text.find("rostopic: \"/imu0: #x\"\n"), std::string::npos) << text->text;
    }
  }
  // Always quoted: Kalibr refuses a topic YAML reads as a number ("rostopic has to be a string").
  for (const char* topic : {"Null", "7", "/imu0"}) {
    o.rostopic = topic;
    EXPECT_NE(RenderFilterExport(ExportFormat::kKalibr, ch, o)->text.find("rostopic: \"" + std::string(topic) + "\"\n"),
              std::string::npos);
  }
}

// PyYAML (YAML 1.1, Kalibr's parser) reads a float only with a '.' and a signed exponent.
TEST(FilterExport, NumbersAlwaysHaveAPointForYaml11) {
  EXPECT_EQ(export_text::Number(2e-6), "2.0e-06");
  EXPECT_EQ(export_text::Number(100.0), "100.0");
  EXPECT_EQ(export_text::Number(0.0015), "0.0015");
  EXPECT_EQ(export_text::Number(1.5e20), "1.5e+20");
  EXPECT_EQ(export_text::Number(0.0), "0.0");
  EXPECT_EQ(export_text::Number(-3.0), "-3.0");
}

TEST(FilterExport, KalibrAndOpenVinsRefuseAModelKalibrWouldReject) {
  const std::vector<ExportChannel> gyro_only = {Gyro("x", 0.005, 0.01, 100.0)};
  for (ExportFormat f : {ExportFormat::kKalibr, ExportFormat::kOpenVins}) {
    auto doc = RenderFilterExport(f, gyro_only, Options());
    ASSERT_FALSE(doc);
    EXPECT_EQ(doc.error().code, ErrorCode::kInput);
    EXPECT_NE(doc.error().message.find("--accel-from"), std::string::npos) << doc.error().message;
  }
  std::vector<ExportChannel> no_walk = Imu();
  no_walk[1].model.random_walk.reset();  // white only: Kalibr refuses a random walk <= 0
  auto doc = RenderFilterExport(ExportFormat::kKalibr, no_walk, Options());
  ASSERT_FALSE(doc);
  EXPECT_NE(doc.error().message.find("accelerometer random walk is 0"), std::string::npos) << doc.error().message;
}

TEST(FilterExport, OpenVinsHasTheOpenCvDirectiveAndImu0) {
  auto doc = RenderFilterExport(ExportFormat::kOpenVins, Imu(), Options());
  ASSERT_TRUE(doc) << doc.error().message;
  EXPECT_EQ(doc->text.rfind("%YAML:1.0\n", 0), 0u);
  EXPECT_NE(doc->text.find("\nimu0:\n  accelerometer_noise_density: "), std::string::npos) << doc->text;
  EXPECT_NEAR(ValueOf(doc->text, "gyroscope_noise_density") / kGyroN, 1.0, 1e-5);
}

// EKF3 predicts every 12 ms: sqrt(1/0.012) = 9.128709; PX4 EKF2 every 10 ms.
TEST(FilterExport, FilterRateDefaultsToEachEkf) {
  ExportOptions o = Options();
  o.filter_rate_hz.reset();
  auto ap = RenderFilterExport(ExportFormat::kArduPilot, Imu(), o);
  ASSERT_TRUE(ap);
  EXPECT_NEAR(ValueOf(ap->text, "EK3_GYRO_P_NSE") / (kGyroN * 9.128709), 1.0, 1e-5) << ap->text;
  EXPECT_NE(ap->text.find("EKF_TARGET_DT = 0.012 s"), std::string::npos);
  EXPECT_NE(ap->text.find("\nEK3_GYRO_P_NSE,"), std::string::npos);  // Mission Planner's NAME,VALUE
  auto px4 = RenderFilterExport(ExportFormat::kPx4, Imu(), o);
  ASSERT_TRUE(px4);
  EXPECT_NEAR(ValueOf(px4->text, "EKF2_GYR_NOISE") / (kGyroN * 10.0), 1.0, 1e-5);
  EXPECT_NE(px4->text.find("\nEKF2_GYR_NOISE "), std::string::npos);
}

TEST(FilterExport, WarnsAboutValuesOutsideTheDocumentedRange) {
  std::vector<ExportChannel> ch = Imu();
  ch[0].model.gauss_markov[0].sigma = Parameter{2.0};  // K = 2 deg/s sqrt(2/100) -> B_NOISE ~ 0.049 rad/s^2
  auto px4 = RenderFilterExport(ExportFormat::kPx4, ch, Options());
  ASSERT_TRUE(px4);
  auto warned = [](const ExportDocument& d, const std::string& name) {
    for (const std::string& w : d.warnings)
      if (w.rfind(name + " ", 0) == 0) return w;
    return std::string();
  };
  // The accelerometer's 9.8e-4 m/s^2/sqrt(Hz) x 10 = 0.0098 is under EKF2_ACC_NOISE's minimum 0.01.
  EXPECT_NE(warned(*px4, "EKF2_ACC_NOISE").find("below the documented minimum 0.01"), std::string::npos);
  EXPECT_NE(warned(*px4, "EKF2_GYR_B_NOISE").find("above the documented maximum 0.01"), std::string::npos);
  EXPECT_NE(px4->text.find("# WARNING: EKF2_GYR_B_NOISE"), std::string::npos);
  EXPECT_EQ(px4->warnings.size(), 2u);
  auto fine = RenderFilterExport(ExportFormat::kPx4, Imu(), Options());
  ASSERT_TRUE(fine);
  EXPECT_EQ(warned(*fine, "EKF2_GYR_B_NOISE"), "");
}

// A static accelerometer feels gravity: its mean is not a turn-on bias.
TEST(FilterExport, GravityIsRemovedFromTheAccelerometerBias) {
  std::vector<ExportChannel> ch;
  const double means[3] = {0.1, -0.2, 9.9};  // m/s^2
  for (int i = 0; i < 3; ++i) {
    ExportChannel c = Accel(std::string(1, "xyz"[i]), 1e-4, 2e-5);
    c.units = "m/s^2";
    c.model.bias = Parameter{means[i]};
    ch.push_back(c);
  }
  auto r = ReduceChannels(ch, Options());
  ASSERT_TRUE(r);
  const double m = std::sqrt(0.01 + 0.04 + 98.01);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR((*r)[i].bias, means[i] * (1.0 - kG / m), 1e-12);
  auto rotors = RenderFilterExport(ExportFormat::kGazebo, ch, Options());
  ASSERT_TRUE(rotors);
  EXPECT_LT(ValueOf(rotors->text, "accelerometerTurnOnBiasSigma"), 0.2);  // not 9.9
}

TEST(FilterExport, RotorsForkAndSdfNoise) {
  ExportOptions o = Options();
  o.rotors_fork = RotorsFork::kPx4;
  o.link_name = "imu_link";
  auto px4 = RenderFilterExport(ExportFormat::kGazebo, Imu(), o);
  ASSERT_TRUE(px4);
  EXPECT_NEAR(ValueOf(px4->text, "gyroscopeRandomWalk") / kGyroK, 1.0, 1e-5);
  EXPECT_NE(px4->text.find("<linkName>imu_link</linkName>"), std::string::npos);
  auto sdf = RenderFilterExport(ExportFormat::kSdf, Imu(), Options());
  ASSERT_TRUE(sdf);
  // stddev per sample = N sqrt(fs), fs = 200 Hz.
  EXPECT_NEAR(std::strtod(sdf->text.c_str() + sdf->text.find("<stddev>") + 8, nullptr) / (kGyroN * std::sqrt(200.0)),
              1.0, 1e-5);
  EXPECT_NE(sdf->text.find("<dynamic_bias_correlation_time>100.0</dynamic_bias_correlation_time>"), std::string::npos);
}

}  // namespace
}  // namespace sn
