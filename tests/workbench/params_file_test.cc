// The readers of the files users hand to the tool (params.yaml / model files,
// analysis.json): every problem is an input error naming the file, the
// channel and the key, in one short line; every file the writers write reads back.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "workbench/params_writer.h"
#include "workbench/params_yaml.h"
#include "workbench/result/results_json.h"

namespace sn {

namespace {

constexpr const char* kGood =
    "sample_rate_hz: 100\n"
    "channels:\n"
    "  gyro/x:\n"
    "    units: rad/s\n"
    "    white: {density: 0.01}\n"
    "    gauss_markov:\n"
    "      - {sigma: 0.05, tau_c_s: 10}\n";

// One line, short, naming the file and every given word.
void ExpectRefused(const std::string& text, std::initializer_list<const char*> words) {
  const auto r = ParseModelYaml(text, "p.yaml");
  ASSERT_FALSE(r.has_value()) << text;
  EXPECT_EQ(r.error().code, ErrorCode::kInput) << r.error().message;
  const std::string& m = r.error().message;
  EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  EXPECT_LT(m.size(), 400u) << m;
  EXPECT_EQ(m.rfind("p.yaml: ", 0), 0u) << m;
  for (const char* w : words) EXPECT_NE(m.find(w), std::string::npos) << "'" << w << "' not in: " << m;
}

TEST(ParamsYaml, TheGoodFileReads) {
  const auto r = ParseModelYaml(kGood, "p.yaml");
  ASSERT_TRUE(r.has_value()) << r.error().message;
  ASSERT_EQ(r->channels.size(), 1u);
  EXPECT_EQ(r->channels[0].model.gauss_markov[0].correlation_time_s.value, 10.0);
}

TEST(ParamsYaml, RefusesADuplicateKeyAtAnyLevel) {
  ExpectRefused("channels:\n  gyro/x: {white: {density: 0.01}}\nchannels:\n  gyro/y: {white: {density: 0.01}}\n",
                {"duplicate key 'channels'", "line 3", "first at line 1"});
  ExpectRefused("channels:\n  gyro/x: {white: {density: 0.01}}\n  gyro/x: {white: {density: 0.02}}\n",
                {"duplicate key 'gyro/x'", "line 3"});
  ExpectRefused("channels:\n  gyro/x:\n    white: {density: 0.01}\n    white: {density: 0.02}\n",
                {"duplicate key 'white'", "gyro/x", "line 4"});
  ExpectRefused(
      "channels:\n  gyro/x:\n    white: {density: 0.01}\n    gauss_markov: [{sigma: 1, tau_c_s: 10, tau_c_s: 1}]\n",
      {"duplicate key 'tau_c_s'", "gauss_markov[0]", "line 4"});
  ExpectRefused("channels:\n  gyro/x:\n    white: {density: 0.01}\n    fit: {usable: true, usable: false}\n",
                {"duplicate key 'usable'", "fit"});
  ExpectRefused("recording: {sample_rate_hz: 100, sample_rate_hz: 200}\nchannels:\n  gyro/x: {white: {density: 1}}\n",
                {"duplicate key 'sample_rate_hz'", "recording"});
}

TEST(ParamsYaml, RefusesUnknownKeysNamingTheChannelAndTheKnownOnes) {
  ExpectRefused("channels:\n  gyro/x:\n    white: {density: 0.01}\n    gauss_markov: [{sigma: 1, tua_c_s: 10}]\n",
                {"unknown key 'tua_c_s'", "channel gyro/x", "known: sigma", "tau_c_s", "line 4"});
  ExpectRefused("channels:\n  gyro/x: {whit: {density: 0.01}}\n", {"unknown key 'whit'", "channel gyro/x", "known:"});
  ExpectRefused("channels:\n  gyro/x: {white: {densty: 0.01}}\n", {"unknown key 'densty'", "white", "known: density"});
  ExpectRefused("chanels:\n  gyro/x: {white: {density: 0.01}}\n", {"unknown key 'chanels'", "top level"});
  ExpectRefused("recording: {rate: 100}\nchannels:\n  gyro/x: {white: {density: 0.01}}\n",
                {"unknown key 'rate'", "recording"});
}

TEST(ParamsYaml, RefusesValuesOutsideTheirPhysicalRange) {
  const std::string head = "channels:\n  gyro/x:\n    white: {density: 0.01}\n";
  for (const char* tau : {"1e308", "0", "-1", ".nan", ".inf", "1e12"})
    ExpectRefused(head + "    gauss_markov: [{sigma: 1, tau_c_s: " + tau + "}]\n",
                  {"channel gyro/x gauss_markov[0].tau_c_s", "required finite, > 0 and below 1e+12"});
  for (const char* density : {"-1", ".nan", "-.inf", "1e200"})
    ExpectRefused(std::string("channels:\n  gyro/x: {white: {density: ") + density + "}}\n",
                  {"channel gyro/x white.density", ">= 0"});
  ExpectRefused(head + "    random_walk: {density: .nan}\n", {"random_walk.density"});
  ExpectRefused(head + "    bias_instability: {b: -3}\n", {"bias_instability.b"});
  ExpectRefused(head + "    white_noise: 1\n", {"unknown key 'white_noise'"});
  ExpectRefused(head + "    sinusoid: [{amplitude: 1, frequency_hz: 0}]\n", {"sinusoid[0].frequency_hz"});
  ExpectRefused(head + "    gauss_markov: [{sigma: abc, tau_c_s: 1}]\n", {"'abc' is not a number"});
  ExpectRefused(head + "    gauss_markov: [{sigma: 1, tau_c_s: 1, identifiable: maybe}]\n", {"identifiable"});
  for (const char* rate : {"0", "-5", ".nan", ".inf", "1e-300"}) {
    ExpectRefused(std::string("sample_rate_hz: ") + rate + "\n" + head, {"sample_rate_hz", "line 1"});
    ExpectRefused(std::string("recording: {sample_rate_hz: ") + rate + "}\n" + head, {"recording.sample_rate_hz"});
  }
  ExpectRefused("recording: {samples: -3}\n" + head, {"recording.samples", "integer >= 0"});
}

TEST(ParamsYaml, MessagesQuoteShortAndEscapedUserText) {
  const std::string long_key(500, 'k');
  const auto r = ParseModelYaml("channels:\n  gyro/x: {" + long_key + ": 1}\n", "p.yaml");
  ASSERT_FALSE(r.has_value());
  EXPECT_LT(r.error().message.size(), 300u) << r.error().message;
  EXPECT_NE(r.error().message.find("..."), std::string::npos);
  const auto nl = ParseModelYaml("channels:\n  \"gyro/x\\nsecond line\": {whit: 1}\n", "p.yaml");
  ASSERT_FALSE(nl.has_value());
  EXPECT_EQ(nl.error().message.find('\n'), std::string::npos) << nl.error().message;
  EXPECT_NE(nl.error().message.find("gyro/x\\nsecond line"), std::string::npos) << nl.error().message;
}

// Every block the writer emits (terms, standard errors, identifiability, the
// metadata blocks and the kalman block) is accepted by the reader, with the
// same values, for a name that needs quoting too.
TEST(ParamsYaml, EveryFileTheWriterWritesReadsBack) {
  for (const std::string name : {"gyro/x", "gyro/x\n: #1 \"q\" \x01"}) {
    ParamsDocument doc;
    doc.recording_path = "rec.h5";
    doc.sample_rate_hz = 100.0;
    doc.samples = 1'000'000;
    ParamsChannel pc;
    pc.model.name = name;
    pc.model.units = "rad/s";
    NoiseModel& m = pc.model.model;
    m.bias = Parameter{0.007, 1e-5};
    m.white = Parameter{7.1e-4, 2e-6};
    m.quantization = Parameter{1e-6};
    m.bias_instability = Parameter{2.2e-4, 1e-5};
    m.random_walk = Parameter{1.5e-5};
    m.rate_ramp = Parameter{-1e-8};
    GaussMarkovTerm front;
    front.sigma = Parameter{6e-3};
    front.correlation_time_s = Parameter{0.0055};
    front.identifiable = false;
    GaussMarkovTerm slow;
    slow.sigma = Parameter{2e-4, 1e-5};
    slow.correlation_time_s = Parameter{138.0, 12.0};
    m.gauss_markov = {front, slow};
    m.sinusoids.push_back(SinusoidTerm{Parameter{9e-3}, 0.564});
    NoiseModel alternative;
    alternative.white = Parameter{7.2e-4, 3e-6};
    alternative.gauss_markov.push_back({Parameter{3e-4, 2e-5}, Parameter{400.0, 90.0}, true});
    pc.model.alternatives.push_back({"white+gm", 3.25, alternative});
    pc.extra["fit"] = {{"usable", true},
                       {"spec", "white+gm"},
                       {"quality", {{"ratio", {1.0, nullptr}}}},
                       {"psd_fit", {{"noise_model", {{"white", {{"density", 1e-3}}}}}}}};
    pc.extra["classical"] = {{"method", "IEEE 952"}, {"N", 7e-4}};
    doc.channels.push_back(pc);
    auto yaml = ParamsToYaml(doc);
    ASSERT_TRUE(yaml.has_value()) << yaml.error().message;
    ASSERT_NE(yaml->find("kalman:"), std::string::npos);
    auto back = ParseModelYaml(*yaml, "p.yaml");
    ASSERT_TRUE(back.has_value()) << back.error().message << "\n" << *yaml;
    ASSERT_EQ(back->channels.size(), 1u);
    const ChannelModel& c = back->channels[0];
    EXPECT_EQ(c.name, name);
    EXPECT_EQ(c.units, "rad/s");
    EXPECT_EQ(*back->sample_rate_hz, 100.0);
    EXPECT_EQ(back->samples, 1'000'000);
    EXPECT_DOUBLE_EQ(c.model.white->value, 7.1e-4);
    EXPECT_DOUBLE_EQ(c.model.white->stderr_, 2e-6);
    EXPECT_DOUBLE_EQ(c.model.rate_ramp->value, -1e-8);
    ASSERT_EQ(c.model.gauss_markov.size(), 2u);
    EXPECT_FALSE(c.model.gauss_markov[0].identifiable);
    EXPECT_DOUBLE_EQ(c.model.gauss_markov[1].correlation_time_s.value, 138.0);
    ASSERT_EQ(c.model.sinusoids.size(), 1u);
    EXPECT_DOUBLE_EQ(c.model.sinusoids[0].frequency_hz, 0.564);
    ASSERT_EQ(c.alternatives.size(), 1u);
    EXPECT_EQ(c.alternatives[0].spec, "white+gm");
    EXPECT_DOUBLE_EQ(c.alternatives[0].delta_criterion, 3.25);
    EXPECT_DOUBLE_EQ(c.alternatives[0].model.white->stderr_, 3e-6);
    ASSERT_EQ(c.alternatives[0].model.gauss_markov.size(), 1u);
    EXPECT_DOUBLE_EQ(c.alternatives[0].model.gauss_markov[0].correlation_time_s.value, 400.0);
  }
}

// An alternative holds its spec, its criterion margin and terms: no units,
// bias, metadata or alternatives of its own, and at least one term.
TEST(ParamsYaml, AnAlternativeIsOnlyASpecAMarginAndTerms) {
  const std::string head = "channels:\n  gyro/x:\n    units: rad/s\n    white: {density: 1.0e-3}\n    alternatives:\n";
  auto ok = ParseModelYaml(head +
                               "      - {spec: white+random_walk, delta_criterion: 2, white: {density: 1.1e-3},\n"
                               "         random_walk: {density: 1e-5}}\n",
                           "p.yaml");
  ASSERT_TRUE(ok.has_value()) << ok.error().message;
  ASSERT_EQ(ok->channels[0].alternatives.size(), 1u);
  EXPECT_DOUBLE_EQ(ok->channels[0].alternatives[0].model.random_walk->value, 1e-5);
  for (const char* bad :
       {"      - {spec: w, units: rad/s, white: {density: 1e-3}}\n",
        "      - {spec: w, bias: {value: 1}, white: {density: 1e-3}}\n",
        "      - {spec: w, fit: {}, white: {density: 1e-3}}\n",
        "      - {spec: w, alternatives: [], white: {density: 1e-3}}\n",
        "      - {spec: w, delta_criterion: -1, white: {density: 1e-3}}\n", "      - {spec: w}\n", "      - 3\n"}) {
    auto r = ParseModelYaml(head + bad, "p.yaml");
    ASSERT_FALSE(r.has_value()) << bad;
    EXPECT_NE(r.error().message.find("alternatives[0]"), std::string::npos) << r.error().message;
  }
  auto not_a_list = ParseModelYaml(head.substr(0, head.size() - 1) + " 3\n", "p.yaml");
  EXPECT_FALSE(not_a_list.has_value());
}

// A valid curve, then one field at a time made hostile.
nlohmann::json Curve() {
  AllanCurve c;
  c.statistic = "oadev";
  c.sample_period_s = 0.01;
  c.samples = 100000;
  c.m = {1, 2, 4};
  c.tau_s = {0.01, 0.02, 0.04};
  c.deviation = {1.0, 0.7, 0.5};
  c.deviation_low = {0.9, 0.6, 0.4};
  c.deviation_high = {1.1, 0.8, 0.6};
  c.edf = {1000, 500, 250};
  c.term_count = {99999, 99997, 99993};
  c.alpha = {0, 0, 0};
  return AllanCurveToJson(c);
}

void ExpectCurveRefused(const nlohmann::json& curve, const char* word) {
  const nlohmann::json channel = {{"name", "gyro/x"}, {"units", "rad/s"}, {"sample_rate_hz", 100.0}, {"allan", curve}};
  Expected<ChannelAnalysis> r = InputError("not run");
  EXPECT_NO_THROW(r = ChannelAnalysisFromJson(channel, "a.json"));
  ASSERT_FALSE(r.has_value()) << curve.dump();
  EXPECT_EQ(r.error().code, ErrorCode::kInput);
  EXPECT_NE(r.error().message.find("a.json: channel gyro/x"), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find(word), std::string::npos) << r.error().message;
  EXPECT_EQ(r.error().message.find('\n'), std::string::npos) << r.error().message;
}

TEST(ResultsJson, AValidCurveReads) {
  const nlohmann::json channel = {{"name", "gyro/x"}, {"sample_rate_hz", 100.0}, {"allan", Curve()}};
  const auto r = ChannelAnalysisFromJson(channel, "a.json");
  ASSERT_TRUE(r.has_value()) << r.error().message;
  EXPECT_EQ(r->allan[0].tau_s.size(), 3u);
}

TEST(ResultsJson, RefusesANonIncreasingOrNonPositiveTau) {
  auto c = Curve();
  c["tau_s"] = {0.04, 0.02, 0.01};
  ExpectCurveRefused(c, "not increasing");
  c["tau_s"] = {0.01, 0.01, 0.04};
  ExpectCurveRefused(c, "not increasing");
  c["tau_s"] = {0.0, 0.02, 0.04};
  ExpectCurveRefused(c, "tau_s[0] = 0");
  c["tau_s"] = {-0.01, 0.02, 0.04};
  ExpectCurveRefused(c, "tau_s[0]");
  c["tau_s"] = {0.01, nullptr, 0.04};
  ExpectCurveRefused(c, "tau_s[1] = nan");
}

TEST(ResultsJson, RefusesABadDeviationAndMismatchedLengths) {
  auto c = Curve();
  c["adev"] = {1.0, -0.7, 0.5};
  ExpectCurveRefused(c, "adev[1]");
  c["adev"] = {1.0, nullptr, 0.5};
  ExpectCurveRefused(c, "adev[1]");
  c["adev"] = {1.0, 0.5};
  ExpectCurveRefused(c, "'adev' has 2 values");
  c = Curve();
  c["edf"] = {1.0, 2.0};
  ExpectCurveRefused(c, "'edf' has 2 values");
  c = Curve();
  c["m"] = {1, 2};
  ExpectCurveRefused(c, "'m' has 2 values");
  c = Curve();
  c["m"] = {1.5, 2, 4};
  ExpectCurveRefused(c, "m[0]");
  c = Curve();
  c["m"] = {1e300, 2, 4};
  ExpectCurveRefused(c, "m[0]");
}

TEST(ResultsJson, ATypeErrorIsAnInputErrorNeverAnException) {
  auto c = Curve();
  c["tau_s"] = "abc";
  ExpectCurveRefused(c, "'tau_s' is not an array");
  c["tau_s"] = {1, "x", 3};
  ExpectCurveRefused(c, "tau_s[1] = \"x\" is not a number");
  c = Curve();
  c["statistic"] = 5;
  ExpectCurveRefused(c, "type");
  c = Curve();
  c["confidence"] = "high";
  ExpectCurveRefused(c, "type");
  c = Curve();
  c["sample_period_s"] = "x";
  ExpectCurveRefused(c, "sample_period_s");
  for (const nlohmann::json& channel :
       {nlohmann::json{{"name", 5}, {"allan", Curve()}},
        nlohmann::json{{"name", "gyro/x"}, {"units", 5}, {"allan", Curve()}},
        nlohmann::json{{"name", "gyro/x"}, {"mean", "m"}, {"allan", Curve()}},
        nlohmann::json{{"name", "gyro/x"}, {"allan", Curve()}, {"psd", {{"freq_hz", {1, 2}}, {"density", "d"}}}},
        nlohmann::json{{"name", "gyro/x"}, {"allan", Curve()}, {"psd", {{"freq_hz", {2, 1}}, {"density", {1, 1}}}}},
        nlohmann::json{{"name", "gyro/x"}, {"allan", Curve()}, {"fft_lines", {{{"freq_hz", -1}}}}},
        nlohmann::json{
            {"name", "gyro/x"}, {"allan", Curve()}, {"fft_lines", {{{"freq_hz", 1}, {"amplitude", "a"}}}}}}) {
    Expected<ChannelAnalysis> r = InputError("not run");
    EXPECT_NO_THROW(r = ChannelAnalysisFromJson(channel, "a.json")) << channel.dump();
    ASSERT_FALSE(r.has_value()) << channel.dump();
    EXPECT_EQ(r.error().code, ErrorCode::kInput) << channel.dump();
    EXPECT_NE(r.error().message.find("a.json"), std::string::npos) << r.error().message;
  }
}

}  // namespace
}  // namespace sn
