// sensornoise export params.yaml --format kalibr|openvins|vins|px4|px4-qgc|ardupilot|gtsam|gazebo|sdf|json [-o FILE]
//
// Filter parameters for other tools from a fitted (or hand-edited) model; each
// file states its conventions (exports/filter_export.h). Without -o the
// text goes to stdout. Values outside a consumer's documented range are
// warned about on stderr, and with --strict refused (exit 3); a channel whose
// model failed its own check in the run (params.yaml's validation block) puts a
// WARNING line into the file and on stderr, and with --strict exits 5.
// --inflate auto|none|X scales the noise density and random walk
// (exports/inflation.h); every file states the principled factor either way.
#include <cstdio>

#include "cli/command.h"
#include "cli/flag_checks.h"
#include "exports/filter_export.h"
#include "lib/atomic_file.h"
#include "lib/message_text.h"
#include "lib/units.h"
#include "workbench/params_yaml.h"
#include "workbench/tool_version.h"

namespace sn::cli {
namespace {

struct ExportCommandOptions {
  std::string params;
  std::string format;
  std::string output;
  std::string axis_policy = "worst";
  std::optional<double> filter_rate_hz;
  std::optional<double> rate_hz;
  std::string rostopic = "/imu0";
  std::string accel_from, gyro_from;
  std::string rotors_fork = "upstream";
  std::string link_name;
  std::optional<std::string> robot_namespace;
  std::string inflate = "none";
  std::string horizon = "1:600";
  double inflation_confidence = 0.95;
  bool strict = false;
  bool force = false;
};

bool IsKind(const ChannelModel& c, Quantity q) { return ClassifyUnits(c.units).quantity == q; }

// The channels of one sensor kind from a second params file, for a model that
// lacks them (a gyro-only record exported for Kalibr, which needs both).
Status AddChannelsFrom(const std::string& path, Quantity kind, const char* flag, std::vector<ExportChannel>& out) {
  for (const ExportChannel& c : out)
    if (ClassifyUnits(c.units).quantity == kind)
      return UsageError(std::string(flag) + ": the model already has " +
                        (kind == Quantity::kAngularRate ? "gyroscope" : "accelerometer") + " channels");
  auto file = ReadModelFile(path);
  if (!file) return std::unexpected(file.error());
  std::size_t added = 0;
  for (const ChannelModel& c : file->channels)
    if (IsKind(c, kind)) {
      out.push_back({c.name, c.units, c.model, c.alternatives});
      ++added;
    }
  if (added == 0)
    return InputError(
        EscapeControl(path) + " (" + flag + "): no " +
        (kind == Quantity::kAngularRate ? "gyroscope (rad/s, deg/s, ...)" : "accelerometer (m/s^2, g, ...)") +
        " channel");
  return {};
}

Status Run(const ExportCommandOptions& o) {
  auto format = ParseExportFormat(o.format);
  if (!format) return std::unexpected(format.error());
  auto policy = ParseAxisPolicy(o.axis_policy);
  if (!policy) return UsageError("--axis-policy: " + policy.error().message);
  auto fork = ParseRotorsFork(o.rotors_fork);
  if (!fork) return std::unexpected(fork.error());
  if (!o.output.empty())
    if (auto ok = CheckOutputPath(o.output, o.force, {o.params, o.accel_from, o.gyro_from}); !ok) return ok;
  auto file = ReadModelFile(o.params);
  if (!file) return std::unexpected(file.error());
  const double rate = o.rate_hz.value_or(file->sample_rate_hz.value_or(0.0));
  if (!(rate > 0.0)) return InputError(o.params + ": no recording.sample_rate_hz; give --rate");
  std::vector<std::string> failures;
  std::vector<ExportChannel> channels = ExportChannelsOf(*file, failures);
  if (!o.accel_from.empty())
    if (auto ok = AddChannelsFrom(o.accel_from, Quantity::kAcceleration, "--accel-from", channels); !ok) return ok;
  if (!o.gyro_from.empty())
    if (auto ok = AddChannelsFrom(o.gyro_from, Quantity::kAngularRate, "--gyro-from", channels); !ok) return ok;
  ExportOptions options;
  options.sample_rate_hz = rate;
  options.filter_rate_hz = o.filter_rate_hz;
  options.axis_policy = *policy;
  options.rostopic = o.rostopic;
  options.rotors_fork = *fork;
  options.link_name = o.link_name;
  options.robot_namespace = o.robot_namespace;
  options.source = o.params;
  options.tool_version = ToolVersion();
  options.model_check_failures = failures;
  if (auto ok = ParseInflation(o.inflate, options); !ok) return ok;
  if (auto ok = ParseHorizon(o.horizon, options.inflation); !ok) return ok;
  options.inflation.confidence = o.inflation_confidence;
  // The flags were checked when parsed and the file's rate when read: what
  // fails here keeps its own code.
  if (auto ok = options.Validate(); !ok) return std::unexpected(ok.error().WithContext(o.params));
  auto doc = RenderFilterExport(*format, channels, options);
  if (!doc) return std::unexpected(doc.error().WithContext(o.params));
  // --strict: a model that fails its own check is a verdict (exit 5), a value
  // outside the consumer's range an input problem (exit 3).
  if (o.strict && !options.model_check_failures.empty())
    return std::unexpected(Error{ErrorCode::kVerdictFail, o.params + ": " + doc->warnings.back() + " (--strict)"});
  if (o.strict && !doc->warnings.empty()) return InputError(o.params + ": " + doc->warnings.front() + " (--strict)");
  for (const std::string& w : doc->warnings) std::fprintf(stderr, "warning: %s\n", EscapeControl(w).c_str());
  if (o.output.empty()) {
    std::fwrite(doc->text.data(), 1, doc->text.size(), stdout);
    std::fflush(stdout);
    return {};
  }
  return WriteFileAtomically(o.output, doc->text, o.force ? Replace::kYes : Replace::kNo);
}

}  // namespace

void RegisterExportCommand(CLI::App& root, std::vector<Command>& commands, const CommonFlags&) {
  auto options = std::make_shared<ExportCommandOptions>();
  CLI::App* app = root.add_subcommand(
      "export",
      "filter parameters for Kalibr, OpenVINS, VINS, PX4 EKF2, ArduPilot EKF3, GTSAM, Gazebo (RotorS, SDF), JSON");
  app->add_option("params", options->params, "params.yaml")->required();
  app->add_option("--format", options->format,
                  "kalibr, openvins, vins (VINS-Mono/Fusion), px4, px4-qgc (QGroundControl file), ardupilot, gtsam "
                  "(IMUKittiExampleGPS's metadata file), gazebo (RotorS plugin), sdf or json")
      ->required();
  app->add_option("-o,--output", options->output, "output file (default: stdout)");
  app->add_option("--axis-policy", options->axis_policy, "one value per sensor: worst or mean axis (per-axis in json)")
      ->capture_default_str();
  app->add_option("--filter-rate", options->filter_rate_hz,
                  "EKF prediction rate [Hz] for px4/ardupilot/json (default: px4 100, ardupilot 1/0.012 s = 83.3)")
      ->check(FiniteNumber(FlagBound::kPositive));
  app->add_option("--rate", options->rate_hz, "IMU sample rate [Hz] when params.yaml has none")
      ->check(FiniteNumber(FlagBound::kPositive));
  app->add_option("--rostopic", options->rostopic, "kalibr/openvins: the IMU topic")->capture_default_str();
  app->add_option("--accel-from", options->accel_from,
                  "params.yaml whose accelerometer channels complete a gyro-only model");
  app->add_option("--gyro-from", options->gyro_from,
                  "params.yaml whose gyroscope channels complete an accel-only model");
  app->add_option("--rotors-fork", options->rotors_fork,
                  "gazebo: upstream (RotorS) or px4 (PX4-SITL_gazebo) element names")
      ->capture_default_str();
  app->add_option("--link-name", options->link_name, "gazebo: the IMU's link (else a placeholder to fill in)");
  app->add_option("--robot-namespace", options->robot_namespace, "gazebo: the robot namespace (else a placeholder)");
  app->add_option("--inflate", options->inflate,
                  "auto: multiply the noise density and random walk by each channel's principled factor (the "
                  "smallest whose predicted drift bounds the fitted model and its alternatives; docs/robotics.md); "
                  "a number: by that; none: the sensor's own values. Every file states the principled factor")
      ->capture_default_str();
  app->add_option("--horizon", options->horizon,
                  "FROM:TO seconds: the horizons the principled factor covers (how long the filter runs on the IMU "
                  "alone between corrections)")
      ->capture_default_str();
  app->add_option("--inflation-confidence", options->inflation_confidence,
                  "one-sided level of the fit-uncertainty bound the principled factor covers, in (0.5, 1)")
      ->capture_default_str()
      ->check(CLI::Range(0.5, 1.0));
  app->add_flag("--strict", options->strict,
                "a value outside the consumer's documented range is an error (exit 3); a model that failed its own "
                "check in the run (params.yaml validation: fail) exits 5");
  app->add_flag("--force", options->force, "replace an existing output file");
  commands.push_back({app, [options] { return Run(*options); }});
}

}  // namespace sn::cli
