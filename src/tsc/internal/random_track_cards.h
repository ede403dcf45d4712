#pragma once
// The PSD and PSDBAND cards of FLEX, LATERAL and HALF (tsc/random_track_card.h): their
// schema entries, their reading with every user error located at the card, and the spectra.
#include <optional>
#include <string>
#include <vector>

#include "railfreq/deck/schema.h"
#include "railfreq/deck/validated_deck.h"
#include "railfreq/tsc/random_track_card.h"
#include "railfreq/psd/track_spectrum.h"

namespace railfreq::tsc::internal {

/// Declares PSD (text, optional) and PSDBAND (two reals in Hz, > 0, increasing, optional).
void AddRandomTrackCards(deck::Schema* schema);

/// Reads PSD and PSDBAND. `wanted`: the components the program applies (FLEX, HALF: vertical;
/// LATERAL: alignment and cross-level). A spec without an explicit component must provide
/// every wanted one; a spec naming one component applies that one only (it must be wanted;
/// the others go to RandomTrackCard::omitted).
/// @param speed_problem  empty, or why the run has no constant speed (e.g. "VLTEST = 2 ...").
/// @throws deck::DeckError "PSD: a random response needs a constant speed …" (at the card)
///   when speed_problem is set; "PSD value: track spec …" for a spec that does not parse or
///   lacks a component; "PSDBAND: card not used without PSD"; "PSDBAND value 2: must be
///   greater than …" for an empty band.
RandomTrackCard ReadRandomTrackCard(const deck::ValidatedDeck& v,
                                    const std::vector<psd::Irregularity>& wanted,
                                    const std::string& speed_problem);

/// The spectrum of each card component (TABLE paths relative to the deck's directory).
/// @throws deck::DeckError at the PSD value for a table that cannot be read.
std::vector<psd::TrackSpectrum> CardSpectra(const RandomTrackCard& card,
                                            const std::string& deck_file);

}  // namespace railfreq::tsc::internal
