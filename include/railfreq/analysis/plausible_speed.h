#pragma once
/// The highest forward speed the linear analyses accept (m/s). 1000 m/s (3600 km/h) is six
/// times the wheel–rail speed record (574.8 km/h = 159.7 m/s, TGV 2007) and about three
/// times the speed of sound: no rail vehicle model means anything above it, and 1e308 m/s
/// would print as "inf km/h". Decks (SPEED, CRITICAL) and command lines (--speed, --speeds,
/// --critical) refuse speeds above it.
namespace railfreq::analysis {

constexpr double kMaxPlausibleSpeedMps = 1000.0;

}  // namespace railfreq::analysis
