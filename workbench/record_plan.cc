#include "workbench/record_plan.h"

#include <cmath>
#include <cstdio>
#include <limits>

#include "fitters/cramer_rao.h"
#include "lib/message_text.h"
#include "lib/units.h"
#include "workbench/spec_screening.h"

namespace sn {
namespace {

double Nan() { return std::numeric_limits<double>::quiet_NaN(); }
nlohmann::json Finite(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

bool Matches(const std::string& wanted, const std::string& symbol) {
  return wanted == "*" || wanted == symbol || (wanted == "T" && symbol == "T1") ||
         (wanted == "sigma" && symbol == "sigma1");
}

}  // namespace

Expected<std::vector<PrecisionTarget>> ParsePrecisionTargets(const std::string& text) {
  std::vector<PrecisionTarget> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, comma - start);
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos || eq == 0)
      return UsageError("--precision: " + Quote(Clip(item, 40)) + " is not SYMBOL=PERCENT% (e.g. K=10%)");
    const std::optional<NumberWithUnit> q = SplitNumberAndUnit(item.substr(eq + 1));
    if (!q || !(q->unit.empty() || q->unit == "%") || !(q->value > 0.0))
      return UsageError("--precision: " + Quote(Clip(item, 40)) + ": the precision must be a number > 0");
    double v = q->value;
    if (q->unit == "%") v /= 100.0;
    if (v >= 1.0) return UsageError("--precision: " + Quote(Clip(item, 40)) + ": a precision below 100 % is needed");
    out.push_back(PrecisionTarget{item.substr(0, eq), v});
    start = comma + 1;
  }
  return out;
}

Expected<ChannelModel> DatasheetChannel(const DatasheetFigures& figures) {
  ChannelModel c;
  c.name = "datasheet";
  std::optional<Quantity> quantity;
  auto take = [&](const std::optional<std::string>& text, SpecFigure figure, const char* flag,
                  std::optional<Parameter> NoiseModel::*member) -> Status {
    if (!text) return {};
    auto limit = ParseDatasheetFigure(figure, *text, flag);
    if (!limit) return std::unexpected(limit.error());
    if (quantity && *quantity != limit->quantity)
      return UsageError(std::string(flag) + ": mixes a gyroscope's and an accelerometer's units");
    quantity = limit->quantity;
    c.model.*member = Parameter{limit->value * limit->to_si};
    return {};
  };
  if (auto ok = take(figures.white, SpecFigure::kWhite, "--arw", &NoiseModel::white); !ok)
    return std::unexpected(ok.error());
  if (auto ok = take(figures.bias_instability, SpecFigure::kBiasInstability, "--bias-instability",
                     &NoiseModel::bias_instability);
      !ok)
    return std::unexpected(ok.error());
  if (auto ok = take(figures.random_walk, SpecFigure::kRandomWalk, "--rrw", &NoiseModel::random_walk); !ok)
    return std::unexpected(ok.error());
  if (!quantity)
    return UsageError("plan: give a params.yaml or at least one datasheet figure (--arw, --bias-instability, --rrw)");
  c.units = *quantity == Quantity::kAcceleration ? "m/s^2" : "rad/s";
  return c;
}

Status PlanOptions::Validate() const {
  if (duration_s && (!std::isfinite(*duration_s) || !(*duration_s > 0.0))) return UsageError("--duration must be > 0");
  for (const PrecisionTarget& t : targets)
    if (!(t.relative > 0.0 && t.relative < 1.0)) return UsageError("--precision: each target must be in (0, 100 %)");
  return {};
}

Expected<ChannelPlan> PlanChannel(const ChannelModel& channel, double sample_rate_hz, const PlanOptions& options) {
  if (auto ok = options.Validate(); !ok) return std::unexpected(ok.error());
  if (!(sample_rate_hz > 0.0) || !std::isfinite(sample_rate_hz))
    return UsageError(channel.name + ": the sample rate is unknown: give --rate HZ");
  // The bounds' shape at a nominal length: every parameter's name, symbol and value.
  const long long nominal = options.duration_s ? std::llround(*options.duration_s * sample_rate_hz) : 1 << 20;
  if (nominal < 16) return UsageError("--duration is shorter than 16 samples at this rate");
  auto bounds = CramerRaoBounds(channel.model, RecordShape::Contiguous(sample_rate_hz, nominal));
  if (!bounds) return std::unexpected(bounds.error().WithContext(channel.name));
  for (const PrecisionTarget& t : options.targets) {
    bool found = false;
    for (const ParameterBound& b : bounds->parameters) found = found || Matches(t.symbol, b.symbol);
    if (!found) {
      std::string known;
      for (const ParameterBound& b : bounds->parameters) known += (known.empty() ? "" : ", ") + b.symbol;
      return UsageError(channel.name + ": --precision names " + Quote(Clip(t.symbol, 20)) +
                        ", which the model does not have (it has " + known + ")");
    }
  }
  ChannelPlan plan{channel.name, channel.units, sample_rate_hz, options.duration_s, {}};
  for (std::size_t i = 0; i < bounds->parameters.size(); ++i) {
    const ParameterBound& b = bounds->parameters[i];
    PlanRow row{b.name, b.symbol, b.value, Nan(), Nan(), false, Nan(), Nan()};
    if (options.duration_s) row.crb = b.crb, row.relative = b.relative(), row.determined = b.determined();
    if (options.targets.empty()) row.target = kAdvisedRelativeBound;
    for (const PrecisionTarget& t : options.targets)
      if (Matches(t.symbol, b.symbol)) row.target = t.relative;
    if (std::isfinite(row.target)) {
      auto length = LengthForRelativeBound(channel.model, sample_rate_hz, static_cast<int>(i), row.target);
      if (!length) return std::unexpected(length.error().WithContext(channel.name));
      row.length_s = *length;
    }
    plan.rows.push_back(std::move(row));
  }
  return plan;
}

Expected<std::vector<ChannelPlan>> Plan(const PlanRequest& r) {
  const bool datasheet = r.figures.white || r.figures.bias_instability || r.figures.random_walk;
  if (datasheet && r.model) return UsageError("plan: give a params.yaml or datasheet figures, not both");
  std::vector<ChannelModel> channels;
  std::optional<double> rate = r.rate_hz;
  if (!r.model) {
    auto c = DatasheetChannel(r.figures);
    if (!c) return std::unexpected(c.error());
    if (!rate) return UsageError("plan: datasheet figures need the sample rate (--rate HZ)");
    channels.push_back(std::move(*c));
  } else {
    if (!rate) rate = r.model->sample_rate_hz;
    if (!rate) return UsageError(r.model_source + ": has no recording.sample_rate_hz: give the rate (--rate HZ)");
    channels = r.model->channels;
  }
  std::vector<ChannelPlan> plans;
  for (const ChannelModel& c : channels) {
    if (!c.model.HasAnyNoiseTerm()) continue;
    auto p = PlanChannel(c, *rate, r.options);
    if (!p) return std::unexpected(p.error());
    plans.push_back(std::move(*p));
  }
  if (plans.empty()) return InputError(r.model_source + ": no channel has a noise term to plan with");
  return plans;
}

nlohmann::json PlanToJson(const std::vector<ChannelPlan>& plans) {
  nlohmann::json channels = nlohmann::json::array();
  for (const ChannelPlan& p : plans) {
    nlohmann::json rows = nlohmann::json::array();
    for (const PlanRow& r : p.rows) {
      nlohmann::json j{{"name", r.name}, {"symbol", r.symbol}, {"value", Finite(r.value)}};
      if (p.duration_s) j["crb"] = Finite(r.crb), j["relative"] = Finite(r.relative), j["determined"] = r.determined;
      if (std::isfinite(r.target)) j["target"] = r.target, j["length_s"] = Finite(r.length_s);
      rows.push_back(j);
    }
    nlohmann::json c{
        {"name", p.channel}, {"units", p.units}, {"sample_rate_hz", p.sample_rate_hz}, {"parameters", rows}};
    if (p.duration_s) c["duration_s"] = *p.duration_s;
    channels.push_back(c);
  }
  return {{"method", "Cramér-Rao bound, Whittle information of the differenced record (docs/theory.md)"},
          {"determined_limit", kDeterminedRelativeBound},
          {"channels", channels}};
}

std::string PlanToText(const std::vector<ChannelPlan>& plans) {
  std::string out;
  char buf[256];
  for (const ChannelPlan& p : plans) {
    std::snprintf(buf, sizeof buf, "%s [%s] at %.6g Hz", p.channel.c_str(), p.units.c_str(), p.sample_rate_hz);
    out += buf;
    if (p.duration_s) out += ", record " + FormatLength(*p.duration_s);
    out += ":\n";
    for (const PlanRow& r : p.rows) {
      std::snprintf(buf, sizeof buf, "  %-7s %-24s %12.4g", r.symbol.c_str(), r.name.c_str(), r.value);
      out += buf;
      if (p.duration_s) {
        std::snprintf(buf, sizeof buf, "   +/-%.3g %% at 1 sigma%s", 100.0 * r.relative,
                      r.determined ? "" : " (not determined)");
        out += buf;
      }
      if (std::isfinite(r.target)) {
        std::snprintf(buf, sizeof buf, "   +/-%.3g %% needs ", 100.0 * r.target);
        out += buf + (std::isfinite(r.length_s) ? FormatLength(r.length_s) : std::string("more than any record"));
      }
      out += "\n";
    }
  }
  return out;
}

}  // namespace sn
