#pragma once
/// Program FLEX (TSC report §5): flexible car body (bounce z2, pitch φ, first
/// bending mode e with w(x,t) = W(x) e(t)), two one-DOF trucks (y1, y2), a hanging
/// mass z1 on a spring–damper under the body; primary springs k1/2 at each
/// wheel to the rigid track. Built from the general model (Vehicle + Linearize),
/// not from the printed eqs. 5-15…5-22, which carry several typesetting errors
/// (see tests/tsc/flex/flex_program_test.cc, which re-derives M, C, K from the
/// energies 5-2…5-4 by hand).
///
/// Positions x are from the leading end of the body, as in Fig. 5-1: truck 1
/// (wheels 1, 2, leading) at x = d, truck 2 at LL − d, hanging mass at b.
/// Damping: c2 = 2 β2 sqrt(k2 M2), cT = 2 βT sqrt(kT MT) (eqs. 5-42a, b).
/// Wheel eccentricity (Table 5-4, eqs. 5-28, 5-29): at ω_ε = V/r (VLTEST = 1)
/// the input of wheel k becomes v0 (exp(−iω_ε τ_k) + ε_k exp(iθ_k)); ω_ε is
/// added to the frequency list.
#include <ostream>
#include <string>
#include <vector>

#include "railfreq/analysis/complex_modes.h"
#include "railfreq/linearize/linear_system.h"
#include "railfreq/model/vehicle.h"
#include "railfreq/tsc/flex/flex_inputs.h"
#include "railfreq/report/results.h"

namespace railfreq::tsc {

struct FlexModel {
  model::Vehicle vehicle;
  int car = -1;                        ///< body index
  int car_z = -1, car_pitch = -1, bending = -1, truck1_z = -1, truck2_z = -1,
      hanging_z = -1;                  ///< DOF indices (hanging_z = −1 without a hanging mass)
  int hanging = -1;                    ///< body index of the hanging mass
  double cg_position_m = 0.0;          ///< x̄ used (XBAR, or eq. 5-39 for INCODE 2–4)
  double pitch_inertia_kg_m2 = 0.0;    ///< I2 (eq. 5-36 or 5-38)
  double modal_mass = 0.0;             ///< M11
  double modal_stiffness = 0.0;        ///< k11
  double secondary_damping_ns_per_m = 0.0;  ///< c2
  double hanging_damping_ns_per_m = 0.0;    ///< cT
  std::vector<std::string> warnings;   ///< e.g. a tabulated mode violating eq. 5-8
  /// Body-fixed position (forward offset from the CG) of a point at x from the leading end.
  double ForwardOffset(double x_from_lead_m) const { return cg_position_m - x_from_lead_m; }
};

/// @throws deck::DeckError when inputs are geometrically inconsistent (LL − 2D ≠ 2A).
FlexModel BuildFlexModel(const FlexInputs& inputs);

struct FlexRun {
  FlexModel model;
  linearize::LinearSystem system;
  analysis::ModesResult modes;
  std::vector<double> frequencies_hz;   ///< the deck's, plus FW when eccentricity applies
  int eccentricity_index = -1;          ///< index of FW in frequencies_hz, −1 if none
  double fm_hz = 0.0;                   ///< FM: hanging-mass natural frequency sqrt(kT/MT)/2π
  double fw_hz = 0.0;                   ///< FW: eccentricity frequency V/(2π r)
  Eigen::MatrixXcd q;                   ///< q̂ per unit v0
  report::Results results;
};

/// @throws core::NumericalError on solver failure; deck::DeckError as BuildFlexModel.
FlexRun RunFlex(const FlexInputs& inputs);

void PrintFlexReport(std::ostream& out, const FlexInputs& inputs, const FlexRun& run);

}  // namespace railfreq::tsc
