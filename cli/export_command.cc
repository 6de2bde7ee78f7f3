// sensornoise export params.yaml --format kalibr|px4|ardupilot|gazebo|json [-o FILE]
//
// Filter parameters for other tools from a fitted (or hand-edited) model; each
// file states its conventions. Without -o the text goes to stdout.
#include <cstdio>

#include "lib/atomic_file.h"
#include "cli/command.h"
#include "cli/flag_checks.h"
#include "cli/params_yaml.h"
#include "lib/kalman/filter_export.h"

namespace sn::cli {
namespace {

struct ExportCommandOptions {
  std::string params;
  std::string format;
  std::string output;
  std::string axis_policy = "worst";
  double filter_rate_hz = 100.0;
  std::optional<double> rate_hz;
  std::string rostopic = "/imu0";
  bool force = false;
};

Status Run(const ExportCommandOptions& o) {
  auto format = ParseExportFormat(o.format);
  if (!format) return std::unexpected(format.error());
  auto policy = ParseAxisPolicy(o.axis_policy);
  if (!policy) return UsageError("--axis-policy: " + policy.error().message);
  if (!o.output.empty())
    if (auto ok = CheckOutputPath(o.output, o.force, {o.params}); !ok) return ok;
  auto file = ReadModelFile(o.params);
  if (!file) return std::unexpected(file.error());
  const double rate = o.rate_hz.value_or(file->sample_rate_hz.value_or(0.0));
  if (!(rate > 0.0)) return InputError(o.params + ": no recording.sample_rate_hz; give --rate");
  std::vector<ExportChannel> channels;
  for (const ChannelModel& c : file->channels) channels.push_back({c.name, c.units, c.model});
  ExportOptions options;
  options.sample_rate_hz = rate;
  options.filter_rate_hz = o.filter_rate_hz;
  options.axis_policy = *policy;
  options.rostopic = o.rostopic;
  options.source = o.params;
  options.tool_version = Version();
  // The flags were checked when parsed and the file's rate when read: what
  // fails here keeps its own code.
  if (auto ok = options.Validate(); !ok) return std::unexpected(ok.error().WithContext(o.params));
  auto text = RenderFilterExport(*format, channels, options);
  if (!text) return std::unexpected(text.error().WithContext(o.params));
  if (o.output.empty()) {
    std::fwrite(text->data(), 1, text->size(), stdout);
    std::fflush(stdout);
    return {};
  }
  return WriteFileAtomically(o.output, *text, o.force ? Replace::kYes : Replace::kNo);
}

}  // namespace

void RegisterExportCommand(CLI::App& root, std::vector<Command>& commands, const CommonFlags&) {
  auto options = std::make_shared<ExportCommandOptions>();
  CLI::App* app = root.add_subcommand("export", "filter parameters for Kalibr/OpenVINS, PX4 EKF2, ArduPilot EKF3, Gazebo, JSON");
  app->add_option("params", options->params, "params.yaml")->required();
  app->add_option("--format", options->format, "kalibr, px4, ardupilot, gazebo or json")->required();
  app->add_option("-o,--output", options->output, "output file (default: stdout)");
  app->add_option("--axis-policy", options->axis_policy, "one value per sensor: worst or mean axis (per-axis in json)")
      ->capture_default_str();
  app->add_option("--filter-rate", options->filter_rate_hz, "EKF prediction rate [Hz] for px4/ardupilot")
      ->check(FiniteNumber(FlagBound::kPositive))->capture_default_str();
  app->add_option("--rate", options->rate_hz, "IMU sample rate [Hz] when params.yaml has none")
      ->check(FiniteNumber(FlagBound::kPositive));
  app->add_option("--rostopic", options->rostopic, "kalibr: the IMU topic")->capture_default_str();
  app->add_flag("--force", options->force, "replace an existing output file");
  commands.push_back({app, [options] { return Run(*options); }});
}

}  // namespace sn::cli
