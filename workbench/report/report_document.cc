#include "workbench/report/report_document.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>

#include <fmt/format.h>

#include "fitters/cramer_rao.h"
#include "fitters/parameter_layout.h"
#include "lib/noise_theory.h"
#include "workbench/report/conventional_units.h"

namespace sn::report {
namespace {

using Kind = Block::Kind;
using Tone = Block::Tone;

std::string Superscript(int exponent) {
  static const char* kDigits[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
  std::string digits = std::to_string(std::abs(exponent));
  std::string out = exponent < 0 ? "⁻" : "";
  for (char c : digits) out += kDigits[c - '0'];
  return out;
}

// Plain numbers in [1e-3, 1e6) are printed positionally, others with a power of ten.
bool NeedsExponent(double v) {
  const double a = std::abs(v);
  return a != 0.0 && (a < 1e-3 || a >= 1e6);
}

// Drops trailing zeros after a decimal point ("0.09620" -> "0.0962", "2.000" -> "2").
std::string TrimZeros(std::string s) {
  if (s.find('.') == std::string::npos) return s;
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}

// `significant` significant digits, positional or as mantissa×10^k, trailing zeros dropped.
std::string Number(double v, int significant = 5) {
  if (!std::isfinite(v)) return "—";
  if (v == 0.0) return "0";
  const int k = static_cast<int>(std::floor(std::log10(std::abs(v))));
  if (!NeedsExponent(v)) {
    const int decimals = std::max(0, significant - 1 - k);
    return TrimZeros(fmt::format("{:.{}f}", v, decimals));
  }
  return TrimZeros(fmt::format("{:.{}f}", v / std::pow(10.0, k), significant - 1)) + "×10" + Superscript(k);
}

std::string Integer(long long v) {
  // Thin-space thousands grouping keeps 20000000 readable.
  std::string digits = std::to_string(v < 0 ? -v : v);
  std::string out;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += "\u2009";
    out += digits[i];
  }
  return (v < 0 ? "-" : "") + out;
}

std::string Duration(double s) {
  if (s >= 3600.0) return fmt::format("{} s ({:.2f} h)", Number(s, 6), s / 3600.0);
  return Number(s, 6) + " s";
}

std::string Bytes(long long n) {
  if (n >= (1LL << 20)) return fmt::format("{} bytes ({:.1f} MiB)", Integer(n), n / 1048576.0);
  return fmt::format("{} bytes", Integer(n));
}

Block Heading(int level, std::string text, std::string anchor = {}) {
  Block b;
  b.kind = Kind::kHeading;
  b.level = level;
  b.text = std::move(text);
  b.anchor = std::move(anchor);
  return b;
}

Block Paragraph(std::string text, Tone tone = Tone::kNone) {
  Block b;
  b.kind = Kind::kParagraph;
  b.text = std::move(text);
  b.tone = tone;
  return b;
}

Block List(std::vector<std::string> items) {
  Block b;
  b.kind = Kind::kList;
  b.items = std::move(items);
  return b;
}

Block TableBlock(Table t) {
  Block b;
  b.kind = Kind::kTable;
  b.table = std::move(t);
  return b;
}

Block FigureBlock(const Figure& f) {
  Block b;
  b.kind = Kind::kFigure;
  b.figure = &f;
  return b;
}

Block Code(std::string text, std::string language = {}) {
  Block b;
  b.kind = Kind::kCode;
  b.text = std::move(text);
  b.anchor = std::move(language);  // the code block's language tag
  return b;
}

std::string Anchor(std::string_view text) {
  std::string s;
  for (char c : text) {
    if (std::isalnum(static_cast<unsigned char>(c))) {
      s += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    } else if (!s.empty() && s.back() != '-') {
      s += '-';
    }
  }
  while (!s.empty() && s.back() == '-') s.pop_back();
  return s.empty() ? "section" : s;
}

Table KeyValueTable(const std::vector<KeyValue>& rows, std::string key_header = "item",
                    std::string value_header = "value") {
  Table t;
  t.header = {std::move(key_header), std::move(value_header)};
  for (const KeyValue& kv : rows) t.rows.push_back({kv.key, kv.value});
  return t;
}

// ---- parameters ----------------------------------------------------------

std::string ConventionalText(double value, double se, ParameterKind kind, const UnitFamily& family) {
  std::string out;
  for (const Conventional& c : ConventionalUnits(kind, family)) {
    if (!out.empty()) out += "; ";
    out += FormatWithUncertainty(value * c.scale, std::isfinite(se) ? se * c.scale : se) + " " + c.unit;
  }
  return out.empty() ? "—" : out;
}

// The Cramér-Rao bound of a value as "4.6e+03 (46 %; not determined by this record)".
std::string BoundText(const Parameter& p) {
  if (!p.has_crb()) return "—";
  const double rel = p.crb / std::max(std::abs(p.value), 1e-300);
  return fmt::format("{} ({} %{})", Number(p.crb, 2), Number(100.0 * rel, 2),
                     rel > kDeterminedRelativeBound ? "; not determined by this record" : "");
}

void ParameterRow(Table& t, const std::string& term, const std::string& symbol, const Parameter& p, ParameterKind kind,
                  const ChannelResult& ch, const UnitFamily& family, std::string note) {
  t.rows.push_back({term, symbol, FormatWithUncertainty(p.value, p.stderr_), BoundText(p), SiUnit(kind, ch.units),
                    ConventionalText(p.value, p.stderr_, kind, family), std::move(note)});
}

Table ParameterTable(const ChannelResult& ch, double tau0) {
  Table t;
  t.header = {"term", "parameter",    "value ± 1σ",          "CRB (1σ, this record)",
              "unit", "conventional", "identifiable / notes"};
  const NoiseModel& m = *ch.noise_model;
  const UnitFamily family = ClassifyUnits(ch.units);
  if (m.quantization) {
    ParameterRow(t, "quantization", "Q", *m.quantization, ParameterKind::kQuantization, ch, family, "AV = 3Q²/τ²");
  }
  if (m.white) {
    ParameterRow(t, family.quantity == SensorKind::kAcceleration ? "white noise (VRW)" : "white noise (ARW)", "N",
                 *m.white, ParameterKind::kWhite, ch, family,
                 fmt::format("AV = N²/τ; N = √(two-sided PSD); one-sided PSD level 2N² = {} ({})²/Hz",
                             Number(2.0 * m.white->value * m.white->value), ch.units));
  }
  if (tau0 > 0.0 && HasFrontEnd(m, tau0)) {
    Parameter n_eff;
    n_eff.value = EffectiveWhiteDensity(m, tau0);
    ParameterRow(
        t, family.quantity == SensorKind::kAcceleration ? "effective white noise (VRW)" : "effective white noise (ARW)",
        "N_eff", n_eff, ParameterKind::kWhite, ch, family,
        "√(N² + front-end N_eq²): the white level at τ well above the front end (docs/theory.md)");
  }
  if (m.bias_instability) {
    ParameterRow(t, "bias instability", "B", *m.bias_instability, ParameterKind::kRate, ch, family,
                 "flat AV floor (2 ln2/π)B², ADEV floor 0.664 B");
  }
  for (std::size_t i = 0; i < m.gauss_markov.size(); ++i) {
    const GaussMarkovTerm& gm = m.gauss_markov[i];
    if (tau0 > 0.0 && IsFrontEnd(gm, tau0)) {
      ParameterRow(t, "front end (fast Gauss-Markov)", "σ (stationary std)", gm.sigma, ParameterKind::kRate, ch, family,
                   "colours the white noise over the first lags; part of N_eff");
      ParameterRow(t, "front end (fast Gauss-Markov)", "T (correlation time)", gm.correlation_time_s,
                   ParameterKind::kTime, ch, family,
                   fmt::format("{:.2g} sample periods", gm.correlation_time_s.value / tau0));
      continue;
    }
    const std::string term = m.gauss_markov.size() == 1 ? "Gauss-Markov" : fmt::format("Gauss-Markov {}", i + 1);
    const double k_eq = std::sqrt(gm.DrivingPsd());
    const std::string ident =
        gm.identifiable ? "yes" : "NO: σ and T not separable from this record; only K_eq = σ√(2/T) is meaningful";
    ParameterRow(t, term, "σ (stationary std)", gm.sigma, ParameterKind::kRate, ch, family, ident);
    ParameterRow(t, term, "T (correlation time)", gm.correlation_time_s, ParameterKind::kTime, ch, family,
                 gm.identifiable ? "yes" : "NO (see σ)");
    Parameter keq;
    keq.value = k_eq;
    ParameterRow(t, term, "K_eq = σ√(2/T) (derived)", keq, ParameterKind::kRandomWalk, ch, family,
                 "random-walk equivalent for τ ≪ T; white equivalent √(2σ²T) for τ ≫ T");
  }
  if (m.random_walk) {
    ParameterRow(t, "random walk", "K", *m.random_walk, ParameterKind::kRandomWalk, ch, family, "AV = K²τ/3");
  }
  if (m.rate_ramp) {
    ParameterRow(t, "rate ramp", "R", *m.rate_ramp, ParameterKind::kRamp, ch, family, "AV = R²τ²/2");
  }
  for (const SinusoidTerm& s : m.sinusoids) {
    ParameterRow(t, fmt::format("tone {:.4g} Hz", s.frequency_hz), "A (amplitude)", s.amplitude, ParameterKind::kRate,
                 ch, family, "IEEE-952 sinusoidal term, frequency from the FFT lines / PSD bands");
  }
  ParameterRow(t, "bias (not a noise term)", "b₀", m.bias, ParameterKind::kRate, ch, family,
               "record mean (turn-on bias)");
  return t;
}

// ---- summary ---------------------------------------------------------------

double Tau0(const ReportData& data) {
  return data.recording.sample_rate_hz && *data.recording.sample_rate_hz > 0.0 ? 1.0 / *data.recording.sample_rate_hz
                                                                               : 0.0;
}

// The model check is the filter's consistency with this recording, not a
// datasheet verdict: named so that it cannot be read as a --spec pass.
std::string ModelCheckText(const std::string& verdict) {
  if (verdict == "pass") return "the model is consistent with the recording";
  if (verdict == "fail") return "the model is NOT consistent with the recording";
  return verdict;
}

std::string ShortModelCheck(const std::string& verdict) {
  if (verdict == "pass") return "consistent";
  if (verdict == "fail") return "NOT consistent";
  return verdict;
}

std::string SummaryLine(const ChannelResult& ch, double tau0) {
  std::vector<std::string> parts;
  const UnitFamily family = ClassifyUnits(ch.units);
  auto conv = [&](double v, ParameterKind kind) {
    const auto c = ConventionalUnits(kind, family);
    return c.empty() ? "" : fmt::format(" ({} {})", Number(v * c.front().scale, 4), c.front().unit);
  };
  if (ch.noise_model) {
    const NoiseModel& m = *ch.noise_model;
    // N is the effective white level (white + front end, docs/theory.md "Front end").
    const double n = tau0 > 0.0 ? EffectiveWhiteDensity(m, tau0) : (m.white ? m.white->value : 0.0);
    auto bound = [&](const std::string& name) -> std::string {
      const ParameterBound* b = ch.precision ? ch.precision->Find(name) : nullptr;
      return b ? " (" + DescribeBound(*b) + ")" : "";
    };
    if (n > 0.0) {
      parts.push_back(fmt::format("N = {} {}{}{}", Number(n, 4), SiUnit(ParameterKind::kWhite, ch.units),
                                  conv(n, ParameterKind::kWhite),
                                  tau0 > 0.0 && HasFrontEnd(m, tau0) ? "" : bound("white.density")));
    }
    if (m.bias_instability) {
      parts.push_back(fmt::format("B = {} {}{}{}", Number(m.bias_instability->value, 4), ch.units,
                                  conv(m.bias_instability->value, ParameterKind::kRate), bound("bias_instability.b")));
    } else if (ch.classical && ch.classical->b) {
      parts.push_back(fmt::format("B read-off = {} {} (ADEV minimum / 0.664; not a term of the model)",
                                  Number(*ch.classical->b, 4), ch.units));
    }
    for (std::size_t i = 0; i < m.gauss_markov.size(); ++i) {
      const GaussMarkovTerm& gm = m.gauss_markov[i];
      if (tau0 > 0.0 && IsFrontEnd(gm, tau0)) continue;
      const std::string at = "gauss_markov[" + std::to_string(i) + "].";
      parts.push_back(fmt::format("GM σ = {} {}{}, T = {} s{}{}", Number(gm.sigma.value, 4), ch.units,
                                  bound(at + "sigma"), Number(gm.correlation_time_s.value, 4), bound(at + "tau_c_s"),
                                  gm.identifiable ? "" : " (not identifiable)"));
    }
    if (m.random_walk) {
      parts.push_back(fmt::format("K = {} {}{}", Number(m.random_walk->value, 4),
                                  SiUnit(ParameterKind::kRandomWalk, ch.units), bound("random_walk.density")));
    }
  } else if (ch.classical && ch.classical->n) {
    parts.push_back(
        fmt::format("N (read-off) = {} {}", Number(*ch.classical->n, 4), SiUnit(ParameterKind::kWhite, ch.units)));
    if (ch.classical->b) parts.push_back(fmt::format("B (read-off) = {} {}", Number(*ch.classical->b, 4), ch.units));
  }
  if (ch.validation && !ch.validation->verdict.empty())
    parts.push_back("model check: " + ModelCheckText(ch.validation->verdict));
  std::string line = ch.name + ": ";
  if (parts.empty()) return line + "Allan deviation only (no fitted model)";
  for (std::size_t i = 0; i < parts.size(); ++i) line += (i ? "; " : "") + parts[i];
  return line;
}

// ---- datasheet ---------------------------------------------------------------

// How a bounded parameter is shown: its kind (units), its label, and the --spec
// keys that state a limit on it (workbench/spec_screening.cc).
struct DatasheetFigure {
  ParameterKind kind = ParameterKind::kRate;
  std::string label;
  std::vector<std::string> spec_keys;
};

DatasheetFigure FigureOf(const std::string& name, const std::string& symbol, const UnitFamily& family) {
  const bool accel = family.quantity == SensorKind::kAcceleration;
  if (name == "white.density")
    return {ParameterKind::kWhite, accel ? "VRW N" : "ARW N", {"arw", "vrw", "noise_density", "white"}};
  if (name == "bias_instability.b")
    return {ParameterKind::kRate, "bias instability B (fitted flicker term)", {"bias_instability"}};
  if (name == "random_walk.density")
    return {ParameterKind::kRandomWalk, accel ? "acceleration random walk K" : "RRW K", {"rrw", "random_walk"}};
  if (name == "rate_ramp.r") return {ParameterKind::kRamp, "rate ramp R", {}};
  if (name == "quantization.q") return {ParameterKind::kQuantization, "quantization Q", {}};
  if (name.ends_with(".tau_c_s")) return {ParameterKind::kTime, "Gauss-Markov " + symbol + " (correlation time)", {}};
  if (name.ends_with(".sigma")) return {ParameterKind::kRate, "Gauss-Markov " + symbol + " (stationary std)", {}};
  return {ParameterKind::kRate, "tone amplitude " + symbol, {}};
}

// A value in the first conventional unit of its kind, else in the signal's units.
std::pair<double, std::string> Display(ParameterKind kind, const ChannelResult& ch, const UnitFamily& family) {
  const auto conv = ConventionalUnits(kind, family);
  if (!conv.empty()) return {conv.front().scale, conv.front().unit};
  return {1.0, SiUnit(kind, ch.units)};
}

// A 95 % interval from the fit's standard error: log-normal for a level (a scale
// parameter's error is relative: value x exp(+/-1.96 se/value)), symmetric for
// the signed ramp.
std::string Interval95(const Parameter& p, bool signed_value, double scale) {
  if (!p.has_stderr()) return "—";
  constexpr double z = 1.959963984540054;
  if (signed_value || p.value <= 0.0)
    return fmt::format("[{}, {}]", Number((p.value - z * p.stderr_) * scale, 3),
                       Number((p.value + z * p.stderr_) * scale, 3));
  const double f = std::exp(z * p.stderr_ / p.value);
  return fmt::format("[{}, {}]", Number(p.value / f * scale, 3), Number(p.value * f * scale, 3));
}

// The table a lab engineer hands on: per channel, each fitted figure with its
// 95 % interval, its Cramér-Rao bound for this record, and the datasheet limit
// and verdict when --spec gave one.
void DatasheetSection(const ReportData& data, Document& doc) {
  const bool any = std::any_of(data.channels.begin(), data.channels.end(), [](const ChannelResult& c) {
    return c.precision.has_value() || !c.spec.empty() || c.psd_disagreement.has_value();
  });
  if (!any) return;
  doc.blocks.push_back(Heading(2, "Datasheet", "datasheet"));
  doc.blocks.push_back(Paragraph(
      "Each figure of the fitted model, with its 95 % interval (from the fit's standard error) and its "
      "Cramér-Rao bound: the smallest 1σ any estimator can reach from this record (docs/theory.md, \"Precision "
      "and record length\"). A figure whose bound exceeds 30 % is not determined by this record; the last column "
      "says how long one record must be to bring it to ±10 %. The datasheet verdict is the --spec check; the model "
      "check further down is a different question (is the model consistent with this recording?).",
      Tone::kNote));
  std::vector<std::string> advice;
  for (const ChannelResult& ch : data.channels) {
    const UnitFamily family = ClassifyUnits(ch.units);
    Table t;
    t.header = {"figure",      "value",       "95 % interval",   "CRB (1σ)",
                "determined?", "±10 % needs", "datasheet limit", "--spec verdict"};
    std::vector<bool> spec_used(ch.spec.size(), false);
    auto spec_cells = [&](const std::vector<std::string>& keys) -> std::pair<std::string, std::string> {
      for (std::size_t i = 0; i < ch.spec.size(); ++i) {
        if (std::find(keys.begin(), keys.end(), ch.spec[i].key) == keys.end()) continue;
        spec_used[i] = true;
        return {Number(ch.spec[i].limit, 4) + " " + ch.spec[i].unit, SpecVerdictName(ch.spec[i].verdict)};
      }
      return {"—", "—"};
    };
    if (ch.precision && ch.noise_model) {
      const ParameterLayout layout = ParameterLayout::ForModel(*ch.noise_model);
      for (const ParameterBound& b : ch.precision->parameters) {
        const DatasheetFigure fig = FigureOf(b.name, b.symbol, family);
        const auto [scale, unit] = Display(fig.kind, ch, family);
        const Parameter* p = layout.At(*ch.noise_model, layout.Index(b.name));
        const auto [limit, verdict] = spec_cells(fig.spec_keys);
        t.rows.push_back(
            {fig.label, Number(b.value * scale, 4) + " " + unit,
             p ? Interval95(*p, b.name == "rate_ramp.r", scale) : "—",
             fmt::format("{} ({} %)", Number(b.crb * scale, 2), Number(100.0 * b.relative(), 2)),
             b.determined() ? "yes" : "NOT determined by this record",
             b.relative() > kAdvisedRelativeBound
                 ? (std::isfinite(b.length_for_advised_s) ? FormatLength(b.length_for_advised_s) : "out of reach")
                 : "reached",
             limit, verdict});
        if (b.relative() > kAdvisedRelativeBound)
          advice.push_back(ch.name + ": record " + FormatLength(ch.precision->record_length_s) + ": " + b.symbol + " " +
                           DescribeBound(b));
      }
    }
    // Limits on a figure the model has no term for (a B limit checked against
    // the read-off or an upper bound): their own rows, with the basis named.
    for (std::size_t i = 0; i < ch.spec.size(); ++i) {
      if (spec_used[i]) continue;
      const SpecCheck& c = ch.spec[i];
      t.rows.push_back({c.key + " (" + c.basis + ")", c.value ? Number(*c.value, 4) + " " + c.unit : "—",
                        fmt::format("[{}, {}]", Number(c.low, 3), Number(c.high, 3)) + " " + c.unit, "—", "—", "—",
                        Number(c.limit, 4) + " " + c.unit, SpecVerdictName(c.verdict)});
    }
    if (t.rows.empty() && !ch.psd_disagreement) continue;
    doc.blocks.push_back(Heading(3, ch.name + " [" + ch.units + "]"));
    if (!t.rows.empty()) doc.blocks.push_back(TableBlock(std::move(t)));
    // The figures are the Allan fit's; when the PSD fit of the same terms says
    // otherwise the reader of a datasheet must see it beside them.
    if (ch.psd_disagreement)
      doc.blocks.push_back(Paragraph("The Allan and PSD fits disagree: " + *ch.psd_disagreement, Tone::kFail));
  }
  if (!advice.empty()) {
    doc.blocks.push_back(Heading(3, "Record length"));
    doc.blocks.push_back(List(std::move(advice)));
  }
}

// ---- sections --------------------------------------------------------------

void RecordingSection(const ReportData& data, Document& doc) {
  doc.blocks.push_back(Heading(2, "Recording", "recording"));
  const RecordingInfo& r = data.recording;
  Table t;
  t.header = {"item", "value"};
  t.rows.push_back({"file", r.path.empty() ? "—" : r.path});
  if (r.size_bytes) t.rows.push_back({"size", Bytes(*r.size_bytes)});
  if (!r.sha256.empty()) t.rows.push_back({"SHA-256", r.sha256});
  if (r.sample_rate_hz) t.rows.push_back({"sample rate", Number(*r.sample_rate_hz, 8) + " Hz"});
  if (r.samples) t.rows.push_back({"samples per channel", Integer(*r.samples)});
  if (r.duration_s) t.rows.push_back({"duration", Duration(*r.duration_s)});
  std::string channels;
  for (const ChannelResult& ch : data.channels)
    channels += (channels.empty() ? "" : ", ") + ch.name + " [" + ch.units + "]";
  t.rows.push_back({"channels analysed", channels});
  doc.blocks.push_back(TableBlock(std::move(t)));
  // Signals: one column per signal, one row per property; the time-base rows
  // (time.*, rate_source) go to the timestamp-quality table instead.
  auto is_time_key = [](const std::string& key) { return key.rfind("time.", 0) == 0 || key == "rate_source"; };
  std::vector<std::string> keys, time_keys;
  for (const auto& s : r.signals) {
    for (const KeyValue& kv : s) {
      auto& list = is_time_key(kv.key) ? time_keys : keys;
      if (std::find(list.begin(), list.end(), kv.key) == list.end()) list.push_back(kv.key);
    }
  }
  auto per_signal = [&](const std::vector<std::string>& rows) {
    Table st;
    st.header = {"property"};
    for (std::size_t i = 0; i < r.signals.size(); ++i) {
      std::string name = fmt::format("signal {}", i + 1);
      for (const KeyValue& kv : r.signals[i]) {
        if (kv.key == "name" || (kv.key == "path" && name.rfind("signal ", 0) == 0)) name = kv.value;
      }
      st.header.push_back(name);
    }
    for (const std::string& key : rows) {
      std::vector<std::string> row = {key};
      for (const auto& s : r.signals) {
        std::string value = "—";
        for (const KeyValue& kv : s) {
          if (kv.key == key) value = kv.value;
        }
        row.push_back(value);
      }
      st.rows.push_back(std::move(row));
    }
    return st;
  };
  if (!keys.empty()) {
    doc.blocks.push_back(Heading(3, "Signals"));
    doc.blocks.push_back(TableBlock(per_signal(keys)));
  }
  doc.blocks.push_back(Heading(3, "Timestamp quality"));
  if (!r.timestamp_quality.empty()) doc.blocks.push_back(TableBlock(KeyValueTable(r.timestamp_quality)));
  if (!time_keys.empty()) doc.blocks.push_back(TableBlock(per_signal(time_keys)));
  if (r.timestamp_quality.empty() && time_keys.empty()) {
    doc.blocks.push_back(Paragraph("Not reported.", Tone::kNote));
  }
}

void ConventionsSection(Document& doc) {
  doc.blocks.push_back(Heading(2, "Conventions", "conventions"));
  doc.blocks.push_back(List({
      "σ(τ) is the overlapping Allan deviation of the rate samples at τ = m/fs (NIST SP 1065 eq. (14)); "
      "error bars are 68.3 % confidence intervals from the χ² distribution with the equivalent degrees of freedom.",
      "White noise: N is the ARW/VRW coefficient of IEEE Std 952-1997, defined by AV = N²/τ. It equals the "
      "square root of the TWO-sided PSD; the one-sided PSD level (what the PSD figures show) is 2N². "
      "A datasheet that quotes a one-sided noise density gives √2·N.",
      "Bias instability B: the flat AV floor (2 ln2/π)B², i.e. ADEV floor 0.664 B. Random walk K: AV = K²τ/3. "
      "Rate ramp R: AV = R²τ²/2. Quantization Q: AV = 3Q²/τ².",
      "Gauss-Markov: σ is the stationary standard deviation and T the correlation time (db/dt = −b/T + √(2σ²/T) w); "
      "its AV is the exact sampled form (docs/theory.md, Conventions). For τ ≪ T it looks like a random walk with "
      "K_eq = σ√(2/T); a term is flagged not identifiable when the record cannot separate σ from T.",
      "IEEE-952 read-off points (figures: open symbols; tables: 'read-off'): N on the −1/2 line at τ = 1 s, "
      "B = ADEV minimum / 0.664, K on the +1/2 line at τ = 3 s.",
      "Values are in the signal's own units and seconds; uncertainties are 1σ standard errors of the fit. "
      "Conventional units: °/√h = 60·°/√s, °/h, °/h/√h for gyroscopes; m/s/√h, µg, µg/√Hz for accelerometers "
      "(g = 9.80665 m/s²).",
  }));
}

Table ClassicalTable(const std::vector<const ChannelResult*>& channels) {
  Table t;
  t.header = {"axis", "N read-off (at τ_N)", "B read-off (ADEV min / 0.664; not the model's B)", "K read-off (at τ_K)"};
  for (const auto* ch : channels) {
    if (!ch->classical) continue;
    const ClassicalReadOff& ro = *ch->classical;
    const UnitFamily family = ClassifyUnits(ch->units);
    auto cell = [&](const std::optional<double>& v, ParameterKind kind, double tau) {
      if (!v) return std::string("—");
      std::string s = Number(*v, 4) + " " + SiUnit(kind, ch->units);
      const auto conv = ConventionalUnits(kind, family);
      if (!conv.empty()) s += " = " + Number(*v * conv.front().scale, 4) + " " + conv.front().unit;
      if (tau > 0.0) s += fmt::format(" (τ = {} s)", Number(tau, 4));
      return s;
    };
    t.rows.push_back({ch->Axis(), cell(ro.n, ParameterKind::kWhite, ro.n_tau_s),
                      cell(ro.b, ParameterKind::kRate, ro.b_tau_s),
                      cell(ro.k, ParameterKind::kRandomWalk, ro.k_tau_s)});
  }
  return t;
}

void ValidationSection(const std::vector<const ChannelResult*>& channels, const SignalFigures* figs,
                       const std::string& signal, Document& doc) {
  const bool any =
      std::any_of(channels.begin(), channels.end(), [](const auto* c) { return c->validation.has_value(); });
  doc.blocks.push_back(Heading(3, signal + ": validation (Kalman bias estimator)", Anchor(signal + "-validation")));
  if (!any) {
    doc.blocks.push_back(Paragraph("No validation in results.json (an analyze/fit-only run).", Tone::kNote));
    return;
  }
  if (figs && figs->validation) doc.blocks.push_back(FigureBlock(*figs->validation));
  Table t;
  t.header = {"axis",
              "model check (consistent with the recording?)",
              "NIS mean",
              "χ² interval of the mean",
              "verdict band (test level, floor)",
              "inside verdict band"};
  for (const auto* ch : channels) {
    if (!ch->validation) continue;
    const ValidationResult& v = *ch->validation;
    std::string interval = "—", band = "—", inside = "—";
    if (v.nis_low && v.nis_high) {
      interval = fmt::format("[{:.5f}, {:.5f}]", *v.nis_low, *v.nis_high);
      if (v.nis_confidence) interval += fmt::format(" ({:.4g} %)", 100.0 * *v.nis_confidence);
    }
    // The verdict's band when given, else the chi-square interval itself.
    const std::optional<double> lo = v.nis_accept_low ? v.nis_accept_low : v.nis_low;
    const std::optional<double> hi = v.nis_accept_high ? v.nis_accept_high : v.nis_high;
    if (v.nis_accept_low && v.nis_accept_high) band = fmt::format("[{:.5f}, {:.5f}]", *lo, *hi);
    if (v.nis_mean && lo && hi) inside = (*v.nis_mean >= *lo && *v.nis_mean <= *hi) ? "yes" : "NO";
    t.rows.push_back({ch->Axis(), v.verdict.empty() ? "—" : ShortModelCheck(v.verdict),
                      v.nis_mean ? fmt::format("{:.5f}", *v.nis_mean) : "—", interval, band, inside});
  }
  doc.blocks.push_back(TableBlock(std::move(t)));

  auto per_axis = [&](const std::string& title, std::vector<KeyValue> ValidationResult::*rows) {
    std::vector<std::string> keys;
    for (const auto* ch : channels) {
      if (!ch->validation) continue;
      for (const KeyValue& kv : (*ch->validation).*rows) {
        if (std::find(keys.begin(), keys.end(), kv.key) == keys.end()) keys.push_back(kv.key);
      }
    }
    if (keys.empty()) return;
    doc.blocks.push_back(Heading(4, title));
    Table w;
    w.header = {"statistic"};
    for (const auto* ch : channels) {
      if (ch->validation) w.header.push_back(ch->Axis());
    }
    for (const std::string& key : keys) {
      std::vector<std::string> row = {key};
      for (const auto* ch : channels) {
        if (!ch->validation) continue;
        std::string value = "—";
        for (const KeyValue& kv : (*ch->validation).*rows) {
          if (kv.key == key) value = kv.value;
        }
        row.push_back(value);
      }
      w.rows.push_back(std::move(row));
    }
    doc.blocks.push_back(TableBlock(std::move(w)));
  };
  per_axis("Whiteness of the normalised innovations", &ValidationResult::whiteness);
  per_axis("Other validation statistics", &ValidationResult::other);
  doc.blocks.push_back(Heading(4, "Verdict"));
  for (const auto* ch : channels) {
    if (!ch->validation) continue;
    const ValidationResult& v = *ch->validation;
    const Tone tone = v.verdict == "pass" ? Tone::kPass : v.verdict == "fail" ? Tone::kFail : Tone::kNone;
    doc.blocks.push_back(Paragraph(ch->name + ": " + (v.verdict.empty() ? "no verdict" : v.verdict), tone));
    if (!v.reasons.empty()) doc.blocks.push_back(List(v.reasons));
    if (!v.notes.empty()) {
      doc.blocks.push_back(Paragraph("Notes:", Tone::kNote));
      doc.blocks.push_back(List(v.notes));
    }
  }
}

// The drift table: at a few horizons, the 1-sigma error of each integral under
// the fitted model, the white + random walk exported, and that inflated by its
// principled factor; then each factor's reasoning.
void DriftSection(const std::vector<const ChannelResult*>& channels, const SignalFigures* figs,
                  const std::string& signal, Document& doc) {
  if (std::none_of(channels.begin(), channels.end(), [](const auto* c) { return !c->drift.empty(); })) return;
  doc.blocks.push_back(Heading(3, signal + ": the drift each model means", Anchor(signal + "-drift")));
  if (figs && figs->drift) doc.blocks.push_back(FigureBlock(*figs->drift));
  const std::vector<double> wanted{1.0, 10.0, 100.0, 1000.0, 3600.0};
  Table t;
  t.header = {"axis", "quantity", "model"};
  for (double h : wanted) t.header.push_back(Number(h, 4) + " s");
  std::vector<std::string> reasons;
  for (const auto* ch : channels) {
    for (const DriftRecord& d : ch->drift) {
      auto at = [&](const std::vector<double>& sigma, double factor) {
        std::vector<std::string> cells;
        for (double h : wanted) {
          std::string cell = "—";
          for (std::size_t j = 0; j < d.horizon_s.size() && j < sigma.size(); ++j)
            if (std::abs(d.horizon_s[j] - h) <= 1e-6 * h) cell = Number(sigma[j] * factor, 3);
          cells.push_back(cell);
        }
        return cells;
      };
      auto row = [&](const std::string& model, const std::vector<double>& sigma, double factor) {
        std::vector<std::string> r{ch->Axis(), d.quantity + " [" + d.units + "]", model};
        for (std::string& c : at(sigma, factor)) r.push_back(std::move(c));
        t.rows.push_back(std::move(r));
      };
      row("fitted", d.full, 1.0);
      if (d.consumers.empty()) continue;
      const auto& [name, given] = d.consumers.front();
      row("exported (white + random walk)", given, 1.0);
      for (const InflationRecord& inf : ch->inflation)
        if (inf.consumer == name) row("inflated x" + Number(inf.factor, 3), given, inf.factor);
    }
    for (const InflationRecord& inf : ch->inflation)
      reasons.push_back(ch->name + ", " + inf.consumer + ": " + inf.reasoning);
  }
  doc.blocks.push_back(TableBlock(std::move(t)));
  if (!reasons.empty()) {
    doc.blocks.push_back(
        Paragraph("The principled inflation factor (export --inflate auto applies it; docs/robotics.md, Inflation):"));
    doc.blocks.push_back(List(std::move(reasons)));
  }
}

void SignalSection(const ReportData& data, const std::string& signal, const SignalFigures* figs, Document& doc) {
  const auto channels = data.ChannelsOf(signal);
  doc.blocks.push_back(Heading(2, "Signal " + signal, Anchor("signal-" + signal)));
  std::vector<std::string> warnings;
  for (const auto* ch : channels) {
    for (const std::string& w : ch->warnings) warnings.push_back(ch->name + ": " + w);
  }
  if (!warnings.empty()) {
    doc.blocks.push_back(Paragraph("Analysis warnings:", Tone::kFail));
    doc.blocks.push_back(List(std::move(warnings)));
  }
  doc.blocks.push_back(Heading(3, signal + ": Allan deviation", Anchor(signal + "-adev")));
  if (figs && figs->adev) doc.blocks.push_back(FigureBlock(*figs->adev));
  if (figs && figs->fit_quality) doc.blocks.push_back(FigureBlock(*figs->fit_quality));
  if (std::any_of(channels.begin(), channels.end(), [](const auto* c) { return c->classical.has_value(); })) {
    doc.blocks.push_back(Heading(4, "IEEE-952 graphical read-off"));
    doc.blocks.push_back(TableBlock(ClassicalTable(channels)));
  }
  doc.blocks.push_back(Heading(3, signal + ": power spectral density", Anchor(signal + "-psd")));
  if (figs && figs->psd) {
    doc.blocks.push_back(FigureBlock(*figs->psd));
  } else {
    doc.blocks.push_back(Paragraph("No PSD in results.json.", Tone::kNote));
  }
  doc.blocks.push_back(Heading(4, "Spectral lines (FFT)"));
  bool any_lines_field = false;
  Table lines;
  lines.header = {"axis", "frequency [Hz]", "amplitude (peak)", "SNR [dB]"};
  for (const auto* ch : channels) {
    if (!ch->fft_lines) continue;
    any_lines_field = true;
    for (const FftLine& l : *ch->fft_lines) {
      lines.rows.push_back({ch->Axis(), Number(l.freq_hz, 6), Number(l.amplitude, 4) + " " + ch->units,
                            std::isfinite(l.snr_db) ? fmt::format("{:.1f}", l.snr_db) : "—"});
    }
  }
  if (!any_lines_field) {
    doc.blocks.push_back(Paragraph("No line search in results.json.", Tone::kNote));
  } else if (lines.rows.empty()) {
    doc.blocks.push_back(Paragraph("No spectral lines found above the noise floor."));
  } else {
    doc.blocks.push_back(TableBlock(std::move(lines)));
  }
  doc.blocks.push_back(Heading(3, signal + ": noise-model parameters", Anchor(signal + "-parameters")));
  bool any_model = false;
  for (const auto* ch : channels) {
    if (!ch->noise_model) continue;
    any_model = true;
    doc.blocks.push_back(Heading(4, ch->name + " [" + ch->units + "]"));
    doc.blocks.push_back(TableBlock(ParameterTable(*ch, Tau0(data))));
  }
  if (!any_model) doc.blocks.push_back(Paragraph("No fitted noise model in results.json.", Tone::kNote));
  ValidationSection(channels, figs, signal, doc);
  DriftSection(channels, figs, signal, doc);
}

void ExportsSection(const ReportData& data, Document& doc) {
  if (data.exports.empty()) return;
  doc.blocks.push_back(Heading(2, "Filter-parameter exports", "exports"));
  doc.blocks.push_back(
      Paragraph("The same parameters in the formats of common estimators and simulators "
                "(kalibr_imu.yaml is beside this report; `sensornoise export` writes the others)."));
  for (const auto& [format, text] : data.exports) {
    doc.blocks.push_back(Heading(3, format));
    const bool xml = format == "gazebo" || format == "sdf";
    const bool yaml = format == "kalibr" || format == "openvins";
    doc.blocks.push_back(Code(text, format == "json" ? "json" : xml ? "xml" : yaml ? "yaml" : ""));
  }
}

void ProvenanceSection(const ReportData& data, Document& doc) {
  doc.blocks.push_back(Heading(2, "Provenance", "provenance"));
  Table t;
  t.header = {"item", "value"};
  t.rows.push_back({"tool", data.tool_name + (data.tool_version.empty() ? "" : " " + data.tool_version)});
  doc.blocks.push_back(TableBlock(std::move(t)));
  if (!data.provenance) {
    doc.blocks.push_back(Paragraph("No provenance block in results.json.", Tone::kNote));
    return;
  }
  const Provenance& p = *data.provenance;
  if (!p.command_line.empty()) {
    doc.blocks.push_back(Heading(3, "Command line"));
    doc.blocks.push_back(Code(p.command_line, "sh"));
  }
  if (!p.options.empty()) {
    doc.blocks.push_back(Heading(3, "Options"));
    doc.blocks.push_back(TableBlock(KeyValueTable(p.options, "option", "value")));
  }
  if (!p.timings_s.empty()) {
    doc.blocks.push_back(Heading(3, "Timings"));
    doc.blocks.push_back(TableBlock(KeyValueTable(p.timings_s, "stage", "time [s]")));
  }
}

}  // namespace

std::string FormatWithUncertainty(double value, double se) {
  if (!std::isfinite(value)) return "—";
  if (!std::isfinite(se) || se <= 0.0) return Number(value);
  // Two significant digits of the uncertainty fix the value's last digit.
  const double ref = value != 0.0 ? std::abs(value) : se;
  int k = 0;
  if (NeedsExponent(ref)) k = static_cast<int>(std::floor(std::log10(ref)));
  const double scale = std::pow(10.0, k);
  const double v = value / scale;
  const double s = se / scale;
  const int last_digit = 1 - static_cast<int>(std::floor(std::log10(s)));  // decimals to print
  double vr = v, sr = s;
  if (last_digit < 0) {
    // Uncertainty >= 100: round both to its second significant digit (9120 ± 2853 -> 9100 ± 2900).
    const double q = std::pow(10.0, -last_digit);
    vr = std::round(v / q) * q;
    sr = std::round(s / q) * q;
  }
  const int decimals = std::clamp(last_digit, 0, 12);
  const std::string body = fmt::format("{:.{}f} ± {:.{}f}", vr, decimals, sr, decimals);
  return k == 0 ? body : "(" + body + ")×10" + Superscript(k);
}

Document BuildDocument(const ReportData& data, const std::vector<SignalFigures>& figures) {
  Document doc;
  doc.title =
      "Noise characterisation: " + (data.recording.path.empty() ? std::string("recording") : data.recording.path);
  doc.blocks.push_back(Heading(1, doc.title, "top"));
  doc.blocks.push_back(Paragraph(
      fmt::format("Produced by {}{} from results.json alone (IEEE Std 952-1997 noise model, overlapping Allan "
                  "variance, Kalman bias-estimator validation).",
                  data.tool_name, data.tool_version.empty() ? "" : " " + data.tool_version),
      Tone::kNote));
  doc.blocks.push_back(Heading(2, "Summary", "summary"));
  std::vector<std::string> summary;
  for (const ChannelResult& ch : data.channels) summary.push_back(SummaryLine(ch, Tau0(data)));
  doc.blocks.push_back(List(std::move(summary)));
  DatasheetSection(data, doc);
  RecordingSection(data, doc);
  ConventionsSection(doc);
  for (const std::string& signal : data.Signals()) {
    const SignalFigures* figs = nullptr;
    for (const SignalFigures& f : figures) {
      if (f.signal == signal) figs = &f;
    }
    SignalSection(data, signal, figs, doc);
  }
  ExportsSection(data, doc);
  ProvenanceSection(data, doc);
  return doc;
}

}  // namespace sn::report
