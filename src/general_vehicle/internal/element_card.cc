#include "general_vehicle/internal/element_kind.h"

#include <cmath>

#include <fmt/format.h>

#include "general_vehicle/internal/vehicle_axes.h"
#include "railfreq/deck/field_value.h"
#include "railfreq/units/si_magnitude.h"
#include "railfreq/units/units.h"

namespace railfreq::general_vehicle::internal {

using units::Quantity;

Eigen::Vector3d ElementCard::Point(const char* kx, const char* ky, const char* kz,
                                   const Eigen::Vector3d& fallback_m) const {
  Eigen::Vector3d p;
  p.x() = RealOr(kx, Quantity::kLengthInches, fallback_m.x() - offset_m_.x());
  p.y() = RealOr(ky, Quantity::kLengthInches, fallback_m.y() - offset_m_.y());
  p.z() = RealOr(kz, Quantity::kLengthInches, fallback_m.z() - offset_m_.z());
  return p + offset_m_;
}

model::Axis ElementCard::TranslationAxis() const {
  const deck::Field* f = Find("AXIS");
  if (!f) throw CardError("missing field AXIS= (x, y or z)");
  const auto a = ParseAxis(f->text);
  if (!a || static_cast<int>(*a) > 2) {
    throw Error(*f, "AXIS", fmt::format("expected x, y or z, got '{}'", f->text));
  }
  return *a;
}

ElementLine ElementCard::AxisOrLine(const Eigen::Vector3d& point_m) const {
  ElementLine line;
  const deck::Field* axis = Find("AXIS");
  const deck::Field* b = nullptr;
  for (const char* key : {"XB", "YB", "ZB"}) {
    if (!b) b = Find(key);
  }
  if (axis && b) throw Error(*b, b->key, "give AXIS= or the B point XB= YB= ZB=, not both");
  if (!axis && !b) {
    throw CardError("missing field AXIS= (x, y or z) or XB= YB= ZB= (the B point of a line)");
  }
  if (axis) {
    line.axis = TranslationAxis();
    line.point_b_m = point_m;
    line.direction = Eigen::Vector3d::Unit(static_cast<int>(line.axis));
    return line;
  }
  line.along_axis = false;
  line.point_b_m = Point("XB", "YB", "ZB", point_m);
  if ((line.point_b_m - point_m).norm() < 1e-9) {
    throw Error(*b, b->key, "the B point coincides with the A point X= Y= Z=");
  }
  line.direction = (line.point_b_m - point_m).normalized();
  return line;
}

std::pair<double, double> ElementCard::StiffnessAndDamping(Quantity qk, Quantity qc,
                                                       const char* what) const {
  const double k = Required("K", qk, what);
  const double c = RealOr("C", qc, 0.0);
  CheckNonNegative("K", k);
  CheckNonNegative("C", c);
  CheckCoefficient("K", k);
  CheckCoefficient("C", c);
  return {k, c};
}

void ElementCard::CheckCoefficient(const std::string& key, double value) const {
  const double a = std::abs(value);
  if (a == 0.0 || (a >= kMinElementCoefficient && a <= kMaxElementCoefficient)) return;
  const deck::Field* f = Find(key);
  if (f == nullptr) return;
  throw Error(*f, key,
              fmt::format("{} ({:g} in SI units) is outside the plausible magnitude {:g} to {:g} "
                          "of a stiffness or damping coefficient (give 0 for none)",
                          f->text, value, kMinElementCoefficient, kMaxElementCoefficient));
}

double ElementCard::TableValue(size_t i, Quantity q) const {
  const deck::Field& f = *positional()[i];
  const auto v = deck::ParseReal(f.text);
  if (!v) throw TableError(i, deck::TypeMismatchMessage(deck::FieldType::kReal, f.text));
  const double si = units::ToSi(q, units(), *v, gravity_mps2());
  const std::string problem = units::SiMagnitudeProblem(q, units(), *v, si);
  if (!problem.empty()) throw TableError(i, problem);
  return si;
}

deck::DeckError ElementCard::TableError(size_t i, const std::string& message) const {
  return Error(*positional()[i], fmt::format("value {}", i + 1), message);
}

}  // namespace railfreq::general_vehicle::internal
