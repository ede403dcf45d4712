#include "railfreq/contact/profile_io.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <utility>

#include <fmt/format.h>

#include "contact/internal/text_lines.h"

namespace railfreq::contact {
namespace {

using internal::ColumnOf;
using internal::ParseNumber;
using internal::SplitFields;
using internal::SplitLines;
using internal::Trim;

}  // namespace

namespace {

std::string Located(const std::string& file, int line, int column, const std::string& message) {
  if (line <= 0) return fmt::format("{}: error: {}", file, message);
  if (column <= 0) return fmt::format("{}:{}: error: {}", file, line, message);
  return fmt::format("{}:{}:{}: error: {}", file, line, column, message);
}

}  // namespace

ProfileError::ProfileError(std::string file, int line, std::string message)
    : ProfileError(std::move(file), line, 0, std::move(message)) {}

ProfileError::ProfileError(std::string file, int line, int column, std::string message)
    : std::runtime_error(Located(file, line, column, message)), file_(std::move(file)),
      line_(line), column_(column), message_(std::move(message)) {}

const char* ToString(ProfileKind kind) {
  return kind == ProfileKind::kWheel ? "wheel" : "rail";
}

std::string ReadTextFile(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw ProfileError(path.string(), 0, "is a directory, not a file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw ProfileError(path.string(), 0,
                       fmt::format("cannot open: {}", std::strerror(errno)));
  }
  std::stringstream s;
  s << in.rdbuf();
  if (in.bad()) throw ProfileError(path.string(), 0, "read error");
  return s.str();
}

namespace {

/// The lower median of `v` (not empty).
double LowerMedian(std::vector<double> v) {
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>((v.size() - 1) / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

}  // namespace

void CheckProfilePoints(const ProfilePoints& points, const std::string& unit_question) {
  const std::vector<double>& y = points.y_m;
  const std::vector<double>& z = points.z_m;
  const std::size_t n = std::min(y.size(), z.size());
  if (n < 2) return;
  auto line_of = [&](std::size_t i) { return i < points.line.size() ? points.line[i] : 0; };
  // Distance of a point from the bulk of the profile (its median point).
  const double y_mid = LowerMedian(y), z_mid = LowerMedian(z);
  auto off_centre = [&](std::size_t i) { return std::hypot(y[i] - y_mid, z[i] - z_mid); };
  std::vector<double> gaps(n - 1);
  for (std::size_t i = 1; i < n; ++i) gaps[i - 1] = std::hypot(y[i] - y[i - 1], z[i] - z[i - 1]);
  const double spacing = LowerMedian(gaps);
  for (std::size_t i = 1; i < n; ++i) {
    const double gap = gaps[i - 1];
    if (!(gap > kMaxProfilePointGapM && gap > kProfileOutlierRatio * spacing)) continue;
    const std::size_t k = off_centre(i) >= off_centre(i - 1) ? i : i - 1;
    const std::size_t other = k == i ? i - 1 : i;
    throw ProfileError(
        points.file, line_of(k),
        fmt::format("the point y = {:g} mm, z = {:g} mm lies {:g} mm from the point on line {}, "
                    "more than {:g} mm and {:g} times the median point spacing ({:g} mm): an "
                    "outlier (a typo?); {}",
                    y[k] * 1e3, z[k] * 1e3, gap * 1e3, line_of(other), kMaxProfilePointGapM * 1e3,
                    kProfileOutlierRatio, spacing * 1e3, unit_question));
  }
  for (const auto& [v, name] : {std::pair{&y, "y"}, std::pair{&z, "z"}}) {
    const auto [lo, hi] = std::minmax_element(v->begin(), v->end());
    if (!(*hi - *lo > kMaxProfileExtentM)) continue;
    const std::size_t k_lo = static_cast<std::size_t>(lo - v->begin());
    const std::size_t k_hi = static_cast<std::size_t>(hi - v->begin());
    const std::size_t k = off_centre(k_hi) >= off_centre(k_lo) ? k_hi : k_lo;
    const double span = *hi - *lo;
    const std::string micrometres =
        span * 1e-3 <= kMaxProfileExtentM
            ? fmt::format(" (read as micrometres it would span {:g} mm)", span)
            : std::string();
    throw ProfileError(
        points.file, line_of(k),
        fmt::format("the profile spans {:g} mm in {} ({:g} … {:g} mm; this point: {:g} mm), more "
                    "than the limit {:g} mm (wheel and rail profiles span about 150 mm): {}{}",
                    span * 1e3, name, *lo * 1e3, *hi * 1e3, (*v)[k] * 1e3,
                    kMaxProfileExtentM * 1e3, unit_question, micrometres));
  }
  // The origin is the profile's reference point (tape circle, rail origin): it lies on or
  // next to the profile, never metres away (a shift.y of 1e308, a file in another frame).
  for (const auto& [v, name] : {std::pair{&y, "y"}, std::pair{&z, "z"}}) {
    const auto far = std::max_element(v->begin(), v->end(), [](double a, double b) {
      return std::abs(a) < std::abs(b);
    });
    if (!(std::abs(*far) > kMaxProfileExtentM)) continue;
    throw ProfileError(
        points.file, line_of(static_cast<std::size_t>(far - v->begin())),
        fmt::format("{} = {:g} mm lies more than {:g} mm from the profile's origin (its "
                    "reference point, e.g. the tape circle): {}",
                    name, *far * 1e3, kMaxProfileExtentM * 1e3, unit_question));
  }
}

ProfilePoints ParseTwoColumnProfile(std::string_view text, const std::string& file_name,
                                    const TwoColumnOptions& options) {
  ProfilePoints out;
  out.file = file_name;
  const std::vector<std::string_view> lines = SplitLines(text);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const int line_no = static_cast<int>(i) + 1;
    const std::string_view line = Trim(lines[i]);
    if (line.empty() || line[0] == '#' || line[0] == '%' || line[0] == '!') continue;
    const std::vector<std::string_view> fields = SplitFields(line);
    if (fields.size() != 2) {
      throw ProfileError(file_name, line_no,
                         fmt::format("expected 2 numbers \"y z\" (mm), found {} fields",
                                     fields.size()));
    }
    double v[2];
    for (int k = 0; k < 2; ++k) {
      if (!ParseNumber(fields[k], &v[k])) {
        throw ProfileError(file_name, line_no, ColumnOf(lines[i], fields[k]),
                           fmt::format("{} value \"{}\" is not a finite number",
                                       k == 0 ? "y" : "z", fields[k]));
      }
    }
    out.y_m.push_back((options.mirror_y ? -v[0] : v[0]) * 1e-3);
    out.z_m.push_back((options.mirror_z ? -v[1] : v[1]) * 1e-3);
    out.line.push_back(line_no);
  }
  if (out.y_m.size() < 2) {
    throw ProfileError(file_name, 0,
                       fmt::format("a profile needs at least 2 points \"y z\", found {}",
                                   out.y_m.size()));
  }
  CheckProfilePoints(out, "is the file in mm?");
  return out;
}

ProfilePoints ReadTwoColumnProfile(const std::filesystem::path& path,
                                   const TwoColumnOptions& options) {
  return ParseTwoColumnProfile(ReadTextFile(path), path.string(), options);
}

namespace {

enum class Section { kNone, kHeader, kSpline, kPoint };

struct SimpackKey {
  double value = 0.0;
  int line = 0;
  bool given = false;
};

/// Keys with numeric values that the reader applies (see profile_io.h).
class SimpackKeys {
 public:
  SimpackKeys() {
    for (const char* k :
         {"version", "type", "approx.smooth", "point.dist.min", "shift.y", "shift.z", "rotate",
          "bound.y.min", "bound.y.max", "bound.z.min", "bound.z.max", "mirror.y", "mirror.z",
          "inversion", "units.len.f", "units.ang.f"}) {
      keys_.push_back({k, SimpackKey{}});
    }
  }
  /// The key of that name, or null if the reader does not apply it.
  SimpackKey* Find(const std::string& name) {
    for (auto& kv : keys_) {
      if (kv.first == name) return &kv.second;
    }
    return nullptr;
  }
  const SimpackKey& operator[](const std::string& name) const {
    for (const auto& kv : keys_) {
      if (kv.first == name) return kv.second;
    }
    throw std::logic_error("unknown SIMPACK key " + name);
  }
  /// The value if given, else `fallback`.
  double Or(const std::string& name, double fallback) const {
    const SimpackKey& k = (*this)[name];
    return k.given ? k.value : fallback;
  }

 private:
  std::vector<std::pair<std::string, SimpackKey>> keys_;
};

/// What the blocks of a SIMPACK file hold, before the keys are applied.
struct SimpackBlocks {
  SimpackKeys keys;
  std::vector<double> y, z;
  std::vector<int> lines_of_points;
  std::string comment;
};

/// Removes a '!' comment (outside quotes).
std::string_view StripComment(std::string_view line) {
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (line[i] == '\'' || line[i] == '"') quoted = !quoted;
    if (!quoted && line[i] == '!') return line.substr(0, i);
  }
  return line;
}

std::string Lower(std::string_view text) {
  std::string lower(text);
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return lower;
}

const char* BeginName(Section s) {
  return s == Section::kPoint    ? "point.begin"
         : s == Section::kHeader ? "header.begin"
                                 : "spline.begin";
}

/// The nesting of the header.begin/end, spline.begin/end, point.begin/end lines.
class SectionTracker {
 public:
  explicit SectionTracker(const std::string& file_name) : file_name_(file_name) {}
  Section section() const { return section_; }

  /// Moves from `inside` to `next` at the line `name`; throws if `inside` is not open.
  void Open(Section inside, Section next, const char* name, int line_no) {
    if (section_ != inside) {
      if (section_ == Section::kPoint || (section_ == Section::kHeader && inside != section_) ||
          (section_ == Section::kSpline && inside == Section::kNone)) {
        throw ProfileError(file_name_, section_line_,
                           fmt::format("'{}' is not closed before '{}' (line {})",
                                       BeginName(section_), name, line_no));
      }
      throw ProfileError(file_name_, line_no,
                         fmt::format("'{}' outside its enclosing block", name));
    }
    section_ = next;
    section_line_ = line_no;
  }

  /// Handles a block line ("header.begin", …): true if `lower` is one.
  bool Handle(const std::string& lower, int line_no, bool* seen_spline, bool* seen_points,
              bool* points_closed) {
    if (lower == "header.begin") {
      Open(Section::kNone, Section::kHeader, "header.begin", line_no);
    } else if (lower == "header.end") {
      Open(Section::kHeader, Section::kNone, "header.end", line_no);
    } else if (lower == "spline.begin") {
      Open(Section::kNone, Section::kSpline, "spline.begin", line_no);
      *seen_spline = true;
    } else if (lower == "spline.end") {
      Open(Section::kSpline, Section::kNone, "spline.end", line_no);
    } else if (lower == "point.begin") {
      Open(Section::kSpline, Section::kPoint, "point.begin", line_no);
      if (*seen_points) throw ProfileError(file_name_, line_no, "a second 'point.begin' block");
      *seen_points = true;
    } else if (lower == "point.end") {
      Open(Section::kPoint, Section::kSpline, "point.end", line_no);
      *points_closed = true;
    } else {
      return false;
    }
    return true;
  }

  /// At the end of the file: every block is closed.
  void CheckClosed() const {
    if (section_ == Section::kNone) return;
    throw ProfileError(
        file_name_, section_line_,
        fmt::format("'{}' is not closed before the end of the file", BeginName(section_)));
  }

 private:
  const std::string& file_name_;
  Section section_ = Section::kNone;
  int section_line_ = 0;
};

/// A "y z [weight]" line of the point block.
void ReadPointLine(std::string_view raw_line, std::string_view line, int line_no,
                   const std::string& file_name, SimpackBlocks* blocks) {
  const std::vector<std::string_view> fields = SplitFields(line);
  if (fields.size() < 2 || fields.size() > 3) {
    throw ProfileError(
        file_name, line_no,
        fmt::format("expected a point \"y z [weight]\", found {} fields", fields.size()));
  }
  double v[3] = {0.0, 0.0, 1.0};
  for (std::size_t k = 0; k < fields.size(); ++k) {
    if (!ParseNumber(fields[k], &v[k])) {
      throw ProfileError(file_name, line_no, ColumnOf(raw_line, fields[k]),
                         fmt::format("{} value \"{}\" is not a finite number",
                                     k == 0   ? "y"
                                     : k == 1 ? "z"
                                              : "weight",
                                     fields[k]));
    }
  }
  blocks->y.push_back(v[0]);
  blocks->z.push_back(v[1]);
  blocks->lines_of_points.push_back(line_no);
}

/// A "key = value" line of the header or spline block.
void ReadKeyLine(std::string_view raw_line, std::string_view line, int line_no, Section section,
                 const std::string& file_name, SimpackBlocks* blocks) {
  const std::size_t eq = line.find('=');
  if (eq == std::string_view::npos) {
    throw ProfileError(file_name, line_no,
                       fmt::format("expected \"key = value\", found \"{}\"", line));
  }
  const std::string name = Lower(Trim(line.substr(0, eq)));
  const std::string_view value = Trim(line.substr(eq + 1));
  if (name == "comment") {
    std::string_view v = value;
    if (v.size() >= 2 && (v.front() == '\'' || v.front() == '"')) v = v.substr(1, v.size() - 2);
    blocks->comment = std::string(Trim(v));
    return;
  }
  // `type` and `version` belong to the header; the spline block has its own `type`
  // (of the original data file), which is ignored.
  const bool header_key = name == "type" || name == "version";
  if (header_key != (section == Section::kHeader)) return;
  SimpackKey* key = blocks->keys.Find(name);
  if (key == nullptr) return;  // other keys (file, file.mtime, …) are ignored
  double v = 0.0;
  if (!ParseNumber(value, &v)) {
    throw ProfileError(file_name, line_no, ColumnOf(raw_line, value),
                       fmt::format("{}: value \"{}\" is not a finite number", name, value));
  }
  *key = SimpackKey{v, line_no, true};
}

SimpackBlocks ReadSimpackBlocks(std::string_view text, const std::string& file_name) {
  SimpackBlocks blocks;
  SectionTracker sections(file_name);
  bool seen_spline = false, seen_points = false, points_closed = false;
  const std::vector<std::string_view> lines = SplitLines(text);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const int line_no = static_cast<int>(i) + 1;
    const std::string_view line = Trim(StripComment(lines[i]));
    if (line.empty()) continue;
    if (sections.Handle(Lower(line), line_no, &seen_spline, &seen_points, &points_closed)) continue;
    const Section section = sections.section();
    if (section == Section::kPoint) {
      ReadPointLine(lines[i], line, line_no, file_name, &blocks);
    } else if (section == Section::kHeader || section == Section::kSpline) {
      ReadKeyLine(lines[i], line, line_no, section, file_name, &blocks);
    } else {
      throw ProfileError(
          file_name, line_no,
          fmt::format("unexpected text outside the header and spline blocks: \"{}\"", line));
    }
  }
  sections.CheckClosed();
  if (!seen_spline || !seen_points || !points_closed) {
    throw ProfileError(file_name, 0, "no 'spline.begin' … 'point.begin' … 'point.end' block");
  }
  return blocks;
}

/// A 0/1 flag key (false if not given).
bool Flag(const SimpackKeys& keys, const char* name, const std::string& file_name) {
  const SimpackKey& k = keys[name];
  if (!k.given) return false;
  if (k.value != 0.0 && k.value != 1.0) {
    throw ProfileError(file_name, k.line, fmt::format("{} must be 0 or 1, got {}", name, k.value));
  }
  return k.value == 1.0;
}

/// The keys that say how to read the points rather than move them.
struct SimpackFrame {
  bool mirror_y = false, mirror_z = false;
  double len_f = 1000.0;  ///< units.len.f; SIMPACK's default length unit for profiles is mm
};

/// The header's `type`, the mirror flags, the units and the checks of the keys that are read
/// but not applied (notes for those that are ignored).
SimpackFrame ReadFrameKeys(const SimpackKeys& keys, const std::string& file_name,
                           ProfilePoints* out) {
  const SimpackKey& type = keys["type"];
  if (type.given) {
    if (type.value == 0.0) {
      out->kind = ProfileKind::kRail;
    } else if (type.value == 1.0) {
      out->kind = ProfileKind::kWheel;
    } else {
      throw ProfileError(file_name, type.line,
                         fmt::format("type must be 0 (rail) or 1 (wheel), got {}", type.value));
    }
  }
  SimpackFrame frame;
  frame.mirror_y = Flag(keys, "mirror.y", file_name);
  frame.mirror_z = Flag(keys, "mirror.z", file_name);
  Flag(keys, "inversion", file_name);
  if (keys["units.len.f"].given) {
    frame.len_f = keys["units.len.f"].value;
    if (!(frame.len_f > 0.0)) {
      throw ProfileError(file_name, keys["units.len.f"].line,
                         fmt::format("units.len.f must be positive, got {}", frame.len_f));
    }
  } else {
    out->notes.push_back(fmt::format("{}: no units.len.f, assuming mm", file_name));
  }
  if (keys["units.ang.f"].given && !(keys["units.ang.f"].value > 0.0)) {
    throw ProfileError(
        file_name, keys["units.ang.f"].line,
        fmt::format("units.ang.f must be positive, got {}", keys["units.ang.f"].value));
  }
  if (keys["rotate"].given && keys["rotate"].value != 0.0) {
    throw ProfileError(file_name, keys["rotate"].line,
                       "rotate != 0 is not supported (give the rail inclination instead)");
  }
  if (keys["approx.smooth"].given && keys["approx.smooth"].value != 0.0) {
    out->notes.push_back(
        fmt::format("{}: approx.smooth = {} is not applied (points are "
                    "interpolated, not smoothed)",
                    file_name, keys["approx.smooth"].value));
  }
  return frame;
}

}  // namespace

ProfilePoints ParseSimpackProfile(std::string_view text, const std::string& file_name) {
  ProfilePoints out;
  out.file = file_name;
  const SimpackBlocks b = ReadSimpackBlocks(text, file_name);
  out.comment = b.comment;
  const SimpackKeys& keys = b.keys;
  const SimpackFrame frame = ReadFrameKeys(keys, file_name, &out);

  // The keys in SIMPACK's numbered order (profile_io.h). 1: point.dist.min.
  const double dist_min = keys.Or("point.dist.min", 0.0);
  std::vector<std::size_t> kept;
  for (std::size_t i = 0; i < b.y.size(); ++i) {
    if (dist_min > 0.0 && !kept.empty()) {
      const std::size_t j = kept.back();
      if (std::hypot(b.y[i] - b.y[j], b.z[i] - b.z[j]) < dist_min) continue;
    }
    kept.push_back(i);
  }
  const double shift_y = keys.Or("shift.y", 0.0);
  const double shift_z = keys.Or("shift.z", 0.0);
  const bool bound_y = keys["bound.y.min"].given && keys["bound.y.max"].given &&
                       keys["bound.y.min"].value < keys["bound.y.max"].value;
  const bool bound_z = keys["bound.z.min"].given && keys["bound.z.max"].given &&
                       keys["bound.z.min"].value < keys["bound.z.max"].value;
  for (std::size_t i : kept) {
    double yy = b.y[i] + shift_y;  // 2
    double zz = b.z[i] + shift_z;
    if (bound_y && (yy < keys["bound.y.min"].value || yy > keys["bound.y.max"].value))
      continue;  // 4
    if (bound_z) zz = std::clamp(zz, keys["bound.z.min"].value, keys["bound.z.max"].value);
    if (frame.mirror_y) yy = -yy;  // 5
    if (frame.mirror_z) zz = -zz;
    out.y_m.push_back(yy / frame.len_f);   // 7, m
    out.z_m.push_back(-zz / frame.len_f);  // SIMPACK z down -> railfreq z up
    out.line.push_back(b.lines_of_points[i]);
  }
  if (out.y_m.size() < 2) {
    throw ProfileError(file_name, 0,
                       fmt::format("a profile needs at least 2 points, {} left after the "
                                   "header's point.dist.min and bounds",
                                   out.y_m.size()));
  }
  CheckProfilePoints(out, fmt::format("is units.len.f = {:g} right (1000 for a file in mm)?",
                                      frame.len_f));
  return out;
}

ProfilePoints ReadSimpackProfile(const std::filesystem::path& path) {
  return ParseSimpackProfile(ReadTextFile(path), path.string());
}

ProfilePoints ReadProfilePoints(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".prw" || ext == ".prr") return ReadSimpackProfile(path);
  return ReadTwoColumnProfile(path);
}

Profile MakeProfile(const ProfilePoints& points, ProfileKind kind,
                    ProfileInterpolation interpolation, std::vector<std::string>* notes) {
  if (points.kind && *points.kind != kind) {
    throw ProfileError(points.file, 0,
                       fmt::format("the file's header says it is a {} profile, but it is used "
                                   "as a {} profile",
                                   ToString(*points.kind), ToString(kind)));
  }
  auto line_of = [&](int index) {
    return index >= 0 && index < static_cast<int>(points.line.size()) ? points.line[index] : 0;
  };
  VisiblePart part;
  try {
    part = VisibleProfilePart(points.y_m, points.z_m, kind == ProfileKind::kRail);
  } catch (const ProfileShapeError& e) {
    std::string message = e.what();
    if (e.fold_index() >= 0) {
      message = fmt::format(
          "the {} profile is not a function z(y) where it can be touched: it turns back or "
          "runs vertically at line {}, and this point lies {} the part kept",
          ToString(kind), line_of(e.fold_index()),
          kind == ProfileKind::kRail ? "above" : "below");
    }
    throw ProfileError(points.file, line_of(e.point_index()), message);
  }
  if (notes && (part.dropped_before > 0 || part.dropped_after > 0)) {
    notes->push_back(fmt::format(
        "{}: {} profile uses lines {}–{}; {} point(s) before and {} after lie on vertical or "
        "undercut parts that cannot be touched and were dropped",
        points.file, ToString(kind), line_of(part.index.front()), line_of(part.index.back()),
        part.dropped_before, part.dropped_after));
  }
  try {
    return Profile(std::move(part.y_m), std::move(part.z_m), interpolation, points.file);
  } catch (const std::invalid_argument& e) {
    throw ProfileError(points.file, 0, e.what());
  }
}

Profile ReadProfile(const std::filesystem::path& path, ProfileKind kind,
                    ProfileInterpolation interpolation, std::vector<std::string>* notes) {
  const ProfilePoints points = ReadProfilePoints(path);
  if (notes) notes->insert(notes->end(), points.notes.begin(), points.notes.end());
  return MakeProfile(points, kind, interpolation, notes);
}

}  // namespace railfreq::contact
