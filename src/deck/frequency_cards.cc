#include "railfreq/deck/frequency_cards.h"

#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "railfreq/deck/field_value.h"

namespace railfreq::deck {

const char kIfreqMeaning[] =
    "IFREQ (railfreq's reading; Volume II of the TSC report, which defined it, is lost): "
    "IFREQ = 1 spaces the DF(I) points of frequency range I linearly, IFREQ = 2 "
    "logarithmically (a constant ratio between neighbouring points), over [FL(I), FL(I+1)] "
    "with both limits included (DF(I) >= 2). A limit shared by two ranges is computed once, "
    "so the frequencies increase strictly from FL(1) to FL(NDF+1), "
    "DF(1) + ... + DF(NDF) - (NDF - 1) points in all.";

std::vector<double> FrequencyPoints(const std::vector<FrequencyRange>& ranges) {
  std::vector<double> points;
  for (const FrequencyRange& range : ranges) {
    if (range.points < 2 || !(range.low_hz > 0.0) || !(range.high_hz > range.low_hz)) {
      throw std::invalid_argument("FrequencyPoints: malformed frequency range");
    }
    if (!points.empty() && range.low_hz < points.back()) {
      throw std::invalid_argument("FrequencyPoints: range starts below the previous range");
    }
    const bool shared = !points.empty() && range.low_hz == points.back();
    const int n = range.points;
    for (int k = shared ? 1 : 0; k < n; ++k) {
      const double t = static_cast<double>(k) / (n - 1);
      double f = range.spacing == FrequencySpacing::kLinear
                     ? range.low_hz + (range.high_hz - range.low_hz) * t
                     : range.low_hz * std::pow(range.high_hz / range.low_hz, t);
      if (k == n - 1) f = range.high_hz;
      if (k == 0) f = range.low_hz;
      points.push_back(f);
    }
  }
  return points;
}

void AddFrequencyCards(Schema* schema, int max_ranges) {
  using units::Quantity;
  if (max_ranges < 1) throw std::invalid_argument("AddFrequencyCards: max_ranges must be >= 1");
  schema->Add("NDF", "Number of frequency ranges considered", FieldType::kInteger)
      .Constrain(Constraint::InRange(1, max_ranges))
      .Optional()
      .Format("I2");
  schema->Add("IFREQ", "Frequency spacing in each range (1 linear, 2 logarithmic)",
              FieldType::kInteger)
      .Constrain(Constraint::OneOf({1, 2}))
      .Optional()
      .Format("I2");
  schema->Add("DF", "Number of points computed in each frequency range", FieldType::kInteger)
      .Count(1, max_ranges)
      .Constrain(Constraint::InRange(2, kMaxPointsPerRange))
      .Optional()
      .Format(std::to_string(max_ranges) + "I4");
  schema->Add("FL", "Lower and upper frequency limits of the frequency ranges", FieldType::kReal,
              Quantity::kFrequency)
      .Count(2, max_ranges + 1)
      .Constrain(Constraint::Positive().StrictlyIncreasing())
      .Optional()
      .Format("8F10.4");
  schema->Add("FREQ", "Frequency ranges, logarithmic: f_low f_high n per range", FieldType::kReal,
              Quantity::kFrequency)
      .Count(3, CardSpec::kUnbounded)
      .Groups(3)
      .Optional();
}

namespace {

std::vector<FrequencyRange> ReadControlRanges(const ValidatedDeck& deck) {
  const size_t ndf = static_cast<size_t>(deck.Integer("NDF"));
  deck.ExpectCount("DF", ndf, "NDF");
  deck.ExpectCount("FL", ndf + 1, "NDF+1");
  const std::vector<long> df = deck.Integers("DF");
  const std::vector<double>& fl = deck.Reals("FL");
  if (fl.back() > kMaxFrequencyHz) {
    throw deck.ValueError("FL", fl.size() - 1,
                          "must be at most " + FormatNumber(kMaxFrequencyHz) +
                              " Hz (the limit), got " + FormatNumber(fl.back()));
  }
  const FrequencySpacing spacing = deck.Integer("IFREQ") == 1 ? FrequencySpacing::kLinear
                                                               : FrequencySpacing::kLogarithmic;
  std::vector<FrequencyRange> ranges;
  for (size_t i = 0; i < ndf; ++i) {
    ranges.push_back({fl[i], fl[i + 1], static_cast<int>(df[i]), spacing});
  }
  return ranges;
}

std::vector<FrequencyRange> ReadFreqRanges(const ValidatedDeck& deck) {
  const CheckedCard& card = deck.Get("FREQ");
  std::vector<FrequencyRange> ranges;
  for (size_t g = 0; g + 2 < card.numbers.size(); g += 3) {
    const double low = card.numbers[g];
    const double high = card.numbers[g + 1];
    const double n = card.numbers[g + 2];
    std::string problem = Constraint::Positive().Check(low);
    if (!problem.empty()) throw deck.ValueError("FREQ", g, "f_low " + problem);
    if (!ranges.empty() && low < ranges.back().high_hz) {
      throw deck.ValueError("FREQ", g,
                            "f_low must not be below the previous range's f_high " +
                                FormatNumber(ranges.back().high_hz) + ", got " +
                                FormatNumber(low));
    }
    if (!(high > low)) {
      throw deck.ValueError("FREQ", g + 1,
                            "f_high must be greater than f_low " + FormatNumber(low) + ", got " +
                                FormatNumber(high));
    }
    if (high > kMaxFrequencyHz) {
      throw deck.ValueError("FREQ", g + 1,
                            "f_high must be at most " + FormatNumber(kMaxFrequencyHz) +
                                " Hz (the limit), got " + FormatNumber(high));
    }
    if (!ParseInteger(card.texts[g + 2])) {
      throw deck.ValueError("FREQ", g + 2,
                            "number of points: " +
                                TypeMismatchMessage(FieldType::kInteger, card.texts[g + 2]));
    }
    problem = Constraint::InRange(2, kMaxPointsPerRange).Check(n);
    if (!problem.empty()) throw deck.ValueError("FREQ", g + 2, "number of points " + problem);
    ranges.push_back({low, high, static_cast<int>(n), FrequencySpacing::kLogarithmic});
  }
  return ranges;
}

// Throws at value `index` of card `name` (the points of range `range`) when the ranges up to
// it have more than kMaxFrequencyPoints points.
void CheckTotalPoints(const ValidatedDeck& deck, const char* name,
                      const std::vector<FrequencyRange>& ranges,
                      const std::vector<size_t>& value_index) {
  long total = 0;
  for (size_t r = 0; r < ranges.size(); ++r) {
    total += ranges[r].points - (r > 0 && ranges[r].low_hz == ranges[r - 1].high_hz ? 1 : 0);
    if (total > kMaxFrequencyPoints) {
      throw deck.ValueError(name, value_index[r],
                            "the frequency ranges up to this one have " + std::to_string(total) +
                                " points, more than the limit of " +
                                std::to_string(kMaxFrequencyPoints) + " for all ranges together");
    }
  }
}

std::vector<size_t> Indices(size_t count, size_t first, size_t step) {
  std::vector<size_t> out;
  for (size_t k = 0; k < count; ++k) out.push_back(first + k * step);
  return out;
}

}  // namespace

std::vector<double> ReadFrequencies(const ValidatedDeck& deck) {
  const char* const group[] = {"NDF", "IFREQ", "DF", "FL"};
  std::optional<std::string> first_of_group;
  for (const char* name : group) {
    if (deck.Has(name) && (!first_of_group || deck.Before(name, *first_of_group))) {
      first_of_group = name;
    }
  }
  if (deck.Has("FREQ")) {
    if (first_of_group) throw deck.ConflictError("FREQ", *first_of_group);
    const std::vector<FrequencyRange> ranges = ReadFreqRanges(deck);
    CheckTotalPoints(deck, "FREQ", ranges, Indices(ranges.size(), 2, 3));
    return FrequencyPoints(ranges);
  }
  if (!first_of_group) {
    throw DeckError(deck.end(), "FREQ", "",
                    "missing frequency specification: give FREQ f_low f_high n [...], or the "
                    "cards NDF, IFREQ, DF and FL");
  }
  for (const char* name : group) {
    if (!deck.Has(name)) {
      throw deck.MissingCard(name, "NDF, IFREQ, DF and FL go together (" + *first_of_group +
                                       " is given)");
    }
  }
  const std::vector<FrequencyRange> ranges = ReadControlRanges(deck);
  CheckTotalPoints(deck, "DF", ranges, Indices(ranges.size(), 0, 1));
  return FrequencyPoints(ranges);
}

}  // namespace railfreq::deck
