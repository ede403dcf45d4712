#include "railfreq/sweep/sweep_output.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <numeric>
#include <set>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include "railfreq/core/csv.h"
#include "railfreq/deck/field_value.h"
#include "railfreq/report/heat_map.h"
#include "railfreq/report/svg_plot.h"

namespace railfreq::sweep {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

constexpr std::size_t kMaxListedRanges = 20;

using core::CsvField;

std::string CsvNumber(double v) { return std::isfinite(v) ? deck::FormatNumber(v) : ""; }

Json JsonNumber(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

std::string ValueColumn(const SweepResults& r) {
  return r.unit.empty() ? r.quantity : fmt::format("{} [{}]", r.quantity, r.unit);
}

std::string AxisLabel(const SweepResults& r) {
  return r.unit.empty() ? r.quantity : fmt::format("{} ({})", r.quantity, r.unit);
}

std::string BoundaryLabel(const SweepResults& r, double boundary) {
  const std::string unit = r.unit.empty() || r.unit == "1" ? "" : " " + r.unit;
  return fmt::format("boundary: {} = {}{}", r.quantity, deck::FormatNumber(boundary), unit);
}

std::size_t CountOk(const SweepResults& r) {
  return static_cast<std::size_t>(std::count_if(r.points.begin(), r.points.end(), [](const PointResult& p) {
    return p.evaluation.status == "ok";
  }));
}

std::vector<std::string> PlotNotes(const SweepResults& r) {
  std::vector<std::string> notes{fmt::format("deck: {}", r.deck),
                                 fmt::format("{} points, {} ok", r.points.size(), CountOk(r))};
  for (const ParameterRange& p : r.parameters) {
    notes.push_back(fmt::format("{}: {} values ({})", p.name, p.values.size(),
                                SpacingName(p.spacing)));
  }
  return notes;
}

/// Indices 0..n−1 ordered by values[i].
std::vector<std::size_t> SortedOrder(const std::vector<double>& values) {
  std::vector<std::size_t> order(values.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return values[a] < values[b]; });
  return order;
}

/// Value at each global point (NaN unless ok), P entries.
std::vector<double> ValuesByPoint(const SweepResults& r) {
  std::vector<double> v(r.total_points, kNaN);
  for (const PointResult& p : r.points) {
    if (p.point < v.size() && p.evaluation.status == "ok") v[p.point] = p.evaluation.value;
  }
  return v;
}

std::string LinePlot(const SweepResults& r, std::optional<double> boundary) {
  const ParameterRange& p = r.parameters[0];
  const std::vector<double> by_point = ValuesByPoint(r);
  report::PlotSpec spec;
  spec.title = fmt::format("{} vs {}", r.quantity, p.name);
  spec.subtitle = fmt::format("SWEEP: {}", r.deck);
  spec.x_label = p.name;
  spec.y_label = AxisLabel(r);
  spec.log_x = p.spacing == Spacing::kLog;
  spec.log_y = false;
  spec.id = "railfreq-sweep";
  report::PlotCurve curve;
  curve.label = r.quantity;
  for (std::size_t i : SortedOrder(p.values)) {
    curve.x.push_back(p.values[i]);
    curve.y.push_back(by_point[i]);
  }
  spec.curves.push_back(curve);
  if (boundary) {
    const auto [lo, hi] = std::minmax_element(p.values.begin(), p.values.end());
    spec.curves.push_back({BoundaryLabel(r, *boundary), {*lo, *hi}, {*boundary, *boundary}});
  }
  spec.notes = PlotNotes(r);
  return report::RenderSvg(spec);
}

std::string HeatMapPlot(const SweepResults& r, std::optional<double> boundary) {
  const ParameterRange& px = r.parameters[0];
  const ParameterRange& py = r.parameters[1];
  const std::vector<double> by_point = ValuesByPoint(r);
  const std::vector<std::size_t> ox = SortedOrder(px.values), oy = SortedOrder(py.values);
  report::HeatMapSpec spec;
  spec.title = fmt::format("{} over {} and {}", r.quantity, px.name, py.name);
  spec.subtitle = fmt::format("SWEEP: {}", r.deck);
  spec.x_label = px.name;
  spec.y_label = py.name;
  spec.value_label = AxisLabel(r);
  spec.log_x = px.spacing == Spacing::kLog;
  spec.log_y = py.spacing == Spacing::kLog;
  const std::size_t ny = py.values.size();
  for (std::size_t i : ox) spec.x.push_back(px.values[i]);
  for (std::size_t j : oy) spec.y.push_back(py.values[j]);
  for (std::size_t i : ox) {
    for (std::size_t j : oy) spec.values.push_back(by_point[i * ny + j]);
  }
  if (boundary) {
    spec.contour_level = boundary;
    spec.contour_label = BoundaryLabel(r, *boundary);
  }
  spec.notes = PlotNotes(r);
  spec.id = "railfreq-sweep-heat-map";
  return report::RenderHeatMap(spec);
}

// --- JSON reading -----------------------------------------------------------------------

[[noreturn]] void Bad(const std::string& where, const std::string& why) {
  throw std::runtime_error(fmt::format("{}: {}", where, why));
}

const Json& Member(const Json& object, const char* key, const std::string& where) {
  if (!object.is_object()) Bad(where, "expected an object");
  const auto it = object.find(key);
  if (it == object.end()) Bad(where, fmt::format("missing \"{}\"", key));
  return *it;
}

std::string String(const Json& object, const char* key, const std::string& where) {
  const Json& v = Member(object, key, where);
  if (!v.is_string()) Bad(where, fmt::format("\"{}\" is not a string", key));
  return v.get<std::string>();
}

double NumberOrNull(const Json& object, const char* key, const std::string& where) {
  const Json& v = Member(object, key, where);
  if (v.is_null()) return kNaN;
  if (!v.is_number()) Bad(where, fmt::format("\"{}\" is not a number or null", key));
  return v.get<double>();
}

long Integer(const Json& object, const char* key, const std::string& where) {
  const Json& v = Member(object, key, where);
  if (!v.is_number_integer()) Bad(where, fmt::format("\"{}\" is not an integer", key));
  return v.get<long>();
}

bool SameParameters(const ParameterRange& a, const ParameterRange& b) {
  return a.name == b.name && a.spacing == b.spacing && a.values == b.values && a.texts == b.texts;
}

/// "b = 1,2,3 (list)": the deck texts of the values.
std::string DescribeValues(const ParameterRange& p) {
  std::string texts;
  for (const std::string& t : p.texts) texts += (texts.empty() ? "" : ",") + t;
  return fmt::format("{} = {} ({})", p.name, texts, SpacingName(p.spacing));
}

std::string DescribeParameters(const std::vector<ParameterRange>& ps) {
  std::string s;
  for (const ParameterRange& p : ps) {
    if (!s.empty()) s += ", ";
    s += fmt::format("{} ({} {} values)", p.name, p.values.size(), SpacingName(p.spacing));
  }
  return s;
}

/// "3, 5-9, 12" for ascending indices (at most kMaxListedRanges ranges, then "…").
std::string IndexRanges(const std::vector<std::size_t>& indices) {
  std::string s;
  std::size_t ranges = 0;
  for (std::size_t k = 0; k < indices.size();) {
    std::size_t e = k;
    while (e + 1 < indices.size() && indices[e + 1] == indices[e] + 1) ++e;
    if (ranges == kMaxListedRanges) {
      s += ", …";
      break;
    }
    if (!s.empty()) s += ", ";
    s += e == k ? fmt::format("{}", indices[k]) : fmt::format("{}-{}", indices[k], indices[e]);
    ++ranges;
    k = e + 1;
  }
  return s;
}

}  // namespace

std::optional<double> DefaultBoundary(const std::string& quantity) {
  if (quantity.rfind("min_damping", 0) == 0) return 0.0;
  return std::nullopt;
}

std::string RenderCsv(const SweepResults& r) {
  std::string out = "point";
  for (const ParameterRange& p : r.parameters) out += "," + CsvField(p.name);
  out += "," + CsvField(ValueColumn(r)) + ",status,mode,frequency_hz,message\n";
  for (const PointResult& p : r.points) {
    out += fmt::format("{}", p.point);
    for (double v : p.values) out += "," + CsvNumber(v);
    const Evaluation& e = p.evaluation;
    out += fmt::format(",{},{},{},{},{}\n", CsvNumber(e.value), CsvField(e.status),
                       CsvField(e.mode), CsvNumber(e.frequency_hz), CsvField(e.message));
  }
  return out;
}

nlohmann::ordered_json ToJson(const SweepResults& r) {
  Json j;
  j["program"] = "SWEEP";
  j["deck"] = r.deck;
  j["quantity"] = r.quantity;
  j["unit"] = r.unit;
  Json params = Json::array();
  for (const ParameterRange& p : r.parameters) {
    params.push_back(Json{{"name", p.name},
                          {"spacing", SpacingName(p.spacing)},
                          {"values", p.values},
                          {"texts", p.texts}});
  }
  j["parameters"] = params;
  j["shard"] = Json{{"index", r.shard.index}, {"count", r.shard.count}};
  Json points = Json::array();
  for (const PointResult& p : r.points) {
    Json values = Json::object();
    for (std::size_t k = 0; k < r.parameters.size() && k < p.values.size(); ++k) {
      values[r.parameters[k].name] = p.values[k];
    }
    const Evaluation& e = p.evaluation;
    points.push_back(Json{{"point", p.point},
                          {"params", values},
                          {"value", JsonNumber(e.value)},
                          {"status", e.status},
                          {"mode", e.mode},
                          {"frequency_hz", JsonNumber(e.frequency_hz)},
                          {"message", e.message}});
  }
  j["points"] = points;
  if (!r.timings.phases().empty()) {
    Json timings = Json::object();
    for (const auto& [phase, seconds] : r.timings.phases()) timings[phase] = seconds;
    j["timings_s"] = timings;
  }
  return j;
}

std::string RenderJson(const SweepResults& r) {
  return ToJson(r).dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

SweepResults FromJson(const nlohmann::ordered_json& j, const std::string& where) {
  SweepResults r;
  if (String(j, "program", where) != "SWEEP") Bad(where, "not a railfreq-sweep results.json");
  r.deck = String(j, "deck", where);
  r.quantity = String(j, "quantity", where);
  r.unit = String(j, "unit", where);
  const Json& params = Member(j, "parameters", where);
  if (!params.is_array() || params.empty()) Bad(where, "\"parameters\" is not a non-empty array");
  for (std::size_t k = 0; k < params.size(); ++k) {
    const std::string w = fmt::format("{}: parameters[{}]", where, k);
    ParameterRange p;
    p.name = String(params[k], "name", w);
    if (params[k].contains("spacing")) {
      try {
        p.spacing = ParseSpacing(String(params[k], "spacing", w));
      } catch (const std::invalid_argument& e) {
        Bad(w, e.what());
      }
    }
    const Json& values = Member(params[k], "values", w);
    if (!values.is_array()) Bad(w, "\"values\" is not an array");
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (!values[i].is_number()) Bad(w, fmt::format("values[{}] is not a number", i));
      p.values.push_back(values[i].get<double>());
    }
    if (params[k].contains("texts")) {
      const Json& texts = Member(params[k], "texts", w);
      if (!texts.is_array() || texts.size() != values.size()) {
        Bad(w, "\"texts\" is not an array as long as \"values\"");
      }
      for (std::size_t i = 0; i < texts.size(); ++i) {
        if (!texts[i].is_string()) Bad(w, fmt::format("texts[{}] is not a string", i));
        p.texts.push_back(texts[i].get<std::string>());
      }
    } else {
      for (double v : p.values) p.texts.push_back(deck::FormatNumber(v));
    }
    r.parameters.push_back(std::move(p));
  }
  const Json& shard = Member(j, "shard", where);
  r.shard.index = static_cast<int>(Integer(shard, "index", where + ": shard"));
  r.shard.count = static_cast<int>(Integer(shard, "count", where + ": shard"));
  SweepPlan plan = [&]() {
    try {
      return SweepPlan(r.parameters, r.shard);
    } catch (const std::invalid_argument& e) {
      Bad(where, e.what());
    }
  }();
  r.total_points = plan.total_points();
  const Json& points = Member(j, "points", where);
  if (!points.is_array()) Bad(where, "\"points\" is not an array");
  for (std::size_t k = 0; k < points.size(); ++k) {
    const std::string w = fmt::format("{}: points[{}]", where, k);
    const Json& q = points[k];
    PointResult p;
    const long index = Integer(q, "point", w);
    if (index < 0 || static_cast<std::size_t>(index) >= r.total_points) {
      Bad(w, fmt::format("point {} is outside 0..{}", index, r.total_points - 1));
    }
    p.point = static_cast<std::size_t>(index);
    const Json& values = Member(q, "params", w);
    for (const ParameterRange& pr : r.parameters) {
      const Json& v = Member(values, pr.name.c_str(), w + ": params");
      if (!v.is_number()) Bad(w, fmt::format("params.{} is not a number", pr.name));
      p.values.push_back(v.get<double>());
    }
    if (p.values != plan.Values(p.point)) {
      Bad(w, fmt::format("the parameter values of point {} are not the sweep's", p.point));
    }
    p.evaluation.value = NumberOrNull(q, "value", w);
    p.evaluation.status = String(q, "status", w);
    if (q.contains("mode")) p.evaluation.mode = String(q, "mode", w);
    if (q.contains("frequency_hz")) p.evaluation.frequency_hz = NumberOrNull(q, "frequency_hz", w);
    if (q.contains("message")) p.evaluation.message = String(q, "message", w);
    r.points.push_back(std::move(p));
  }
  std::sort(r.points.begin(), r.points.end(),
            [](const PointResult& a, const PointResult& b) { return a.point < b.point; });
  for (std::size_t k = 1; k < r.points.size(); ++k) {
    if (r.points[k].point == r.points[k - 1].point) {
      Bad(where, fmt::format("point {} appears twice", r.points[k].point));
    }
  }
  return r;
}

SweepResults ReadSweepResults(const std::filesystem::path& dir) {
  const fs::path file = dir / "results.json";
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(fmt::format("cannot read {}", file.string()));
  std::stringstream text;
  text << in.rdbuf();
  Json j;
  try {
    j = Json::parse(text.str());
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(fmt::format("{}: not valid JSON: {}", file.string(), e.what()));
  }
  return FromJson(j, file.string());
}

std::string PlotFileName(const SweepResults& r) {
  if (r.shard.count != 1) return "";
  if (r.parameters.size() == 1) return "sweep.svg";
  if (r.parameters.size() == 2) return "heat_map.svg";
  return "";
}

std::string NoPlotReason(const SweepResults& r) {
  if (!PlotFileName(r).empty()) return "";
  if (r.shard.count != 1) {
    return fmt::format("no plot for shard {} (merge the shards with --merge for the plot)",
                       r.shard.ToString());
  }
  return fmt::format("no plot: {} parameters (a plot is drawn for one or two; see results.csv, "
                     "results.json)",
                     r.parameters.size());
}

std::vector<core::OutputFile> RenderSweepOutputs(const SweepResults& r,
                                                   std::optional<double> boundary) {
  std::vector<core::OutputFile> files;
  files.push_back({"results.csv", RenderCsv(r)});
  files.push_back({"results.json", RenderJson(r)});
  const std::string plot = PlotFileName(r);
  try {
    if (plot == "sweep.svg") files.push_back({plot, LinePlot(r, boundary)});
    if (plot == "heat_map.svg") files.push_back({plot, HeatMapPlot(r, boundary)});
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(fmt::format("{}: {}", plot, e.what()));
  }
  return files;
}

std::vector<std::string> WriteSweepOutputs(const SweepResults& r, const std::filesystem::path& dir,
                                           std::optional<double> boundary) {
  const std::vector<core::OutputFile> files = RenderSweepOutputs(r, boundary);
  core::WriteOutputFiles(files, dir);
  std::vector<std::string> names;
  for (const core::OutputFile& f : files) names.push_back(f.name);
  return names;
}

std::string RenderTable(const SweepResults& r) {
  std::vector<std::string> header{"point"};
  for (const ParameterRange& p : r.parameters) header.push_back(p.name);
  header.push_back(ValueColumn(r));
  header.push_back("status");
  std::vector<std::vector<std::string>> rows;
  for (const PointResult& p : r.points) {
    std::vector<std::string> row{fmt::format("{}", p.point)};
    for (double v : p.values) row.push_back(fmt::format("{:.6g}", v));
    row.push_back(std::isfinite(p.evaluation.value) ? fmt::format("{:.6g}", p.evaluation.value)
                                                    : "-");
    row.push_back(p.evaluation.status);
    rows.push_back(std::move(row));
  }
  std::vector<std::size_t> width(header.size());
  for (std::size_t c = 0; c < header.size(); ++c) {
    width[c] = header[c].size();
    for (const auto& row : rows) width[c] = std::max(width[c], row[c].size());
  }
  std::string out;
  const auto line = [&](const std::vector<std::string>& cells) {
    std::string s;
    for (std::size_t c = 0; c < cells.size(); ++c) {
      if (c > 0) s += "  ";
      // Status is text (left-aligned, last); the rest are numbers (right-aligned).
      s += c + 1 == cells.size() ? cells[c] : fmt::format("{:>{}}", cells[c], width[c]);
    }
    out += s + "\n";
  };
  line(header);
  for (const auto& row : rows) line(row);
  return out;
}

std::string SummaryLine(const SweepResults& r, const std::filesystem::path& dir,
                        const std::vector<std::string>& files) {
  std::map<std::string, std::size_t> counts;
  for (const PointResult& p : r.points) ++counts[p.evaluation.status];
  std::string statuses;
  if (counts.count("ok") != 0) statuses = fmt::format("{} ok", counts["ok"]);
  for (const auto& [status, n] : counts) {
    if (status == "ok") continue;
    statuses += fmt::format("{}{} {}", statuses.empty() ? "" : ", ", n, status);
  }
  const PointResult* least = nullptr;
  const PointResult* greatest = nullptr;
  for (const PointResult& p : r.points) {
    if (p.evaluation.status != "ok") continue;
    if (least == nullptr || p.evaluation.value < least->evaluation.value) least = &p;
    if (greatest == nullptr || p.evaluation.value > greatest->evaluation.value) greatest = &p;
  }
  const std::string unit = r.unit.empty() || r.unit == "1" ? "" : " " + r.unit;
  std::string extremes;
  if (least != nullptr) {
    extremes = fmt::format("; least {:.6g}{} at point {}, greatest {:.6g}{} at point {}",
                           least->evaluation.value, unit, least->point,
                           greatest->evaluation.value, unit, greatest->point);
  }
  std::string names;
  for (const std::string& f : files) names += (names.empty() ? "" : ", ") + f;
  return fmt::format("SUMMARY: {} {} (shard {} of {}), {}{}; outputs in {}/ ({})", r.points.size(),
                     r.points.size() == 1 ? "point" : "points", r.shard.ToString(),
                     r.total_points, statuses.empty() ? "no points" : statuses, extremes,
                     dir.string(), names);
}

SweepResults MergeShards(const std::vector<SweepResults>& shards,
                         const std::vector<std::string>& names) {
  if (shards.empty()) throw std::runtime_error("--merge: no shard outputs given");
  if (names.size() != shards.size()) {
    throw std::runtime_error("MergeShards: one name per shard is needed");
  }
  const SweepResults& first = shards[0];
  for (std::size_t s = 1; s < shards.size(); ++s) {
    const SweepResults& o = shards[s];
    const auto differ = [&](const std::string& what, const std::string& a, const std::string& b) {
      throw std::runtime_error(fmt::format("--merge: {} has {} '{}' but {} has '{}'", names[s], what,
                                           b, names[0], a));
    };
    if (o.deck != first.deck) differ("deck", first.deck, o.deck);
    if (o.quantity != first.quantity) differ("quantity", first.quantity, o.quantity);
    if (o.unit != first.unit) differ("unit", first.unit, o.unit);
    if (o.shard.count != first.shard.count) {
      differ("shard count", fmt::format("{}", first.shard.count), fmt::format("{}", o.shard.count));
    }
    if (o.parameters.size() != first.parameters.size()) {
      differ("parameters", DescribeParameters(first.parameters), DescribeParameters(o.parameters));
    }
    for (std::size_t k = 0; k < o.parameters.size(); ++k) {
      if (!SameParameters(o.parameters[k], first.parameters[k])) {
        differ(fmt::format("parameter {}", k + 1), DescribeValues(first.parameters[k]),
               DescribeValues(o.parameters[k]));
      }
    }
  }
  SweepResults merged;
  merged.deck = first.deck;
  merged.quantity = first.quantity;
  merged.unit = first.unit;
  merged.parameters = first.parameters;
  merged.shard = Shard{1, 1};
  const SweepPlan plan(merged.parameters);
  merged.total_points = plan.total_points();
  std::vector<int> owner(merged.total_points, -1);
  std::vector<const PointResult*> by_point(merged.total_points, nullptr);
  for (std::size_t s = 0; s < shards.size(); ++s) {
    for (const PointResult& p : shards[s].points) {
      if (p.point >= merged.total_points) {
        throw std::runtime_error(fmt::format("--merge: {}: point {} is outside 0..{}", names[s],
                                             p.point, merged.total_points - 1));
      }
      if (p.values != plan.Values(p.point)) {
        throw std::runtime_error(fmt::format(
            "--merge: {}: the parameter values of point {} are not the sweep's", names[s], p.point));
      }
      const Shard& shard = shards[s].shard;
      if (shard.count >= 1 && p.point % static_cast<std::size_t>(shard.count) !=
                                  static_cast<std::size_t>(shard.index - 1)) {
        throw std::runtime_error(fmt::format("--merge: {}: point {} does not belong to its shard {}",
                                             names[s], p.point, shard.ToString()));
      }
      if (owner[p.point] >= 0) {
        throw std::runtime_error(fmt::format("--merge: point {} is in both {} and {}", p.point,
                                             names[static_cast<std::size_t>(owner[p.point])],
                                             names[s]));
      }
      owner[p.point] = static_cast<int>(s);
      by_point[p.point] = &p;
    }
  }
  std::vector<std::size_t> missing;
  for (std::size_t p = 0; p < merged.total_points; ++p) {
    if (by_point[p] == nullptr) missing.push_back(p);
  }
  if (!missing.empty()) {
    throw std::runtime_error(fmt::format("--merge: the shards are incomplete; missing points: {} "
                                         "({} of {})",
                                         IndexRanges(missing), missing.size(),
                                         merged.total_points));
  }
  for (const PointResult* p : by_point) merged.points.push_back(*p);
  return merged;
}

}  // namespace railfreq::sweep
