#pragma once
/// Reading a Δr function from a text file (millimetres; returned in metres).
///   - one value Δr per line (EN 15302 style, e.g. shared/data/en15302/dr_ce_E1.dat), on the
///     grid y_i = y_start + i·y_step, which must then be given; or
///   - two values "y Δr" per line (y strictly increasing); y_start / y_step must not be given.
/// Fields are separated by blanks, tabs, ',' or ';'; blank lines and lines starting with
/// '#', '%' or '!' are skipped. Sign convention: Δr = r_left − r_right with y to the left
/// (delta_r_function.h).
/// Limits (a Δr table in µm read as mm, or an outlier, is an error, not a silent result):
///   kMaxDeltaRExtentM  the y span (and |y start| of a one-column grid): 0.2 m; EN 15302's
///                      tables span ±7.1…±15 mm and the flanges stop a wheelset at about
///                      ±10 mm, so 0.2 m is more than 6× the widest table;
///   kMaxDeltaRM        |Δr|: 0.1 m; Δr cannot exceed the flange height (about 30 mm);
///   kMinDeltaRStepM    the y step (grid) and every y increment (two columns): 1 nm, a
///                      thousandth of the 1 µm to which Δr tables give y (a denormal step
///                      made the conicity's 2a³/3 underflow to 0 and tan γe NaN).
/// @throws ProfileError "file:line[:column]: error: …" for a malformed line, a value that
///         is not a finite decimal number (with its column), a line with a different number
///         of values than the first, a non-increasing y, a value beyond the limits, a
///         missing, superfluous or non-finite grid, fewer than 2 values, or an unreadable
///         file. ParseDeltaRTable reads a file's text (no I/O; for tests and fuzzing).
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "railfreq/contact/delta_r_function.h"
#include "railfreq/contact/profile_error.h"

namespace railfreq::contact {

inline constexpr double kMaxDeltaRExtentM = 0.2;
inline constexpr double kMaxDeltaRM = 0.1;
inline constexpr double kMinDeltaRStepM = 1e-9;

struct DeltaRGrid {
  std::optional<double> y_start_m;  ///< first y for one-column files, m
  std::optional<double> y_step_m;   ///< > 0, m
};

DeltaRFunction ParseDeltaRTable(std::string_view text, const std::string& file_name,
                                const DeltaRGrid& grid = {});
DeltaRFunction ReadDeltaRFile(const std::filesystem::path& path, const DeltaRGrid& grid = {});

}  // namespace railfreq::contact
