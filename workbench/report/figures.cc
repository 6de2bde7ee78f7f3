#include "workbench/report/figures.h"
#include "workbench/report/html_report.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>
#include <utility>

#include <fmt/format.h>

#include "lib/atomic_file.h"
#include "lib/noise_theory.h"
#include "lib/temporary_folder.h"

namespace sn::report {
namespace {

namespace fs = std::filesystem;

// Okabe-Ito palette: blue, vermillion, bluish green, orange, reddish purple,
// sky blue, yellow, black. The first three are the x, y, z axes.
constexpr const char* kAxisColours[] = {"#0072B2", "#D55E00", "#009E73", "#E69F00",
                                        "#CC79A7", "#56B4E9", "#F0E442", "#000000"};
const char* AxisColour(std::size_t i) { return kAxisColours[i % std::size(kAxisColours)]; }

// Legend under the plot in columns: the plot keeps the full width of an A4 page.
constexpr const char* kKeyBelow =
    "set key outside below center horizontal Left reverse samplen 4 spacing 1.1 width 2 height 1 maxrows 4 font "
    "KEYFONT\n"
    "set xlabel offset 0,0.15\n";

// Points per decade of the model curves: smooth at A4 width.
constexpr int kModelPointsPerDecade = 40;

struct XY {
  std::vector<double> x, y;
  void Add(double a, double b) {
    x.push_back(a);
    y.push_back(b);
  }
};

bool Positive(double v) { return std::isfinite(v) && v > 0.0; }

// Log-scale range that bounds the values, widened to whole decades.
struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = 0.0;
  void Include(double v) {
    if (!Positive(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  [[nodiscard]] bool valid() const { return std::isfinite(lo) && hi > 0.0; }
  [[nodiscard]] std::string Gnuplot() const {
    double a = std::pow(10.0, std::floor(std::log10(lo)));
    double b = std::pow(10.0, std::ceil(std::log10(hi)));
    if (!(b > a)) b = a * 10.0;
    return fmt::format("[{:.6g}:{:.6g}]", a, b);
  }
};

// One gnuplot script: datablocks first, then the plotting body twice (SVG and PNG).
class Script {
 public:
  // Adds a datablock of (x, y[, more columns]) rows with all columns positive
  // and finite; returns its name, or "" when no row survives (the series is skipped).
  std::string Block(const std::vector<const std::vector<double>*>& columns) {
    std::string rows;
    const std::size_t n = columns.front()->size();
    for (std::size_t i = 0; i < n; ++i) {
      bool ok = true;
      for (const auto* c : columns) ok = ok && i < c->size() && Positive((*c)[i]);
      if (!ok) continue;
      for (std::size_t j = 0; j < columns.size(); ++j) {
        rows += fmt::format("{}{:.9g}", j ? " " : "", (*columns[j])[i]);
      }
      rows += '\n';
    }
    if (rows.empty()) return "";
    const std::string name = fmt::format("$d{}", blocks_++);
    data_ += name + " << EOD\n" + rows + "EOD\n";
    return name;
  }
  std::string Block(const XY& xy) { return Block({&xy.x, &xy.y}); }

  std::string Text(const fs::path& svg, const fs::path& png, int width, int height, double png_scale,
                   const std::string& body) const {
    std::string s = "set encoding utf8\n" + data_;
    s += fmt::format(
        "set terminal svg size {},{} dynamic enhanced font \"Helvetica,15\" linewidth 1.2 "
        "background \"#ffffff\"\n",
        width, height);
    // Open symbols come out about twice as large in gnuplot's SVG as in pngcairo.
    s += "PS_MARK = 1.4\nPS_DATA = 0.55\nKEYFONT = \",13\"\nKEYFONT_SMALL = \",12\"\n";
    s += "set output " + GnuplotQuoted(svg.string()) + "\n" + body + "unset output\n";
    s += "reset\n";
    s += fmt::format(
        "set terminal pngcairo size {},{} enhanced font \"Helvetica,{:.0f}\" linewidth {:.2f} "
        "background \"#ffffff\"\n",
        static_cast<int>(width * png_scale), static_cast<int>(height * png_scale), 12.0 * png_scale, 1.2 * png_scale);
    s += fmt::format("PS_MARK = 2.0\nPS_DATA = 0.9\nKEYFONT = \",{:.0f}\"\nKEYFONT_SMALL = \",{:.0f}\"\n",
                     12.0 * png_scale, 11.0 * png_scale);
    s += "set output " + GnuplotQuoted(png.string()) + "\n" + body + "unset output\n";
    return s;
  }

 private:
  std::string data_;
  int blocks_ = 0;
};

// Settings shared by every log-log panel.
std::string LogLogAxes(const std::string& xlabel, const std::string& ylabel, const Range& x, const Range& y) {
  std::string s;
  s += "set logscale xy\n";
  s += "set format x \"10^{%L}\"\nset format y \"10^{%L}\"\n";
  s += "set xtics 10 nomirror out\nset ytics 10 nomirror out\nset mxtics 10\nset mytics 10\n";
  s += "set border 3 lw 1\n";
  s += "set grid xtics ytics mxtics mytics lt 1 lc rgb \"#cfcfcf\" lw 0.6, lt 1 lc rgb \"#ececec\" lw 0.5\n";
  s += "set xlabel " + GnuplotQuoted(xlabel) + " noenhanced\n";
  s += "set ylabel " + GnuplotQuoted(ylabel) + " noenhanced\n";
  // Without a single positive finite point the axes still need a range: gnuplot
  // cannot autoscale a log axis on nothing.
  s += "set xrange " + (x.valid() ? x.Gnuplot() : std::string("[0.1:10]")) + "\n";
  s += "set yrange " + (y.valid() ? y.Gnuplot() : std::string("[0.1:10]")) + "\n";
  return s;
}

// Each plotted element, joined into one `plot` command.
class PlotList {
 public:
  void Add(std::string element) { items_.push_back(std::move(element)); }
  void Append(const PlotList& other) { items_.insert(items_.end(), other.items_.begin(), other.items_.end()); }
  [[nodiscard]] bool empty() const { return items_.empty(); }
  [[nodiscard]] std::string Command() const {
    if (items_.empty()) return "plot NaN notitle\n";  // an empty frame with its axes and labels
    std::string s = "plot ";
    for (std::size_t i = 0; i < items_.size(); ++i) s += (i ? ", \\\n     " : "") + items_[i];
    return s + "\n";
  }

 private:
  std::vector<std::string> items_;
};

std::string Title(const std::string& text) { return "title " + GnuplotQuoted(text) + " noenhanced"; }

double SamplePeriod(const ReportData& data, const ChannelResult& ch) {
  if (data.recording.sample_rate_hz && *data.recording.sample_rate_hz > 0.0) {
    return 1.0 / *data.recording.sample_rate_hz;
  }
  double tmin = std::numeric_limits<double>::infinity();
  for (double t : ch.allan.tau_s) {
    if (Positive(t)) tmin = std::min(tmin, t);
  }
  return std::isfinite(tmin) ? tmin : 1.0;
}

// A model component drawn separately: its legend name, dash type and ADEV / PSD value.
struct Component {
  std::string name;
  std::string dash;                                     ///< gnuplot dashtype
  std::function<double(long long m, double tau0)> av;   ///< Allan variance at m
  std::function<double(double f_hz, double tau0)> psd;  ///< one-sided PSD (null: not drawn)
};

std::vector<Component> Components(const NoiseModel& model) {
  namespace th = sn::theory;
  std::vector<Component> out;
  if (model.quantization) {
    const double q = model.quantization->value;
    out.push_back({"quantization Q", "4",
                   [q](long long m, double t0) { return th::QuantizationAllanVariance(q, m * t0); },
                   [q](double f, double t0) { return th::QuantizationSampledPsd(q, f, t0); }});
  }
  if (model.white) {
    const double n = model.white->value;
    out.push_back({"white N", "2", [n](long long m, double t0) { return th::WhiteAllanVariance(n, m * t0); },
                   [n](double, double) { return th::WhitePsd(n); }});
  }
  if (model.bias_instability) {
    const double b = model.bias_instability->value;
    out.push_back({"bias instability B (floor)", "5",
                   [b](long long, double) { return th::BiasInstabilityPlateauAllanVariance(b); },
                   [b](double f, double) { return th::BiasInstabilityPsd(b, f); }});
  }
  for (std::size_t i = 0; i < model.gauss_markov.size(); ++i) {
    const double s = model.gauss_markov[i].sigma.value;
    const double t = model.gauss_markov[i].correlation_time_s.value;
    const std::string name = model.gauss_markov.size() == 1 ? "Gauss-Markov" : fmt::format("Gauss-Markov {}", i + 1);
    out.push_back({name, i == 0 ? "3" : "(2,6)",
                   [s, t](long long m, double t0) { return th::GaussMarkovAllanVariance(s, t, m, t0); },
                   [s, t](double f, double t0) { return th::GaussMarkovSampledPsd(s, t, f, t0); }});
  }
  if (model.random_walk) {
    const double k = model.random_walk->value;
    out.push_back({"random walk K", "(14,6)",
                   [k](long long m, double t0) { return th::RandomWalkAllanVariance(k, m, t0); },
                   [k](double f, double t0) { return th::RandomWalkSampledPsd(k, f, t0); }});
  }
  for (std::size_t i = 0; i < model.sinusoids.size(); ++i) {
    const double a = model.sinusoids[i].amplitude.value, f0 = model.sinusoids[i].frequency_hz;
    out.push_back({fmt::format("tone {:.3g} Hz", f0), "(1,3)",
                   [a, f0](long long m, double t0) { return th::SinusoidAllanVariance(a, f0, m, t0); },
                   nullptr});  // a line, not a density
  }
  if (model.rate_ramp) {
    const double r = model.rate_ramp->value;
    out.push_back({"rate ramp R", "(4,4,14,4)",
                   [r](long long m, double t0) { return th::RateRampAllanVariance(r, m * t0); },
                   nullptr});  // deterministic, removed by detrending: not in the PSD
  }
  return out;
}

bool ValidModel(const NoiseModel& model) {
  for (const GaussMarkovTerm& gm : model.gauss_markov) {
    if (!Positive(gm.sigma.value) || !Positive(gm.correlation_time_s.value)) return false;
  }
  return model.HasAnyNoiseTerm();
}

// Averaging factors on a log grid over [tau_lo, tau_hi], deduplicated.
std::vector<long long> ModelGrid(double tau_lo, double tau_hi, double tau0) {
  std::vector<long long> ms;
  const double lo = std::log10(std::max(tau_lo, tau0));
  const double hi = std::log10(std::max(tau_hi, tau0));
  const int n = std::max(2, static_cast<int>(std::ceil((hi - lo) * kModelPointsPerDecade)) + 1);
  for (int i = 0; i < n; ++i) {
    const double tau = std::pow(10.0, lo + (hi - lo) * i / (n - 1));
    const long long m = std::max(1LL, std::llround(tau / tau0));
    if (ms.empty() || ms.back() != m) ms.push_back(m);
  }
  return ms;
}

struct ModelCurves {
  XY total;
  std::vector<std::pair<Component, XY>> parts;
};

ModelCurves AllanModel(const NoiseModel& model, double tau0, double tau_lo, double tau_hi) {
  ModelCurves out;
  const std::vector<long long> ms = ModelGrid(tau_lo, tau_hi, tau0);
  for (long long m : ms) {
    out.total.Add(m * tau0, std::sqrt(sn::theory::ModelAllanVariance(model, m, tau0)));
  }
  for (const Component& c : Components(model)) {
    XY xy;
    for (long long m : ms) xy.Add(m * tau0, std::sqrt(c.av(m, tau0)));
    out.parts.emplace_back(c, std::move(xy));
  }
  return out;
}

ModelCurves PsdModel(const NoiseModel& model, double tau0, double f_lo, double f_hi) {
  ModelCurves out;
  const double nyquist = 0.5 / tau0;
  f_hi = std::min(f_hi, nyquist);
  if (!(f_hi > f_lo)) return out;
  const int n = std::max(2, static_cast<int>(std::ceil(std::log10(f_hi / f_lo) * kModelPointsPerDecade)) + 1);
  std::vector<double> fs;
  for (int i = 0; i < n; ++i) fs.push_back(f_lo * std::pow(f_hi / f_lo, static_cast<double>(i) / (n - 1)));
  for (double f : fs) out.total.Add(f, sn::theory::ModelPsd(model, f, tau0));
  for (const Component& c : Components(model)) {
    if (!c.psd) continue;
    XY xy;
    for (double f : fs) xy.Add(f, c.psd(f, tau0));
    out.parts.emplace_back(c, std::move(xy));
  }
  return out;
}

// Legend entries for component dash types, drawn once in black (the colour says the axis).
void ComponentLegend(const std::vector<std::string>& names, const std::vector<std::string>& dashes, PlotList& plot) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    plot.Add(fmt::format("NaN with lines lw 1.5 dt {} lc rgb \"#000000\" {}", dashes[i], Title(names[i])));
  }
}

void NoteComponent(const Component& c, std::vector<std::string>& names, std::vector<std::string>& dashes) {
  if (std::find(names.begin(), names.end(), c.name) == names.end()) {
    names.push_back(c.name);
    dashes.push_back(c.dash);
  }
}

std::string SafeStem(std::string_view signal) {
  // Only [A-Za-z0-9_-], and short enough that "validation_" + stem + ".svg" and
  // its temporary name stay far below NAME_MAX.
  std::string s;
  for (char c : signal) s += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_') ? c : '_';
  if (s.size() > 96) s.resize(96);
  return s.empty() ? "signal" : s;
}

std::string UnitsOf(const std::vector<const ChannelResult*>& channels) {
  std::string units = channels.front()->units;
  for (const auto* c : channels) {
    if (c->units != units) return "mixed units";
  }
  return units;
}

// ---- the three figure kinds ------------------------------------------------

std::string AdevBody(const ReportData& data, const std::vector<const ChannelResult*>& channels, Script& script) {
  Range xr, yr;
  for (const auto* ch : channels) {
    for (std::size_t i = 0; i < ch->allan.tau_s.size(); ++i) {
      xr.Include(ch->allan.tau_s[i]);
      yr.Include(ch->allan.deviation[i]);
      if (ch->allan.has_bounds()) {
        yr.Include(ch->allan.low[i]);
        yr.Include(ch->allan.high[i]);
      }
    }
  }
  PlotList plot;   // measured points, read-offs and legend entries: drawn last, on top
  PlotList lines;  // model curves, drawn first
  std::vector<std::string> names, dashes;
  bool any_model = false;
  bool readoff[3] = {false, false, false};
  for (std::size_t a = 0; a < channels.size(); ++a) {
    const ChannelResult& ch = *channels[a];
    const char* colour = AxisColour(a);
    const std::string label = ch.Axis();
    if (ch.allan.has_bounds()) {
      const std::string d = script.Block({&ch.allan.tau_s, &ch.allan.deviation, &ch.allan.low, &ch.allan.high});
      if (!d.empty()) {
        plot.Add(fmt::format("{} using 1:2:3:4 with yerrorbars pt 7 ps PS_DATA lw 1.2 lc rgb \"{}\" {}", d, colour,
                             Title(label + " measured (68 % CI)")));
      }
    } else {
      const std::string d = script.Block({&ch.allan.tau_s, &ch.allan.deviation});
      if (!d.empty()) {
        plot.Add(fmt::format("{} using 1:2 with points pt 7 ps PS_DATA lc rgb \"{}\" {}", d, colour,
                             Title(label + " measured")));
      }
    }
    if (ch.noise_model && ValidModel(*ch.noise_model) && xr.valid()) {
      const double tau0 = SamplePeriod(data, ch);
      const ModelCurves mc = AllanModel(*ch.noise_model, tau0, xr.lo / 1.5, xr.hi * 1.5);
      for (const auto& [c, xy] : mc.parts) {
        const std::string d = script.Block(xy);
        if (d.empty()) continue;
        lines.Add(fmt::format("{} using 1:2 with lines lw 1.3 dt {} lc rgb \"{}\" notitle", d, c.dash, colour));
        NoteComponent(c, names, dashes);
      }
      const std::string d = script.Block(mc.total);
      if (!d.empty()) {
        lines.Add(fmt::format("{} using 1:2 with lines lw 2 lc rgb \"{}\" notitle", d, colour));
        any_model = true;
      }
    }
    if (ch.classical) {
      const ClassicalReadOff& ro = *ch.classical;
      // ADEV of each read-off on the curve where it was read (IEEE 952 Annex C):
      // N on N/sqrt(tau) at tau_N, B at the floor 0.664 B, K on K sqrt(tau/3) at tau_K.
      const double kFloor = std::sqrt(sn::theory::BiasInstabilityPlateauAllanVariance(1.0));
      struct Mark {
        std::optional<double> value;
        double tau;
        double adev;
        int pt;
        int slot;
      };
      const Mark marks[] = {
          {ro.n, ro.n_tau_s, ro.n ? *ro.n / std::sqrt(ro.n_tau_s) : 0.0, 4, 0},
          {ro.b, ro.b_tau_s, ro.b ? *ro.b * kFloor : 0.0, 6, 1},
          {ro.k, ro.k_tau_s, ro.k ? *ro.k * std::sqrt(ro.k_tau_s / 3.0) : 0.0, 8, 2},
      };
      for (const Mark& m : marks) {
        if (!m.value || !Positive(m.tau) || !Positive(m.adev)) continue;
        XY xy;
        xy.Add(m.tau, m.adev);
        yr.Include(m.adev);
        const std::string d = script.Block(xy);
        plot.Add(fmt::format("{} using 1:2 with points pt {} ps PS_MARK lw 2 lc rgb \"{}\" notitle", d, m.pt, colour));
        readoff[m.slot] = true;
      }
    }
  }
  if (any_model) plot.Add("NaN with lines lw 2.2 lc rgb \"#000000\" title \"fitted model (sum)\"");
  ComponentLegend(names, dashes, plot);
  const char* readoff_names[] = {"IEEE-952 read-off N (τ = 1 s)", "IEEE-952 read-off B (floor / 0.664)",
                                 "IEEE-952 read-off K (τ = 3 s)"};
  const int readoff_pt[] = {4, 6, 8};
  for (int i = 0; i < 3; ++i) {
    if (readoff[i]) {
      plot.Add(fmt::format("NaN with points pt {} ps PS_MARK lw 2 lc rgb \"#000000\" {}", readoff_pt[i],
                           Title(readoff_names[i])));
    }
  }
  if (yr.valid()) {
    yr.lo /= 1.5;
    yr.hi *= 1.5;
  }
  std::string body =
      LogLogAxes("averaging time τ [s]",
                 StatisticName(channels.front()->allan.statistic) + " σ(τ) [" + UnitsOf(channels) + "]", xr, yr);
  body += kKeyBelow;
  lines.Append(plot);
  body += lines.Command();
  return body;
}

bool HasPsd(const std::vector<const ChannelResult*>& channels) {
  return std::any_of(channels.begin(), channels.end(),
                     [](const auto* c) { return c->psd && !c->psd->freq_hz.empty(); });
}

std::string PsdBody(const ReportData& data, const std::vector<const ChannelResult*>& channels, Script& script) {
  Range xr, yr;
  for (const auto* ch : channels) {
    if (!ch->psd) continue;
    for (std::size_t i = 0; i < ch->psd->freq_hz.size(); ++i) {
      if (!Positive(ch->psd->density[i])) continue;
      xr.Include(ch->psd->freq_hz[i]);
      yr.Include(ch->psd->density[i]);
    }
  }
  PlotList plot;   // measured points and legend entries, on top
  PlotList lines;  // model curves, underneath
  std::vector<std::string> names, dashes;
  bool any_model = false;
  for (std::size_t a = 0; a < channels.size(); ++a) {
    const ChannelResult& ch = *channels[a];
    if (!ch.psd) continue;
    const char* colour = AxisColour(a);
    const std::string d = script.Block({&ch.psd->freq_hz, &ch.psd->density});
    if (!d.empty()) {
      plot.Add(fmt::format("{} using 1:2 with points pt 7 ps PS_DATA lc rgb \"{}\" {}", d, colour,
                           Title(ch.Axis() + " measured")));
    }
    if (ch.noise_model && ValidModel(*ch.noise_model) && xr.valid()) {
      const double tau0 = SamplePeriod(data, ch);
      const ModelCurves mc = PsdModel(*ch.noise_model, tau0, xr.lo, xr.hi);
      for (const auto& [c, xy] : mc.parts) {
        const std::string b = script.Block(xy);
        if (b.empty()) continue;
        lines.Add(fmt::format("{} using 1:2 with lines lw 1.3 dt {} lc rgb \"{}\" notitle", b, c.dash, colour));
        NoteComponent(c, names, dashes);
      }
      const std::string b = script.Block(mc.total);
      if (!b.empty()) {
        lines.Add(fmt::format("{} using 1:2 with lines lw 2 lc rgb \"{}\" notitle", b, colour));
        any_model = true;
      }
    }
  }
  if (any_model) plot.Add("NaN with lines lw 2.2 lc rgb \"#000000\" title \"fitted model (sum)\"");
  ComponentLegend(names, dashes, plot);
  if (yr.valid()) {
    yr.lo /= 2.0;
    yr.hi *= 2.0;
  }
  const std::string units = UnitsOf(channels);
  std::string body = LogLogAxes("frequency f [Hz]", "one-sided PSD G(f) [(" + units + ")²/Hz]", xr, yr);
  body += kKeyBelow;
  lines.Append(plot);
  body += lines.Command();
  return body;
}

bool HasFitQuality(const std::vector<const ChannelResult*>& channels) {
  return std::any_of(channels.begin(), channels.end(), [](const auto* c) { return c->fit_quality.has_value(); });
}

// measured / model ADEV per axis against tau (log x, linear y), each axis's
// accepted range as thin dashed lines of its colour, and the line 1.
std::string FitQualityBody(const std::vector<const ChannelResult*>& channels, Script& script) {
  Range xr;
  double ylo = 0.8, yhi = 1.2;
  PlotList plot;
  for (std::size_t a = 0; a < channels.size(); ++a) {
    const ChannelResult& ch = *channels[a];
    if (!ch.fit_quality) continue;
    const FitQualityCurve& q = *ch.fit_quality;
    for (std::size_t j = 0; j < q.tau_s.size(); ++j) {
      if (!Positive(q.tau_s[j]) || !Positive(q.ratio[j])) continue;
      xr.Include(q.tau_s[j]);
      ylo = std::min(ylo, q.ratio[j]);
      yhi = std::max(yhi, q.ratio[j]);
    }
    const char* colour = AxisColour(a);
    const std::string band = script.Block({&q.tau_s, &q.low, &q.high});
    if (!band.empty()) {
      plot.Add(fmt::format("{} using 1:2 with lines lw 0.8 dt 2 lc rgb \"{}\" notitle", band, colour));
      plot.Add(fmt::format("{} using 1:3 with lines lw 0.8 dt 2 lc rgb \"{}\" notitle", band, colour));
    }
    const std::string d = script.Block({&q.tau_s, &q.ratio});
    if (!d.empty())
      plot.Add(fmt::format("{} using 1:2 with linespoints pt 7 ps PS_DATA lw 1.4 lc rgb \"{}\" {}", d, colour,
                           Title(ch.Axis() + " measured / model")));
  }
  plot.Add("1 with lines lw 1 lc rgb \"#000000\" notitle");
  plot.Add("NaN with lines lw 0.8 dt 2 lc rgb \"#000000\" title \"accepted: 95 % interval or ±10 %, the wider\"");
  std::string s;
  s += "set logscale x\nset format x \"10^{%L}\"\nset xtics 10 nomirror out\nset mxtics 10\nset ytics nomirror out\n";
  s +=
      "set border 3 lw 1\nset grid xtics ytics mxtics lt 1 lc rgb \"#cfcfcf\" lw 0.6, lt 1 lc rgb \"#ececec\" lw 0.5\n";
  s += "set xlabel \"averaging time τ [s]\" noenhanced\nset ylabel \"measured / model ADEV\" noenhanced\n";
  s += "set xrange " + (xr.valid() ? xr.Gnuplot() : std::string("[0.1:10]")) + "\n";
  s += fmt::format("set yrange [{:.3f}:{:.3f}]\n", std::max(0.0, ylo - 0.1), yhi + 0.1);
  s += kKeyBelow;
  s += plot.Command();
  return s;
}

bool HasDrift(const std::vector<const ChannelResult*>& channels) {
  return std::any_of(channels.begin(), channels.end(), [](const auto* c) { return !c->drift.empty(); });
}

// The first integral's predicted 1-sigma error against the horizon, per axis:
// under the fitted model (solid), under the white + random walk the filters
// are given (dashed), and that inflated by its principled factor (dotted).
std::string DriftBody(const std::vector<const ChannelResult*>& channels, Script& script) {
  Range xr, yr;
  PlotList plot;
  std::string units;
  for (std::size_t a = 0; a < channels.size(); ++a) {
    const ChannelResult& ch = *channels[a];
    const DriftRecord* d = nullptr;
    for (const DriftRecord& r : ch.drift)
      if (r.order == 1) d = &r;
    if (d == nullptr) continue;
    units = d->quantity + " [" + d->units + "]";
    const char* colour = AxisColour(a);
    auto include = [&](const std::vector<double>& y) {
      for (std::size_t j = 0; j < y.size() && j < d->horizon_s.size(); ++j)
        if (Positive(y[j]) && Positive(d->horizon_s[j])) xr.Include(d->horizon_s[j]), yr.Include(y[j]);
    };
    include(d->full);
    const std::string full = script.Block({&d->horizon_s, &d->full});
    if (!full.empty())
      plot.Add(fmt::format("{} using 1:2 with lines lw 1.6 lc rgb \"{}\" {}", full, colour,
                           Title(ch.Axis() + " fitted model")));
    if (d->consumers.empty()) continue;
    const auto& [name, given] = d->consumers.front();
    include(given);
    const std::string g = script.Block({&d->horizon_s, &given});
    if (!g.empty()) plot.Add(fmt::format("{} using 1:2 with lines lw 1.2 dt 2 lc rgb \"{}\" notitle", g, colour));
    for (const InflationRecord& inf : ch.inflation) {
      if (inf.consumer != name) continue;
      std::vector<double> inflated = given;
      for (double& v : inflated) v *= inf.factor;
      include(inflated);
      // The block's columns are copied now: `inflated` is local.
      const std::string i = script.Block({&d->horizon_s, &inflated});
      if (!i.empty()) plot.Add(fmt::format("{} using 1:2 with lines lw 1.2 dt 3 lc rgb \"{}\" notitle", i, colour));
    }
  }
  plot.Add("NaN with lines lw 1.2 dt 2 lc rgb \"#000000\" title \"exported (white + random walk)\"");
  plot.Add("NaN with lines lw 1.2 dt 3 lc rgb \"#000000\" title \"exported, inflated by its principled factor\"");
  std::string s = LogLogAxes("horizon t [s]", "1σ error of the integral, " + units, xr, yr);
  s += kKeyBelow;
  s += plot.Command();
  return s;
}

bool HasValidation(const std::vector<const ChannelResult*>& channels) {
  return std::any_of(channels.begin(), channels.end(),
                     [](const auto* c) { return c->validation && !c->validation->allan_after.empty(); });
}

std::string ValidationBody(const ReportData& data, const std::vector<const ChannelResult*>& channels, Script& script) {
  Range xr, yr;
  auto include = [&](const DeviationCurve& c) {
    for (std::size_t i = 0; i < c.tau_s.size(); ++i) {
      xr.Include(c.tau_s[i]);
      yr.Include(c.deviation[i]);
      if (c.has_bounds()) {
        yr.Include(c.low[i]);
        yr.Include(c.high[i]);
      }
    }
  };
  for (const auto* ch : channels) {
    include(ch->allan);
    if (ch->validation) {
      include(ch->validation->allan_after);
      const DeviationCurve& band = ch->validation->corrected_band;
      for (std::size_t i = 0; i < band.tau_s.size(); ++i) {
        yr.Include(band.low[i]);
        yr.Include(band.high[i]);
      }
    }
  }
  if (yr.valid()) {
    yr.lo /= 1.5;
    yr.hi *= 1.5;
  }
  PlotList before, after;              // measured curves
  PlotList before_model, after_white;  // dashed theory, drawn on top of the measured curves
  PlotList bands;                      // acceptance bands, drawn first (underneath)
  bool any_model = false, any_white = false, any_band = false;
  for (std::size_t a = 0; a < channels.size(); ++a) {
    const ChannelResult& ch = *channels[a];
    const char* colour = AxisColour(a);
    const std::string d = script.Block({&ch.allan.tau_s, &ch.allan.deviation});
    if (!d.empty()) {
      before.Add(fmt::format("{} using 1:2 with linespoints pt 7 ps 0.8*PS_DATA lw 1.6 lc rgb \"{}\" {}", d, colour,
                             Title(ch.Axis() + " before correction")));
    }
    if (ch.noise_model && ValidModel(*ch.noise_model) && xr.valid()) {
      const ModelCurves mc = AllanModel(*ch.noise_model, SamplePeriod(data, ch), xr.lo / 1.5, xr.hi * 1.5);
      const std::string b = script.Block(mc.total);
      if (!b.empty()) {
        before_model.Add(fmt::format("{} using 1:2 with lines lw 1.4 dt 2 lc rgb \"{}\" notitle", b, colour));
        any_model = true;
      }
    }
    if (!ch.validation) continue;
    const ValidationResult& v = *ch.validation;
    const DeviationCurve& band = v.corrected_band;
    if (!band.tau_s.empty()) {
      const std::string b = script.Block({&band.tau_s, &band.low, &band.high});
      if (!b.empty()) {
        // Translucent grey: the three axes' bands overlap without hiding the curves.
        bands.Add(
            fmt::format("{} using 1:2:3 with filledcurves fc rgb \"#808080\" fs transparent solid 0.15 noborder {}", b,
                        any_band ? "notitle" : "title \"verdict acceptance band\""));
        any_band = true;
      }
    }
    const DeviationCurve& c = v.allan_after;
    if (c.has_bounds()) {
      const std::string b = script.Block({&c.tau_s, &c.deviation, &c.low, &c.high});
      if (!b.empty()) {
        after.Add(fmt::format("{} using 1:2:3:4 with yerrorlines pt 7 ps 0.8*PS_DATA lw 1.6 lc rgb \"{}\" {}", b,
                              colour, Title(ch.Axis() + " after KF (68 % CI)")));
      }
    } else if (!c.empty()) {
      const std::string b = script.Block({&c.tau_s, &c.deviation});
      if (!b.empty()) {
        after.Add(fmt::format("{} using 1:2 with linespoints pt 7 ps 0.8*PS_DATA lw 1.6 lc rgb \"{}\" {}", b, colour,
                              Title(ch.Axis() + " after KF")));
      }
    }
    if (!v.predicted_white.empty()) {
      const std::string b = script.Block({&v.predicted_white.tau_s, &v.predicted_white.deviation});
      if (!b.empty()) {
        after_white.Add(fmt::format("{} using 1:2 with lines lw 1.4 dt 2 lc rgb \"#000000\" notitle", b));
        any_white = true;
      }
    }
  }
  before.Append(before_model);
  after.Append(after_white);
  bands.Append(after);
  after = bands;
  if (any_model)
    before.Add("NaN with lines lw 1.3 dt 2 lc rgb \"#000000\" title \"fitted model (dashed, axis colour)\"");
  if (any_white) after.Add("NaN with lines lw 1.3 dt 2 lc rgb \"#000000\" title \"predicted white N√(1−K)/√τ\"");
  const std::string ylabel = StatisticName(channels.front()->allan.statistic) + " σ(τ) [" + UnitsOf(channels) + "]";
  std::string body = "set multiplot layout 1,2\n";
  body += LogLogAxes("averaging time τ [s]", ylabel, xr, yr);
  body += "set key inside left bottom vertical Left reverse samplen 4 spacing 1.05 font KEYFONT_SMALL box opaque\n";
  body += "set title \"Before correction (seed paper Fig. 2); dashed = fitted model\"\n";
  body += before.Command();
  body += "set title \"After Kalman bias correction (seed paper Fig. 3); dashed = N√(1−K)/√τ\"\n";
  body += after.Command();
  body += "unset multiplot\n";
  return body;
}

Expected<std::string> ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return InputError(fmt::format("{}: gnuplot wrote no file", path.string()));
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// gnuplot exits 0 even when its output could not be written (a full disk, a file
// size limit): a figure is taken only when it is complete, i.e. an SVG closes
// its root element and a PNG ends with its IEND chunk (PNG specification, 5.6).
Status CheckComplete(const fs::path& svg, const std::string& svg_text, const fs::path& png) {
  const auto close = svg_text.rfind("</svg>");
  if (close == std::string::npos || svg_text.find_first_not_of(" \t\r\n", close + 6) != std::string::npos)
    return InputError(fmt::format("{}: gnuplot wrote an incomplete figure (disk full?)", svg.string()));
  static constexpr unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  static constexpr unsigned char kIend[12] = {0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xae, 0x42, 0x60, 0x82};
  std::ifstream in(png, std::ios::binary);
  unsigned char head[8] = {0}, tail[12] = {0};
  const bool ok = in.read(reinterpret_cast<char*>(head), 8) && in.seekg(-12, std::ios::end) &&
                  in.read(reinterpret_cast<char*>(tail), 12) && std::memcmp(head, kSignature, 8) == 0 &&
                  std::memcmp(tail, kIend, 12) == 0;
  if (!ok) return InputError(fmt::format("{}: gnuplot wrote an incomplete figure (disk full?)", png.string()));
  return {};
}

Expected<Figure> Render(const std::string& id, const std::string& title, const std::string& caption,
                        const Script& script, const std::string& body, int width, int height,
                        const FigureOptions& options, const fs::path& tmp, const fs::path& outdir) {
  const fs::path svg = tmp / (id + ".svg");
  const fs::path png = tmp / (id + ".png");
  const fs::path gp = tmp / (id + ".gp");
  // gnuplot runs inside `tmp`: the script names its outputs without a folder.
  auto written =
      WriteFileAtomically(gp, script.Text(svg.filename(), png.filename(), width, height, options.png_scale, body));
  if (!written) return std::unexpected(written.error());
  auto ran = RunGnuplot(gp, tmp / (id + ".log"), options.gnuplot);
  if (!ran) return std::unexpected(ran.error().WithContext(id));
  auto text = ReadText(svg);
  if (!text) return std::unexpected(text.error());
  if (!fs::exists(png)) return InputError(fmt::format("{}: gnuplot wrote no file", png.string()));
  if (auto complete = CheckComplete(svg, *text, png); !complete) return std::unexpected(complete.error());
  Figure f;
  f.id = id;
  f.title = title;
  f.caption = caption;
  f.svg_file = "figures/" + id + ".svg";
  f.png_file = "figures/" + id + ".png";
  f.inline_svg = InlineSvg(*text, id + "-", title);
  if (auto m = MoveFileAtomically(svg, outdir / f.svg_file); !m) return std::unexpected(m.error());
  if (auto m = MoveFileAtomically(png, outdir / f.png_file); !m) return std::unexpected(m.error());
  return f;
}

void ReplaceAll(std::string& s, std::string_view from, std::string_view to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) {
    s.replace(at, from.size(), to);
  }
}

// The same five entities escape XML text and attributes (SVG is XML).
std::string XmlEscape(std::string_view text) { return HtmlEscape(text); }

}  // namespace

std::string InlineSvg(std::string_view svg, std::string_view id_prefix, std::string_view title) {
  std::string s(svg);
  // Drop everything before the <svg element (XML prolog, DOCTYPE, comments).
  if (const auto at = s.find("<svg"); at != std::string::npos) s.erase(0, at);
  ReplaceAll(s, " xmlns=\"http://www.w3.org/2000/svg\"", "");
  ReplaceAll(s, "\n xmlns=\"http://www.w3.org/2000/svg\"", "");
  ReplaceAll(s, "\n xmlns:xlink=\"http://www.w3.org/1999/xlink\"", "");
  ReplaceAll(s, " xmlns:xlink=\"http://www.w3.org/1999/xlink\"", "");
  const std::string p(id_prefix);
  for (const char* q : {"'", "\""}) {
    ReplaceAll(s, std::string(" id=") + q, std::string(" id=") + q + p);
    ReplaceAll(s, std::string("href=") + q + "#", std::string("href=") + q + "#" + p);
  }
  ReplaceAll(s, "url(#", "url(#" + p);
  ReplaceAll(s, "<title>Gnuplot</title>", "<title>" + XmlEscape(title) + "</title>");
  if (const auto at = s.find("<svg"); at != std::string::npos) {
    s.insert(at + 4, " class=\"figure\" role=\"img\" aria-label=\"" + XmlEscape(title) + "\"");
  }
  return s;
}

Expected<std::vector<SignalFigures>> MakeFigures(const ReportData& data, const fs::path& outdir,
                                                 const FigureOptions& options) {
  std::error_code ec;
  fs::create_directories(outdir / "figures", ec);
  if (ec) return InputError(fmt::format("{}: cannot create: {}", (outdir / "figures").string(), ec.message()));
  auto tmp = TemporaryFolder::Create(outdir, "report-tmp");
  if (!tmp) return std::unexpected(tmp.error());

  std::vector<SignalFigures> out;
  for (const std::string& signal : data.Signals()) {
    const auto channels = data.ChannelsOf(signal);
    SignalFigures sf;
    sf.signal = signal;
    const std::string stem = SafeStem(signal);
    {
      Script script;
      const std::string body = AdevBody(data, channels, script);
      auto f = Render("adev_" + stem, signal + ": Allan deviation and fitted noise model",
                      "Overlapping Allan deviation of each axis with its 68 % confidence interval (points, bars), "
                      "the fitted model (solid) and its components drawn separately (dashed, same colour), "
                      "and the IEEE-952 graphical read-off points (open symbols).",
                      script, body, options.width_px, options.height_px, options, tmp->path(), outdir);
      if (!f) return std::unexpected(f.error());
      sf.adev = std::move(*f);
    }
    if (HasPsd(channels)) {
      Script script;
      const std::string body = PsdBody(data, channels, script);
      auto f = Render("psd_" + stem, signal + ": power spectral density and fitted noise model",
                      "One-sided PSD G(f) (log-binned Welch estimate, points) with the fitted model (solid) and "
                      "its components (dashed). White noise of coefficient N has the one-sided level 2N².",
                      script, body, options.width_px, options.height_px, options, tmp->path(), outdir);
      if (!f) return std::unexpected(f.error());
      sf.psd = std::move(*f);
    }
    if (HasFitQuality(channels)) {
      Script script;
      const std::string body = FitQualityBody(channels, script);
      auto f = Render("fitquality_" + stem, signal + ": how well the fitted model follows the measured curve",
                      "Measured ADEV divided by the fitted model's ADEV at every tau of the curve (points), with "
                      "the accepted range (dashed): the measured curve's 95 % interval or ±10 %, whichever is "
                      "wider. Points inside the range are taus where the model describes the sensor.",
                      script, body, options.width_px, options.height_px * 2 / 3, options, tmp->path(), outdir);
      if (!f) return std::unexpected(f.error());
      sf.fit_quality = std::move(*f);
    }
    if (HasDrift(channels)) {
      Script script;
      const std::string body = DriftBody(channels, script);
      auto f = Render("drift_" + stem, signal + ": the drift each model means",
                      "Predicted 1σ error of the integrated signal (a gyro's angle, an accelerometer's velocity) "
                      "from a known start, against the horizon: under the fitted model (solid), under the white "
                      "noise + random walk that Kalibr, OpenVINS, VINS, PX4 and ArduPilot are given (dashed), and "
                      "those values multiplied by the principled inflation factor (dotted; export --inflate auto).",
                      script, body, options.width_px, options.height_px, options, tmp->path(), outdir);
      if (!f) return std::unexpected(f.error());
      sf.drift = std::move(*f);
    }
    if (HasValidation(channels)) {
      Script script;
      const std::string body = ValidationBody(data, channels, script);
      auto f =
          Render("validation_" + stem, signal + ": Allan deviation before and after the Kalman bias correction",
                 "Left: the recording's ADEV with the fitted model (dashed), as in the seed paper's Fig. 2. "
                 "Right: the ADEV of the Kalman-corrected signal with the predicted white line "
                 "N√(1−K)/√τ (dashed), as in its Fig. 3, and the verdict's acceptance band (grey) where "
                 "results.json gives it; a matched filter follows the line at every τ.",
                 script, body, options.validation_width_px, options.validation_height_px, options, tmp->path(), outdir);
      if (!f) return std::unexpected(f.error());
      sf.validation = std::move(*f);
    }
    out.push_back(std::move(sf));
  }
  return out;
}

}  // namespace sn::report
