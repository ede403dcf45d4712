// SPRING: card, reader, builder (model::Bushing) and report description.
#include "railfreq/general_vehicle/elements/spring.h"

#include <fmt/format.h>

#include "general_vehicle/internal/element_kind.h"
#include "railfreq/core/text.h"
#include "railfreq/model/bushing.h"
#include "railfreq/units/units.h"

namespace railfreq::general_vehicle {
namespace {

using units::Quantity;

const char* const kDiagonalK[6] = {"KX", "KY", "KZ", "KROLL", "KPITCH", "KYAW"};
const char* const kDiagonalC[6] = {"CX", "CY", "CZ", "CROLL", "CPITCH", "CYAW"};

std::vector<std::string> SpringKeys() {
  std::vector<std::string> keys = {"A", "B", "X", "Y", "Z", "MIRROR", "FRAME"};
  for (int i = 0; i < 6; ++i) {
    keys.push_back(kDiagonalK[i]);
    keys.push_back(kDiagonalC[i]);
  }
  for (int i = 1; i <= 6; ++i) {
    for (int j = i + 1; j <= 6; ++j) {
      keys.push_back(fmt::format("K{}{}", i, j));
      keys.push_back(fmt::format("C{}{}", i, j));
    }
  }
  return keys;
}

void ReadSpring(const internal::ElementCard& k, VehicleElementInput* e) {
  auto p = std::make_shared<SpringParameters>();
  e->point_m = k.Point();
  for (int i = 0; i < 6; ++i) {
    const Quantity qk = i < 3 ? Quantity::kStiffness : Quantity::kRotationalStiffness;
    const Quantity qc = i < 3 ? Quantity::kDamping : Quantity::kRotationalDamping;
    p->stiffness(i, i) = k.RealOr(kDiagonalK[i], qk, 0.0);
    p->damping(i, i) = k.RealOr(kDiagonalC[i], qc, 0.0);
    k.CheckNonNegative(kDiagonalK[i], p->stiffness(i, i));
    k.CheckNonNegative(kDiagonalC[i], p->damping(i, i));
    k.CheckCoefficient(kDiagonalK[i], p->stiffness(i, i));
    k.CheckCoefficient(kDiagonalC[i], p->damping(i, i));
  }
  for (int i = 0; i < 6; ++i) {
    for (int j = i + 1; j < 6; ++j) {
      const bool mixed = (i < 3) != (j < 3);
      const Quantity qk = mixed ? Quantity::kForce
                                : (i < 3 ? Quantity::kStiffness : Quantity::kRotationalStiffness);
      const Quantity qc = i < 3 && j < 3 ? Quantity::kDamping : Quantity::kRotationalDamping;
      const std::string kk = fmt::format("K{}{}", i + 1, j + 1);
      const std::string ck = fmt::format("C{}{}", i + 1, j + 1);
      if (const deck::Field* f = k.Find(ck); f && mixed && k.units() == units::UnitSystem::kUs) {
        throw k.Error(*f, ck, "translation–rotation damping coupling needs UNITS SI");
      }
      const double kv = k.RealOr(kk, qk, 0.0), cv = k.RealOr(ck, qc, 0.0);
      k.CheckCoefficient(kk, kv);
      k.CheckCoefficient(ck, cv);
      p->stiffness(i, j) = p->stiffness(j, i) = kv;
      p->damping(i, j) = p->damping(j, i) = cv;
    }
  }
  if (p->stiffness.isZero(0.0) && p->damping.isZero(0.0)) {
    throw k.CardError("the spring has no stiffness and no damping (give KX…, CX…)");
  }
  if (const deck::Field* f = k.Find("FRAME")) {
    const std::string v = core::Upper(f->text);
    if (v != "TRACK" && v != "A") {
      throw k.Error(*f, "FRAME",
                    "must be TRACK (the force keeps its direction in the track frame) or A "
                    "(its components turn with body A), got '" + f->text + "'");
    }
    p->turns_with_a = v == "A";
  }
  e->parameters = std::move(p);
}

}  // namespace

std::shared_ptr<const ElementParameters> SpringParameters::Mirrored() const {
  auto m = std::make_shared<SpringParameters>(*this);
  const int odd[6] = {0, 1, 0, 1, 0, 1};
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      if ((odd[i] + odd[j]) % 2 == 1) {
        m->stiffness(i, j) = -m->stiffness(i, j);
        m->damping(i, j) = -m->damping(i, j);
      }
    }
  }
  return m;
}

void SpringParameters::Build(const VehicleElementInput& e, const ElementBuildContext& c) const {
  c.vehicle().AddElement(std::make_shared<model::Bushing>(
      e.name, c.At(e.body_a, e.point_m), c.At(e.body_b, e.point_m), stiffness, damping,
      turns_with_a ? model::Bushing::ForceFrame::kBodyA : model::Bushing::ForceFrame::kTrack));
}

std::string SpringParameters::Describe() const {
  static const char* kAxis[6] = {"x", "y", "z", "roll", "pitch", "yaw"};
  using internal::DescribeValue;
  std::string s;
  auto add = [&](const std::string& t) { s += (s.empty() ? "" : ", ") + t; };
  for (int i = 0; i < 6; ++i) {
    for (int j = i; j < 6; ++j) {
      const char* unit_k = i < 3 && j < 3 ? "N/m" : (i >= 3 && j >= 3 ? "N m/rad" : "N/rad");
      const std::string pair = i == j ? kAxis[i] : fmt::format("{}-{}", kAxis[i], kAxis[j]);
      if (stiffness(i, j) != 0.0) {
        add(fmt::format("k{} {} {}", pair, DescribeValue(stiffness(i, j)), unit_k));
      }
      if (damping(i, j) != 0.0) add(fmt::format("c{} {}", pair, DescribeValue(damping(i, j))));
    }
  }
  if (turns_with_a) add("frame turning with A");
  return s;
}

namespace internal {

const ElementKind& SpringKind() {
  static const ElementKind kind = MakeElementKind(
      "SPRING", "6×6 linear spring–damper at one point (bushing)", SpringKeys(), false, ReadSpring);
  return kind;
}

}  // namespace internal
}  // namespace railfreq::general_vehicle
