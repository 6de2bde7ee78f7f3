// The fleet summary (docs/fleet.md): fleet.json, fleet.csv and the fleet report
// from the units' unit.json records. The outlier rule is the modified z-score of
// Iglewicz and Hoaglin ("How to Detect and Handle Outliers", ASQC 1993) on the
// log10 of each figure across units, |0.6745 (x - median) / MAD| > 3.5: robust
// to the outliers themselves, and on a log scale because noise figures scatter
// by factors, not by amounts.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string_view>

#include <fmt/format.h>

#include "fitters/cramer_rao.h"
#include "lib/atomic_file.h"
#include "lib/message_text.h"
#include "lib/temporary_folder.h"
#include "lib/text_file.h"
#include "workbench/fleet/fleet.h"
#include "workbench/report/figures.h"
#include "workbench/report/gnuplot_runner.h"
#include "workbench/report/html_report.h"
#include "workbench/report/markdown_report.h"
#include "workbench/tool_version.h"

namespace sn {
namespace fs = std::filesystem;
namespace {

constexpr double kOutlierScore = 3.5;
const char* const kFigureKeys[] = {"N", "B", "K", "GM_sigma", "GM_T"};

std::string FigureLabel(const std::string& key, const std::string& signal_unit_kind) {
  if (key == "N") return signal_unit_kind == "gyro" ? "ARW" : "white noise";
  if (key == "B") return "bias instability";
  if (key == "K") return "random walk";
  if (key == "GM_sigma") return "GM sigma";
  return "GM T";
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct Sample {
  std::string unit;
  double value = 0.0;
  bool outlier = false;
  double relative_crb = std::nan("");  ///< the unit's own Cramér-Rao bound, relative; NaN when unknown
};

struct Distribution {
  std::string channel, key, unit;
  std::vector<Sample> samples;
  double median = 0.0, mad_log10 = 0.0, min = 0.0, max = 0.0;
  /// The units' median relative CRB, and the fleet's robust relative spread
  /// 1.4826 MAD(ln x): a spread well above the bound is a real difference
  /// between units, one at the bound is what each record could tell.
  double median_relative_crb = std::nan(""), relative_spread = 0.0;
  std::optional<double> limit;  ///< the spec limit in the figure's unit
};

void Analyse(Distribution& d) {
  std::vector<double> values, logs;
  for (const Sample& s : d.samples) {
    values.push_back(s.value);
    logs.push_back(std::log10(s.value));
  }
  d.median = Median(values);
  d.min = *std::min_element(values.begin(), values.end());
  d.max = *std::max_element(values.begin(), values.end());
  const double centre = Median(logs);
  std::vector<double> deviations;
  for (double l : logs) deviations.push_back(std::abs(l - centre));
  d.mad_log10 = Median(deviations);
  d.relative_spread = 1.4826 * std::log(10.0) * d.mad_log10;
  std::vector<double> bounds;
  for (const Sample& s : d.samples)
    if (std::isfinite(s.relative_crb)) bounds.push_back(s.relative_crb);
  if (!bounds.empty()) d.median_relative_crb = Median(bounds);
  // Too few units give no robust scale to stand out from.
  if (d.samples.size() < 5 || !(d.mad_log10 > 0.0)) return;
  for (std::size_t i = 0; i < d.samples.size(); ++i)
    d.samples[i].outlier = std::abs(0.6745 * (logs[i] - centre) / d.mad_log10) > kOutlierScore;
}

// One CSV cell (RFC 4180 quoting). A text cell that starts like a formula
// (=, +, -, @, tab or carriage return: OWASP, "CSV Injection") gets a leading
// apostrophe, which spreadsheets show as text instead of evaluating; numbers
// are written by Num and never pass through here.
std::string Csv(const std::string& s) {
  std::string cell = s;
  if (!cell.empty() && std::string_view("=+-@\t\r").find(cell.front()) != std::string_view::npos) cell = "'" + cell;
  if (cell.find_first_of(",\"\n\r") == std::string::npos) return cell;
  std::string out = "\"";
  for (char c : cell) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// fleet.csv's columns: every row has exactly these, a failed unit's too.
constexpr std::string_view kCsvColumns[] = {"unit",     "status",        "channel", "model",  "usable",   "validation",
                                            "N",        "N_unit",        "B",       "B_unit", "K",        "K_unit",
                                            "GM_sigma", "GM_sigma_unit", "GM_T_s",  "spec",   "outliers", "reason"};
constexpr std::size_t kCsvColumnCount = std::size(kCsvColumns);

std::string CsvRow(const std::vector<std::string>& cells) {
  std::string row;
  for (std::size_t i = 0; i < kCsvColumnCount; ++i) row += (i ? "," : "") + (i < cells.size() ? cells[i] : "");
  return row + "\n";
}

/// A number of a record, NaN when absent or not a number (a bound has value null).
double NumberOf(const nlohmann::json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_number() ? it->get<double>() : std::nan("");
}

std::string Num(double v) { return fmt::format("{:.6g}", v); }

std::string Signal(const std::string& channel) { return channel.substr(0, channel.find('/')); }
std::string Axis(const std::string& channel) {
  const auto slash = channel.find('/');
  return slash == std::string::npos ? channel : channel.substr(slash + 1);
}

/// One strip plot per signal and figure: units as points per axis (outliers
/// red), the median as a bar, the spec limit as a dashed line; a log scale when
/// the values span more than a factor 20.
Status WriteFigure(const fs::path& dir, const std::string& name, const std::string& title,
                   const std::vector<const Distribution*>& axes) {
  std::ostringstream data, medians;
  std::string xtics;
  double lo = 1e300, hi = 0.0;
  std::optional<double> limit;
  for (std::size_t a = 0; a < axes.size(); ++a) {
    const Distribution& d = *axes[a];
    xtics += (xtics.empty() ? "" : ", ") + report::GnuplotQuoted(Axis(d.channel)) + " " + std::to_string(a);
    for (std::size_t i = 0; i < d.samples.size(); ++i) {
      // A deterministic spread across the strip (golden-ratio sequence).
      const double jitter = (std::fmod(0.618034 * static_cast<double>(i + 1), 1.0) - 0.5) * 0.5;
      // Columns: x, value, outlier, the value's +/- 1 sigma Cramér-Rao bound (0 when unknown).
      const double rel = std::isfinite(d.samples[i].relative_crb) ? d.samples[i].relative_crb : 0.0;
      data << a + jitter << ' ' << fmt::format("{:.9g}", d.samples[i].value) << ' ' << (d.samples[i].outlier ? 1 : 0)
           << ' ' << fmt::format("{:.9g}", std::max(d.samples[i].value * (1.0 - rel), 0.5 * d.samples[i].value)) << ' '
           << fmt::format("{:.9g}", d.samples[i].value * (1.0 + rel)) << '\n';
    }
    medians << a << ' ' << fmt::format("{:.9g}", d.median) << '\n';
    lo = std::min(lo, d.min);
    hi = std::max(hi, d.max);
    if (d.limit) limit = d.limit;
  }
  if (limit) {
    lo = std::min(lo, *limit);
    hi = std::max(hi, *limit);
  }
  // One unit (or equal values) gives an empty range: pad by 5 % of the value.
  const bool log_scale = hi > 20.0 * lo;
  const double pad = std::max(0.1 * (hi - lo), 0.05 * std::abs(hi));
  if (auto ok = WriteFileAtomically(dir / (name + ".dat"), data.str()); !ok) return ok;
  if (auto ok = WriteFileAtomically(dir / (name + "_median.dat"), medians.str()); !ok) return ok;
  std::ostringstream gp;
  gp << "set terminal svg size 520,360 dynamic font 'DejaVu Sans,11'\n"
     << "set output " << report::GnuplotQuoted(name + ".svg") << "\n"
     << "set title " << report::GnuplotQuoted(title) << " noenhanced\n"
     << (log_scale ? "set logscale y\n" : "") << "set format y '%g'\nset grid ytics\nset key off\n"
     << "set xrange [-0.6:" << static_cast<double>(axes.size()) - 0.4 << "]\n"
     << "set yrange [" << (log_scale ? lo / 1.25 : lo - pad) << ":" << (log_scale ? hi * 1.25 : hi + pad) << "]\n"
     << "set xtics (" << xtics << ")\n";
  if (limit)
    gp << "set arrow from graph 0, first " << *limit << " to graph 1, first " << *limit
       << " nohead dashtype 2 linecolor rgb '#c0392b' linewidth 1.5\n";
  gp << "plot " << report::GnuplotQuoted(name + ".dat")
     << " using 1:2:4:5 with yerrorbars pointtype -1 linewidth 0.8 linecolor rgb '#aab7c4', "
     << report::GnuplotQuoted(name + ".dat")
     << " using 1:($3 == 0 ? $2 : 1/0) with points pointtype 7 pointsize 0.6 linecolor rgb '#2e86c1', "
     << report::GnuplotQuoted(name + ".dat")
     << " using 1:($3 == 1 ? $2 : 1/0) with points pointtype 7 pointsize 0.9 linecolor rgb '#c0392b', "
     << report::GnuplotQuoted(name + "_median.dat")
     << " using 1:2:(0.3) with xerrorbars pointtype -1 linewidth 2 linecolor rgb 'black'\n";
  const fs::path script = dir / (name + ".gp");
  if (auto ok = WriteFileAtomically(script, gp.str()); !ok) return ok;
  auto ok = report::RunGnuplot(script, dir / (name + ".log"));
  std::error_code ec;
  for (const char* suffix : {".dat", "_median.dat", ".gp", ".log"}) fs::remove(dir / (name + suffix), ec);
  return ok;
}

}  // namespace

Expected<FleetSummary> WriteFleetSummary(const FleetOptions& o, const std::vector<FleetUnit>& units) {
  FleetSummary summary;
  nlohmann::json records = nlohmann::json::array();
  std::map<std::pair<std::string, std::string>, Distribution> distributions;  // (channel, key)
  std::vector<std::string> channel_order;
  std::map<std::string, std::map<std::string, int>> models;  // channel -> model -> units
  for (const FleetUnit& u : units) {
    const auto text = ReadTextFile(o.outdir / "units" / u.name / "unit.json", kMaxSmallTextBytes, "unit record");
    nlohmann::json r;
    try {
      if (text) r = nlohmann::json::parse(*text);
    } catch (const nlohmann::json::exception&) {
      r = nullptr;
    }
    const bool readable = IsUnitRecord(r);
    if (!readable)
      r = {{"unit", u.name},
           {"recording", u.recording},
           {"status", "failed"},
           {"exit_code", 3},
           {"reason", r.is_null() ? "no unit.json (the unit did not finish)"
                                  : "its unit.json is not a unit record (not written by this tool); run it again"},
           {"channels", nlohmann::json::array()}};
    ++summary.units;
    if (r.value("status", "") == "done") {
      ++summary.done;
    } else {
      ++summary.failed;
    }
    std::string spec = "not screened";
    for (const nlohmann::json& c : r["channels"]) {
      const std::string channel = c.value("name", "");
      if (std::find(channel_order.begin(), channel_order.end(), channel) == channel_order.end())
        channel_order.push_back(channel);
      ++models[channel][c.value("model", "")];
      for (const auto& [key, f] : c["figures"].items()) {
        Distribution& d = distributions[{channel, key}];
        d.channel = channel;
        d.key = key;
        d.unit = f.value("unit", "");
        const double v = NumberOf(f, "value");
        if (v > 0.0 && std::isfinite(v)) d.samples.push_back({u.name, v, false, NumberOf(f, "relative_crb")});
      }
      if (c.contains("spec"))
        for (const nlohmann::json& check : c["spec"]) {
          const std::string verdict = check.value("verdict", "");
          if (verdict == "fail")
            spec = "fail";
          else if (verdict == "inconclusive" && spec != "fail")
            spec = "inconclusive";
          else if (verdict == "pass" && spec == "not screened")
            spec = "pass";
          // The limit in the figure's conventional unit, for the plot.
          const std::string key = check.value("figure", "");
          const std::string fig = key == "arw" || key == "vrw" || key == "noise_density" || key == "white" ? "N"
                                  : key == "bias_instability"                                              ? "B"
                                                                                                           : "K";
          // The figure and the check's value are one quantity in two units.
          if (c["figures"].contains(fig) && NumberOf(check, "value") > 0.0 &&
              NumberOf(c["figures"][fig], "value") > 0.0)
            distributions[{channel, fig}].limit =
                NumberOf(check, "max") * NumberOf(c["figures"][fig], "value") / NumberOf(check, "value");
        }
    }
    r["spec_verdict"] = spec;
    if (spec == "fail") ++summary.spec_failed;
    records.push_back(r);
  }
  for (auto& [k, d] : distributions)
    if (!d.samples.empty()) Analyse(d);

  // fleet.json
  nlohmann::json stats = nlohmann::json::object();
  for (const auto& [k, d] : distributions) {
    if (d.samples.empty()) continue;
    nlohmann::json outliers = nlohmann::json::array();
    for (const Sample& s : d.samples)
      if (s.outlier) {
        outliers.push_back(s.unit);
        summary.outliers.push_back(s.unit + " " + d.channel + " " + d.key);
      }
    stats[d.channel][d.key] = {{"unit", d.unit}, {"units", d.samples.size()}, {"median", d.median},  {"min", d.min},
                               {"max", d.max},   {"mad_log10", d.mad_log10},  {"outliers", outliers}};
    stats[d.channel][d.key]["relative_spread"] = d.relative_spread;
    if (std::isfinite(d.median_relative_crb)) stats[d.channel][d.key]["median_relative_crb"] = d.median_relative_crb;
  }
  summary.exit_code = summary.spec_failed > 0 ? static_cast<int>(ErrorCode::kSpecFail)
                      : summary.failed > 0    ? static_cast<int>(ErrorCode::kInput)
                                              : 0;
  nlohmann::json fleet = {{"tool", {{"name", "sensornoise"}, {"version", ToolVersion()}}},
                          {"units", records},
                          {"counts",
                           {{"units", summary.units},
                            {"done", summary.done},
                            {"failed", summary.failed},
                            {"spec_failed", summary.spec_failed}}},
                          {"distributions", stats},
                          {"models", models},
                          {"outlier_rule", "modified z-score |0.6745 (log10 x - median) / MAD| > 3.5 across units"},
                          {"exit_code", summary.exit_code}};
  if (o.unit.spec) fleet["spec"] = {{"path", o.unit.spec->path}, {"confidence", o.unit.spec->confidence}};

  // fleet.csv: one row per unit and channel (one row for a failed unit).
  std::ostringstream csv;
  {
    std::vector<std::string> header(std::begin(kCsvColumns), std::end(kCsvColumns));
    csv << CsvRow(header);
  }
  for (const nlohmann::json& r : records) {
    const std::string unit = r.value("unit", "");
    if (r["channels"].empty()) {
      std::vector<std::string> row(kCsvColumnCount);
      row[0] = Csv(unit);
      row[1] = Csv(r.value("status", ""));
      row[15] = Csv(r.value("spec_verdict", ""));
      row[17] = Csv(r.value("reason", ""));
      csv << CsvRow(row);
      continue;
    }
    for (const nlohmann::json& c : r["channels"]) {
      const std::string channel = c.value("name", "");
      std::vector<std::string> row{Csv(unit),
                                   Csv(r.value("status", "")),
                                   Csv(channel),
                                   Csv(c.value("model", "")),
                                   c.value("usable", false) ? "true" : "false",
                                   Csv(c.value("verdict", ""))};
      for (const char* key : kFigureKeys) {
        const bool has = c["figures"].contains(key);
        row.push_back(has ? Num(NumberOf(c["figures"][key], "value")) : "");
        if (std::string(key) != "GM_T") row.push_back(has ? Csv(c["figures"][key].value("unit", "")) : "");
      }
      std::string spec = "not screened", flagged;
      if (c.contains("spec")) {
        spec.clear();
        for (const nlohmann::json& check : c["spec"])
          spec += (spec.empty() ? "" : " ") + check.value("figure", "") + ":" + check.value("verdict", "");
      }
      for (const char* key : kFigureKeys)
        if (auto it = distributions.find({channel, key}); it != distributions.end())
          for (const Sample& s : it->second.samples)
            if (s.unit == unit && s.outlier) flagged += (flagged.empty() ? "" : " ") + std::string(key);
      // A characterised unit's reason (exit 4 or 6) is in its columns already.
      const bool failed = r.value("status", "") != "done" || r.value("exit_code", 0) == 4;
      row.insert(row.end(), {Csv(spec), Csv(flagged), Csv(failed ? r.value("reason", "") : "")});
      csv << CsvRow(row);
    }
  }

  // Figures, then the reports, all in a staging folder published at the end.
  auto staging = TemporaryFolder::Create(o.outdir, ".fleet-summary");
  if (!staging) return std::unexpected(staging.error());
  const fs::path dir = staging->path();
  std::error_code ec;
  fs::create_directories(dir / "fleet_figures", ec);
  std::vector<std::string> signals;
  for (const std::string& c : channel_order)
    if (std::find(signals.begin(), signals.end(), Signal(c)) == signals.end()) signals.push_back(Signal(c));
  struct FigureFile {
    std::string signal, key, file, title;
  };
  std::vector<FigureFile> figures;
  for (const std::string& signal : signals)
    for (const char* key : kFigureKeys) {
      std::vector<const Distribution*> axes;
      for (const std::string& c : channel_order)
        if (Signal(c) == signal)
          if (auto it = distributions.find({c, key}); it != distributions.end() && !it->second.samples.empty())
            axes.push_back(&it->second);
      if (axes.empty()) continue;
      const std::string name = signal + "_" + key;
      const std::string title = signal + ": " + FigureLabel(key, signal) + " [" + axes[0]->unit + "] across " +
                                std::to_string(summary.done) + " units";
      if (auto ok = WriteFigure(dir / "fleet_figures", name, title, axes); !ok) return std::unexpected(ok.error());
      figures.push_back({signal, key, name + ".svg", title});
    }

  std::ostringstream md, html;
  md << "# Fleet report\n\n"
     << summary.units << " units: " << summary.done << " characterised, " << summary.failed << " failed";
  if (o.unit.spec) md << ", " << summary.spec_failed << " outside the spec (" << o.unit.spec->path << ")";
  md << ".\n\n## Units\n\n| unit | status | spec | models | reason |\n|---|---|---|---|---|\n";
  html << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>Fleet report</title>"
       << "<style>body{font-family:DejaVu Sans,sans-serif;max-width:1100px;margin:2em auto;}"
       << "table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:2px 6px;font-size:90%}"
       << ".fail{color:#c0392b;font-weight:bold}.figs{display:flex;flex-wrap:wrap;gap:8px}"
       << "figure{margin:0}svg.figure{width:520px;max-width:100%;height:auto}</style></head><body>\n"
       << "<h1>Fleet report</h1>\n<p>" << summary.units << " units: " << summary.done << " characterised, "
       << summary.failed << " failed";
  if (o.unit.spec)
    html << ", " << summary.spec_failed << " outside the spec (" << report::HtmlEscape(o.unit.spec->path) << ")";
  html << ".</p>\n<h2>Distributions</h2>\n<p>Each point is a unit, with its own Cramér-Rao bound (1 sigma, grey); the "
       << "bar is the median; red points stand out by the modified z-score on log10 (|z| &gt; 3.5); the dashed line "
       << "is the spec limit.</p>\n<div class=\"figs\">\n";
  for (const FigureFile& f : figures) {
    std::ifstream in(dir / "fleet_figures" / f.file);
    std::stringstream svg;
    svg << in.rdbuf();
    html << "<figure>" << report::InlineSvg(svg.str(), f.signal + "_" + f.key + "_", f.title) << "</figure>\n";
  }
  html << "</div>\n<h2>Units</h2>\n<table><tr><th>unit</th><th>status</th><th>spec</th><th>models</th>"
       << "<th>stands out</th><th>reason</th></tr>\n";
  for (const nlohmann::json& r : records) {
    const std::string unit = r.value("unit", "");
    std::string model_list, flagged;
    for (const nlohmann::json& c : r["channels"])
      model_list += (model_list.empty() ? "" : "; ") + c.value("name", "") + " " + c.value("model", "");
    for (const std::string& s : summary.outliers)
      if (s.rfind(unit + " ", 0) == 0) flagged += (flagged.empty() ? "" : "; ") + s.substr(unit.size() + 1);
    const std::string spec = r.value("spec_verdict", "");
    md << "| " << report::MarkdownEscape(unit) << " | " << r.value("status", "") << " | " << spec << " | "
       << report::MarkdownEscape(model_list) << " | " << report::MarkdownEscape(OneLine(r.value("reason", "")))
       << " |\n";
    html << "<tr><td>" << report::HtmlEscape(unit) << "</td><td"
         << (r.value("status", "") == "done" ? "" : " class=\"fail\"") << ">"
         << report::HtmlEscape(r.value("status", "")) << "</td><td" << (spec == "fail" ? " class=\"fail\"" : "") << ">"
         << spec << "</td><td>" << report::HtmlEscape(model_list) << "</td><td>" << report::HtmlEscape(flagged)
         << "</td><td>" << report::HtmlEscape(r.value("reason", "")) << "</td></tr>\n";
  }
  html << "</table>\n<h2>Figures per channel</h2>\n<table><tr><th>channel</th><th>figure</th><th>unit</th>"
       << "<th>median</th><th>min</th><th>max</th><th>spread between units</th><th>median bound (CRB)</th>"
       << "<th>stand out</th></tr>\n";
  md << "\n## Distributions\n\nThe spread between units is 1.4826 MAD of ln(value), relative; the bound is the "
        "median of the units' own relative Cramér-Rao bounds (1 sigma): a spread well above the bound is a real "
        "difference between units, one near it is what each record could tell.\n\n"
        "| channel | figure | unit | median | min | max | spread between units | median bound (CRB) | stand out "
        "|\n|---|---|---|---|---|---|---|---|---|\n";
  for (const std::string& c : channel_order)
    for (const char* key : kFigureKeys) {
      auto it = distributions.find({c, key});
      if (it == distributions.end() || it->second.samples.empty()) continue;
      const Distribution& d = it->second;
      std::string flagged;
      for (const Sample& s : d.samples)
        if (s.outlier) flagged += (flagged.empty() ? "" : ", ") + s.unit;
      const std::string spread = fmt::format("{:.0f} %", 100.0 * d.relative_spread);
      const std::string bound = std::isfinite(d.median_relative_crb)
                                    ? fmt::format("{:.2g} %", 100.0 * d.median_relative_crb) +
                                          (d.median_relative_crb > kDeterminedRelativeBound ? " (not determined)" : "")
                                    : std::string("-");
      md << "| " << report::MarkdownEscape(c) << " | " << key << " | " << report::MarkdownEscape(d.unit) << " | "
         << Num(d.median) << " | " << Num(d.min) << " | " << Num(d.max) << " | " << spread << " | " << bound << " | "
         << report::MarkdownEscape(flagged) << " |\n";
      html << "<tr><td>" << report::HtmlEscape(c) << "</td><td>" << key << "</td><td>" << report::HtmlEscape(d.unit)
           << "</td><td>" << Num(d.median) << "</td><td>" << Num(d.min) << "</td><td>" << Num(d.max) << "</td><td>"
           << spread << "</td><td>" << report::HtmlEscape(bound) << "</td><td>" << report::HtmlEscape(flagged)
           << "</td></tr>\n";
    }
  html << "</table>\n</body></html>\n";
  md << "\n## Figures\n\n";
  for (const FigureFile& f : figures) md << "![" << f.title << "](fleet_figures/" << f.file << ")\n\n";

  if (auto ok = WriteFileAtomically(dir / "fleet.csv", csv.str()); !ok) return std::unexpected(ok.error());
  if (auto ok = WriteFileAtomically(dir / "fleet_report.md", md.str()); !ok) return std::unexpected(ok.error());
  if (auto ok = WriteFileAtomically(dir / "fleet_report.html", html.str()); !ok) return std::unexpected(ok.error());
  if (auto ok = WriteFileAtomically(dir / "fleet.json", fleet.dump(1) + "\n"); !ok) return std::unexpected(ok.error());
  // Publish: the figures, then the reports, fleet.json last (its presence marks a complete summary).
  fs::create_directories(o.outdir / "fleet_figures", ec);
  for (const FigureFile& f : figures)
    if (auto ok = MoveFileAtomically(dir / "fleet_figures" / f.file, o.outdir / "fleet_figures" / f.file); !ok)
      return std::unexpected(ok.error());
  for (const char* name : {"fleet.csv", "fleet_report.md", "fleet_report.html", "fleet.json"})
    if (auto ok = MoveFileAtomically(dir / name, o.outdir / name); !ok) return std::unexpected(ok.error());
  return summary;
}

}  // namespace sn
