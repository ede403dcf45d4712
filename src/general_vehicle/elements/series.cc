// SERIES: card, reader, builder (model::AddSeriesSpringDamper) and report description.
#include "railfreq/general_vehicle/elements/series.h"

#include <fmt/format.h>

#include "general_vehicle/internal/element_kind.h"
#include "railfreq/model/series_spring_damper.h"

namespace railfreq::general_vehicle {
namespace {

using units::Quantity;

void ReadSeries(const internal::ElementCard& k, VehicleElementInput* e) {
  auto p = std::make_shared<SeriesParameters>();
  e->point_m = k.Point();
  p->axis = k.TranslationAxis();
  p->damping_n_s_per_m = k.Required("C", Quantity::kDamping, "damping");
  p->stiffness_n_per_m = k.Required("K", Quantity::kStiffness, "series stiffness");
  k.CheckPositive("C", p->damping_n_s_per_m);
  k.CheckPositive("K", p->stiffness_n_per_m);
  k.CheckCoefficient("C", p->damping_n_s_per_m);
  k.CheckCoefficient("K", p->stiffness_n_per_m);
  e->parameters = std::move(p);
}

}  // namespace

std::shared_ptr<const ElementParameters> SeriesParameters::Mirrored() const {
  return std::make_shared<SeriesParameters>(*this);
}

void SeriesParameters::Build(const VehicleElementInput& e, const ElementBuildContext& c) const {
  model::AddSeriesSpringDamper(&c.vehicle(), e.name, c.At(e.body_a, e.point_m),
                               c.At(e.body_b, e.point_m), axis, stiffness_n_per_m,
                               damping_n_s_per_m);
}

std::string SeriesParameters::Describe() const {
  return fmt::format("{}: c {} N s/m in series with k {} N/m", model::AxisName(axis),
                     internal::DescribeValue(damping_n_s_per_m),
                     internal::DescribeValue(stiffness_n_per_m));
}

namespace internal {

const ElementKind& SeriesKind() {
  static const ElementKind kind = MakeElementKind(
      "SERIES", "damper in series with a stiffness, one axis",
      {"A", "B", "X", "Y", "Z", "AXIS", "C", "K", "MIRROR"}, false, ReadSeries);
  return kind;
}

}  // namespace internal
}  // namespace railfreq::general_vehicle
