#include "railfreq/contact/delta_r_io.h"

#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "contact/internal/text_lines.h"
#include "railfreq/contact/profile_io.h"

namespace railfreq::contact {

DeltaRFunction ParseDeltaRTable(std::string_view text, const std::string& file_name,
                                const DeltaRGrid& grid) {
  using namespace internal;
  std::vector<double> y, dr;
  std::vector<int> lines;
  std::size_t columns = 0;
  int first_line = 0;
  const std::vector<std::string_view> all = SplitLines(text);
  for (std::size_t i = 0; i < all.size(); ++i) {
    const int line_no = static_cast<int>(i) + 1;
    const std::string_view line = Trim(all[i]);
    if (line.empty() || line[0] == '#' || line[0] == '%' || line[0] == '!') continue;
    const std::vector<std::string_view> f = SplitFields(line);
    if (f.size() != 1 && f.size() != 2) {
      throw ProfileError(file_name, line_no,
                         fmt::format("expected \"Δr\" or \"y Δr\" (mm), found {} fields", f.size()));
    }
    if (columns == 0) {
      columns = f.size();
      first_line = line_no;
    } else if (f.size() != columns) {
      throw ProfileError(file_name, line_no,
                         fmt::format("{} value(s) here but {} on line {}", f.size(), columns,
                                     first_line));
    }
    double v[2];
    for (std::size_t k = 0; k < f.size(); ++k) {
      if (!ParseNumber(f[k], &v[k])) {
        throw ProfileError(file_name, line_no, ColumnOf(all[i], f[k]),
                           fmt::format("{} value \"{}\" is not a finite number",
                                       f.size() == 2 && k == 0 ? "y" : "Δr", f[k]));
      }
    }
    const double dr_mm = v[columns - 1];
    if (!(std::abs(dr_mm) * 1e-3 <= kMaxDeltaRM)) {
      throw ProfileError(file_name, line_no, ColumnOf(all[i], f[columns - 1]),
                         fmt::format("|Δr| = {:g} mm is more than the limit {:g} mm: is the file "
                                     "in mm?",
                                     std::abs(dr_mm), kMaxDeltaRM * 1e3));
    }
    if (columns == 2) {
      if (!y.empty() && !(v[0] * 1e-3 > y.back())) {
        throw ProfileError(file_name, line_no,
                           fmt::format("y = {} mm does not increase (previous line: {} mm)", v[0],
                                       y.back() * 1e3));
      }
      if (!y.empty() && !(v[0] * 1e-3 - y.back() >= kMinDeltaRStepM)) {
        throw ProfileError(file_name, line_no,
                           fmt::format("y = {} mm is less than the minimum increment {:g} mm "
                                       "above the previous line's {} mm",
                                       v[0], kMinDeltaRStepM * 1e3, y.back() * 1e3));
      }
      y.push_back(v[0] * 1e-3);
      dr.push_back(v[1] * 1e-3);
    } else {
      dr.push_back(v[0] * 1e-3);
    }
    lines.push_back(line_no);
  }
  if (dr.size() < 2) {
    throw ProfileError(file_name, 0,
                       fmt::format("a Δr function needs at least 2 values, found {}", dr.size()));
  }
  if (columns == 2) {
    if (grid.y_start_m || grid.y_step_m) {
      throw ProfileError(file_name, first_line,
                         "the file gives y in its first column; a y start and step are not used "
                         "with it");
    }
    if (y.back() - y.front() > kMaxDeltaRExtentM) {
      const bool last = std::abs(y.back()) >= std::abs(y.front());
      throw ProfileError(
          file_name, last ? lines.back() : lines.front(),
          fmt::format("the Δr function spans {:g} mm in y ({:g} … {:g} mm), more than the limit "
                      "{:g} mm: is the file in mm?",
                      (y.back() - y.front()) * 1e3, y.front() * 1e3, y.back() * 1e3,
                      kMaxDeltaRExtentM * 1e3));
    }
    return DeltaRFunction(std::move(y), std::move(dr));
  }
  if (!grid.y_start_m || !grid.y_step_m) {
    throw ProfileError(file_name, 0,
                       "one Δr value per line: the grid (y start and y step) must be given");
  }
  if (!std::isfinite(*grid.y_start_m)) {
    throw ProfileError(file_name, 0,
                       fmt::format("the y start must be finite, got {} mm", *grid.y_start_m * 1e3));
  }
  if (!(*grid.y_step_m > 0.0) || !std::isfinite(*grid.y_step_m)) {
    throw ProfileError(file_name, 0,
                       fmt::format("the y step must be positive and finite, got {} mm",
                                   *grid.y_step_m * 1e3));
  }
  if (!(*grid.y_step_m >= kMinDeltaRStepM)) {
    throw ProfileError(file_name, 0,
                       fmt::format("the y step {:g} mm is below the minimum {:g} mm",
                                   *grid.y_step_m * 1e3, kMinDeltaRStepM * 1e3));
  }
  const double y_end = *grid.y_start_m + *grid.y_step_m * static_cast<double>(dr.size() - 1);
  if (!(std::abs(*grid.y_start_m) <= kMaxDeltaRExtentM &&
        y_end - *grid.y_start_m <= kMaxDeltaRExtentM)) {
    throw ProfileError(
        file_name, 0,
        fmt::format("the grid (y start {:g} mm, y step {:g} mm, {} values) reaches y = {:g} mm; "
                    "|y start| and the span must be at most {:g} mm: is the step in mm?",
                    *grid.y_start_m * 1e3, *grid.y_step_m * 1e3, dr.size(), y_end * 1e3,
                    kMaxDeltaRExtentM * 1e3));
  }
  try {
    return DeltaRFunction::FromGrid(*grid.y_start_m, *grid.y_step_m, std::move(dr));
  } catch (const std::invalid_argument& e) {  // a step below the start's round-off
    throw ProfileError(file_name, 0,
                       fmt::format("the grid (y start {:g} mm, y step {:g} mm): {}",
                                   *grid.y_start_m * 1e3, *grid.y_step_m * 1e3, e.what()));
  }
}

DeltaRFunction ReadDeltaRFile(const std::filesystem::path& path, const DeltaRGrid& grid) {
  return ParseDeltaRTable(ReadTextFile(path), path.string(), grid);
}

}  // namespace railfreq::contact
