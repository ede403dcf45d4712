#include "model/internal/gauge_table_blend.h"

#include <algorithm>
#include <cstddef>
#include <utility>

namespace railfreq::model::internal {

TableBlend PickTables(const contact::ContactLookupTable& nominal,
                      const std::vector<contact::GaugeWideningTable>& widened, double w) {
  TableBlend b;
  b.table[0] = &nominal;
  b.half_residual[0] = 0.5 * w;
  if (widened.empty() || w == 0.0) return b;
  // The nodes w_j with the nominal table at 0, in order.
  auto node = [&](std::size_t k, std::size_t zero) -> std::pair<double, const contact::ContactLookupTable*> {
    if (k == zero) return {0.0, &nominal};
    const contact::GaugeWideningTable& g = widened[k < zero ? k : k - 1];
    return {g.widening_m, g.table.get()};
  };
  const std::size_t zero = static_cast<std::size_t>(
      std::lower_bound(widened.begin(), widened.end(), 0.0,
                       [](const contact::GaugeWideningTable& g, double v) { return g.widening_m < v; }) -
      widened.begin());
  const std::size_t n = widened.size() + 1;
  auto single = [&](std::size_t k) {
    const auto [wk, t] = node(k, zero);
    b.table[0] = t;
    b.half_residual[0] = 0.5 * (w - wk);
    return b;
  };
  if (w <= node(0, zero).first) return single(0);
  if (w >= node(n - 1, zero).first) return single(n - 1);
  std::size_t k = 0;
  while (k + 2 < n && node(k + 1, zero).first <= w) ++k;
  const auto [w0, t0] = node(k, zero);
  const auto [w1, t1] = node(k + 1, zero);
  if (w == w0) return single(k);
  const double t = (w - w0) / (w1 - w0);
  b.n = 2;
  b.table[0] = t0;
  b.table[1] = t1;
  b.half_residual[0] = 0.5 * (w - w0);
  b.half_residual[1] = 0.5 * (w - w1);
  b.weight[0] = 1.0 - t;
  b.weight[1] = t;
  return b;
}

ProfileContactEvaluation BlendEvaluations(const ProfileContactEvaluation& a, const ProfileContactEvaluation& b,
                               double wa, double wb) {
  const ProfileContactEvaluation& main = wa >= wb ? a : b;
  ProfileContactEvaluation e = main;
  auto mix = [&](double x, double y) { return wa * x + wb * y; };
  e.edge_force_n = mix(a.edge_force_n, b.edge_force_n);
  e.inside_table = a.inside_table && b.inside_table;
  auto mix_common = [&](auto* o, const auto& x, const auto& y) {
    o->wheel_load_n = mix(x.wheel_load_n, y.wheel_load_n);
    o->vertical_force_n = mix(x.vertical_force_n, y.vertical_force_n);
    o->normal_force_n = mix(x.normal_force_n, y.normal_force_n);
    o->contact_angle_rad = mix(x.contact_angle_rad, y.contact_angle_rad);
    o->rolling_radius_m = mix(x.rolling_radius_m, y.rolling_radius_m);
    o->xi = mix(x.xi, y.xi);
    o->eta = mix(x.eta, y.eta);
    o->phi_per_m = mix(x.phi_per_m, y.phi_per_m);
    o->fx_n = mix(x.fx_n, y.fx_n);
    o->ft_n = mix(x.ft_n, y.ft_n);
    o->mn_nm = mix(x.mn_nm, y.mn_nm);
    o->saturation = mix(x.saturation, y.saturation);
    o->lateral_force_n = mix(x.lateral_force_n, y.lateral_force_n);
  };
  for (int w = 0; w < 2; ++w) {
    const ProfileWheelContactState &x = a.wheel[w], &y = b.wheel[w];
    ProfileWheelContactState& o = e.wheel[w];
    mix_common(&o, x, y);
    if (x.num_patches != y.num_patches) continue;
    for (int k = 0; k < x.num_patches; ++k) {
      ProfileContactPatchState& pc = o.patch[k];
      const ProfileContactPatchState &px = x.patch[k], &py = y.patch[k];
      mix_common(&pc, px, py);
      pc.gap_m = mix(px.gap_m, py.gap_m);
      pc.weight = mix(px.weight, py.weight);
      pc.lateral_position_m = mix(px.lateral_position_m, py.lateral_position_m);
    }
  }
  return e;
}

}  // namespace railfreq::model::internal
