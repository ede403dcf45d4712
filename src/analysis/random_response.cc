#include "railfreq/analysis/random_response.h"

#include <cmath>
#include <complex>

#include <fmt/format.h>

namespace railfreq::analysis {
namespace {

using Complex = std::complex<double>;

}  // namespace

RandomResponse SolveRandomResponse(const linearize::LinearSystem& s, const std::vector<RandomOutput>& outputs,
                                   const std::vector<double>& f,
                                   const std::vector<RandomComponent>& components,
                                   double speed_mps, const FrequencyResponseOptions& options) {
  RandomResponse r;
  r.frequencies_hz = f;
  r.psd = Eigen::MatrixXd::Zero(static_cast<int>(outputs.size()), static_cast<int>(f.size()));
  auto fail = [&](core::SolveStatus st, const std::string& m) {
    r.status = st;
    r.message = m;
    return r;
  };
  if (!(speed_mps > 0.0) || !std::isfinite(speed_mps)) {
    return fail(core::SolveStatus::kInvalidInput, fmt::format("speed must be > 0, got {}", speed_mps));
  }
  const int m = s.num_inputs();
  for (const RandomComponent& c : components) {
    if (c.gains.size() != m || !c.temporal_psd) {
      return fail(core::SolveStatus::kInvalidInput,
                  fmt::format("component '{}': needs {} gains and a PSD", c.name, m));
    }
  }
  for (const RandomOutput& o : outputs) {
    if (o.map.Cq.size() != s.num_dofs() || (o.map.Du.size() != 0 && o.map.Du.size() != m) ||
        o.derivative < 0) {
      return fail(core::SolveStatus::kInvalidInput, "output '" + o.map.name + "': inconsistent sizes");
    }
  }
  double x_lead = -INFINITY;
  for (double x : s.input_x_m) x_lead = std::max(x_lead, x);
  std::vector<InputAmplitudes> cases;
  for (const RandomComponent& c : components) {
    cases.push_back([&, gains = c.gains](double fk) {
      const double w = 2.0 * M_PI * fk;
      Eigen::VectorXcd a(m);
      for (int j = 0; j < m; ++j) {
        const double tau = (x_lead - s.input_x_m.at(j)) / speed_mps;
        a[j] = gains[j] * std::exp(Complex(0.0, -w * tau));
      }
      return a;
    });
  }
  const std::vector<FrequencyResponse> fr = SolveFrequencyResponses(s, f, cases, options);
  for (size_t c = 0; c < components.size(); ++c) {
    if (!fr[c].ok()) return fail(fr[c].status, fr[c].message);
    for (size_t o = 0; o < outputs.size(); ++o) {
      const Eigen::VectorXcd y = fr[c].Output(outputs[o].map);
      for (size_t k = 0; k < f.size(); ++k) {
        const double w = 2.0 * M_PI * f[k];
        const double gain = std::pow(w, 2 * outputs[o].derivative);   // |iω|^(2r)
        const double sc = components[c].temporal_psd(f[k]);
        if (!(sc >= 0.0) || !std::isfinite(sc)) {
          return fail(core::SolveStatus::kInvalidInput,
                      fmt::format("component '{}': PSD at {} Hz is {}", components[c].name, f[k], sc));
        }
        r.psd(static_cast<int>(o), static_cast<int>(k)) += std::norm(y[k]) * gain * sc;
      }
    }
  }
  return r;
}

}  // namespace railfreq::analysis
