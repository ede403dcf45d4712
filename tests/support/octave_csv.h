#pragma once
/// Sums of the mean-square column of an octave CSV written by the random-track
/// post-processing (tsc/internal/random_track.h: "fraction,band_index,f_lower_Hz,
/// f_centre_Hz,f_upper_Hz,mean_square_…,rms_…"), per fraction label.
#include <map>
#include <sstream>
#include <string>

namespace railfreq::testing {

inline std::map<std::string, double> OctaveMeanSquareSums(const std::string& csv) {
  std::map<std::string, double> sums;
  std::istringstream lines(csv);
  std::string line;
  std::getline(lines, line);  // header
  while (std::getline(lines, line)) {
    std::istringstream fields(line);
    std::string fraction, cell;
    std::getline(fields, fraction, ',');
    for (int i = 0; i < 5 && std::getline(fields, cell, ','); ++i) {
      if (i == 4) sums[fraction] += std::stod(cell);
    }
  }
  return sums;
}

}  // namespace railfreq::testing
