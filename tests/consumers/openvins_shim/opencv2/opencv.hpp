// OpenVINS's parser includes <opencv2/opencv.hpp>, which pulls in every OpenCV
// module Debian built; it uses cv::FileStorage only (core). This header,
// first on the parser's include path, gives it the core module alone, so the
// tests need libopencv-core-dev and not all of OpenCV's development packages.
#pragma once
#include <opencv2/core.hpp>
