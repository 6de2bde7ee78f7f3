#pragma once
// The device's nominal sample rate from a measured one. Time stamps give the
// mean step of the record (199.995 Hz for a 200 Hz IMU whose host clock runs a
// little fast, or whose stamps are rounded); a device runs at a round rate of
// its data sheet. Candidates: every value of at most three significant digits
// (200, 250, 833, 952 Hz ...) and the binary divisions of decimal clocks,
// 2^k x 10^j (819.2, 409.6, 2048 Hz ...). Three-digit neighbours are at least
// 1/999 = 0.1 % apart, so a tolerance of half that picks at most one of them.
// The tolerance, 0.05 % (500 ppm), is ten times a typical MEMS crystal's
// +/-50 ppm: a larger rate error is a clock error and is reported, not hidden.
#include <optional>
#include <string>
#include <string_view>

#include "lib/error.h"

namespace sn {

// The physical range of sample rates (docs/formats.md, Recordings): from one
// sample in 11.6 days to 1 GHz. Outside it the analysers' time scales
// overflow or underflow double precision; a value there is a damaged file or
// a wrong argument. Every entry that takes a rate (the recording reader, the
// Python module) checks it here.
inline constexpr double kMinSampleRateHz = 1e-6;
inline constexpr double kMaxSampleRateHz = 1e9;

/// Input error "WHAT: sample rate R Hz; required between 1e-06 and 1e+09 Hz"
/// unless the rate is finite and inside [kMinSampleRateHz, kMaxSampleRateHz].
Status CheckSampleRate(double rate_hz, std::string_view what);

inline constexpr double kNominalRateTolerance = 5e-4;

/// The candidate (see above) nearest to `measured_hz` within `tolerance`
/// (relative); nullopt when none is, or for a non-finite or non-positive rate.
std::optional<double> NominalRate(double measured_hz, double tolerance = kNominalRateTolerance);

/// What a user must know about a rate measured from time stamps when no
/// candidate lies within the tolerance: its distance from the nearest value of
/// two significant digits ("196.1 Hz is 1.95 % below 200 Hz: beyond the 0.05 %
/// a device clock explains"). Empty when a nominal rate matches.
std::string RateErrorNote(double measured_hz, double tolerance = kNominalRateTolerance);

}  // namespace sn
