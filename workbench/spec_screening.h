// Datasheet screening (`run --spec`, `fleet --spec`): each limit of a spec file
// (docs/fleet.md, "Spec files") against the fitted figure of every channel of its signal
// and that figure's uncertainty. A limit is a maximum; the verdict is
//   pass          when the upper end of the figure's interval is at or below it,
//   fail          when the lower end is above it,
//   inconclusive  when the interval straddles it.
// The interval is the fit's value +- z stderr (z = Phi^-1((1 + c) / 2), c the
// spec's confidence); a figure the fitted model does not carry is bounded from
// the Allan curve itself (every term adds to the Allan variance, IEEE Std
// 952-1997 Annex C: AV >= N^2/tau, >= (2 ln2/pi) B^2 on the flicker floor,
// >= K^2 tau/3), with the chi-square upper limit of each point at the same c, so
// an absent term can pass (the curve shows it is small) but never fail.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "fitters/classical_figures.h"
#include "lib/allan_curve.h"
#include "lib/error.h"
#include "lib/noise_model.h"
#include "lib/units.h"
#include "workbench/result/spec_check.h"

namespace sn {

/// The figures a limit can bound, in IEEE-952 terms.
enum class SpecFigure {
  kWhite,            ///< N: ARW (gyro), VRW or noise density (accel)
  kBiasInstability,  ///< B
  kRandomWalk,       ///< K: RRW (gyro), acceleration random walk
};

struct SpecLimit {
  std::string signal;  ///< dataset name: "gyro", "accel"
  std::string key;     ///< as written: "arw", "vrw", "noise_density", "bias_instability", "rrw", ...
  SpecFigure figure = SpecFigure::kWhite;
  double value = 0.0;                    ///< as written, in `unit`
  std::string unit;                      ///< as written: "deg/sqrt(h)"
  double to_si = 1.0;                    ///< value * to_si = the limit in SI (rad/s or m/s^2 based)
  Quantity quantity = Quantity::kOther;  ///< what the unit measures
};

struct SpecFile {
  std::string path;
  double confidence = 0.95;  ///< two-sided level of the figure intervals
  std::vector<SpecLimit> limits;
};

/// Reads a spec file (YAML, docs/fleet.md, "Spec files"). Input errors name the file and
/// the key: an unknown figure or unit, a unit of the wrong kind for the figure,
/// a value that is not a positive finite number, a duplicate key, a confidence
/// outside (0, 1).
Expected<SpecFile> ReadSpecFile(const std::string& path);
Expected<SpecFile> ParseSpecYaml(const std::string& text, const std::string& source);

/// A datasheet figure written as a number and its unit ("0.3deg/sqrt(h)",
/// "5 deg/h"; the units of a spec file): the limit's value, unit, SI factor and
/// quantity (signal and key left empty). Usage error naming `where` otherwise.
Expected<SpecLimit> ParseDatasheetFigure(SpecFigure figure, const std::string& text, const std::string& where);

/// What the screening needs of one fitted channel.
struct SpecChannelInput {
  std::string name;   ///< "gyro/x"
  std::string units;  ///< the signal's units ("rad/s", "deg/s", "m/s^2", ...)
  double tau0_s = 0.0;
  NoiseModel model;                   ///< fitted terms with stderr_
  const AllanCurve* allan = nullptr;  ///< the fitted Allan curve (for the bounds)
  ClassicalFigures classical;
};

/// The checks of every limit whose signal is the channel's ("gyro" for
/// "gyro/x"). Input error when the channel's units do not measure what a limit's
/// unit does (a deg/h limit on an m/s^2 channel) or are not convertible.
Expected<std::vector<SpecCheck>> CheckAgainstSpec(const SpecFile& spec, const SpecChannelInput& channel);

/// Input error when a limit of `signal` is in a unit that the signal's `units`
/// do not measure (checked before any work: a deg/h limit on an m/s^2 signal).
Status CheckSpecUnits(const SpecFile& spec, const std::string& signal, const std::string& units);

/// Signals the spec names that the recording lacks (a spec for accel on a
/// gyro-only record checks nothing there: the caller says so).
std::vector<std::string> SpecSignalsMissing(const SpecFile& spec, const std::vector<std::string>& signals);

/// "ARW pass, bias_instability inconclusive".
std::string SpecChecksSummary(const std::vector<SpecCheck>& checks);
bool AnySpecFail(const std::vector<SpecCheck>& checks);

}  // namespace sn
