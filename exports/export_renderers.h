// The renderers behind RenderFilterExport (filter_export.h), one per consumer
// family, each in its own file; internal to sensornoise::kalman.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "exports/filter_export.h"
#include "lib/error.h"

namespace sn::export_render {

struct Inputs {
  const std::vector<ReducedNoise>& channels;  ///< per channel, for the mapping notes
  const ReducedNoise* gyro = nullptr;         ///< the aggregate of the gyroscope axes, or none
  const ReducedNoise* accel = nullptr;        ///< the aggregate of the accelerometer axes, or none
  const ExportOptions& options;
  double filter_rate_hz = 0.0;  ///< FilterRateFor(format, options)
};

/// "what written by sensornoise VERSION from SOURCE", a WARNING line per model
/// that fails its own check, and the axis policy, as
/// comment lines opened by `comment` (and closed by `close`).
std::string HeaderLines(const std::string& comment, const ExportOptions& options, std::string_view what,
                        const std::string& close = "");
/// The header line that states the inflation mode, horizons and confidence.
std::string InflationLine(const ExportOptions& options);
/// The warning a file carries for a channel whose model fails its own check.
std::string ModelCheckWarning(const std::string& failure);
/// How each term of each channel was mapped, as comment lines.
std::string NoteLines(const std::string& comment, const std::vector<ReducedNoise>& channels,
                      const std::string& close = "");

Expected<ExportDocument> Kalibr(const Inputs& in, bool openvins);                 // export_kalibr.cc
ExportDocument Autopilot(const Inputs& in, bool px4);                             // export_autopilot.cc
ExportDocument Px4Qgc(const Inputs& in);                                          // export_autopilot.cc
ExportDocument Vins(const Inputs& in);                                            // export_autopilot.cc
Expected<ExportDocument> Gtsam(const Inputs& in);                                 // export_gtsam.cc
ExportDocument Rotors(const Inputs& in);                                          // export_gazebo.cc
ExportDocument Sdf(const Inputs& in);                                             // export_gazebo.cc
ExportDocument Json(const Inputs& in, const std::vector<ReducedNoise>& sensors);  // export_json.cc

}  // namespace sn::export_render
