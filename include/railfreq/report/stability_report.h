#pragma once
/// A self-contained HTML report of a linear stability analysis: tables, inline SVG
/// figures (RenderSvg plots and a plan-view drawing of the mode shape at onset), inline
/// CSS, no scripts and no network references (the only URIs are the XHTML and SVG
/// namespace names). The document is HTML5 and well-formed XML (XHTML-compatible), and
/// identical input gives byte-identical output (the renderer reads no clock).
///
/// Document structure (stable, so tests can find things):
///   <h1> title, <p class="generated">, <nav class="contents">, then
///   <section id="summary">, "model", "contact", "eigenvalues", "plots",
///   "critical-speed", "notes", each opening with an <h2>.
///   Tables: <table class="data"> with <caption>, <thead> and <tbody>; a cell that reads
///   as a number (digits with sign, point, exponent, ±, i, %, …) gets class="num" (right
///   aligned), and so does the header of a column of numbers. A table without rows is a
///   <p class="empty"> line.
///   Figures: <figure><svg …>…</svg><figcaption>…</figcaption></figure>.
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "railfreq/report/plan_view.h"
#include "railfreq/report/svg_plot.h"

namespace railfreq::report {

struct ReportTable {
  std::string caption;
  std::vector<std::string> header;            ///< column titles with units, e.g. "Frequency (Hz)"
  std::vector<std::vector<std::string>> rows; ///< already formatted cells
};

struct StabilityReport {
  std::string title;            ///< deck title
  std::string deck_file;
  std::string generated_by;     ///< e.g. "railfreq-stability 0.x, 2026-12-13" (supplied by the caller)
  std::vector<std::pair<std::string, std::string>> summary;   ///< key facts, in order (label, value)
  ReportTable bodies;           ///< model summary: bodies, masses, inertias
  ReportTable suspension;       ///< suspension elements
  ReportTable contact;          ///< conicity used and how it was obtained, creep coefficients
  ReportTable eigen_table;      ///< eigenvalues at the design speed, with labels
  ReportTable real_roots;       ///< real roots (first-order states), listed apart; may be empty
  std::vector<PlotSpec> plots;  ///< each rendered with RenderSvg and inlined; distinct PlotSpec::id
  bool has_critical_speed = false;
  std::string critical_statement;   ///< e.g. "Linear critical speed 62.31 m/s (224.3 km/h): …"
  ReportTable crossings;        ///< every threshold crossing in the range
  std::vector<PlanViewBody> onset_shape;   ///< mode shape at onset, plan view; empty: no drawing
  std::string onset_caption;
  /// Optional, inside "critical-speed" after the onset shape, under
  /// <h3 id="nonlinear-critical-speed">: the time-domain (ramp method) critical speeds
  /// against the linear ones (railfreq-timesim --critical-ramp), with its figure.
  std::string nonlinear_statement;
  ReportTable nonlinear_comparison;        ///< no rows: the part is left out
  std::optional<PlotSpec> nonlinear_plot;
  std::vector<std::string> notes;          ///< rendered as paragraphs
  std::string plan_view_id = "onset-shape";  ///< id prefix of the plan-view SVG
};

/// The HTML5 document (UTF-8): <h1> title, a generated-by line, then sections in this
/// order, each a <section id="..."> with an <h2>: "summary", "model" (bodies + suspension
/// tables), "contact", "eigenvalues" (eigen table, real roots), "plots" (each inlined SVG
/// in a <figure> with <figcaption>), "critical-speed" (statement, crossings table, plan
/// view), "notes". All text XML-escaped. Well-formed XML as well (every element closed,
/// attributes quoted, no bare '&').
/// @throws std::invalid_argument if a table row has more cells than its header, two
///         plots share an id (or one equals plan_view_id), or RenderSvg/RenderPlanView throw.
std::string RenderStabilityReportHtml(const StabilityReport& report);

/// Writes the document atomically (core::WriteFileAtomically: a temporary file in the same
/// directory, then a rename over `file`; an existing file is replaced). The directory is not
/// created.
/// @throws std::invalid_argument as RenderStabilityReportHtml (before any I/O);
///         std::runtime_error on I/O failure (e.g. the directory does not exist), leaving
///         no partial or temporary file.
void WriteStabilityReport(const StabilityReport& report, const std::filesystem::path& file);

}  // namespace railfreq::report
