// DAMPER: card, reader, builder (model::TabulatedDamper) and report description.
#include "railfreq/general_vehicle/elements/damper.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "general_vehicle/internal/element_kind.h"
#include "railfreq/model/tabulated_damper.h"
#include "railfreq/units/units.h"

namespace railfreq::general_vehicle {
namespace {

using units::Quantity;

void ReadDamper(const internal::ElementCard& k, VehicleElementInput* e) {
  auto p = std::make_shared<DamperParameters>();
  e->point_m = k.Point();
  p->line = k.AxisOrLine(e->point_m);
  const auto& pos = k.positional();
  const size_t n = pos.size() - 1;
  if (n < 4 || n % 2 != 0) {
    throw k.CardError(fmt::format(
        "expected the force-velocity table as pairs v1 F1 v2 F2 … (at least 2 pairs), got {} "
        "values",
        n));
  }
  for (size_t i = 1; i < pos.size(); ++i) {
    const bool velocity = (i % 2) == 1;
    // US decks: velocities in in/s (the length unit per second), forces in lb.
    const double si = k.TableValue(i, velocity ? Quantity::kLengthInches : Quantity::kForce);
    std::vector<double>& column = velocity ? p->table_velocity_mps : p->table_force_n;
    if (velocity && !column.empty() && !(si > column.back())) {
      throw k.TableError(i, "velocities must be strictly increasing");
    }
    if (!velocity && !column.empty() && si < column.back()) {
      throw k.TableError(i, "forces must not decrease (a passive damper)");
    }
    column.push_back(si);
  }
  double scale = 0.0;
  for (double f : p->table_force_n) scale = std::max(scale, std::abs(f));
  const double f0 = model::InterpolateForceTable(p->table_velocity_mps, p->table_force_n, 0.0);
  if (!(std::abs(f0) <= 1e-9 * scale)) {
    throw k.CardError(fmt::format(
        "the table must pass through F(0) = 0 (a point 0 0, or a segment through 0); it gives "
        "F(0) = {:.6g} {}",
        units::FromSi(Quantity::kForce, k.units(), f0, k.gravity_mps2()),
        units::DeckUnitName(Quantity::kForce, k.units())));
  }
  e->parameters = std::move(p);
}

}  // namespace

std::shared_ptr<const ElementParameters> DamperParameters::Mirrored() const {
  auto m = std::make_shared<DamperParameters>(*this);
  m->line = line.Mirrored();
  return m;
}

void DamperParameters::Build(const VehicleElementInput& e, const ElementBuildContext& c) const {
  const auto damper = std::make_shared<model::TabulatedDamper>(
      e.name, c.At(e.body_a, e.point_m), c.At(e.body_b, line.point_b_m), line.direction,
      table_velocity_mps, table_force_n);
  c.vehicle().AddElement(damper);
  const double below = damper->TangentDamping(-1e-12), at = damper->TangentDamping(0.0);
  if (below != at) {
    c.Note(fmt::format(
        "DAMPER {}: the table's slope changes at v = 0 ({:.6g} N s/m below, {:.6g} N s/m "
        "above); the linear analyses use the slope above (extension)",
        e.name, below, at));
  }
}

std::string DamperParameters::Describe() const {
  using internal::DescribeValue;
  return fmt::format("force-velocity table, {} points, {} to {} N at {} to {} m/s",
                     table_velocity_mps.size(), DescribeValue(table_force_n.front()),
                     DescribeValue(table_force_n.back()), DescribeValue(table_velocity_mps.front()),
                     DescribeValue(table_velocity_mps.back()));
}

namespace internal {

const ElementKind& DamperKind() {
  static const ElementKind kind = MakeElementKind(
      "DAMPER", "force–velocity table along an axis or a line",
      {"A", "B", "X", "Y", "Z", "XB", "YB", "ZB", "AXIS", "MIRROR"}, true, ReadDamper);
  return kind;
}

}  // namespace internal
}  // namespace railfreq::general_vehicle
