#pragma once
/// A dense matrix as a Matrix Market file (NIST Matrix Market exchange format, "coordinate
/// real general", the form scipy.io.mmread, MATLAB's mmread and Julia's MatrixMarket read):
///   %%MatrixMarket matrix coordinate real general
///   % <each comment line>
///   <rows> <columns> <entries>
///   <i> <j> <value>        one line per nonzero entry, 1-based, column by column
/// Exact zeros (±0) are left out. Values are printed as %.17g: 17 significant digits give
/// back the same double through strtod (Eigen's unsupported saveMarket also writes 17
/// digits, digits10 + 2, but only of sparse matrices).
#include <string>
#include <vector>

#include <Eigen/Core>

namespace railfreq::report {

/// @param comments  lines written after the header, each prefixed by "% " (no line breaks).
/// @throws std::invalid_argument if an entry is not finite (naming it, 1-based) or a
///         comment holds a line break.
std::string MatrixMarketText(const Eigen::MatrixXd& matrix,
                             const std::vector<std::string>& comments = {});

}  // namespace railfreq::report
