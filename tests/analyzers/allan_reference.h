// Readers for the Stable32/allantools reference files in SN_REFERENCE_DIR
// (read in place, never copied: their licences are not ours). Test-only.
#pragma once

#include <zlib.h>

#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

namespace sn::testing {

inline std::string ReferencePath(const std::string& relative) {
  return std::string(SN_REFERENCE_DIR) + "/allantools/" + relative;
}

/// Lines of a text file, gzip or plain (zlib reads both).
inline std::vector<std::string> ReadLines(const std::string& path) {
  std::vector<std::string> lines;
  gzFile file = gzopen(path.c_str(), "rb");
  if (file == nullptr) return lines;
  std::string current;
  char buf[1 << 16];
  int got = 0;
  while ((got = gzread(file, buf, sizeof buf)) > 0) {
    for (int i = 0; i < got; ++i) {
      if (buf[i] == '\n') {
        lines.push_back(current);
        current.clear();
      } else if (buf[i] != '\r') {
        current.push_back(buf[i]);
      }
    }
  }
  if (!current.empty()) lines.push_back(current);
  gzclose(file);
  return lines;
}

inline bool IsComment(const std::string& line) {
  const auto first = line.find_first_not_of(" \t");
  return first == std::string::npos || line[first] == '#';
}

/// One number per line; '#' lines are comments.
inline std::vector<double> ReadDataFile(const std::string& path) {
  std::vector<double> values;
  for (const std::string& line : ReadLines(path)) {
    if (IsComment(line)) continue;
    values.push_back(std::strtod(line.c_str(), nullptr));
  }
  return values;
}

/// A data row of a Stable32 result file: AF Tau # Alpha MinSigma Sigma MaxSigma.
struct Stable32Row {
  long long af = 0;
  double tau = 0.0;
  long long count = 0;
  int alpha = 0;
  double min_sigma = 0.0;
  double sigma = 0.0;
  double max_sigma = 0.0;
};

inline std::vector<Stable32Row> ReadStable32(const std::string& path) {
  std::vector<Stable32Row> rows;
  for (const std::string& line : ReadLines(path)) {
    if (IsComment(line)) continue;
    std::istringstream in(line);
    Stable32Row r;
    if (in >> r.af >> r.tau >> r.count >> r.alpha >> r.min_sigma >> r.sigma >> r.max_sigma) {
      rows.push_back(r);
    }
  }
  return rows;
}

}  // namespace sn::testing
