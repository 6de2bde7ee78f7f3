// sensornoise plan [PARAMS.yaml] [--arw ..] [--bias-instability ..] [--rrw ..]
//   [--rate HZ] [--duration 3h | --precision K=10%,T=30%] [--json]:
// the record length each parameter needs, or the precision a record of a given
// length reaches (workbench/record_plan.h; docs/commands.md, "How long to record").
#include <cstdio>
#include <memory>
#include <string>

#include "cli/command.h"
#include "cli/flag_checks.h"
#include "lib/message_text.h"
#include "lib/units.h"
#include "workbench/record_plan.h"

namespace sn::cli {
namespace {

struct PlanFlags {
  std::string params;
  DatasheetFigures figures;
  std::optional<double> rate_hz;
  std::string duration;
  std::string precision;
  bool json = false;
};

// "3h", "90 min", "2d", "3600" (seconds): a length in seconds.
Expected<double> ParseLength(const std::string& text) {
  const std::optional<NumberWithUnit> q = SplitNumberAndUnit(text);
  double scale = 0.0;
  if (q && (q->unit.empty() || q->unit == "s"))
    scale = 1.0;
  else if (q && q->unit == "min")
    scale = 60.0;
  else if (q && q->unit == "h")
    scale = 3600.0;
  else if (q && q->unit == "d")
    scale = 86400.0;
  if (scale == 0.0 || !(q->value > 0.0))
    return UsageError("--duration: " + Quote(Clip(text, 40)) + " is not a length > 0 (s, min, h or d)");
  return q->value * scale;
}

Status Run(const PlanFlags& f) {
  PlanOptions options;
  if (!f.duration.empty()) {
    auto d = ParseLength(f.duration);
    if (!d) return std::unexpected(d.error());
    options.duration_s = *d;
  }
  if (!f.precision.empty()) {
    auto t = ParsePrecisionTargets(f.precision);
    if (!t) return std::unexpected(t.error());
    options.targets = std::move(*t);
  }
  PlanRequest request;
  request.figures = f.figures;
  request.rate_hz = f.rate_hz;
  request.options = std::move(options);
  if (!f.params.empty()) {
    auto file = ReadModelFile(f.params);
    if (!file) return std::unexpected(file.error());
    request.model = std::move(*file);
    request.model_source = f.params;
  }
  auto plans = Plan(request);
  if (!plans) return std::unexpected(plans.error());
  const std::string out = f.json ? PlanToJson(*plans).dump(2) + "\n" : PlanToText(*plans);
  std::fwrite(out.data(), 1, out.size(), stdout);
  std::fflush(stdout);
  return {};
}

}  // namespace

void RegisterPlanCommand(CLI::App& root, std::vector<Command>& commands, const CommonFlags&) {
  auto f = std::make_shared<PlanFlags>();
  CLI::App* app = root.add_subcommand(
      "plan", "record length each parameter needs, or the precision a record length reaches (Cramér-Rao bound)");
  app->add_option("params", f->params, "fitted params.yaml (or give datasheet figures)");
  app->add_option("--arw,--vrw,--noise-density", f->figures.white,
                  "white noise, a number and its unit: 0.3deg/sqrt(h)");
  app->add_option("--bias-instability", f->figures.bias_instability, "bias instability: 5deg/h");
  app->add_option("--rrw", f->figures.random_walk, "rate (or acceleration) random walk: 2deg/h/sqrt(h)");
  app->add_option("--rate", f->rate_hz, "sample rate [Hz] (default: the params.yaml's)")
      ->check(FiniteNumber(FlagBound::kPositive));
  app->add_option("--duration", f->duration, "record length: the precision each parameter reaches (3h, 90min, 2d)");
  app->add_option("--precision", f->precision, "targets: the record length each needs (K=10%,T=30%; * = all)");
  app->add_flag("--json", f->json, "machine-readable output");
  commands.push_back({app, [f] { return Run(*f); }});
}

}  // namespace sn::cli
