#include "lib/sample_rate.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "lib/message_text.h"

namespace sn {
namespace {

// `x` rounded to `digits` significant digits.
double RoundSignificant(double x, int digits) {
  const double scale = std::pow(10.0, digits - 1 - static_cast<int>(std::floor(std::log10(x))));
  return std::round(x * scale) / scale;
}

}  // namespace

std::optional<double> NominalRate(double measured_hz, double tolerance) {
  if (!std::isfinite(measured_hz) || !(measured_hz > 0.0) || !(tolerance >= 0.0)) return std::nullopt;
  std::optional<double> best;
  double best_error = tolerance;
  auto consider = [&](double candidate) {
    if (!(candidate > 0.0)) return;
    const double error = std::abs(measured_hz - candidate) / candidate;
    if (error <= best_error) {
      best_error = error;
      best = candidate;
    }
  };
  for (int digits = 1; digits <= 3; ++digits) consider(RoundSignificant(measured_hz, digits));
  // 2^k x 10^j: the power of two nearest in log, for each decade scaling.
  for (int j = -6; j <= 6; ++j) {
    const double decade = std::pow(10.0, j);
    const double k = std::round(std::log2(measured_hz / decade));
    if (k >= 0.0 && k <= 20.0) consider(std::ldexp(decade, static_cast<int>(k)));
  }
  return best;
}

std::string RateErrorNote(double measured_hz, double tolerance) {
  if (!std::isfinite(measured_hz) || !(measured_hz > 0.0) || NominalRate(measured_hz, tolerance)) return "";
  const double round = RoundSignificant(measured_hz, 2);
  const double relative = (measured_hz - round) / round;
  return FormatNumber(measured_hz) + " Hz is " + FormatNumber(100.0 * std::abs(relative)) + " % " +
         (relative < 0.0 ? "below " : "above ") + FormatNumber(round) + " Hz: beyond the " +
         FormatNumber(100.0 * tolerance) +
         " % a device clock explains (a clock error, or a device rate that is not round); the measured rate is used";
}

Status CheckSampleRate(double rate_hz, std::string_view what) {
  const auto inside = [](double r) { return std::isfinite(r) && r >= kMinSampleRateHz && r <= kMaxSampleRateHz; };
  if (inside(rate_hz)) return {};
  // As many digits as it takes for the printed rate to be outside the range
  // too (stamps 1 ns apart give 1000000000.0000001 Hz, which "%.6g" would
  // print as the bound itself); 17 digits always round-trip a double.
  std::string shown;
  for (int digits = 6; digits <= 17; ++digits) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.*g", digits, rate_hz);
    shown = buf;
    if (!inside(std::strtod(buf, nullptr))) break;
  }
  return InputError(std::string(what) + ": sample rate " + shown + " Hz; required between " +
                    FormatNumber(kMinSampleRateHz) + " and " + FormatNumber(kMaxSampleRateHz) + " Hz");
}

}  // namespace sn
