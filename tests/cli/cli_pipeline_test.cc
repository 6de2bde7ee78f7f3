// The pipeline through the command line as a user runs it: simulate ->
// analyze -> fit -> validate -> export, and run -> report, with checks against
// the simulated truth (tolerances from docs/theory.md, "Likelihood refinement and achievable accuracy").
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/support/h5_fixture.h"
#include "tests/support/run_command.h"

namespace sn {
namespace {

using test::RunSensornoise;
using test::Slurp;
namespace fs = std::filesystem;

// GM + white at a MEMS-like SNR (sigma^2 T / N^2 = 250), L = 300 T.
constexpr double kN = 0.01, kSigma = 0.05, kT = 10.0, kL = 3000.0;

class Pipeline : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = test::ScratchDir("pipeline");
    std::ofstream(Path("truth.yaml"))
        << "sample_rate_hz: 100\nchannels:\n"
           "  gyro/x: {units: rad/s, white: {density: 0.01}, gauss_markov: [{sigma: 0.05, tau_c_s: 10}]}\n"
           "  gyro/y: {units: rad/s, white: {density: 0.01}, gauss_markov: [{sigma: 0.05, tau_c_s: 10}]}\n";
    const auto r =
        RunSensornoise("simulate --model " + Path("truth.yaml") + " --duration 3000 --seed 42 -o " + Path("rec.h5"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static std::string Path(const std::string& name) { return (dir_ / name).string(); }
  static fs::path dir_;
};
fs::path Pipeline::dir_;

TEST_F(Pipeline, AnalyzeFitValidateExportRecoverTheTruth) {
  auto r = RunSensornoise("analyze " + Path("rec.h5") + " -o " + Path("analysis.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto analysis = nlohmann::json::parse(Slurp(Path("analysis.json")));
  ASSERT_EQ(analysis["channels"].size(), 2u);
  const auto& allan = analysis["channels"][0]["allan"];
  EXPECT_EQ(allan["tau_s"].size(), allan["adev"].size());
  EXPECT_EQ(allan["tau_s"].size(), allan["edf"].size());
  EXPECT_NEAR(allan["tau_s"][0].get<double>(), 0.01, 1e-15);
  // White level of the PSD at high frequency: 2 N^2 (+ the GM's 4 sigma^2 T/(1+(2 pi f T)^2), negligible at 40 Hz).
  const auto& psd = analysis["channels"][0]["psd"];
  const std::size_t last = psd["density"].size() - 2;
  EXPECT_NEAR(psd["density"][last].get<double>() / (2 * kN * kN), 1.0, 0.1);

  r = RunSensornoise("fit " + Path("analysis.json") + " -o " + Path("params.yaml"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string params = Slurp(Path("params.yaml"));
  EXPECT_NE(params.find("kalman:"), std::string::npos);
  EXPECT_NE(params.find("Phi:"), std::string::npos);
  // The fitted values, through the same reader validate uses (a JSON dump of the fit is in run's results).
  r = RunSensornoise("run " + Path("rec.h5") + " -o " + Path("out"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto results = nlohmann::json::parse(Slurp(Path("out/results.json")));
  for (const auto& c : results["channels"]) {
    const auto& m = c["noise_model"];
    ASSERT_TRUE(m.contains("white")) << c["name"];
    ASSERT_TRUE(m.contains("gauss_markov")) << "auto selection must find the GM: " << c["fit"]["selection_reason"];
    ASSERT_EQ(m["gauss_markov"].size(), 1u) << c["fit"]["selection_reason"];
    // Tolerances of docs/theory.md, "Likelihood refinement and achievable accuracy": N 1 %, sigma 2 sqrt(T/L), T 4
    // sqrt(T/L) for L >= 100 T.
    const double rel = std::sqrt(kT / kL);
    EXPECT_NEAR(m["white"]["density"].get<double>() / kN, 1.0, 0.01) << c["name"];
    EXPECT_NEAR(m["gauss_markov"][0]["sigma"].get<double>() / kSigma, 1.0, 2 * rel) << c["name"];
    EXPECT_NEAR(m["gauss_markov"][0]["tau_c_s"].get<double>() / kT, 1.0, 4 * rel) << c["name"];
    EXPECT_TRUE(c["fit"]["usable"].get<bool>());
    EXPECT_EQ(c["validation"]["verdict"], "pass") << c["validation"]["reasons"].dump();
    // The drift of the angle under the fitted white + GM (lib/drift.h), from
    // the integral of its covariance written out here: N^2 t + 2 sigma^2 T^2 (t/T - 1 + e^(-t/T)).
    ASSERT_EQ(c["drift"].size(), 1u);
    const auto& d = c["drift"][0];
    EXPECT_EQ(d["quantity"], "angle");
    EXPECT_EQ(d["units"], "rad");
    const double n = m["white"]["density"], sigma = m["gauss_markov"][0]["sigma"], tc = m["gauss_markov"][0]["tau_c_s"];
    ASSERT_EQ(d["horizon_s"].front(), 1.0);
    ASSERT_EQ(d["horizon_s"].back(), 3600.0);
    for (std::size_t h = 0; h < d["horizon_s"].size(); ++h) {
      const double t = d["horizon_s"][h];
      const double expected = std::sqrt(n * n * t + 2 * sigma * sigma * tc * tc * (t / tc - 1 + std::exp(-t / tc)));
      EXPECT_NEAR(d["full"][h].get<double>() / expected, 1.0, 1e-9) << t;
    }
    EXPECT_EQ(d["consumers"].size(), 2u);
  }

  // validate the fitted params: pass; a wrong model (sigma x10): fail, exit 5 with --strict.
  r = RunSensornoise("validate " + Path("rec.h5") + " --params " + Path("out/params.yaml") + " --strict -o " +
                     Path("v.json"));
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  std::ofstream(Path("wrong.yaml"))
      << "channels:\n  gyro/x: {units: rad/s, white: {density: 0.01}, gauss_markov: [{sigma: 0.5, tau_c_s: 10}]}\n";
  r = RunSensornoise("validate " + Path("rec.h5") + " --params " + Path("wrong.yaml") + " --strict");
  EXPECT_EQ(r.exit_code, 5) << r.out << r.err;
  EXPECT_NE(r.out.find("over-tuned"), std::string::npos) << r.out;
  EXPECT_EQ(r.ErrLines(), 1);

  for (const char* format : {"px4", "ardupilot", "gazebo", "sdf", "json"}) {
    r = RunSensornoise(std::string("export ") + Path("out/params.yaml") + " --format " + format);
    EXPECT_EQ(r.exit_code, 0) << format << ": " << r.err;
    EXPECT_FALSE(r.out.empty()) << format;
  }
  // A gyro-only model is refused for Kalibr and OpenVINS, which need both sensors.
  for (const char* format : {"kalibr", "openvins"}) {
    r = RunSensornoise(std::string("export ") + Path("out/params.yaml") + " --format " + format);
    EXPECT_EQ(r.exit_code, 3) << format << ": " << r.out;
    EXPECT_NE(r.err.find("--accel-from"), std::string::npos) << r.err;
    EXPECT_EQ(r.ErrLines(), 1) << r.err;
    EXPECT_TRUE(r.out.empty());
  }
  EXPECT_EQ(RunSensornoise("export " + Path("out/params.yaml") + " --format nosuch").exit_code, 2);
}

TEST_F(Pipeline, FitRefinesAShortRecordByTheLikelihoodUnlessToldNot) {
  // L = 30 T: `fit REC.h5` refines by the block-mean likelihood;
  // --no-refine keeps the Allan fit; from analysis.json there are no samples.
  const auto r0 =
      RunSensornoise("simulate --model " + Path("truth.yaml") + " --duration 300 --seed 7 -o " + Path("short.h5"));
  ASSERT_EQ(r0.exit_code, 0) << r0.err;
  auto r = RunSensornoise("fit " + Path("short.h5") + " --model white+gm -o " + Path("short.yaml"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string refined = Slurp(Path("short.yaml"));
  EXPECT_NE(refined.find("refined by the exact likelihood"), std::string::npos) << refined;
  r = RunSensornoise("fit " + Path("short.h5") + " --model white+gm --no-refine -o " + Path("plain.yaml"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(Slurp(Path("plain.yaml")).find("refined by the exact likelihood"), std::string::npos);
  r = RunSensornoise("analyze " + Path("short.h5") + " -o " + Path("short.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = RunSensornoise("fit " + Path("short.json") + " --model white+gm -o " + Path("from_json.yaml"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(Slurp(Path("from_json.yaml")).find("not refined by the likelihood"), std::string::npos);
  // The refined values through run (same FitChannel), against the truth with
  // docs/theory.md, "Likelihood refinement and achievable accuracy" tolerances below 100 T: sigma 2 sqrt(T/L), T 5
  // sqrt(T/L).
  r = RunSensornoise("run " + Path("short.h5") + " --model white+gm -o " + Path("short_run"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto results = nlohmann::json::parse(Slurp(Path("short_run/results.json")));
  const double rel = std::sqrt(kT / 300.0);
  for (const auto& c : results["channels"]) {
    const auto& m = c["noise_model"];
    EXPECT_NEAR(m["white"]["density"].get<double>() / kN, 1.0, 0.01) << c["name"];
    EXPECT_NEAR(m["gauss_markov"][0]["sigma"].get<double>() / kSigma, 1.0, 2 * rel) << c["name"];
    EXPECT_NEAR(m["gauss_markov"][0]["tau_c_s"].get<double>() / kT, 1.0, 5 * rel) << c["name"];
    EXPECT_NE(c["fit"]["message"].get<std::string>().find("refined"), std::string::npos);
  }
}

TEST_F(Pipeline, AnAutoSelectedModelThatFailsItsCheckIsReplacedByOneThatPasses) {
  // The consumer-MEMS preset (white + bias instability + random walk) over ten
  // minutes: on gyro/x the auto selection picks white noise alone, whose
  // filter is over-confident against the simulated truth (NEES far above its
  // band). run fits and checks the alternatives and keeps the first that
  // passes; --no-fallback keeps the failing model, names it in every export
  // and exits 5 with --strict.
  const auto sim =
      RunSensornoise("simulate --preset mems --duration 600 --rate 200 --seed 2 --quiet -o " + Path("mems.h5"));
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  auto r = RunSensornoise("run " + Path("mems.h5") + " --quiet --no-fallback --strict -o " + Path("kept"));
  EXPECT_EQ(r.exit_code, 5) << r.err;
  auto kept = nlohmann::json::parse(Slurp(Path("kept/results.json")));
  ASSERT_EQ(kept["channels"][0]["name"], "gyro/x");
  ASSERT_EQ(kept["channels"][0]["validation"]["verdict"], "fail") << "the premise: the selection's model fails";
  const std::string failed_spec = kept["channels"][0]["fit"]["spec"];
  EXPECT_NE(kept["exports"]["px4"].get<std::string>().find("# WARNING: gyro/x"), std::string::npos);

  r = RunSensornoise("run " + Path("mems.h5") + " -o " + Path("replaced"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto replaced = nlohmann::json::parse(Slurp(Path("replaced/results.json")));
  const auto& x = replaced["channels"][0];
  EXPECT_EQ(x["validation"]["verdict"], "pass") << x["fit"]["selection_reason"];
  EXPECT_NE(x["fit"]["spec"], failed_spec);
  const std::string reason = x["fit"]["selection_reason"];
  EXPECT_NE(reason.find("'" + failed_spec + "' failed its own check"), std::string::npos) << reason;
  EXPECT_NE(reason.find("passes it and replaces it"), std::string::npos) << reason;
  EXPECT_NE(r.out.find("failed it and was replaced"), std::string::npos) << r.out;
  // The candidates of the selection it replaced are kept.
  EXPECT_EQ(x["fit"]["candidates"].size(), kept["channels"][0]["fit"]["candidates"].size());
  EXPECT_EQ(replaced["exports"]["px4"].get<std::string>().find("# WARNING: gyro/x"), std::string::npos);
}

TEST_F(Pipeline, RunWritesEveryFileAndASelfContainedReport) {
  const std::string out = Path("run2");
  auto r = RunSensornoise("run " + Path("rec.h5") + " --model white+gm -o " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"results.json", "params.yaml", "report.html", "report.md"})
    EXPECT_TRUE(fs::exists(fs::path(out) / f)) << f;
  // Gyro-only: no kalibr_imu.yaml, which Kalibr would refuse, and results.json says why.
  EXPECT_FALSE(fs::exists(fs::path(out) / "kalibr_imu.yaml"));
  EXPECT_EQ(nlohmann::json::parse(Slurp(out + "/results.json"))["exports"]["kalibr"].get<std::string>().rfind(
                "not written", 0),
            0u);
  int svg = 0, png = 0;
  for (const auto& e : fs::directory_iterator(fs::path(out) / "figures")) {
    svg += e.path().extension() == ".svg";
    png += e.path().extension() == ".png";
  }
  EXPECT_GE(svg, 3);
  EXPECT_EQ(svg, png);
  const std::string html = Slurp(fs::path(out) / "report.html");
  EXPECT_EQ(html.find("http://"), std::string::npos);
  EXPECT_EQ(html.find("https://"), std::string::npos);
  EXPECT_EQ(html.find("<img"), std::string::npos);
  EXPECT_GE(std::count(html.begin(), html.end(), '\n'), 10);
  const auto results = nlohmann::json::parse(Slurp(fs::path(out) / "results.json"));
  EXPECT_EQ(results["recording"]["sha256"].get<std::string>().size(), 64u);
  EXPECT_TRUE(results["provenance"]["timings_s"].contains("channels"));
  // One summary line per channel on stdout.
  EXPECT_NE(r.out.find("gyro/x:"), std::string::npos);
  EXPECT_NE(r.out.find("model check: consistent with the recording"), std::string::npos) << r.out;
  // An earlier run is not overwritten without --force; `report` rebuilds from results.json alone.
  r = RunSensornoise("run " + Path("rec.h5") + " -o " + out);
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("--force"), std::string::npos);
  fs::remove(fs::path(out) / "report.html");
  r = RunSensornoise("report " + out);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(fs::path(out) / "report.html"));
}

TEST_F(Pipeline, AnalysingCommandsRefuseNaNWithExit3) {
  const std::string rec = Path("nan.h5");
  {
    test::H5Fixture f(rec);
    std::vector<double> v(5000, 0.1);
    v[1234] = NAN;
    f.Doubles("/gyro", {5000}, v);
    f.Attribute("/gyro", "units", "rad/s");
    f.Attribute("/", "sample_rate_hz", 100.0);
  }
  for (const std::string& cmd : {"analyze " + rec + " -o " + Path("n.json"), "fit " + rec + " -o " + Path("n.yaml"),
                                 "run " + rec + " -o " + Path("nout")}) {
    const auto r = RunSensornoise(cmd);
    EXPECT_EQ(r.exit_code, 3) << cmd << ": " << r.err;
    EXPECT_EQ(r.ErrLines(), 1) << r.err;
    EXPECT_NE(r.err.find("1 NaN samples, first at index 1234"), std::string::npos) << r.err;
  }
  EXPECT_FALSE(fs::exists(Path("n.json")));
  // Too short for the request: a PSD segment longer than the record.
  const auto r = RunSensornoise("analyze " + Path("rec.h5") + " --psd-segment 100000 -o " + Path("s.json"));
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("longer than the record"), std::string::npos) << r.err;
}

// The seed paper end to end: Table 1 sensor, 2e5 s at 100 Hz,
// the Kalman filter configured from the true model through `validate`.
TEST(SeedPaper, Table1ThroughTheCommandLine) {
  const auto dir = test::ScratchDir("seed");
  const std::string rec = (dir / "table1.h5").string();
  ASSERT_EQ(RunSensornoise("simulate --preset table1 --duration 200000 --seed 2 -o " + rec).exit_code, 0);
  std::ofstream((dir / "true.yaml").string())
      << "channels:\n"
         "  gyro/x: {units: rad/s, white: {density: 0.01}, gauss_markov: [{sigma: 0.1, tau_c_s: 10000}]}\n"
         "  gyro/y: {units: rad/s, white: {density: 0.01}, gauss_markov: [{sigma: 0.12247448713915890, tau_c_s: "
         "10000}]}\n"
         "  gyro/z: {units: rad/s, white: {density: 0.01}, gauss_markov: [{sigma: 0.14142135623730950, tau_c_s: "
         "10000}]}\n";
  const std::string v = (dir / "v.json").string();
  const auto r = RunSensornoise("validate " + rec + " --params " + (dir / "true.yaml").string() + " -o " + v);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(Slurp(v));
  const double gains[] = {1.4122e-3, 1.7296e-3, 1.9970e-3};  // docs/theory.md, The Kalman bias estimator, Table 1
  const auto a = RunSensornoise("analyze " + rec + " --no-lines -o " + (dir / "a.json").string());
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const auto before = nlohmann::json::parse(Slurp(dir / "a.json"));
  const double minimum_tau[] = {12.3, 9.2, 9.2};  // docs/theory.md, The seed paper's sensor, simulation
  for (int axis = 0; axis < 3; ++axis) {
    const auto& val = j["channels"][axis]["validation"];
    // The gains are given to 5 digits: 1e-4 relative is their rounding.
    EXPECT_NEAR(val["steady_state"]["bias_gain"].get<double>() / gains[axis], 1.0, 1e-4) << axis;
    EXPECT_EQ(val["verdict"], "pass") << val["reasons"].dump();
    EXPECT_GE(val["nis_mean"].get<double>(), val["nis_accept"][0].get<double>());
    EXPECT_LE(val["nis_mean"].get<double>(), val["nis_accept"][1].get<double>());
    // After correction: the white line N sqrt(1-K)/sqrt(tau), 3.16e-4 at 1000 s (the seed paper's
    // Fig. 3 reads 3.1e-4 .. 3.4e-4 from one simulation). One record's ADEV there scatters with relative sd
    // 1/sqrt(2 edf) (edf ~ 300: 4 %), so the band is 3.5 sd about the line.
    const auto& after = val["allan_after"];
    const double k = val["steady_state"]["bias_gain"].get<double>();
    std::size_t near = 0;
    for (std::size_t i = 0; i < after["tau_s"].size(); ++i)
      if (std::abs(std::log(after["tau_s"][i].get<double>() / 1000.0)) <
          std::abs(std::log(after["tau_s"][near].get<double>() / 1000.0)))
        near = i;
    const double tau = after["tau_s"][near].get<double>();
    const double line = 0.01 * std::sqrt(1.0 - k) / std::sqrt(tau);
    const double edf = after["edf"][near].get<double>();
    EXPECT_NEAR(after["adev"][near].get<double>() / line, 1.0, 3.5 / std::sqrt(2.0 * edf)) << axis << " tau " << tau;
    // Before correction the ADEV has its minimum at 12.3 / 9.2 / 9.2 s, +/- one octave step.
    const auto& c = before["channels"][axis]["allan"];
    std::size_t imin = 0;
    for (std::size_t i = 0; i < c["adev"].size(); ++i)
      if (c["adev"][i].get<double>() < c["adev"][imin].get<double>()) imin = i;
    const double tau_min = c["tau_s"][imin].get<double>();
    EXPECT_GE(tau_min, minimum_tau[axis] / 2.0) << axis;
    EXPECT_LE(tau_min, minimum_tau[axis] * 2.0) << axis;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace sn
