#pragma once
// The blend of ProfileWheelsetContact's widened-gauge tables (profile_wheelset_contact.h,
// SetGaugeWideningTables): which tables a frame's gauge widening w is met with, and the
// blend of two evaluations.
#include <vector>

#include "railfreq/contact/contact_table.h"
#include "railfreq/contact/gauge_widening_tables.h"
#include "railfreq/model/profile_wheelset_contact.h"

namespace railfreq::model::internal {

// The two tables around w (the nominal one at w = 0 among them) with the weights 1 − t and t,
// t = (w − w_j)/(w_{j+1} − w_j), each with its residual half widening (w − w_j)/2; one table
// (n = 1) at a node, beyond the tabulated range (the end table) or without widened tables.
struct TableBlend {
  int n = 1;
  const contact::ContactLookupTable* table[2] = {nullptr, nullptr};
  double half_residual[2] = {0.0, 0.0};
  double weight[2] = {1.0, 0.0};
};

// `widened` sorted by widening, without w = 0.
TableBlend PickTables(const contact::ContactLookupTable& nominal,
                      const std::vector<contact::GaugeWideningTable>& widened, double w);

// wa a + wb b for every per-wheel value; the patches where both have as many (else those of
// the heavier weight), the kinds and activity of the heavier one.
ProfileContactEvaluation BlendEvaluations(const ProfileContactEvaluation& a,
                                          const ProfileContactEvaluation& b, double wa, double wb);

}  // namespace railfreq::model::internal
