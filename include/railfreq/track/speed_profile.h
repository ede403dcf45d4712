#pragma once
/// A speed profile along the track (issue 17): the speed V(s) of the leading wheelset
/// prescribed by its position s (m), linear between points (s_i, V_i) (m, m/s; V_i > 0, s_i
/// strictly increasing) and constant beyond the first and last. The run starts at s = 0 at
/// t = 0 and follows ds/dt = V(s), solved exactly on each piece of slope k = dV/ds (1/s):
///   V(t) = V_i e^{k (t − t_i)},   s(t) = s_i + (V_i / k)(e^{k (t − t_i)} − 1),
///   dV/dt = k V,   t_{i+1} − t_i = ln(V_{i+1}/V_i) / k     (k = 0: s = s_i + V_i (t − t_i)),
/// t_i the time the point s_i is passed (negative for points behind the start). A braking or
/// accelerating run into a curve is written as the speeds at track positions, as a
/// dynamicist reads them off a route (a constant-acceleration ramp in time is --speed-ramp).
#include <vector>

namespace railfreq::track {

class SpeedProfile {
 public:
  /// @throws std::invalid_argument naming the point: fewer than 1 point, sizes differing,
  ///   s not finite or not strictly increasing, V not finite or not > 0.
  SpeedProfile(std::vector<double> s_m, std::vector<double> v_mps);

  double SpeedAt(double s_m) const;          ///< V(s), m/s
  double TimeAt(double s_m) const;           ///< t(s), s (t(0) = 0)
  double Path(double t_s) const;             ///< s(t), m
  double Speed(double t_s) const;            ///< V(s(t)), m/s
  double Acceleration(double t_s) const;     ///< dV/dt, m/s²
  double min_speed_mps() const;
  double max_speed_mps() const;
  const std::vector<double>& s_m() const { return s_; }
  const std::vector<double>& v_mps() const { return v_; }

 private:
  // The piece of s: −1 before the first point, n − 1 beyond the last, else i with s_i ≤ s < s_{i+1}.
  int PieceOfS(double s) const;
  int PieceOfT(double t) const;
  double Slope(int piece) const;   // k of the piece (0 outside the points)
  std::vector<double> s_, v_, t_;
};

}  // namespace railfreq::track
