#pragma once
/// Contact lookup tables of one profile pair at widened track gauges (issue 17, Manchester
/// track case 3). A gauge widening w (the rails' y_L − y_R in the track frame, m; < 0
/// narrows) moves each rail outwards by w/2. The nominal table covers each wheel only as far
/// as its rail stays within y_max of the wheelset's shift; these tables hold the geometry of
/// the whole wheelset (both wheels, their common rigid pose) on the track of gauge G + w_j:
///   w_j = j · kGaugeTableStepM, j ≠ 0, for every j with w_j in the step-rounded hull of
///   [w_min, w_max] (j = 0 is the caller's nominal table),
///   half range y_max,j = y_max + w_j/2 rounded up to the table step (the flange contact moves
///   out by w_j/2, so each table keeps the nominal table's margin beyond it),
/// each computed by ContactLookupTable::Compute on ContactGeometry(setup with G + w_j), on
/// up to `threads` threads (0: the hardware's, at most 8). The model::ProfileWheelsetContact
/// blends the two tables around a frame's widening (profile_wheelset_contact.h).
#include <memory>
#include <vector>

#include "railfreq/contact/contact_geometry.h"
#include "railfreq/contact/contact_table.h"

namespace railfreq::contact {

/// Spacing of the widened-gauge tables (m): each wheel is then at most 1 mm from a node of
/// widening, where the table's rigid pose is exact (ProfileWheelsetContact's blend).
inline constexpr double kGaugeTableStepM = 2e-3;
/// The widest and the narrowest gauge tabulated (m).
inline constexpr double kMaxGaugeWideningM = 0.06;
inline constexpr double kMaxGaugeNarrowingM = 0.01;

struct GaugeWideningTable {
  double widening_m = 0.0;   ///< w_j
  std::shared_ptr<const ContactLookupTable> table;
};

/// The tables of the file comment, sorted by w_j; empty if [w_min, w_max] rounds to {0}.
/// @throws std::invalid_argument if a bound is not finite, w_min > w_max, w_max beyond
///         kMaxGaugeWideningM or w_min below −kMaxGaugeNarrowingM, or the options are invalid;
///         core::NumericalError naming w_j if a table cannot be computed.
std::vector<GaugeWideningTable> ComputeGaugeWideningTables(const WheelsetTrackSetup& setup,
                                                           double min_widening_m,
                                                           double max_widening_m,
                                                           const ContactTableOptions& options = {},
                                                           int threads = 0);

}  // namespace railfreq::contact
