# A ROS 1 bag made here goes through import -> run -> export for every format,
# and each file is read back by its consumer's own parser: PyYAML safe_load
# (Kalibr), OpenVINS's own ov_core::YamlParser (third_party/open_vins, over
# OpenCV's cv::FileStorage), libsdformat 12 (gz-sim SDF and
# the RotorS plugin block), and the ground stations' line grammar (PX4, ArduPilot).
find_library(SN_OPENCV_CORE_LIBRARY opencv_core REQUIRED)
find_path(SN_OPENCV_INCLUDE_DIR opencv2/core/persistence.hpp PATH_SUFFIXES opencv4 REQUIRED)
# sdformat12.pc adds -std=c++17, which would override ours: the paths are found one by one.
find_library(SN_SDFORMAT_LIBRARY sdformat12 REQUIRED)
# Named directly: the sanitizers' vptr checks reference ignition::math type
# information from our object, not only through libsdformat.
find_library(SN_IGNITION_MATH_LIBRARY ignition-math6 REQUIRED)
find_path(SN_SDFORMAT_INCLUDE_DIR sdf/Root.hh PATH_SUFFIXES sdformat-12.3 sdformat-12 REQUIRED)
find_path(SN_IGNITION_MATH_INCLUDE_DIR ignition/math/Pose3.hh PATH_SUFFIXES ignition/math6 REQUIRED)
find_path(SN_IGNITION_UTILS_INCLUDE_DIR ignition/utils/ImplPtr.hh PATH_SUFFIXES ignition/utils1 REQUIRED)
find_program(SN_CONSUMER_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)

find_package(Boost REQUIRED COMPONENTS filesystem)
# OpenVINS's parser (GPL-3, tests only; third_party/open_vins/README.md): its
# print.cpp as a library of its own, outside our warning flags.
set(SN_OPENVINS_UTILS ${PROJECT_SOURCE_DIR}/third_party/open_vins/ov_core/src/utils)
add_library(sn_openvins_parser STATIC ${SN_OPENVINS_UTILS}/print.cpp)
# openvins_shim/opencv2/opencv.hpp first: the parser needs OpenCV's core only.
target_include_directories(sn_openvins_parser SYSTEM BEFORE PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/openvins_shim)
target_include_directories(sn_openvins_parser SYSTEM PUBLIC ${SN_OPENVINS_UTILS} ${SN_OPENCV_INCLUDE_DIR})
target_link_libraries(sn_openvins_parser PUBLIC Eigen3::Eigen Boost::filesystem ${SN_OPENCV_CORE_LIBRARY})

sn_add_test(consumer_round_trip_test SOURCES consumer_round_trip_test.cc
  LIBS sensornoise::core ${SN_OPENCV_CORE_LIBRARY} ${SN_SDFORMAT_LIBRARY} ${SN_IGNITION_MATH_LIBRARY} sn_ros1
  sn_openvins_parser LABELS slow)
target_include_directories(consumer_round_trip_test SYSTEM BEFORE PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/openvins_shim)
target_include_directories(consumer_round_trip_test SYSTEM PRIVATE ${SN_OPENCV_INCLUDE_DIR} ${SN_SDFORMAT_INCLUDE_DIR}
  ${SN_IGNITION_MATH_INCLUDE_DIR} ${SN_IGNITION_UTILS_INCLUDE_DIR})
target_compile_definitions(consumer_round_trip_test PRIVATE SN_PYTHON="${SN_CONSUMER_PYTHON}")
# libsdformat's headers pull in <regex>, where GCC 12 with -fsanitize reports a
# false -Wmaybe-uninitialized inside libstdc++ (std::function in the regex NFA,
# GCC bug 105562); every other warning stays an error.
target_compile_options(consumer_round_trip_test PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
add_dependencies(consumer_round_trip_test sensornoise)
