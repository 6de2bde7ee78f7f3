# sensornoise::exports — a fitted noise model as the files filters and simulators
# load (Kalibr, OpenVINS, VINS, PX4, ArduPilot, GTSAM, RotorS, gz-sim, JSON): one renderer per
# format behind filter_export.h. Uses the noise-model vocabulary of lib/ only.
add_library(sn_exports STATIC
  filter_export.cc
  inflation.cc
  export_text.cc
  autopilot_ranges.cc
  export_kalibr.cc
  export_autopilot.cc
  export_gazebo.cc
  export_json.cc
  export_gtsam.cc
)
add_library(sensornoise::exports ALIAS sn_exports)
target_link_libraries(sn_exports PUBLIC sensornoise::core PRIVATE sn_warnings)
