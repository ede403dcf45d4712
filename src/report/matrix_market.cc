#include "railfreq/report/matrix_market.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace railfreq::report {

std::string MatrixMarketText(const Eigen::MatrixXd& matrix,
                             const std::vector<std::string>& comments) {
  std::string out = "%%MatrixMarket matrix coordinate real general\n";
  for (const std::string& c : comments) {
    if (c.find_first_of("\r\n") != std::string::npos) {
      throw std::invalid_argument("Matrix Market comment with a line break: " + c);
    }
    out += "% " + c + "\n";
  }
  std::string entries;
  Eigen::Index count = 0;
  for (Eigen::Index j = 0; j < matrix.cols(); ++j) {
    for (Eigen::Index i = 0; i < matrix.rows(); ++i) {
      const double v = matrix(i, j);
      if (!std::isfinite(v)) {
        throw std::invalid_argument(
            fmt::format("Matrix Market: entry ({}, {}) is not finite ({})", i + 1, j + 1, v));
      }
      if (v == 0.0) continue;
      entries += fmt::format("{} {} {:.17g}\n", i + 1, j + 1, v);
      ++count;
    }
  }
  out += fmt::format("{} {} {}\n", matrix.rows(), matrix.cols(), count);
  return out + entries;
}

}  // namespace railfreq::report
