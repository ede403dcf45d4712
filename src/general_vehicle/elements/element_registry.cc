// The registry of the general deck's element kinds (general_vehicle/internal/element_kind.h).
// Adding a kind: its model::ForceElement, its file here (card, reader, builder, report
// description) and its line below.
#include "general_vehicle/internal/element_kind.h"

namespace railfreq::general_vehicle::internal {

const ElementKind& SpringKind();
const ElementKind& AntiRollKind();
const ElementKind& SeriesKind();
const ElementKind& RodKind();
const ElementKind& BumpstopKind();
const ElementKind& DamperKind();
const ElementKind& FrictionKind();

const std::vector<const ElementKind*>& ElementKinds() {
  static const std::vector<const ElementKind*> kinds = {
      &SpringKind(), &AntiRollKind(), &SeriesKind(), &RodKind(),
      &BumpstopKind(), &DamperKind(), &FrictionKind(),
  };
  return kinds;
}

const ElementKind* FindElementKind(const std::string& name) {
  for (const ElementKind* kind : ElementKinds()) {
    if (kind->card.name == name) return kind;
  }
  return nullptr;
}

}  // namespace railfreq::general_vehicle::internal
