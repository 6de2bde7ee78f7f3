#include "analyzers/window.h"
#include "lib/message_text.h"

#include <array>
#include <cmath>
#include <numbers>
#include <string>

namespace sn {
namespace {

constexpr std::array<WindowKindName, 4> kNames{{
    {WindowKind::kHann, "hann"},
    {WindowKind::kHamming, "hamming"},
    {WindowKind::kBlackmanHarris, "blackman_harris"},
    {WindowKind::kFlatTop, "flat_top"},
}};

std::span<const double> Coefficients(WindowKind kind) {
  static constexpr std::array<double, 2> kHann{0.5, 0.5};
  static constexpr std::array<double, 2> kHamming{0.54, 0.46};
  static constexpr std::array<double, 4> kBlackmanHarris{0.35875, 0.48829, 0.14128, 0.01168};
  static constexpr std::array<double, 5> kFlatTop{0.21557895, 0.41663158, 0.277263158, 0.083578947, 0.006947368};
  switch (kind) {
    case WindowKind::kHann:
      return kHann;
    case WindowKind::kHamming:
      return kHamming;
    case WindowKind::kBlackmanHarris:
      return kBlackmanHarris;
    case WindowKind::kFlatTop:
      return kFlatTop;
  }
  return kHann;
}

}  // namespace

std::span<const WindowKindName> WindowKindNames() { return kNames; }

std::string_view ToString(WindowKind kind) {
  for (const auto& row : kNames) {
    if (row.kind == kind) return row.name;
  }
  return "unknown";
}

Expected<WindowKind> ParseWindowKind(std::string_view name) {
  // "blackman-harris" and "flat-top" are accepted for the table's underscores.
  std::string normalised(name);
  for (char& c : normalised) {
    if (c == '-') c = '_';
  }
  std::string accepted;
  for (const auto& row : kNames) {
    if (row.name == normalised) return row.kind;
    accepted += (accepted.empty() ? "" : ", ") + std::string(row.name);
  }
  return UsageError("unknown window " + Quote(name) + "; expected one of " + accepted);
}

std::vector<double> MakeWindow(WindowKind kind, long long n) {
  std::vector<double> w(static_cast<std::size_t>(n > 0 ? n : 0), 0.0);
  const std::span<const double> a = Coefficients(kind);
  for (long long j = 0; j < n; ++j) {
    const double x = 2.0 * std::numbers::pi * static_cast<double>(j) / static_cast<double>(n);
    double v = 0.0;
    double sign = 1.0;
    for (std::size_t r = 0; r < a.size(); ++r) {
      v += sign * a[r] * std::cos(static_cast<double>(r) * x);
      sign = -sign;
    }
    w[static_cast<std::size_t>(j)] = v;
  }
  return w;
}

int MainLobeHalfWidthBins(WindowKind kind) {
  switch (kind) {
    case WindowKind::kHann:
      return 2;
    case WindowKind::kHamming:
      return 2;
    case WindowKind::kBlackmanHarris:
      return 4;
    case WindowKind::kFlatTop:
      return 5;
  }
  return 2;
}

double WindowKernelPower(WindowKind kind, double x_bins) {
  const std::span<const double> a = Coefficients(kind);
  auto sinc = [](double u) {
    if (std::abs(u) < 1e-12) return 1.0;
    return std::sin(std::numbers::pi * u) / (std::numbers::pi * u);
  };
  double v = a[0] * sinc(x_bins);
  for (std::size_t r = 1; r < a.size(); ++r) {
    const double rd = static_cast<double>(r);
    v += 0.5 * a[r] * (sinc(x_bins - rd) + sinc(x_bins + rd));
  }
  return (v / a[0]) * (v / a[0]);
}

WindowGains ComputeWindowGains(std::span<const double> window) {
  double s1 = 0.0;
  double s2 = 0.0;
  for (double v : window) {
    s1 += v;
    s2 += v * v;
  }
  const double n = static_cast<double>(window.size());
  WindowGains g;
  if (window.empty() || s1 == 0.0) return g;
  g.coherent_gain = s1 / n;
  g.power_gain = s2 / n;
  g.enbw_bins = n * s2 / (s1 * s1);
  return g;
}

}  // namespace sn
