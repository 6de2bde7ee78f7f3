// Data windows (tapers) for spectral estimation, and their gains.
//
// All windows are the periodic ("DFT-even") forms, w_j for j = 0 .. n-1 of a
// length-(n+1) symmetric window with the last point dropped, the form used for
// FFT analysis (scipy.signal.get_window(..., fftbins=True) gives the same).
// Each is a sum of cosines w_j = sum_r (-1)^r a_r cos(2 pi r j / n):
//   hann            a = {0.5, 0.5}
//   hamming         a = {0.54, 0.46}
//   blackman_harris a = {0.35875, 0.48829, 0.14128, 0.01168}   (4-term, -92 dB)
//   flat_top        a = {0.21557895, 0.41663158, 0.277263158, 0.083578947,
//                        0.006947368}   (the coefficients of scipy's "flattop")
// Reference: F. J. Harris, "On the use of windows for harmonic analysis with the
// discrete Fourier transform", Proc. IEEE 66(1), 1978, Table 1 (p. 55) and
// eqs. (13)-(15) for the gains below.
#pragma once

#include <span>
#include <string_view>
#include <vector>

#include "lib/error.h"

namespace sn {

enum class WindowKind { kHann, kHamming, kBlackmanHarris, kFlatTop };

/// One row of the window table, shared by the CLI, the config reader and the report.
struct WindowKindName {
  WindowKind kind;
  std::string_view name;
};

/// The enum <-> string table: hann, hamming, blackman_harris, flat_top.
std::span<const WindowKindName> WindowKindNames();

/// The table name of `kind` ("hann", ...).
std::string_view ToString(WindowKind kind);

/// Parses a table name ('-' accepted for '_': "flat-top"); fails (usage error)
/// naming the accepted values.
Expected<WindowKind> ParseWindowKind(std::string_view name);

/// The n-point periodic window (see file comment). Requires n >= 1.
std::vector<double> MakeWindow(WindowKind kind, long long n);

/// Half-width of the main lobe in DFT bins (first zero of the kernel): 2 for
/// hann/hamming, 4 for blackman_harris, 5 for flat_top (Harris 1978, Table 1).
int MainLobeHalfWidthBins(WindowKind kind);

/// Normalised power kernel |W(x)|^2 / |W(0)|^2 of the window's transform at x
/// bins from the tone, in the large-n limit: W(x) is proportional to
/// sum_{r=-R..R} b_r sinc(x - r), b_0 = a_0, b_{+-r} = a_r / 2, sinc(u) =
/// sin(pi u) / (pi u) (Harris 1978, section V). Relative error O(1/n).
double WindowKernelPower(WindowKind kind, double x_bins);

/// Gains of a window w of length n (Harris 1978 eqs. (13)-(15)).
struct WindowGains {
  double coherent_gain = 0.0;  ///< sum(w) / n: amplitude of a bin-centred tone is A * n * CG / 2
  double power_gain = 0.0;     ///< sum(w^2) / n: noise power gain
  /// Equivalent noise bandwidth in bins, n sum(w^2) / sum(w)^2 (1.5 for hann).
  double enbw_bins = 0.0;
};

WindowGains ComputeWindowGains(std::span<const double> window);

}  // namespace sn
