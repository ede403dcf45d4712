#pragma once
/// A small Matrix Market reader of the test suite, independent of report/matrix_market.h:
/// "%%MatrixMarket matrix coordinate real general", '%' comment lines, "rows cols entries",
/// then "i j value" lines (1-based) read with std::strtod into a dense matrix (missing
/// entries 0). Fails the calling test (ADD_FAILURE) on anything else.
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>

namespace railfreq::testing {

struct ParsedMatrixMarket {
  Eigen::MatrixXd matrix;
  std::vector<std::string> comments;   ///< without the leading "% "
  long entries = 0;                    ///< as declared on the size line
};

inline ParsedMatrixMarket ParseMatrixMarket(const std::string& text) {
  ParsedMatrixMarket out;
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || line != "%%MatrixMarket matrix coordinate real general") {
    ADD_FAILURE() << "bad Matrix Market header: " << line;
    return out;
  }
  while (std::getline(in, line) && !line.empty() && line[0] == '%') {
    out.comments.push_back(line.size() > 2 ? line.substr(2) : "");
  }
  long rows = -1, cols = -1;
  std::istringstream size(line);
  if (!(size >> rows >> cols >> out.entries) || rows < 0 || cols < 0) {
    ADD_FAILURE() << "bad size line: " << line;
    return out;
  }
  out.matrix = Eigen::MatrixXd::Zero(rows, cols);
  long seen = 0;
  while (std::getline(in, line)) {
    std::istringstream entry(line);
    long i = 0, j = 0;
    std::string value;
    if (!(entry >> i >> j >> value) || i < 1 || i > rows || j < 1 || j > cols) {
      ADD_FAILURE() << "bad entry line: " << line;
      return out;
    }
    char* end = nullptr;
    out.matrix(i - 1, j - 1) = std::strtod(value.c_str(), &end);
    if (*end != '\0') ADD_FAILURE() << "bad number: " << value;
    ++seen;
  }
  if (seen != out.entries) ADD_FAILURE() << seen << " entries, size line says " << out.entries;
  return out;
}

}  // namespace railfreq::testing
