#pragma once
/// The frequency-specification cards shared by the TSC programs (FULL Table 4-2,
/// FLEX Table 5-5), and railfreq's friendlier alternative FREQ. A deck gives exactly one of
///   NDF n / IFREQ 1|2 / DF DF(1..n) / FL FL(1..n+1)      (the report's control variables)
///   FREQ f_low f_high n [f_low f_high n ...]            (railfreq: logarithmic ranges)
///
/// IFREQ — our reading (Volume II, which defined it, is lost); kIfreqMeaning states it:
///   IFREQ = 1: the DF(I) points of range I are spaced linearly over [FL(I), FL(I+1)];
///   IFREQ = 2: logarithmically (constant ratio between neighbours).
///   Each range includes both of its limits (DF(I) >= 2); a limit shared by two ranges is
///   computed once, so the frequencies are strictly increasing, FL(1) … FL(NDF+1),
///   DF(1) + … + DF(NDF) − (NDF − 1) of them. The original limit on the total (198 FULL,
///   200 FLEX) is not imposed; each range is limited to kMaxPointsPerRange points, all
///   together to kMaxFrequencyPoints, every frequency to kMaxFrequencyHz.
/// FREQ: each triple is one logarithmic range of n points (2 <= n <= kMaxPointsPerRange)
///   including both ends, 0 < f_low < f_high; a range starts at or above the previous
///   range's f_high; a shared boundary point is computed once.
#include <string>
#include <vector>

#include "railfreq/deck/schema.h"
#include "railfreq/deck/validated_deck.h"

namespace railfreq::deck {

/// Upper limit of the number of points of one range (DF(I) or FREQ n), a guard against typos.
inline constexpr int kMaxPointsPerRange = 100000;
/// Upper limit of the number of points of all ranges together: 100000, 500x the report's
/// own limit (198 FULL, 200 FLEX); each point is one complex solve per damping ratio and one
/// row of every output table. Checked before any point is computed.
inline constexpr int kMaxFrequencyPoints = 100000;
/// Highest frequency of FL and FREQ: 1 MHz, 200x the highest vibration of a rail vehicle
/// (wheel-rail noise ends near 5 kHz) and 20000x the report's 50 Hz; a larger value is a
/// typo, and f = 1e308 overflowed to "singular at f = inf Hz".
inline constexpr double kMaxFrequencyHz = 1e6;

/// Quotable statement of railfreq's interpretation of IFREQ (for --help and the README).
extern const char kIfreqMeaning[];

enum class FrequencySpacing { kLinear = 1, kLogarithmic = 2 };

struct FrequencyRange {
  double low_hz = 0.0;   ///< > 0
  double high_hz = 0.0;  ///< > low_hz
  int points = 2;        ///< >= 2, both limits included
  FrequencySpacing spacing = FrequencySpacing::kLogarithmic;
};

/// The points of consecutive ranges, boundaries shared with the previous range dropped:
///   linear:       f_k = f_low + (f_high − f_low)·k/(n − 1)
///   logarithmic:  f_k = f_low·(f_high/f_low)^(k/(n − 1)),   k = 0 … n − 1
/// (the last point of a range is f_high exactly).
/// @throws std::invalid_argument if a range is malformed or starts below the previous end.
std::vector<double> FrequencyPoints(const std::vector<FrequencyRange>& ranges);

/// The report's limit on NDF for FULL and FLEX (Tables 4-2, 5-5); LATERAL allows 10
/// (Table 6-3).
inline constexpr int kMaxFrequencyRanges = 7;

/// Declares NDF (I2, 1..max_ranges), IFREQ (I2, 1|2), DF (<max_ranges>I4, 1..max_ranges
/// values in [2, 100000]), FL (8F10.4, 2..max_ranges+1 increasing values > 0, Hz) and FREQ,
/// all optional (ReadFrequencies enforces exactly one specification).
/// @param max_ranges  the program's upper limit of NDF, >= 1 (7: "7I4" for DF).
void AddFrequencyCards(Schema* schema, int max_ranges = kMaxFrequencyRanges);

/// Frequencies (Hz, strictly increasing) from a validated deck.
/// @throws DeckError: both or neither specification ("FREQ: missing required card …"), an
///   incomplete NDF group, DF/FL counts not matching NDF, a malformed FREQ triple, more
///   than kMaxFrequencyPoints points (at the DF or FREQ value that passes the limit).
std::vector<double> ReadFrequencies(const ValidatedDeck& deck);

}  // namespace railfreq::deck
