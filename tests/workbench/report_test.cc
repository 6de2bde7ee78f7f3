// Tests of the report writer: `sensornoise report
// OUTDIR` rebuilds report.html, report.md and figures/ from results.json alone.
//
// Input: tests/workbench/data/table1_results.json, a results.json of the seed
// paper's Table 1 sensor computed from the closed forms of docs/theory.md by
// tests/workbench/data/make_table1_results.py (no pipeline needed).
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "workbench/report/conventional_units.h"
#include "workbench/report/figures.h"
#include "workbench/report/html_report.h"
#include "workbench/report/markdown_report.h"
#include "workbench/report/report.h"
#include "workbench/report/report_document.h"
#include "workbench/report/report_model.h"

namespace sn::report {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kExample = fs::path(SN_REPORT_TEST_DATA) / "table1_results.json";

std::string ReadAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

json ExampleJson() { return json::parse(ReadAll(kExample)); }

// A fresh directory under the system temp dir, removed at the end of the test.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& name) {
    std::string templ = (fs::temp_directory_path() / ("sn-report-" + name + "-XXXXXX")).string();
    path_ = ::mkdtemp(templ.data());
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  [[nodiscard]] const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

void WriteJson(const fs::path& dir, const json& j) { std::ofstream(dir / "results.json") << j.dump(1); }

// The values of every attribute `name` (src, href) in markup, quoted with ' or ".
// (A scanner, not std::regex: g++ 12's <regex> trips -Wmaybe-uninitialized under ASan.)
std::vector<std::string> AttributeValues(const std::string& text, const std::string& name) {
  std::vector<std::string> out;
  const std::string key = name + "=";
  for (std::size_t at = text.find(key); at != std::string::npos; at = text.find(key, at + 1)) {
    const char before = at > 0 ? text[at - 1] : ' ';
    if (std::isalnum(static_cast<unsigned char>(before)) || before == '-') continue;  // e.g. data-src=
    std::size_t v = at + key.size();
    if (v >= text.size()) break;
    const char quote = text[v];
    if (quote != '"' && quote != '\'') {
      out.push_back(text.substr(v, text.find_first_of(" >", v) - v));  // unquoted value
      continue;
    }
    const std::size_t end = text.find(quote, v + 1);
    if (end == std::string::npos) break;
    out.push_back(text.substr(v + 1, end - v - 1));
  }
  return out;
}

int CountOf(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
  return n;
}

// One report of the example shared by the checks below (gnuplot runs once).
class ExampleReport : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new ScratchDir("example");
    WriteJson(dir_->path(), ExampleJson());
    auto written = WriteReport(dir_->path());
    ASSERT_TRUE(written.has_value()) << written.error().message;
    summary_ = new ReportSummary(*written);
  }
  static void TearDownTestSuite() {
    delete summary_;
    delete dir_;
    summary_ = nullptr;
    dir_ = nullptr;
  }
  static const fs::path& Dir() { return dir_->path(); }
  static ScratchDir* dir_;
  static ReportSummary* summary_;
};
ScratchDir* ExampleReport::dir_ = nullptr;
ReportSummary* ExampleReport::summary_ = nullptr;

TEST_F(ExampleReport, WritesHtmlMarkdownAndEveryFigureAsSvgAndPng) {
  ASSERT_NE(summary_, nullptr);
  EXPECT_TRUE(fs::is_regular_file(Dir() / "report.html"));
  EXPECT_TRUE(fs::is_regular_file(Dir() / "report.md"));
  // One signal (gyro) with PSD and validation: adev, psd, validation, each as SVG + PNG.
  for (const char* stem : {"adev_gyro", "psd_gyro", "validation_gyro"}) {
    for (const char* ext : {".svg", ".png"}) {
      const fs::path f = Dir() / "figures" / (std::string(stem) + ext);
      EXPECT_TRUE(fs::is_regular_file(f)) << f;
      EXPECT_GT(fs::file_size(f), 5000u) << f << " is too small to hold a plot";
    }
  }
  EXPECT_EQ(summary_->figures.size(), 6u);
  // No temporary names left behind by the atomic writes.
  for (const auto& e : fs::recursive_directory_iterator(Dir())) {
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
    EXPECT_EQ(e.path().filename().string().find(".report-tmp-"), std::string::npos) << e.path();
  }
}

TEST_F(ExampleReport, HtmlIsSelfContainedWithEveryFigureInline) {
  const std::string html = ReadAll(Dir() / "report.html");
  // No external resource of any kind: no URL scheme in src/href, no script, no link/import.
  EXPECT_TRUE(AttributeValues(html, "src").empty());
  EXPECT_EQ(html.find("http://"), std::string::npos);
  EXPECT_EQ(html.find("https://"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_EQ(html.find("@import"), std::string::npos);
  EXPECT_EQ(html.find("<img"), std::string::npos);
  // Every href is an in-page anchor or an SVG symbol reference.
  const std::vector<std::string> hrefs = AttributeValues(html, "href");
  EXPECT_GT(hrefs.size(), 10u);  // the table of contents and the SVG symbol uses
  for (const std::string& target : hrefs) EXPECT_EQ(target.rfind('#', 0), 0u) << target;
  // Three figures, each inline as one <svg> element with a unique id prefix.
  EXPECT_EQ(CountOf(html, "<svg"), 3);
  EXPECT_EQ(CountOf(html, "</svg>"), 3);
  for (const char* id : {"fig-adev_gyro", "fig-psd_gyro", "fig-validation_gyro"}) {
    EXPECT_NE(html.find(id), std::string::npos) << id;
  }
  EXPECT_EQ(html.find("id='gpPt0'"), std::string::npos) << "gnuplot ids must be prefixed per figure";
  EXPECT_NE(html.find("id='adev_gyro-gpPt0'"), std::string::npos);
}

TEST_F(ExampleReport, HtmlCarriesEveryReportSection) {
  const std::string html = ReadAll(Dir() / "report.html");
  for (const char* text : {"Recording",
                           "SHA-256",
                           "table1_demo.h5",
                           "Timestamp quality",
                           "Conventions",
                           "two-sided",
                           "Signal gyro",
                           "IEEE-952 graphical read-off",
                           "Spectral lines (FFT)",
                           "No spectral lines found",
                           "noise-model parameters",
                           "°/√h",
                           "°/h",
                           "identifiable",
                           "NIS mean",
                           "ljung_box_p_value",
                           "steady_state.bias_gain",
                           "stationary recording only",
                           "pass",
                           "Filter-parameter exports",
                           "gyroscope_noise_density",
                           "Provenance",
                           "sensornoise run --demo -o demo_out",
                           "psd_segment_s",
                           "Timings",
                           "0.1.0"}) {
    EXPECT_NE(html.find(text), std::string::npos) << "missing: " << text;
  }
}

TEST_F(ExampleReport, ParameterTableShowsConventionalUnitsOfTheFit) {
  const std::string html = ReadAll(Dir() / "report.html");
  // gyro/x fitted T = 9120 s with stderr 1.75 sqrt(T/L) T = 3569 s (make_table1_results.py),
  // printed to the second significant digit of the error.
  EXPECT_NE(html.find("9100 ± 3600"), std::string::npos);
  // K_eq of the fitted x GM: 0.0962 sqrt(2/9120) = 1.42460e-3 rad/s/sqrt(s), five digits;
  // in deg/h/sqrt(h): x (180/pi) 3600 60 = 17631.
  // The derived K_eq has no bound of its own (the CRB column shows a dash).
  EXPECT_NE(html.find("<td>0.0014246</td><td>—</td><td>rad/s/√s</td><td>17631 °/h/√h</td>"), std::string::npos);
}

TEST_F(ExampleReport, MarkdownReferencesExistingPngs) {
  const std::string md = ReadAll(Dir() / "report.md");
  int images = 0;
  // Images are "![alt](target)"; our alt text escapes ']' so the first "](" closes it.
  for (std::size_t at = md.find("!["); at != std::string::npos; at = md.find("![", at + 2)) {
    const std::size_t open = md.find("](", at);
    const std::size_t close = md.find(')', open);
    ASSERT_NE(close, std::string::npos);
    const std::string target = md.substr(open + 2, close - open - 2);
    EXPECT_EQ(fs::path(target).extension(), ".png") << target;
    EXPECT_TRUE(fs::is_regular_file(Dir() / target)) << target;
    ++images;
  }
  EXPECT_EQ(images, 3);
  EXPECT_NE(md.find("```yaml\n# Kalibr IMU"), std::string::npos);
  EXPECT_NE(md.find("| axis | model check (consistent with the recording?) | NIS mean |"), std::string::npos);
}

TEST_F(ExampleReport, PngFiguresAreValidImagesOfTheConfiguredSize) {
  const FigureOptions defaults;
  for (const auto& [stem, w, h] :
       {std::tuple{"adev_gyro", defaults.width_px, defaults.height_px},
        std::tuple{"validation_gyro", defaults.validation_width_px, defaults.validation_height_px}}) {
    const std::string png = ReadAll(Dir() / "figures" / (std::string(stem) + ".png"));
    ASSERT_GT(png.size(), 24u);
    EXPECT_EQ(png.substr(1, 3), "PNG");
    auto be32 = [&](std::size_t at) {
      return (static_cast<unsigned char>(png[at]) << 24) | (static_cast<unsigned char>(png[at + 1]) << 16) |
             (static_cast<unsigned char>(png[at + 2]) << 8) | static_cast<unsigned char>(png[at + 3]);
    };
    EXPECT_EQ(be32(16), static_cast<int>(w * defaults.png_scale)) << stem;
    EXPECT_EQ(be32(20), static_cast<int>(h * defaults.png_scale)) << stem;
  }
}

TEST(Report, AnalyzeOnlyResultsStillReport) {
  // Only the required parts: tool, recording, channels[].name/units/allan.
  json j = ExampleJson();
  json minimal = {{"tool", j["tool"]}, {"recording", {{"path", "bare.h5"}}}, {"channels", json::array()}};
  for (const json& c : j["channels"]) {
    json allan = c["allan"];
    allan.erase("adev_low");
    allan.erase("adev_high");
    allan.erase("edf");
    minimal["channels"].push_back({{"name", c["name"]}, {"units", c["units"]}, {"allan", allan}});
  }
  ScratchDir dir("minimal");
  WriteJson(dir.path(), minimal);
  auto written = WriteReport(dir.path());
  ASSERT_TRUE(written.has_value()) << written.error().message;
  EXPECT_EQ(written->figures.size(), 2u);  // only the ADEV figure, SVG + PNG
  const std::string html = ReadAll(dir.path() / "report.html");
  EXPECT_EQ(CountOf(html, "<svg"), 1);
  EXPECT_NE(html.find("No fitted noise model"), std::string::npos);
  EXPECT_NE(html.find("No validation"), std::string::npos);
  EXPECT_NE(html.find("No PSD"), std::string::npos);
  EXPECT_TRUE(fs::is_regular_file(dir.path() / "report.md"));
  EXPECT_TRUE(fs::is_regular_file(dir.path() / "figures" / "adev_gyro.png"));
}

TEST(Report, ChannelWithoutUsablePointsStillReports) {
  // A writer's NaN is JSON null; a curve of nulls (or zeros) has nothing to draw
  // on log axes, and the model of a single channel may be absent.
  json j = ExampleJson();
  json& c = j["channels"][0];
  for (auto& v : c["allan"]["adev"]) v = nullptr;
  for (auto& v : c["allan"]["adev_low"]) v = 0.0;
  c.erase("noise_model");
  c.erase("classical");
  json only = {{"tool", j["tool"]}, {"recording", j["recording"]}, {"channels", json::array({c})}};
  ScratchDir dir("no-points");
  WriteJson(dir.path(), only);
  auto written = WriteReport(dir.path());
  ASSERT_TRUE(written.has_value()) << written.error().message;
  EXPECT_TRUE(fs::is_regular_file(dir.path() / "figures" / "adev_gyro.svg"));
}

TEST(Report, TwoSignalsGetTheirOwnFiguresAndAccelUnits) {
  json j = ExampleJson();
  json accel = j["channels"][0];
  accel["name"] = "accel/x";
  accel["units"] = "m/s^2";
  accel.erase("validation");
  accel["fft_lines"] = json::array({{{"freq_hz", 12.5}, {"amplitude", 3.0e-3}, {"snr_db", 31.2}}});
  accel["warnings"] = {"record shorter than 20 correlation times"};
  accel["allan"]["statistic"] = "mdev";
  j["channels"].push_back(accel);
  ScratchDir dir("two-signals");
  WriteJson(dir.path(), j);
  auto written = WriteReport(dir.path());
  ASSERT_TRUE(written.has_value()) << written.error().message;
  EXPECT_TRUE(fs::is_regular_file(dir.path() / "figures" / "adev_accel.svg"));
  EXPECT_TRUE(fs::is_regular_file(dir.path() / "figures" / "psd_accel.png"));
  EXPECT_FALSE(fs::exists(dir.path() / "figures" / "validation_accel.svg"));
  const std::string html = ReadAll(dir.path() / "report.html");
  EXPECT_EQ(CountOf(html, "<svg"), 5);
  EXPECT_NE(html.find("m/s/√h"), std::string::npos);
  EXPECT_NE(html.find("µg/√Hz"), std::string::npos);
  EXPECT_NE(html.find("<td>12.5</td>"), std::string::npos);  // the FFT line row
  EXPECT_NE(html.find("accel/x: record shorter than 20 correlation times"), std::string::npos);
  const std::string svg = ReadAll(dir.path() / "figures" / "adev_accel.svg");
  EXPECT_NE(svg.find("modified Allan deviation"), std::string::npos);
}

TEST(Report, EscapesEveryStringFromTheJson) {
  json j = ExampleJson();
  j["recording"]["path"] = "<script>alert('x')</script>&.h5";
  j["channels"][0]["name"] = "gyro/<b>x</b>";
  j["channels"][0]["validation"]["reasons"] = {"tau < 1 s & \"quoted\""};
  j["exports"]["kalibr"] = "</pre><img src=x>";
  ScratchDir dir("escape");
  WriteJson(dir.path(), j);
  auto written = WriteReport(dir.path());
  ASSERT_TRUE(written.has_value()) << written.error().message;
  const std::string html = ReadAll(dir.path() / "report.html");
  EXPECT_EQ(html.find("<script>"), std::string::npos);
  EXPECT_EQ(html.find("<b>x</b>"), std::string::npos);
  EXPECT_EQ(html.find("<img"), std::string::npos);
  EXPECT_NE(html.find("&lt;script&gt;alert(&#39;x&#39;)&lt;/script&gt;&amp;.h5"), std::string::npos);
  EXPECT_NE(html.find("tau &lt; 1 s &amp; &quot;quoted&quot;"), std::string::npos);
  const std::string md = ReadAll(dir.path() / "report.md");
  EXPECT_EQ(md.find("<script>"), std::string::npos);
  EXPECT_NE(md.find("```yaml\n</pre><img src=x>\n```"), std::string::npos);  // code stays verbatim in a fence
}

TEST(Report, MalformedResultsAreInputErrorsNamingTheProblem) {
  ScratchDir dir("malformed");
  { std::ofstream(dir.path() / "results.json") << "{\"tool\": {\"name\": \"sensornoise\"}, \"recording\": {"; }
  auto truncated = WriteReport(dir.path());
  ASSERT_FALSE(truncated.has_value());
  EXPECT_EQ(truncated.error().code, ErrorCode::kInput);
  EXPECT_NE(truncated.error().message.find("not valid JSON"), std::string::npos) << truncated.error().message;
  EXPECT_FALSE(fs::exists(dir.path() / "report.html"));

  json j = ExampleJson();
  j["channels"][1]["allan"]["adev"].erase(0);
  auto short_adev = ParseResults(j.dump(), "results.json");
  ASSERT_FALSE(short_adev.has_value());
  EXPECT_EQ(short_adev.error().code, ErrorCode::kInput);
  // The codec's words for a curve (as `fit analysis.json` says them): the channel, the curve, both lengths.
  EXPECT_NE(short_adev.error().message.find("channels[1]: channel gyro/y.allan: 'adev' has 22 values, 'tau_s' 23"),
            std::string::npos)
      << short_adev.error().message;

  json no_units = ExampleJson();
  no_units["channels"][2].erase("units");
  auto missing = ParseResults(no_units.dump(), "results.json");
  ASSERT_FALSE(missing.has_value());
  EXPECT_NE(missing.error().message.find("channels[2].units: missing"), std::string::npos) << missing.error().message;

  json bad_type = ExampleJson();
  bad_type["channels"][0]["noise_model"]["gauss_markov"][0]["sigma"] = "big";
  auto typed = ParseResults(bad_type.dump(), "results.json");
  ASSERT_FALSE(typed.has_value());
  EXPECT_NE(typed.error().message.find("channels[0].noise_model.gauss_markov[0].sigma: expected a number"),
            std::string::npos)
      << typed.error().message;

  auto no_file = WriteReport(dir.path() / "does-not-exist");
  ASSERT_FALSE(no_file.has_value());
  EXPECT_EQ(no_file.error().code, ErrorCode::kInput);
}

TEST(Report, FailureLeavesThePreviousReportInPlace) {
  ScratchDir dir("atomic");
  WriteJson(dir.path(), ExampleJson());
  { std::ofstream(dir.path() / "report.html") << "previous report"; }
  ReportOptions options;
  options.figures.gnuplot.executable = "/nonexistent/gnuplot";
  auto written = WriteReport(dir.path(), options);
  ASSERT_FALSE(written.has_value());
  EXPECT_EQ(written.error().code, ErrorCode::kInput);
  EXPECT_NE(written.error().message.find("gnuplot"), std::string::npos) << written.error().message;
  EXPECT_EQ(ReadAll(dir.path() / "report.html"), "previous report");
  for (const auto& e : fs::directory_iterator(dir.path())) {
    EXPECT_EQ(e.path().filename().string().find(".report-tmp-"), std::string::npos) << e.path();
  }
}

TEST(ReportModel, ReadsTheExampleWithItsOptionalParts) {
  auto data = ReadResults(kExample);
  ASSERT_TRUE(data.has_value()) << data.error().message;
  ASSERT_EQ(data->channels.size(), 3u);
  EXPECT_EQ(data->Signals(), std::vector<std::string>{"gyro"});
  const ChannelResult& x = data->channels[0];
  EXPECT_EQ(x.Axis(), "x");
  EXPECT_EQ(x.allan.tau_s.size(), 23u);  // octave m = 1 .. 2^22 (tau <= L/4)
  ASSERT_TRUE(x.noise_model.has_value());
  ASSERT_EQ(x.noise_model->gauss_markov.size(), 1u);
  EXPECT_DOUBLE_EQ(x.noise_model->gauss_markov[0].correlation_time_s.value, 9120.0);
  ASSERT_TRUE(x.validation.has_value());
  EXPECT_EQ(x.validation->verdict, "pass");
  EXPECT_EQ(x.validation->allan_after.tau_s.size(), 23u);
  ASSERT_TRUE(x.fft_lines.has_value());
  EXPECT_TRUE(x.fft_lines->empty());
  EXPECT_EQ(data->exports.count("kalibr"), 1u);
}

TEST(ReportDocument, ShowsTheAllanPsdDisagreementBesideTheDatasheet) {
  auto data = ReadResults(kExample);
  ASSERT_TRUE(data.has_value()) << data.error().message;
  const std::string agreeing = RenderMarkdown(BuildDocument(*data, {}));
  EXPECT_EQ(agreeing.find("disagree"), std::string::npos);
  data->channels[1].psd_disagreement = "gauss_markov[0].tau_c_s: Allan 9120, PSD 3100 (z = 4.2)";
  const std::string md = RenderMarkdown(BuildDocument(*data, {}));
  const auto datasheet = md.find("Datasheet");
  const auto line = md.find("The Allan and PSD fits disagree: ");
  ASSERT_NE(datasheet, std::string::npos);
  ASSERT_NE(line, std::string::npos) << md.substr(datasheet, 600);
  EXPECT_GT(line, datasheet);
  EXPECT_NE(md.find("Allan 9120, PSD 3100", line), std::string::npos);
  EXPECT_LT(md.find("gyro/y", datasheet), line);  // under the channel it belongs to
}

TEST(ConventionalUnits, GyroFiguresOfTable1) {
  // docs/theory.md, Conventions: N = 0.01 rad/s/sqrt(Hz) "= 34 deg/sqrt(h)":
  // 0.01 * (180/pi) * 60 = 34.3775 deg/sqrt(h) (exact arithmetic, 1e-12 relative).
  const UnitFamily gyro = ClassifyUnits("rad/s");
  ASSERT_EQ(gyro.quantity, SensorKind::kAngularRate);
  const auto white = ConventionalUnits(ParameterKind::kWhite, gyro);
  ASSERT_EQ(white.size(), 1u);
  EXPECT_NEAR(0.01 * white[0].scale, 34.37746770784939, 1e-12 * 34.4);
  // 1 deg/h in rad/s back to deg/h.
  const auto rate = ConventionalUnits(ParameterKind::kRate, ClassifyUnits("deg/h"));
  EXPECT_NEAR(rate[0].scale, 1.0, 1e-12);
  // 1 g of bias is 1e6 ug.
  const auto accel = ConventionalUnits(ParameterKind::kRate, ClassifyUnits("g"));
  EXPECT_NEAR(accel[0].scale, 1e6, 1e-6);
  EXPECT_TRUE(ConventionalUnits(ParameterKind::kWhite, ClassifyUnits("V")).empty());
}

TEST(FormatWithUncertainty, TwoSignificantDigitsOfTheError) {
  EXPECT_EQ(FormatWithUncertainty(0.0100023, 1.1e-5), "0.010002 ± 0.000011");
  EXPECT_EQ(FormatWithUncertainty(9120.0, 2853.0), "9100 ± 2900");
  EXPECT_EQ(FormatWithUncertainty(1.41421e-4, 2.1e-6), "(1.414 ± 0.021)×10⁻⁴");
  EXPECT_EQ(FormatWithUncertainty(0.5, std::nan("")), "0.5");
}

TEST(InlineSvg, PrefixesIdsAndDropsThePrologAndNamespaces) {
  const std::string svg =
      "<?xml version=\"1.0\"?>\n<svg \n viewBox=\"0 0 10 10\"\n xmlns=\"http://www.w3.org/2000/svg\"\n"
      " xmlns:xlink=\"http://www.w3.org/1999/xlink\"\n>\n<title>Gnuplot</title><defs><path id='gpPt1'/></defs>"
      "<use xlink:href='#gpPt1'/><g clip-path=\"url(#c1)\"></g></svg>";
  const std::string out = InlineSvg(svg, "f-", "A & B");
  EXPECT_EQ(out.rfind("<svg", 0), 0u);
  EXPECT_EQ(out.find("http"), std::string::npos);
  EXPECT_NE(out.find("id='f-gpPt1'"), std::string::npos);
  EXPECT_NE(out.find("href='#f-gpPt1'"), std::string::npos);
  EXPECT_NE(out.find("url(#f-c1)"), std::string::npos);
  EXPECT_NE(out.find("<title>A &amp; B</title>"), std::string::npos);
}

// ---- the browser check ----------------------------------

bool HaveChromium() {
  return std::system("command -v chromium >/dev/null 2>&1 || command -v chromium-browser >/dev/null 2>&1") == 0;
}

std::string Shell(const std::string& command) {
  std::string out;
  if (FILE* p = ::popen(command.c_str(), "r")) {
    char buf[512];
    while (std::fgets(buf, sizeof buf, p) != nullptr) out += buf;
    ::pclose(p);
  }
  return out;
}

bool BrowserCheckRuns() {
  const char* ci = std::getenv("CI");
  const bool in_ci = ci != nullptr && std::string(ci) == "true";
  if (HaveChromium()) return true;
  if (in_ci) ADD_FAILURE() << "CI=true but chromium is not installed (apt-get install -y chromium)";
  return false;
}

// Renders `html` with scripts/render_report_screenshot.sh; returns the script's output.
std::string Screenshot(const fs::path& html, const fs::path& png, const std::string& size) {
  const std::string script = std::string(SN_SOURCE_DIR) + "/scripts/render_report_screenshot.sh";
  return Shell("'" + script + "' '" + html.string() + "' '" + png.string() + "' " + size + " 2>&1");
}

double ImageStat(const fs::path& png, const std::string& operations) {
  return std::atof(Shell("convert '" + png.string() + "' " + operations + " info:").c_str());
}

TEST_F(ExampleReport, RendersInHeadlessChromiumToANonBlankA4Screenshot) {
  if (!BrowserCheckRuns()) GTEST_SKIP() << "chromium not installed; the browser check runs in CI";
  const fs::path png = Dir() / "screenshot.png";
  const std::string log = Screenshot(Dir() / "report.html", png, "1240,1754");
  ASSERT_TRUE(fs::is_regular_file(png)) << log;
  // Size: the --window-size of the script, A4 at 150 dpi.
  EXPECT_EQ(Shell("identify -format '%w %h' '" + png.string() + "'"), "1240 1754");
  // Not blank: a uniform page has grey-level standard deviation 0; this page of
  // headings, tables and the top of a figure measured 0.13 (grey levels 0..1).
  // 0.05 leaves room for font differences between machines.
  const double stddev = ImageStat(png, "-colorspace Gray -format '%[fx:standard_deviation]'");
  EXPECT_GT(stddev, 0.05) << "screenshot looks blank";
}

TEST_F(ExampleReport, InlineSvgFigureRendersInHeadlessChromium) {
  if (!BrowserCheckRuns()) GTEST_SKIP() << "chromium not installed; the browser check runs in CI";
  // A page with the report's own <head> and only its ADEV figure: the coloured
  // curves can only come from the inline SVG.
  const std::string html = ReadAll(Dir() / "report.html");
  const std::size_t body = html.find("<body>");
  const std::size_t fig = html.find("<figure id=\"fig-adev_gyro\">");
  const std::size_t fig_end = html.find("</figure>", fig);
  ASSERT_NE(body, std::string::npos);
  ASSERT_NE(fig, std::string::npos);
  ASSERT_NE(fig_end, std::string::npos);
  const fs::path page = Dir() / "figure_only.html";
  std::ofstream(page) << html.substr(0, body + 6) << html.substr(fig, fig_end + 9 - fig) << "</body></html>";
  const fs::path png = Dir() / "figure_only.png";
  const std::string log = Screenshot(page, png, "1240,1000");
  ASSERT_TRUE(fs::is_regular_file(png)) << log;
  // Fraction of saturated pixels (HSL saturation > 30 %): the Okabe-Ito curves
  // cover 1.2 % of this page; a page whose SVG did not render has none (grey text only).
  // A quarter of the measured value is the bound.
  const double coloured =
      ImageStat(png, "-colorspace HSL -channel G -separate +channel -threshold 30% -format '%[fx:mean]'");
  EXPECT_GT(coloured, 0.003) << "the inline SVG figure did not render in the browser";
}

}  // namespace
}  // namespace sn::report
