// The report's figures, drawn by gnuplot: per signal (gyro, accel, ...) the
// Allan deviation with its fitted model and components, the PSD with the fitted
// model, and the validation pair (the seed paper's Figs. 2 and 3: ADEV before
// and after the Kalman bias correction, with the predicted white line).
//
// Every figure is written as SVG (inlined in report.html) and PNG (referenced
// by report.md) into OUTDIR/figures/, each file moved into place atomically.
// Log-log axes with decade labels (10^k), units on every axis, the Okabe-Ito
// colour-blind-safe palette (M. Okabe, K. Ito, "Color Universal Design", 2008).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "lib/error.h"
#include "workbench/report/gnuplot_runner.h"
#include "workbench/report/report_model.h"

namespace sn::report {

struct FigureOptions {
  GnuplotOptions gnuplot;
  int width_px = 960;              ///< SVG user units of a single-panel figure (A4 text width at ~90 dpi x 1.1)
  int height_px = 680;             ///< SVG user units of a single-panel figure
  int validation_width_px = 1240;  ///< the two-panel validation figure
  int validation_height_px = 560;
  double png_scale = 1.5;  ///< PNG pixels per SVG unit (sharp when printed at A4 width)
};

struct Figure {
  std::string id;          ///< file stem, e.g. "adev_gyro"
  std::string title;       ///< one line, plain text
  std::string caption;     ///< what is drawn and the conventions, plain text
  std::string inline_svg;  ///< SVG markup ready to embed in HTML (no prolog, ids made unique)
  std::string svg_file;    ///< path relative to OUTDIR: "figures/adev_gyro.svg"
  std::string png_file;    ///< path relative to OUTDIR: "figures/adev_gyro.png"
};

struct SignalFigures {
  std::string signal;                 ///< "gyro"
  std::optional<Figure> adev;         ///< always drawn (allan is required)
  std::optional<Figure> psd;          ///< when any channel has a PSD
  std::optional<Figure> validation;   ///< when any channel has allan_after
  std::optional<Figure> fit_quality;  ///< when any channel has fit.quality
  std::optional<Figure> drift;        ///< when any channel has a drift prediction
};

/// Draws every figure of `data` into `outdir`/figures/ (created if needed),
/// using a private temporary directory inside `outdir` that is removed again.
/// The model curves are the closed forms of lib/noise_theory.h (docs/theory.md
/// sections 2 and 2.1: sampled GM and random-walk forms, the bias-instability
/// floor) evaluated at tau = m / sample_rate_hz.
/// Fails with an input error when gnuplot is missing or fails, or a file cannot
/// be written; figures already moved into place by then stay (each is complete).
Expected<std::vector<SignalFigures>> MakeFigures(const ReportData& data, const std::filesystem::path& outdir,
                                                 const FigureOptions& options = {});

/// Turns gnuplot's standalone SVG into markup for inlining into HTML: drops the
/// XML prolog, DOCTYPE and namespace declarations (the HTML parser supplies
/// them), sets the <title>, and prefixes every id and #reference with
/// `id_prefix` so that several figures can share one document.
std::string InlineSvg(std::string_view svg, std::string_view id_prefix, std::string_view title);

}  // namespace sn::report
