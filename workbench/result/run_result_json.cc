#include "workbench/result/run_result_json.h"
#include "lib/text_file.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include <fmt/format.h>

#include "lib/atomic_file.h"
#include "lib/message_text.h"
#include "lib/model_spec.h"
#include "lib/noise_terms.h"
#include "workbench/result/fit_json.h"
#include "workbench/result/model_json.h"
#include "workbench/result/results_json.h"

namespace sn {
namespace {

using json = nlohmann::json;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// JSON has no NaN: a non-finite value is written as null and read back as NaN.
json Finite(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
json Numbers(const std::vector<double>& v) {
  json out = json::array();
  for (double x : v) out.push_back(Finite(x));
  return out;
}

// A failed read deep inside a block: thrown by the readers below and turned
// into one input error at the codec's entry (errors are values outside it).
struct ReadFailure {
  std::string path, what;
};

// A JSON value with its path ("channels[2].validation"), for messages.
class In {
 public:
  In(const json& j, std::string path) : j_(j), path_(std::move(path)) {}
  [[nodiscard]] const json& value() const { return j_; }
  [[nodiscard]] const std::string& path() const { return path_; }
  [[noreturn]] void Fail(const std::string& what) const { throw ReadFailure{path_, what}; }

  [[nodiscard]] bool Has(const char* key) const { return j_.is_object() && j_.contains(key) && !j_.at(key).is_null(); }
  [[nodiscard]] In At(const char* key) const {
    if (!j_.is_object()) Fail("expected an object");
    if (!j_.contains(key)) In(json(), Sub(key)).Fail("missing (required)");
    return In(j_.at(key), Sub(key));
  }
  [[nodiscard]] In Object(const char* key) const {
    In v = At(key);
    if (!v.j_.is_object()) v.Fail("expected an object");
    return v;
  }
  [[nodiscard]] In Element(std::size_t i) const { return In(j_.at(i), path_ + "[" + std::to_string(i) + "]"); }
  [[nodiscard]] std::size_t Size() const {
    if (!j_.is_array()) Fail("expected an array");
    return j_.size();
  }

  [[nodiscard]] double AsNumber() const {
    if (j_.is_null()) return kNaN;
    if (!j_.is_number()) Fail("expected a number");
    return j_.get<double>();
  }
  [[nodiscard]] long long AsInteger() const {
    if (!(j_.is_number_integer() || j_.is_number_unsigned())) Fail("expected an integer");
    if (j_.is_number_unsigned() &&
        j_.get<std::uint64_t>() > static_cast<std::uint64_t>(std::numeric_limits<long long>::max()))
      Fail("integer out of range");
    return j_.get<long long>();
  }
  [[nodiscard]] double Number(const char* key) const { return At(key).AsNumber(); }
  [[nodiscard]] std::optional<double> OptionalNumber(const char* key) const {
    if (!Has(key)) return std::nullopt;
    return At(key).AsNumber();
  }
  [[nodiscard]] long long Integer(const char* key) const { return At(key).AsInteger(); }
  [[nodiscard]] int Int(const char* key) const {
    const long long v = Integer(key);
    if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
      At(key).Fail("integer out of range");
    return static_cast<int>(v);
  }
  [[nodiscard]] bool Bool(const char* key) const {
    In v = At(key);
    if (!v.j_.is_boolean()) v.Fail("expected true or false");
    return v.j_.get<bool>();
  }
  [[nodiscard]] std::string String(const char* key) const {
    In v = At(key);
    if (!v.j_.is_string()) v.Fail("expected a string");
    return v.j_.get<std::string>();
  }
  [[nodiscard]] std::vector<double> Numbers(const char* key) const {
    In v = At(key);
    std::vector<double> out(v.Size());
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = v.Element(i).AsNumber();
    return out;
  }
  [[nodiscard]] std::vector<long long> Integers(const char* key) const {
    In v = At(key);
    std::vector<long long> out(v.Size());
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = v.Element(i).AsInteger();
    return out;
  }
  [[nodiscard]] std::vector<bool> Bools(const char* key) const {
    In v = At(key);
    std::vector<bool> out(v.Size());
    for (std::size_t i = 0; i < out.size(); ++i) {
      const In e = v.Element(i);
      if (!e.j_.is_boolean()) e.Fail("expected true or false");
      out[i] = e.j_.get<bool>();
    }
    return out;
  }
  [[nodiscard]] std::vector<std::string> Strings(const char* key) const {
    In v = At(key);
    std::vector<std::string> out(v.Size());
    for (std::size_t i = 0; i < out.size(); ++i) {
      const In e = v.Element(i);
      if (!e.j_.is_string()) e.Fail("expected a string");
      out[i] = e.j_.get<std::string>();
    }
    return out;
  }
  void SameLength(std::size_t size, std::size_t expected, const char* key, const char* abscissa) const {
    if (size != expected) At(key).Fail(fmt::format("{} values, {} has {}", size, abscissa, expected));
  }

 private:
  [[nodiscard]] std::string Sub(const char* key) const { return path_.empty() ? key : path_ + "." + key; }
  const json& j_;
  std::string path_;
};

// --- the noise model and the fit ---------------------------------------------

std::optional<Parameter> ReadParameter(const In& block, const std::string& key) {
  if (!block.Has(key.c_str())) return std::nullopt;
  Parameter p{block.Number(key.c_str())};
  const std::string err = key + "_stderr";
  if (block.Has(err.c_str())) p.stderr_ = block.Number(err.c_str());
  const std::string crb = key + "_crb";
  if (block.Has(crb.c_str())) p.crb = block.Number(crb.c_str());
  return p;
}

Parameter RequiredParameter(const In& block, const char* key) {
  std::optional<Parameter> p = ReadParameter(block, key);
  if (!p) block.At(key).Fail("missing (required in this term)");
  return *p;
}

NoiseModel ReadNoiseModel(const In& m) {
  if (!m.value().is_object()) m.Fail("expected an object");
  NoiseModel model;
  for (const ScalarNoiseTerm& t : kScalarNoiseTerms) {
    const std::string name(t.name);
    if (m.Has(name.c_str())) {
      const In block = m.Object(name.c_str());
      model.*t.in_model = ReadParameter(block, std::string(t.parameter));
      if (!(model.*t.in_model)) block.At(std::string(t.parameter).c_str()).Fail("missing (required in this term)");
    }
  }
  if (m.Has("bias")) model.bias = RequiredParameter(m.Object("bias"), "value");
  if (m.Has("gauss_markov")) {
    const In gm = m.At("gauss_markov");
    for (std::size_t i = 0; i < gm.Size(); ++i) {
      const In e = gm.Element(i);
      if (!e.value().is_object()) e.Fail("expected an object");
      GaussMarkovTerm term;
      term.sigma = RequiredParameter(e, "sigma");
      term.correlation_time_s = RequiredParameter(e, "tau_c_s");
      if (e.Has("identifiable")) term.identifiable = e.Bool("identifiable");
      model.gauss_markov.push_back(term);
    }
  }
  const std::string tones_key(kSinusoidBlockName);
  if (m.Has(tones_key.c_str())) {
    const In tones = m.At(tones_key.c_str());
    for (std::size_t i = 0; i < tones.Size(); ++i) {
      const In e = tones.Element(i);
      if (!e.value().is_object()) e.Fail("expected an object");
      const Parameter amplitude = RequiredParameter(e, "amplitude");
      const double frequency = e.Number("frequency_hz");
      if (!(frequency > 0.0)) e.At("frequency_hz").Fail("not > 0");
      model.sinusoids.push_back(SinusoidTerm{amplitude, frequency});
    }
  }
  return model;
}

Parameter ReadEquivalent(const In& block) {
  Parameter p{block.Number("density")};
  p.stderr_ = block.Number("density_stderr");
  return p;
}

// The IEEE-952 read-off figures (the "classical" block), when the file has them.
void ReadClassical(const In& channel, ClassicalFigures& c) {
  if (!channel.Has("classical")) return;
  const In cl = channel.Object("classical");
  if (cl.Has("N")) c.white_density = cl.Number("N"), c.white_tau_s = cl.Number("N_tau_s");
  if (cl.Has("B")) c.bias_instability = cl.Number("B"), c.bias_instability_tau_s = cl.Number("B_tau_s");
  if (cl.Has("K")) c.random_walk = cl.Number("K"), c.random_walk_tau_s = cl.Number("K_tau_s");
}

// What FitResultToJson wrote (noise_model, fit, classical) as a FitResult. The
// fit is there when the model is; a file without the fit or classical block
// (made by hand, or by an earlier version) reads with their defaults.
FitResult ReadFit(const In& channel) {
  FitResult fit;
  const In nm = channel.At("noise_model");
  fit.model = ReadNoiseModel(nm);
  fit.gauss_markov.resize(fit.model.gauss_markov.size());
  if (nm.Has("gauss_markov")) {
    const In gm = nm.At("gauss_markov");
    for (std::size_t i = 0; i < fit.gauss_markov.size(); ++i) {
      const In e = gm.Element(i);
      GaussMarkovDiagnostics& d = fit.gauss_markov[i];
      if (e.Has("random_walk_equivalent")) {
        d.random_walk_like = true;
        d.random_walk_equivalent = ReadEquivalent(e.Object("random_walk_equivalent"));
      }
      if (e.Has("white_equivalent")) {
        d.white_like = true;
        d.white_equivalent = ReadEquivalent(e.Object("white_equivalent"));
      }
    }
  }
  fit.spec = ModelSpec::Of(fit.model);
  ReadClassical(channel, fit.classical);
  if (!channel.Has("fit")) return fit;
  const In f = channel.Object("fit");
  fit.usable = f.Bool("usable");
  // A model without any term (a bias only) has the empty spec.
  if (const std::string text = f.String("spec"); !text.empty()) {
    auto parsed = ParseModelSpec(text, SpecSource::kFitted);
    if (!parsed) f.At("spec").Fail(parsed.error().message);
    fit.spec = *parsed;
  }
  fit.termination = f.String("termination");
  fit.message = f.String("message");
  fit.iterations = f.Int("iterations");
  fit.objective = f.Number("objective");
  fit.effective_points = f.Number("effective_points");
  fit.discrepancy = f.Number("discrepancy");
  FitQuality& q = fit.quality;
  q.model_adev = f.Numbers("model_adev");
  {
    const In quality = f.Object("quality");
    q.ratio = quality.Numbers("ratio");
    q.low = quality.Numbers("accept_low");
    q.high = quality.Numbers("accept_high");
    quality.SameLength(q.low.size(), q.ratio.size(), "accept_low", "ratio");
    quality.SameLength(q.high.size(), q.ratio.size(), "accept_high", "ratio");
    const In inside = quality.At("inside");
    quality.SameLength(inside.Size(), q.ratio.size(), "inside", "ratio");
    for (std::size_t j = 0; j < q.ratio.size(); ++j) {
      const In e = inside.Element(j);
      if (!e.value().is_null() && !e.value().is_boolean()) e.Fail("expected true, false or null");
      q.judged.push_back(!e.value().is_null());
      q.inside.push_back(e.value().is_boolean() && e.value().get<bool>());
    }
    q.confidence = quality.Number("confidence");
    q.floor = quality.Number("floor");
    q.judged_count = quality.Int("judged");
    q.outside_count = quality.Int("outside");
    q.worst_ratio = quality.Number("worst_ratio");
    q.worst_tau_s = quality.Number("worst_tau_s");
  }
  if (f.Has("candidates")) {
    const In cands = f.At("candidates");
    for (std::size_t i = 0; i < cands.Size(); ++i) {
      const In c = cands.Element(i);
      fit.candidates.push_back(Candidate{c.String("spec"),
                                         c.Int("parameters"),
                                         c.Number("objective"),
                                         c.Number("criterion"),
                                         c.Bool("clean"),
                                         c.String("note"),
                                         {}});
    }
    fit.selection_reason = f.String("selection_reason");
  }
  if (f.Has("psd_fit")) {
    const In p = f.Object("psd_fit");
    PsdFitAgreement& a = fit.psd;
    a.performed = true;
    a.usable = p.Bool("usable");
    a.termination = p.String("termination");
    a.agree = p.Bool("agree");
    a.threshold_z = p.Number("threshold_z");
    a.summary = p.String("summary");
    a.model = ReadNoiseModel(p.At("noise_model"));
    const In params = p.At("parameters");
    for (std::size_t i = 0; i < params.Size(); ++i) {
      const In e = params.Element(i);
      ParameterAgreement pa;
      pa.name = e.String("name");
      pa.allan = e.Number("allan");
      pa.psd = e.Number("psd");
      pa.z = e.Number("z");
      pa.agree = e.Bool("agree");
      pa.identifiable = e.Bool("identifiable_from_psd");
      a.parameters.push_back(pa);
    }
  }
  if (f.Has("precision")) {
    const In p = f.Object("precision");
    PrecisionSummary pr;
    pr.method = p.String("method");
    pr.record_length_s = p.Number("record_length_s");
    pr.sample_rate_hz = p.Number("sample_rate_hz");
    pr.samples = p.Integer("samples");
    pr.segments = p.Int("segments");
    const In params = p.At("parameters");
    for (std::size_t i = 0; i < params.Size(); ++i) {
      const In e = params.Element(i);
      ParameterBound b;
      b.name = e.String("name");
      b.symbol = e.String("symbol");
      b.value = e.Number("value");
      b.crb = e.Number("crb");
      b.length_for_advised_s = e.Number("length_for_advised_s");
      pr.parameters.push_back(std::move(b));
    }
    fit.precision = std::move(pr);
  }
  if (f.Has("bootstrap")) {
    const In b = f.At("bootstrap");
    for (std::size_t i = 0; i < b.Size(); ++i) {
      const In e = b.Element(i);
      fit.bootstrap.push_back(BootstrapInterval{e.String("name"), e.Number("value"), e.Number("stddev"),
                                                e.Number("low_2.5"), e.Number("high_97.5"), e.Int("replicates")});
    }
  }
  return fit;
}

// --- the validation -------------------------------------------------------------

json BandToJson(const BandRecord& b) {
  return {{"name", b.name},
          {"tau_s", Numbers(b.tau_s)},
          {"adev", Numbers(b.adev)},
          {"expected", Numbers(b.expected)},
          {"accept_low", Numbers(b.accept_low)},
          {"accept_high", Numbers(b.accept_high)},
          {"tested", b.tested},
          {"apart", b.apart},
          {"above", b.above},
          {"below", b.below}};
}

BandRecord BandOf(const AdevComparison& c) {
  BandRecord b;
  b.name = c.name;
  for (const AdevBandPoint& p : c.points) {
    b.tau_s.push_back(p.tau_s);
    b.adev.push_back(p.observed);
    b.expected.push_back(p.expected);
    // Stored in the curve's units: the accepted ratio times the model's line.
    b.accept_low.push_back(p.low * p.expected);
    b.accept_high.push_back(p.high * p.expected);
    b.tested.push_back(p.tested);
    b.apart.push_back(p.apart);
  }
  b.above = c.above;
  b.below = c.below;
  return b;
}

BandRecord ReadBand(const In& j) {
  BandRecord b;
  b.name = j.String("name");
  b.tau_s = j.Numbers("tau_s");
  b.adev = j.Numbers("adev");
  b.expected = j.Numbers("expected");
  b.accept_low = j.Numbers("accept_low");
  b.accept_high = j.Numbers("accept_high");
  b.tested = j.Bools("tested");
  b.apart = j.Bools("apart");
  const std::size_t n = b.tau_s.size();
  j.SameLength(b.adev.size(), n, "adev", "tau_s");
  j.SameLength(b.expected.size(), n, "expected", "tau_s");
  j.SameLength(b.accept_low.size(), n, "accept_low", "tau_s");
  j.SameLength(b.accept_high.size(), n, "accept_high", "tau_s");
  j.SameLength(b.tested.size(), n, "tested", "tau_s");
  j.SameLength(b.apart.size(), n, "apart", "tau_s");
  b.above = j.Int("above");
  b.below = j.Int("below");
  return b;
}

json TruthToJson(const TruthRecord& t) {
  json out = {{"bias_rmse", Finite(t.bias_rmse)}, {"predicted_rms", Finite(t.predicted_rms)}};
  if (t.nees_mean) {
    out["nees_mean"] = Finite(*t.nees_mean);
    out["nees_low"] = Finite(t.nees_low.value_or(kNaN));
    out["nees_high"] = Finite(t.nees_high.value_or(kNaN));
    out["effective_samples"] = Finite(t.effective_samples.value_or(kNaN));
  }
  return out;
}

TruthRecord ReadTruth(const In& j) {
  TruthRecord t{j.Number("bias_rmse"), j.Number("predicted_rms"), {}, {}, {}, {}};
  if (j.value().contains("nees_mean")) {
    t.nees_mean = j.Number("nees_mean");
    t.nees_low = j.Number("nees_low");
    t.nees_high = j.Number("nees_high");
    t.effective_samples = j.Number("effective_samples");
  }
  return t;
}

constexpr const char* kLevelsRule =
    "a true model fails a record with probability at most family_wise_level (Bonferroni over "
    "every tau, lag and statistic); a deviation smaller than its floor never fails";

ValidationRecord ReadValidation(const In& v) {
  ValidationRecord r;
  r.verdict = v.String("verdict");
  r.reasons = v.Strings("reasons");
  if (r.verdict == "not validated") return r;
  if (r.verdict != "pass" && r.verdict != "fail") v.At("verdict").Fail("expected pass, fail or not validated");
  r.validated = true;
  r.notes = v.Strings("notes");
  r.judged_from_tau_s = v.Number("judged_from_tau_s");
  if (v.value().contains("expected_nis")) r.expected_nis = v.Number("expected_nis");
  r.nis_mean = v.Number("nis_mean");
  r.nis_low = v.Number("nis_low");
  r.nis_high = v.Number("nis_high");
  r.nis_confidence = v.Number("nis_confidence");
  {
    const In accept = v.At("nis_accept");
    if (accept.Size() != 2) accept.Fail("expected [low, high]");
    r.nis_accept_low = accept.Element(0).AsNumber();
    r.nis_accept_high = accept.Element(1).AsNumber();
  }
  r.tests = v.Int("tests");
  const In levels = v.Object("levels");
  r.family_wise_level = levels.Number("family_wise_level");
  r.nis_floor = levels.Number("nis_floor");
  r.adev_floor = levels.Number("adev_floor");
  r.autocorrelation_floor = levels.Number("autocorrelation_floor");
  r.test_level = v.Number("test_level");
  const In steady = v.Object("steady_state");
  r.bias_gain = steady.Number("bias_gain");
  r.innovation_variance = steady.Number("innovation_variance");
  r.time_constant_s = steady.Number("time_constant_s");
  {
    const In after = v.At("allan_after");
    auto curve = AllanCurveFromJson(after.value(), after.path(), CurveUse::kAsWritten);
    if (!curve) after.Fail(curve.error().message);
    r.allan_after = std::move(*curve);
  }
  r.corrected_band = ReadBand(v.Object("corrected_band"));
  r.innovation_band = ReadBand(v.Object("innovation_band"));
  const In w = v.Object("whiteness");
  r.whiteness.lags = w.Integers("lags");
  r.whiteness.autocorrelation = w.Numbers("autocorrelation");
  w.SameLength(r.whiteness.autocorrelation.size(), r.whiteness.lags.size(), "autocorrelation", "lags");
  r.whiteness.bound = w.Number("bound");
  r.whiteness.limit = w.Number("limit");
  r.whiteness.expected_lag1 = w.Number("expected_lag1");
  r.whiteness.outside = w.Int("outside");
  r.whiteness.ljung_box = w.Number("ljung_box");
  r.whiteness.ljung_box_lags = w.Int("ljung_box_lags");
  r.whiteness.ljung_box_p_value = w.Number("ljung_box_p_value");
  if (v.Has("truth")) r.truth = ReadTruth(v.Object("truth"));
  if (v.Has("smoother_truth")) r.smoother_truth = ReadTruth(v.Object("smoother_truth"));
  const In bias = v.Object("final_bias");
  r.final_bias = bias.Number("value");
  r.final_bias_std = bias.Number("std");
  if (v.Has("bias_instability_approximation")) {
    const In f = v.Object("bias_instability_approximation");
    r.bias_instability_approximation =
        FlickerRecord{f.Integer("gm_terms"), f.Number("tau_min_s"), f.Number("tau_max_s"),
                      f.Number("worst_relative_error"), f.Number("worst_error_tau_s")};
  }
  return r;
}

// --- spec, channels, the whole ----------------------------------------------------

SpecVerdict ReadSpecVerdict(const In& j) {
  const std::string v = j.String("verdict");
  for (SpecVerdict s : {SpecVerdict::kPass, SpecVerdict::kFail, SpecVerdict::kInconclusive})
    if (v == SpecVerdictName(s)) return s;
  j.At("verdict").Fail("expected pass, fail or inconclusive");
}

std::vector<SpecCheck> ReadSpecChecks(const In& j, const std::string& channel) {
  std::vector<SpecCheck> out;
  for (std::size_t i = 0; i < j.Size(); ++i) {
    const In c = j.Element(i);
    SpecCheck s;
    s.channel = channel;
    s.key = c.String("figure");
    s.unit = c.String("unit");
    s.limit = c.Number("max");
    if (c.Has("value")) s.value = c.Number("value");
    s.low = c.Number("low");
    s.high = c.Number("high");
    s.basis = c.String("basis");
    s.verdict = ReadSpecVerdict(c);
    out.push_back(std::move(s));
  }
  return out;
}

json DriftToJson(const DriftRecord& d) {
  json consumers = json::array();
  for (const auto& [name, sigma] : d.consumers) consumers.push_back({{"name", name}, {"sigma", Numbers(sigma)}});
  return {
      {"quantity", d.quantity},  {"units", d.units},       {"order", d.order},      {"horizon_s", Numbers(d.horizon_s)},
      {"full", Numbers(d.full)}, {"consumers", consumers}, {"left_out", d.left_out}};
}

DriftRecord ReadDrift(const In& j) {
  DriftRecord d;
  d.quantity = j.String("quantity");
  d.units = j.String("units");
  d.order = j.Int("order");
  if (d.order != 1 && d.order != 2) j.At("order").Fail("expected 1 or 2");
  d.horizon_s = j.Numbers("horizon_s");
  d.full = j.Numbers("full");
  j.SameLength(d.full.size(), d.horizon_s.size(), "full", "horizon_s");
  const In consumers = j.At("consumers");
  for (std::size_t i = 0; i < consumers.Size(); ++i) {
    const In c = consumers.Element(i);
    std::vector<double> sigma = c.Numbers("sigma");
    c.SameLength(sigma.size(), d.horizon_s.size(), "sigma", "horizon_s");
    d.consumers.emplace_back(c.String("name"), std::move(sigma));
  }
  d.left_out = j.Strings("left_out");
  return d;
}

json InflationToJson(const InflationRecord& r) {
  return {{"consumer", r.consumer},         {"factor", r.factor},
          {"reasoning", r.reasoning},       {"horizon_from_s", r.horizon_from_s},
          {"horizon_to_s", r.horizon_to_s}, {"confidence", r.confidence}};
}

InflationRecord ReadInflation(const In& j) {
  InflationRecord r;
  r.consumer = j.String("consumer");
  r.factor = j.Number("factor");
  if (!(r.factor >= 1.0) || !std::isfinite(r.factor)) j.At("factor").Fail("expected a finite number >= 1");
  r.reasoning = j.String("reasoning");
  r.horizon_from_s = j.Number("horizon_from_s");
  r.horizon_to_s = j.Number("horizon_to_s");
  r.confidence = j.Number("confidence");
  return r;
}

json ChannelToJson(const ChannelRecord& c) {
  json out = ChannelAnalysisToJson(c.analysis);
  if (c.fit) {
    const json fj = FitResultToJson(*c.fit, c.analysis.mean, c.analysis.units);
    for (const char* key : {"noise_model", "fit", "classical"}) out[key] = fj[key];
  }
  if (c.validation) out["validation"] = ValidationRecordToJson(*c.validation);
  if (c.spec) out["spec"] = SpecChecksToJson(*c.spec);
  if (c.timings)
    out["timings_s"] = {
        {"analysis", c.timings->analysis}, {"fit", c.timings->fit}, {"validation", c.timings->validation}};
  if (!c.drift.empty()) {
    json drift = json::array();
    for (const DriftRecord& d : c.drift) drift.push_back(DriftToJson(d));
    out["drift"] = drift;
  }
  if (!c.inflation.empty()) {
    json inflation = json::array();
    for (const InflationRecord& r : c.inflation) inflation.push_back(InflationToJson(r));
    out["inflation"] = inflation;
  }
  return out;
}

ChannelRecord ReadChannel(const In& c) {
  ChannelRecord r;
  if (!c.value().is_object()) c.Fail("expected an object");
  (void)c.String("name");
  (void)c.String("units");
  auto analysis = ChannelAnalysisFromJson(c.value(), c.path(), CurveUse::kAsWritten);
  if (!analysis) c.Fail(analysis.error().message);
  r.analysis = std::move(*analysis);
  r.line_search = c.Has("fft_lines");
  if (c.Has("noise_model")) {
    r.fit = ReadFit(c);
    // One value per tau of the fitted curve, or none (what a schema cannot say).
    const std::size_t taus = r.analysis.allan[0].tau_s.size();
    const FitQuality& q = r.fit->quality;
    for (auto [key, size] : {std::pair{"model_adev", q.model_adev.size()}, std::pair{"quality.ratio", q.ratio.size()}})
      if (size != 0 && size != taus) c.At("fit").Fail(fmt::format("{} has {} values, allan.tau_s {}", key, size, taus));
  }
  if (c.Has("validation")) r.validation = ReadValidation(c.Object("validation"));
  if (c.Has("spec")) r.spec = ReadSpecChecks(c.At("spec"), r.analysis.name);
  if (c.Has("timings_s")) {
    const In t = c.Object("timings_s");
    r.timings = ChannelTimings{t.Number("analysis"), t.Number("fit"), t.Number("validation")};
  }
  if (c.Has("drift")) {
    const In drift = c.At("drift");
    for (std::size_t i = 0; i < drift.Size(); ++i) r.drift.push_back(ReadDrift(drift.Element(i)));
  }
  if (c.Has("inflation")) {
    const In inflation = c.At("inflation");
    for (std::size_t i = 0; i < inflation.Size(); ++i) r.inflation.push_back(ReadInflation(inflation.Element(i)));
  }
  return r;
}

json SignalToJson(const SignalInfo& s) {
  json js = {{"path", s.path},
             {"shape", s.shape},
             {"type", s.element_type},
             {"units", s.units},
             {"axes", s.axes},
             {"samples", s.samples},
             {"sample_rate_hz", s.sample_rate_hz},
             {"rate_source", s.rate_source},
             {"storage", s.storage}};
  if (s.measured_rate_hz > 0.0) js["measured_sample_rate_hz"] = s.measured_rate_hz;
  if (!s.rate_note.empty()) js["rate_note"] = s.rate_note;
  if (s.time.present)
    js["time"] = {{"path", s.time.path},
                  {"nominal_period_s", s.time.nominal_period_s},
                  {"mean_period_s", s.time.mean_period_s},
                  {"jitter_rms_s", s.time.jitter_rms_s},
                  {"gaps", s.time.gaps},
                  {"duplicates", s.time.duplicates},
                  {"out_of_order", s.time.out_of_order}};
  return js;
}

SignalInfo ReadSignal(const In& j) {
  SignalInfo s;
  s.path = j.String("path");
  s.name = s.path.substr(s.path.rfind('/') + 1);
  for (long long d : j.Integers("shape")) {
    if (d < 0) j.At("shape").Fail("expected sizes >= 0");
    s.shape.push_back(static_cast<std::uint64_t>(d));
  }
  s.element_type = j.String("type");
  s.units = j.String("units");
  s.axes = j.Strings("axes");
  s.samples = j.Integer("samples");
  s.sample_rate_hz = j.Number("sample_rate_hz");
  s.rate_source = j.String("rate_source");
  if (j.Has("measured_sample_rate_hz")) s.measured_rate_hz = j.Number("measured_sample_rate_hz");
  if (j.Has("rate_note")) s.rate_note = j.String("rate_note");
  s.storage = j.String("storage");
  if (j.Has("time")) {
    const In t = j.Object("time");
    s.time.present = true;
    s.time.path = t.String("path");
    s.time.nominal_period_s = t.Number("nominal_period_s");
    if (t.Has("mean_period_s")) s.time.mean_period_s = t.Number("mean_period_s");
    s.time.jitter_rms_s = t.Number("jitter_rms_s");
    s.time.gaps = t.Integer("gaps");
    s.time.duplicates = t.Integer("duplicates");
    s.time.out_of_order = t.Integer("out_of_order");
  }
  return s;
}

json ProvenanceToJson(const ProvenanceRecord& p, const std::vector<ChannelRecord>& channels) {
  json timings = json::object();
  if (p.demo_simulation_s) timings["demo_simulation"] = *p.demo_simulation_s;
  for (const ChannelRecord& c : channels)
    if (c.timings)
      timings["channels"][c.analysis.name] = {
          {"analysis", c.timings->analysis}, {"fit", c.timings->fit}, {"validation", c.timings->validation}};
  timings["total_before_report"] = p.total_before_report_s;
  json streamed = nullptr;
  if (p.streamed)
    streamed = {{"block_samples", p.streamed->block_samples},
                {"exact_oadev_up_to_m", p.streamed->exact_oadev_up_to_m},
                {"stride_above", p.streamed->stride_above},
                {"head_samples", p.streamed->head_samples}};
  return {{"command_line", p.command_line},
          {"options",
           {{"analysis", p.analysis_options},
            {"model", p.model},
            {"max_gm", p.max_gm},
            {"bootstrap", p.bootstrap},
            {"fit", p.fit_options},
            {"jobs", p.jobs},
            {"max_memory_gb", p.max_memory_gb},
            {"channels_at_once", p.channels_at_once},
            {"streamed", streamed},
            {"threads_per_channel", p.threads_per_channel},
            {"smoother", p.smoother}}},
          {"timings_s", timings}};
}

ProvenanceRecord ReadProvenance(const In& j) {
  ProvenanceRecord p;
  p.command_line = j.String("command_line");
  const In o = j.Object("options");
  p.analysis_options = o.At("analysis").value();
  p.fit_options = o.At("fit").value();
  p.model = o.String("model");
  p.max_gm = o.Int("max_gm");
  p.bootstrap = o.Int("bootstrap");
  p.jobs = o.Int("jobs");
  p.max_memory_gb = o.Number("max_memory_gb");
  p.channels_at_once = o.Int("channels_at_once");
  if (o.Has("streamed")) {
    const In s = o.Object("streamed");
    p.streamed = StreamedRecord{s.Integer("block_samples"), s.Integer("exact_oadev_up_to_m"), s.Integer("stride_above"),
                                s.Integer("head_samples")};
  }
  p.threads_per_channel = o.Int("threads_per_channel");
  p.smoother = o.Bool("smoother");
  const In t = j.Object("timings_s");
  if (t.Has("demo_simulation")) p.demo_simulation_s = t.Number("demo_simulation");
  p.total_before_report_s = t.Number("total_before_report");
  return p;
}

RunResult ReadRoot(const In& root) {
  if (!root.value().is_object()) root.Fail("expected a JSON object");
  RunResult r;
  const In tool = root.Object("tool");
  r.tool.name = tool.String("name");
  r.tool.version = tool.String("version");
  const In rec = root.Object("recording");
  r.recording.path = rec.String("path");
  if (rec.Has("size_bytes")) {
    const long long size = rec.Integer("size_bytes");
    if (size < 0) rec.At("size_bytes").Fail("expected >= 0");
    r.recording.size_bytes = static_cast<std::uint64_t>(size);
  }
  if (rec.Has("sample_rate_hz")) r.recording.sample_rate_hz = rec.Number("sample_rate_hz");
  if (rec.Has("samples")) r.recording.samples = rec.Integer("samples");
  if (rec.Has("sha256")) r.recording.sha256 = rec.String("sha256");
  if (rec.Has("signals")) {
    const In signals = rec.At("signals");
    for (std::size_t i = 0; i < signals.Size(); ++i) r.recording.signals.push_back(ReadSignal(signals.Element(i)));
  }
  const In channels = root.At("channels");
  for (std::size_t i = 0; i < channels.Size(); ++i) r.channels.push_back(ReadChannel(channels.Element(i)));
  if (root.Has("exports")) {
    const In e = root.Object("exports");
    r.exports.emplace();
    for (const auto& [name, text] : e.value().items()) {
      if (!text.is_string()) e.At(name.c_str()).Fail("expected a string");
      r.exports->emplace_back(name, text.get<std::string>());
    }
  }
  if (root.Has("spec")) {
    const In s = root.Object("spec");
    r.spec =
        SpecSummaryRecord{s.String("path"), s.Number("confidence"), s.String("verdict"), s.Strings("signals_missing")};
  }
  if (root.Has("provenance")) r.provenance = ReadProvenance(root.Object("provenance"));
  return r;
}

}  // namespace

double RecordingRecord::duration_s() const {
  return sample_rate_hz > 0 ? static_cast<double>(samples) / sample_rate_hz : 0.0;
}

RecordingRecord RecordingRecordOf(const RecordingInfo& recording) {
  RecordingRecord r;
  r.path = recording.path;
  r.size_bytes = recording.file_size_bytes;
  if (!recording.signals.empty()) {
    r.sample_rate_hz = recording.signals[0].sample_rate_hz;
    r.samples = recording.signals[0].samples;
  }
  r.signals = recording.signals;
  return r;
}

ValidationRecord NotValidated(std::string reason) {
  ValidationRecord r;
  r.verdict = "not validated";
  r.reasons = {std::move(reason)};
  return r;
}

ValidationRecord ValidationRecordOf(const ChannelValidation& v) {
  const ValidationResult& r = v.result;
  ValidationRecord out;
  out.verdict = r.pass ? "pass" : "fail";
  out.validated = true;
  out.reasons = r.reasons;
  out.notes = r.notes;
  out.judged_from_tau_s = r.judged_from_tau_s;
  if (r.judged_from_tau_s > 0.0) out.expected_nis = r.expected_nis;
  out.nis_mean = r.nis.mean;
  out.nis_low = r.nis.interval.lower;
  out.nis_high = r.nis.interval.upper;
  out.nis_confidence = r.nis.interval.confidence;
  out.nis_accept_low = r.nis_accept_low;
  out.nis_accept_high = r.nis_accept_high;
  out.tests = r.tests;
  out.family_wise_level = r.options.family_wise_level;
  out.nis_floor = r.options.nis_floor;
  out.adev_floor = r.options.adev_floor;
  out.autocorrelation_floor = r.options.autocorrelation_floor;
  out.test_level = r.test_level;
  out.bias_gain = r.steady_state.bias_gain;
  out.innovation_variance = r.steady_state.s;
  out.time_constant_s = r.steady_state.time_constant_s;
  out.allan_after = v.corrected_adev;
  out.corrected_band = BandOf(r.corrected_adev);
  out.innovation_band = BandOf(r.innovation_adev);
  const WhitenessResult& w = r.whiteness;
  out.whiteness =
      WhitenessRecord{w.lags,    w.autocorrelation, w.bound,          r.autocorrelation_limit, r.expected_lag1,
                      w.outside, w.ljung_box,       w.ljung_box_lags, w.ljung_box_p_value};
  if (r.truth)
    out.truth = TruthRecord{r.truth->bias_rmse,      r.truth->predicted_rms,  r.truth->nees_mean,
                            r.truth->interval.lower, r.truth->interval.upper, r.truth->effective_samples};
  if (v.smoothed_truth)
    out.smoother_truth = TruthRecord{v.smoothed_truth->bias_rmse, v.smoothed_truth->predicted_rms, {}, {}, {}, {}};
  out.final_bias = v.final_bias;
  out.final_bias_std = v.final_bias_std;
  if (v.model.flicker)
    out.bias_instability_approximation = FlickerRecord{
        static_cast<long long>(v.model.flicker->sigma.size()), v.model.flicker->tau_min_s, v.model.flicker->tau_max_s,
        v.model.flicker->worst_relative_error, v.model.flicker->worst_error_tau_s};
  return out;
}

json ValidationRecordToJson(const ValidationRecord& r) {
  json out;
  out["verdict"] = r.verdict;
  out["reasons"] = r.reasons;
  if (!r.validated) return out;
  out["notes"] = r.notes;
  out["judged_from_tau_s"] = r.judged_from_tau_s;
  if (r.expected_nis) out["expected_nis"] = Finite(*r.expected_nis);
  out["nis_mean"] = Finite(r.nis_mean);
  out["nis_low"] = Finite(r.nis_low);
  out["nis_high"] = Finite(r.nis_high);
  out["nis_confidence"] = r.nis_confidence;
  out["nis_accept"] = {Finite(r.nis_accept_low), Finite(r.nis_accept_high)};
  out["tests"] = r.tests;
  // The verdict's levels and practical floors (docs/results.md: stated in the results).
  out["levels"] = {{"family_wise_level", r.family_wise_level},
                   {"nis_floor", r.nis_floor},
                   {"adev_floor", r.adev_floor},
                   {"autocorrelation_floor", r.autocorrelation_floor},
                   {"rule", kLevelsRule}};
  out["test_level"] = Finite(r.test_level);
  out["steady_state"] = {{"bias_gain", Finite(r.bias_gain)},
                         {"innovation_variance", Finite(r.innovation_variance)},
                         {"time_constant_s", Finite(r.time_constant_s)}};
  out["allan_after"] = AllanCurveToJson(r.allan_after);
  // The white line the corrected signal should follow: the band's expected values.
  out["predicted_white"] = {{"tau_s", Numbers(r.corrected_band.tau_s)}, {"adev", Numbers(r.corrected_band.expected)}};
  out["corrected_band"] = BandToJson(r.corrected_band);
  out["innovation_band"] = BandToJson(r.innovation_band);
  const WhitenessRecord& w = r.whiteness;
  out["whiteness"] = {{"lags", w.lags},
                      {"autocorrelation", Numbers(w.autocorrelation)},
                      {"bound", Finite(w.bound)},
                      {"limit", Finite(w.limit)},
                      {"expected_lag1", Finite(w.expected_lag1)},
                      {"outside", w.outside},
                      {"ljung_box", Finite(w.ljung_box)},
                      {"ljung_box_lags", w.ljung_box_lags},
                      {"ljung_box_p_value", Finite(w.ljung_box_p_value)}};
  if (r.truth) out["truth"] = TruthToJson(*r.truth);
  if (r.smoother_truth) out["smoother_truth"] = TruthToJson(*r.smoother_truth);
  out["final_bias"] = {{"value", Finite(r.final_bias)}, {"std", Finite(r.final_bias_std)}};
  if (const auto& f = r.bias_instability_approximation)
    out["bias_instability_approximation"] = {{"gm_terms", f->gm_terms},
                                             {"tau_min_s", f->tau_min_s},
                                             {"tau_max_s", f->tau_max_s},
                                             {"worst_relative_error", Finite(f->worst_relative_error)},
                                             {"worst_error_tau_s", Finite(f->worst_error_tau_s)}};
  return out;
}

json SpecChecksToJson(const std::vector<SpecCheck>& checks) {
  json out = json::array();
  for (const SpecCheck& c : checks) {
    json j = {{"figure", c.key},
              {"unit", c.unit},
              {"max", c.limit},
              {"low", c.low},
              {"high", c.high},
              {"basis", c.basis},
              {"verdict", SpecVerdictName(c.verdict)}};
    j["value"] = c.value ? json(*c.value) : json(nullptr);
    out.push_back(j);
  }
  return out;
}

json RunResultToJson(const RunResult& r) {
  json out;
  out["tool"] = {{"name", r.tool.name}, {"version", r.tool.version}};
  const RecordingRecord& rec = r.recording;
  out["recording"] = {{"path", rec.path},
                      {"size_bytes", rec.size_bytes},
                      {"sample_rate_hz", rec.sample_rate_hz},
                      {"samples", rec.samples},
                      {"duration_s", rec.duration_s()}};
  if (rec.sha256) out["recording"]["sha256"] = *rec.sha256;
  json signals = json::array();
  for (const SignalInfo& s : rec.signals) signals.push_back(SignalToJson(s));
  out["recording"]["signals"] = signals;
  out["channels"] = json::array();
  for (const ChannelRecord& c : r.channels) out["channels"].push_back(ChannelToJson(c));
  if (r.exports) {
    out["exports"] = json::object();
    for (const auto& [name, text] : *r.exports) out["exports"][name] = text;
  }
  if (r.spec)
    out["spec"] = {{"path", r.spec->path},
                   {"confidence", r.spec->confidence},
                   {"verdict", r.spec->verdict},
                   {"signals_missing", r.spec->signals_missing}};
  if (r.provenance) out["provenance"] = ProvenanceToJson(*r.provenance, r.channels);
  return out;
}

std::string RunResultText(const RunResult& result) { return RunResultToJson(result).dump(1) + "\n"; }

Expected<RunResult> RunResultFromJson(const json& j, const std::string& source) {
  try {
    return ReadRoot(In(j, ""));
  } catch (const ReadFailure& f) {
    // A section reader's own error already names its path.
    if (f.what.starts_with(f.path) && !f.path.empty()) return InputError(source + ": " + f.what);
    return InputError(source + ": " + (f.path.empty() ? "" : f.path + ": ") + f.what);
  } catch (const json::exception& e) {
    return InputError(source + ": " + Clip(e.what(), 100));
  }
}

Expected<RunResult> ParseRunResult(std::string_view text, const std::string& source) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    return InputError(source + ": not valid JSON: " + Clip(e.what(), 100));
  }
  return RunResultFromJson(j, source);
}

Expected<RunResult> ReadRunResult(const std::filesystem::path& path) {
  auto text = ReadTextFile(path, kMaxResultTextBytes, "results file");
  if (!text) return std::unexpected(text.error());
  return ParseRunResult(*text, path.string());
}

Status WriteRunResult(const std::filesystem::path& path, const RunResult& result) {
  return WriteFileAtomically(path.string(), RunResultText(result));
}

}  // namespace sn
