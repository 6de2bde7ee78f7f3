// Readers for the Stable32/allantools reference files in SN_REFERENCE_DIR
// (read in place, never copied: their licences are not ours). Test-only.
#pragma once

#include <zlib.h>

#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

namespace sn::testing {

inline std::string ReferencePath(const std::string& relative) {
  return std::string(SN_REFERENCE_DIR) + "/allantools/" + relative;
}

/// Whole content of a text file, gzip or plain (zlib reads both).
inline std::string ReadText(const std::string& path) {
  std::string text;
  gzFile file = gzopen(path.c_str(), "rb");
  if (file == nullptr) return text;
  gzbuffer(file, 1 << 20);
  std::vector<char> buf(1 << 20);
  int got = 0;
  while ((got = gzread(file, buf.data(), static_cast<unsigned>(buf.size()))) > 0) text.append(buf.data(), got);
  gzclose(file);
  return text;
}

/// Lines of a text file (without '\n' and '\r').
inline std::vector<std::string> ReadLines(const std::string& path) {
  const std::string text = ReadText(path);
  std::vector<std::string> lines;
  std::size_t begin = 0;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    std::size_t stop = end;
    if (stop > begin && text[stop - 1] == '\r') --stop;
    lines.emplace_back(text, begin, stop - begin);
    begin = end + 1;
  }
  return lines;
}

inline bool IsComment(const std::string& line) {
  const auto first = line.find_first_not_of(" \t");
  return first == std::string::npos || line[first] == '#';
}

/// One number per line; '#' lines are comments.
inline std::vector<double> ReadDataFile(const std::string& path) {
  const std::string text = ReadText(path);
  std::vector<double> values;
  const char* p = text.c_str();
  const char* end = p + text.size();
  while (p < end) {
    const char* eol = static_cast<const char*>(std::memchr(p, '\n', static_cast<std::size_t>(end - p)));
    if (eol == nullptr) eol = end;
    const char* q = p;
    while (q < eol && (*q == ' ' || *q == '\t')) ++q;
    if (q < eol && *q != '#' && *q != '\r') values.push_back(std::strtod(q, nullptr));
    p = eol + 1;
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
