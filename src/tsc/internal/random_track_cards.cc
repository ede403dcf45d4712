#include "tsc/internal/random_track_cards.h"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "railfreq/deck/deck_error.h"
#include "railfreq/psd/track_spectrum_spec.h"

namespace railfreq::tsc::internal {

void AddRandomTrackCards(deck::Schema* s) {
  s->Add("PSD", "Track spectrum for the random response (e.g. ERRI:high, FRA:4)",
         deck::FieldType::kText)
      .Optional();
  s->Add("PSDBAND", "Band of the random response's band rms (default 0.4 10)",
         deck::FieldType::kReal, units::Quantity::kFrequency)
      .Count(2, 2)
      .Constrain(deck::Constraint::Positive().StrictlyIncreasing())
      .Optional();
}

RandomTrackCard ReadRandomTrackCard(const deck::ValidatedDeck& v,
                                    const std::vector<psd::Irregularity>& wanted,
                                    const std::string& speed_problem) {
  RandomTrackCard card;
  if (!v.Has("PSD")) {
    if (v.Has("PSDBAND")) throw v.UnusedCard("PSDBAND", "without PSD");
    return card;
  }
  if (!speed_problem.empty()) {
    throw v.CardError("PSD", "a random response needs a constant speed (" + speed_problem + ")");
  }
  const deck::CheckedCard& c = v.Get("PSD");
  card.spec = c.texts.at(0);
  card.where = c.value_where.at(0);
  psd::TrackSpec spec;
  try {
    spec = psd::ParseTrackSpec(card.spec);
  } catch (const std::invalid_argument& e) {
    throw v.ValueError("PSD", 0, e.what());
  }
  auto names = [&](const std::vector<psd::Irregularity>& list) {
    std::string s;
    for (size_t i = 0; i < list.size(); ++i) {
      s += (i == 0 ? "" : i + 1 == list.size() ? " and " : ", ") + std::string(psd::ToString(list[i]));
    }
    return s;
  };
  if (spec.component) {
    if (std::find(wanted.begin(), wanted.end(), *spec.component) == wanted.end()) {
      throw v.ValueError("PSD", 0,
                         "track spec '" + card.spec + "' names the " +
                             psd::ToString(*spec.component) + " component; this program takes " +
                             names(wanted));
    }
    card.components = {*spec.component};
    for (psd::Irregularity w : wanted) {
      if (w != *spec.component) card.omitted.push_back(w);
    }
  } else {
    for (psd::Irregularity w : wanted) {
      if (!psd::Provides(spec, w)) {
        std::string hint;
        if (wanted.size() > 1) {
          hint = "; give a spec with " + names(wanted) + " (ERRI:…, FRA-SEED003:…) or name one "
                 "component, e.g. '" + card.spec + ":" + psd::ToString(wanted.front()) + "'";
        }
        throw v.ValueError("PSD", 0,
                           "track spec '" + card.spec + "' has no " + psd::ToString(w) +
                               " spectrum (this program takes " + names(wanted) + ")" + hint);
      }
      card.components.push_back(w);
    }
  }
  if (v.Has("PSDBAND")) {
    card.band_lo_hz = v.Si("PSDBAND", 1.0, 0);
    card.band_hi_hz = v.Si("PSDBAND", 1.0, 1);
  }
  return card;
}

std::vector<psd::TrackSpectrum> CardSpectra(const RandomTrackCard& card,
                                            const std::string& deck_file) {
  std::vector<psd::TrackSpectrum> spectra;
  try {
    const psd::TrackSpec spec = psd::ParseTrackSpec(card.spec);
    for (psd::Irregularity c : card.components) {
      spectra.push_back(
          psd::Spectrum(spec, c, std::filesystem::path(deck_file).parent_path()));
    }
  } catch (const std::exception& e) {
    throw deck::DeckError(card.where, "PSD", "value", e.what());
  }
  return spectra;
}

}  // namespace railfreq::tsc::internal
