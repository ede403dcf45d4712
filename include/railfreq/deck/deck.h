#pragma once
/// A deck after reading (reader.h) and before validation (schema.h): the directives
/// already applied (TITLE, UNITS, INCLUDE, PARAM, FORMAT) and the data cards in the
/// order they were read, included files spliced in place, and the PARAM names defined.
#include <string>
#include <vector>

#include "railfreq/deck/card.h"
#include "railfreq/deck/source_location.h"
#include "railfreq/units/quantity.h"

namespace railfreq::deck {

struct Deck {
  std::string file;                  ///< top-level deck name as used in messages
  std::string title;                 ///< TITLE text, verbatim; empty if none
  SourceLocation title_where;        ///< empty file if no TITLE card
  units::UnitSystem units = units::UnitSystem::kUs;  ///< UNITS card, default US
  SourceLocation units_where;        ///< empty file if no UNITS card
  std::vector<Card> cards;           ///< data cards, deck order
  /// The PARAM cards' names as written, in the order read (INCLUDEs followed), with where
  /// each name stands; a name overridden from outside (ReaderOptions) is listed too.
  std::vector<Field> params;
  /// Where errors about the deck as a whole ("missing required card") are reported:
  /// the last line of the top-level deck file, column 1 (line 1 if the file is empty).
  SourceLocation end;
};

}  // namespace railfreq::deck
