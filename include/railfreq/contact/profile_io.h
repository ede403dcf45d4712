#pragma once
/// Readers for wheel and rail profile files. Files hold millimetres; everything returned
/// is in metres, in railfreq's profile frame (profile.h: y towards the field side, z up).
///
/// Two-column files (EN 15302 Annex D style, e.g. inputs/contact/RUIC519A.dat):
///   one point "y z" per line (mm), separated by blanks, tabs, ',' or ';'; blank lines and
///   lines starting with '#', '%' or '!' are skipped; anything else is an error. The file
///   is taken to be in the profile frame already: y towards the field side (a wheel's flange
///   at negative y, its flange back at the smallest y), z up (the flange tip has the lowest
///   z), origin at the profile's reference point (EN wheels: the tape circle, 70 mm from
///   the flange back, z = 0 there). `mirror_y` / `mirror_z` flip files that are not.
///
/// SIMPACK files (.prw wheel, .prr rail; e.g. inputs/contact/MBench_S1002_v3.prw):
///   'header.begin' … 'header.end' with `type` (0 rail, 1 wheel) and `version`;
///   'spline.begin' … 'spline.end' with processing keys and a 'point.begin' … 'point.end'
///   block of "y z [weight]" lines in the file's length unit. '!' starts a comment (so a
///   point line commented out with '!' is skipped). The keys are applied in SIMPACK's
///   numbered order:
///     1 point.dist.min  drop a point closer than this to the previous kept one;
///     2 shift.y, shift.z added to the coordinates;
///     3 rotate          must be 0 (rotation about x is not supported; CONTACT rejects
///                       it too) — use the rail inclination instead;
///     4 bound.y.min/max points outside are deleted, bound.z.min/max clip z (a bound
///                       pair is active only when min < max);
///     5 mirror.y, mirror.z  1: negate y, resp. z;
///     6 inversion       reverses the point order (no effect on the result);
///     7 units.len.f     l[file unit] / l[m] (1000 for mm): metres = value / units.len.f;
///                       units.ang.f is read and checked (> 0) only.
///   approx.smooth ≠ 0 (a smoothing spline) is not applied: the points are interpolated
///   (a note says so). SIMPACK's profile z axis points DOWN; after step 5 its y points to
///   the field side (the S1002 wheel of the Manchester benchmark then has its flange back
///   at y = −70 mm, z = +9.519 mm, i.e. z_up = −9.519 mm as EN 15302's R-UIC519-A, and
///   CONTACT reads these files the same way). The reader returns z_up = −z_SIMPACK.
///   Other keys (file, file.mtime, type of the original data, …) are ignored.
///
/// Errors are ProfileError "file:line[:column]: error: message": unreadable file, a line
/// that is not a point, a value that is not a finite decimal number (nan, inf, 1e999: with
/// its column), a non-numeric or out-of-range key value, a missing or unterminated block,
/// an unsupported key value, fewer than 2 points, an implausible extent or an outlier
/// (CheckProfilePoints), a curve that is not a function z(y) where it can be touched (see
/// VisibleProfilePart), naming the line of the point.
///
/// Strings and buffers: ParseTwoColumnProfile / ParseSimpackProfile read a file's text
/// (no I/O; `file_name` only names it in messages), and MakeProfile builds the Profile.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "railfreq/contact/profile.h"
#include "railfreq/contact/profile_error.h"

namespace railfreq::contact {

enum class ProfileKind { kWheel, kRail };
const char* ToString(ProfileKind kind);  ///< "wheel" / "rail"

/// Points as read, in the profile frame, in file order.
struct ProfilePoints {
  std::string file;                 ///< the name used in messages
  std::vector<double> y_m, z_m;
  std::vector<int> line;            ///< 1-based source line of each point
  std::optional<ProfileKind> kind;  ///< SIMPACK header `type`; none for two-column files
  std::string comment;              ///< SIMPACK `comment`
  std::vector<std::string> notes;   ///< e.g. "approx.smooth = 0.1 is not applied"
};

/// Plausibility limits of the points as read (metres, after the unit conversion). Real
/// profiles span about 150 mm (S1002 wheel −60…70 mm, R-UIC519-A −70…65 mm, a whole UIC 60
/// rail section 150 mm wide and 172 mm high), so a span of more than 0.5 m (3× that) in y
/// or in z is a unit error (a file in µm read as mm spans 140 m) or an outlier, and the
/// contact search would sample it for minutes.
inline constexpr double kMaxProfileExtentM = 0.5;
/// A point farther than this from its predecessor in the file, and more than
/// kProfileOutlierRatio times the median point spacing, is an outlier (a typo such as
/// y = 123456789): a third of a wheel's width; measured profiles have points every
/// 0.1–2 mm (the shipped files: at most 1.7 mm apart).
inline constexpr double kMaxProfilePointGapM = 0.05;
inline constexpr double kProfileOutlierRatio = 100.0;

/// Checks the outlier rule (kMaxProfilePointGapM and kProfileOutlierRatio, consecutive
/// points in file order), the extents (kMaxProfileExtentM in y and in z) and the distance
/// of every point from the origin (|y|, |z| ≤ kMaxProfileExtentM). The parsers
/// call it; `unit_question` ends the message ("is the file in mm?").
/// @throws ProfileError at the line of the offending point (the outlier; the extreme
///         point farther from the profile's median point), with its value in mm.
void CheckProfilePoints(const ProfilePoints& points, const std::string& unit_question);

struct TwoColumnOptions {
  bool mirror_y = false;  ///< negate y (files with the flange at positive y)
  bool mirror_z = false;  ///< negate z (files with z downwards)
};

ProfilePoints ParseTwoColumnProfile(std::string_view text, const std::string& file_name,
                                    const TwoColumnOptions& options = {});
ProfilePoints ReadTwoColumnProfile(const std::filesystem::path& path,
                                   const TwoColumnOptions& options = {});

ProfilePoints ParseSimpackProfile(std::string_view text, const std::string& file_name);
ProfilePoints ReadSimpackProfile(const std::filesystem::path& path);

/// .prw / .prr (any case): SIMPACK; anything else: two-column.
ProfilePoints ReadProfilePoints(const std::filesystem::path& path);

/// The profile of the part that can be touched (VisibleProfilePart: highest point for a
/// rail, lowest for a wheel, followed while z is a function of y). A note is appended to
/// `notes` (if given) when points were dropped.
/// @throws ProfileError if the SIMPACK header says the other kind, or what
///         VisibleProfilePart / Profile throw, located at the offending line.
Profile MakeProfile(const ProfilePoints& points, ProfileKind kind,
                    ProfileInterpolation interpolation = ProfileInterpolation::kMonotoneCubic,
                    std::vector<std::string>* notes = nullptr);

/// ReadProfilePoints + MakeProfile.
Profile ReadProfile(const std::filesystem::path& path, ProfileKind kind,
                    ProfileInterpolation interpolation = ProfileInterpolation::kMonotoneCubic,
                    std::vector<std::string>* notes = nullptr);

/// Reads a whole text file. @throws ProfileError(path, 0, …) if it cannot be read.
std::string ReadTextFile(const std::filesystem::path& path);

}  // namespace railfreq::contact
