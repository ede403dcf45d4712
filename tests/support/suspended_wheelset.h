#pragma once
/// The suspended wheelset of the critical-speed checks: one wheelset (lateral y, yaw ψ)
/// on linear Kalker creep (no spin, gravitational or gyroscopic terms), held to the ground
/// by a lateral spring k_y and a yaw spring k_ψ; also inputs/stability/suspended_wheelset.deck.
/// Characteristic quartic (derived by hand from Q_y = −2f22(ẏ/V − ψ) − k_y y,
/// Q_ψ = −2f11ℓ(ℓψ̇/V + λy/r0) − k_ψ ψ):
///   (m s² + (A/V) s + k_y)(I s² + (B/V) s + k_ψ) + c = 0,
///   A = 2 f22, B = 2 f11 ℓ², c = (2 f22)(2 f11 ℓ λ / r0).
/// Routh–Hurwitz boundary a3 a2 a1 = a1² a4 + a3² a0 of a4 s⁴ + … + a0; with x = 1/V²,
/// a3 = P3 √x, a1 = P1 √x, a2 = A2 + A B x, it is linear in x.
#include <cmath>
#include <sstream>
#include <string>

#include <Eigen/Core>

namespace railfreq::testing::suspended_wheelset {

constexpr double kMass = 1813.0, kYawInertia = 1120.0, kR0 = 0.46, kL = 0.75, kLambda = 0.2;
constexpr double kF11 = 7.0e6, kF22 = 6.0e6, kKy = 2.0e6, kKpsi = 4.0e6;

/// Coefficients a0..a4 of the quartic at speed v (m/s).
inline Eigen::Matrix<double, 5, 1> Quartic(double v) {
  const double a = 2 * kF22, b = 2 * kF11 * kL * kL, c = 4 * kF11 * kF22 * kL * kLambda / kR0;
  Eigen::Matrix<double, 5, 1> q;
  q << kKy * kKpsi + c, (a * kKpsi + b * kKy) / v,
      kMass * kKpsi + kYawInertia * kKy + a * b / (v * v), (kMass * b + kYawInertia * a) / v,
      kMass * kYawInertia;
  return q;
}

/// The critical speed (m/s) of the Routh–Hurwitz boundary.
inline double HurwitzCriticalSpeed() {
  const double a = 2 * kF22, b = 2 * kF11 * kL * kL, c = 4 * kF11 * kF22 * kL * kLambda / kR0;
  const double p3 = kMass * b + kYawInertia * a, p1 = a * kKpsi + b * kKy;
  const double a2 = kMass * kKpsi + kYawInertia * kKy, a0 = kKy * kKpsi + c;
  const double a4 = kMass * kYawInertia;
  const double x = (p1 * p1 * a4 + p3 * p3 * a0 - p3 * p1 * a2) / (p3 * p1 * a * b);
  return 1.0 / std::sqrt(x);
}

/// The wheelset's cards of a UNITS SI general deck, four lines (CONTACT cone, WHEELSET ws,
/// SPRING ky, SPRING kpsi) made from the constants above, so that a deck and the closed form
/// cannot drift apart. `lambda` and `ky` may be &PARAM references; `spin` is the WHEELSET's
/// SPIN= (0: no spin creep); `contact_extra` adds fields to the CONTACT card (" F23=0").
inline std::string DeckCards(const std::string& lambda = "", const std::string& ky = "",
                             const std::string& spin = "0", const std::string& contact_extra = "") {
  std::ostringstream d;
  d.precision(17);
  d << "CONTACT cone TYPE=CONICAL LAMBDA=";
  if (lambda.empty()) d << kLambda; else d << lambda;
  d << " R0=" << kR0 << " L=" << kL << " F11=" << kF11 << " F22=" << kF22 << contact_extra << "\n"
    << "WHEELSET ws MASS=" << kMass << " IXX=800 IYY=100 IZZ=" << kYawInertia
    << " CONTACT=cone SPIN=" << spin << " DOF=y+yaw\n"
    << "SPRING ky A=GROUND B=ws KY=";
  if (ky.empty()) d << kKy; else d << ky;
  d << "\nSPRING kpsi A=GROUND B=ws KYAW=" << kKpsi << "\n";
  return d.str();
}

}  // namespace railfreq::testing::suspended_wheelset
