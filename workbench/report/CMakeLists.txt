# sn_report: report.html / report.md / figures from a run result (in memory, or its results.json).
# Figures are drawn by gnuplot (Debian gnuplot-nox) run as a child process.
add_library(sn_report STATIC
  conventional_units.cc
  figures.cc
  gnuplot_runner.cc
  html_report.cc
  markdown_report.cc
  report.cc
  report_document.cc
  report_model.cc
)
add_library(sensornoise::report ALIAS sn_report)
target_link_libraries(sn_report
  PUBLIC sensornoise::result sensornoise::core
  PRIVATE nlohmann_json::nlohmann_json fmt::fmt sn_warnings)
target_compile_features(sn_report PUBLIC cxx_std_23)
