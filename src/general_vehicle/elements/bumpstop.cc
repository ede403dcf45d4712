// BUMPSTOP: card, reader, builder (model::Bumpstop) and report description.
#include "railfreq/general_vehicle/elements/bumpstop.h"

#include <fmt/format.h>

#include "general_vehicle/internal/element_kind.h"
#include "railfreq/model/bumpstop.h"

namespace railfreq::general_vehicle {
namespace {

using units::Quantity;

void ReadBumpstop(const internal::ElementCard& k, VehicleElementInput* e) {
  auto p = std::make_shared<BumpstopParameters>();
  e->point_m = k.Point();
  p->axis = k.TranslationAxis();
  const auto& pos = k.positional();
  const size_t n = pos.size() - 1;
  if (n < 4 || n % 2 != 0) {
    throw k.CardError(fmt::format(
        "expected the force table as pairs d1 F1 d2 F2 … (at least 2 pairs), got {} values", n));
  }
  for (size_t i = 1; i < pos.size(); ++i) {
    const bool deflection = (i % 2) == 1;
    const double si = k.TableValue(i, deflection ? Quantity::kLengthInches : Quantity::kForce);
    if (!(si >= 0.0)) throw k.TableError(i, fmt::format("must be >= 0, got {}", pos[i]->text));
    std::vector<double>& column = deflection ? p->table_deflection_m : p->table_force_n;
    if (deflection && !column.empty() && !(si > column.back())) {
      throw k.TableError(i, "deflections must increase");
    }
    if (!deflection && column.empty() && si != 0.0) {
      throw k.TableError(i, "the first force must be 0 (the first deflection is the clearance)");
    }
    if (!deflection && !column.empty() && si < column.back()) {
      throw k.TableError(i, "forces must not decrease");
    }
    column.push_back(si);
  }
  e->parameters = std::move(p);
}

}  // namespace

std::shared_ptr<const ElementParameters> BumpstopParameters::Mirrored() const {
  return std::make_shared<BumpstopParameters>(*this);
}

void BumpstopParameters::Build(const VehicleElementInput& e, const ElementBuildContext& c) const {
  c.vehicle().AddElement(std::make_shared<model::Bumpstop>(
      e.name, c.At(e.body_a, e.point_m), c.At(e.body_b, e.point_m), axis, table_deflection_m,
      table_force_n));
}

std::string BumpstopParameters::Describe() const {
  return fmt::format("{}: clearance {} mm, {} table points (tangent 0 at rest)",
                     model::AxisName(axis), internal::DescribeValue(table_deflection_m.front() * 1e3),
                     table_deflection_m.size());
}

namespace internal {

const ElementKind& BumpstopKind() {
  static const ElementKind kind =
      MakeElementKind("BUMPSTOP", "force table with clearance, one axis",
                      {"A", "B", "X", "Y", "Z", "AXIS", "MIRROR"}, true, ReadBumpstop);
  return kind;
}

}  // namespace internal
}  // namespace railfreq::general_vehicle
