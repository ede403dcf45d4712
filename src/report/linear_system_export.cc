#include "railfreq/report/linear_system_export.h"

#include <stdexcept>

#include <fmt/format.h>

#include "railfreq/core/csv.h"
#include "railfreq/report/matrix_market.h"

namespace railfreq::report {
namespace {

bool IsRotation(model::Axis a) {
  return a == model::Axis::kRoll || a == model::Axis::kPitch || a == model::Axis::kYaw;
}

const model::TrackInput& FindInput(const model::Vehicle& vehicle, const std::string& name) {
  for (const model::TrackInput& t : vehicle.inputs()) {
    if (t.name == name) return t;
  }
  throw std::invalid_argument("linear system export: no vehicle input named '" + name + "'");
}

std::string DofsCsv(const linearize::LinearSystem& s, const model::Vehicle& vehicle) {
  std::string csv = "index,name,unit\n";
  for (size_t i = 0; i < s.dof_names.size(); ++i) {
    int d = -1;
    try {
      d = vehicle.DofIndex(s.dof_names[i]);
    } catch (const std::out_of_range&) {
      throw std::invalid_argument("linear system export: no vehicle DOF named '" +
                                  s.dof_names[i] + "'");
    }
    csv += fmt::format("{},{},{}\n", i + 1, core::CsvField(s.dof_names[i]),
                       DofUnit(vehicle.dofs()[d]));
  }
  return csv;
}

std::string InputsCsv(const linearize::LinearSystem& s, const model::Vehicle& vehicle) {
  std::string csv = "index,name,x_m,unit\n";
  for (size_t j = 0; j < s.input_names.size(); ++j) {
    const model::TrackInput& t = FindInput(vehicle, s.input_names[j]);
    csv += fmt::format("{},{},{},{}\n", j + 1, core::CsvField(t.name), t.x_m,
                       IsRotation(t.direction) ? "rad" : "m");
  }
  return csv;
}

}  // namespace

std::string DofUnit(const model::Dof& dof) {
  return dof.kind != model::DofKind::kModal && IsRotation(dof.axis) ? "rad" : "m";
}

std::vector<core::OutputFile> LinearSystemFiles(const std::vector<linearize::LinearSystem>& systems,
                                                const model::Vehicle& vehicle) {
  if (systems.empty()) throw std::invalid_argument("linear system export: no system");
  const linearize::LinearSystem& first = systems.front();
  std::vector<core::OutputFile> files;
  std::string speeds = "speed_mps,M,C,K,Ku,Cu\n";
  const int width = static_cast<int>(std::to_string(systems.size()).size());
  for (size_t k = 0; k < systems.size(); ++k) {
    const linearize::LinearSystem& s = systems[k];
    if (s.dof_names != first.dof_names || s.input_names != first.input_names) {
      throw std::invalid_argument(fmt::format(
          "linear system export: the system at {} m/s has other DOFs or inputs than at {} m/s",
          s.speed_mps, first.speed_mps));
    }
    const std::string suffix = systems.size() == 1 ? "" : fmt::format("_{:0{}}", k + 1, width);
    const struct {
      const char* name;
      const Eigen::MatrixXd* matrix;
      const char* what;
    } matrices[] = {{"M", &s.M, "mass: force per unit acceleration"},
                    {"C", &s.C, "damping: force per unit velocity"},
                    {"K", &s.K, "stiffness: force per unit displacement"},
                    {"Ku", &s.Ku, "input stiffness: force per unit input displacement"},
                    {"Cu", &s.Cu, "input damping: force per unit input velocity"}};
    speeds += fmt::format("{}", s.speed_mps);
    for (const auto& m : matrices) {
      const std::string file = m.name + suffix + ".mtx";
      speeds += "," + file;
      const bool by_input = m.matrix == &s.Ku || m.matrix == &s.Cu;
      files.push_back(
          {file, MatrixMarketText(
                     *m.matrix,
                     {fmt::format("railfreq linear system at V = {} m/s: "
                                  "M q'' + C q' + K q = Ku u + Cu u'",
                                  s.speed_mps),
                      fmt::format("{} ({}), SI units: N or N m per m or rad", m.name, m.what),
                      fmt::format("rows: DOFs of dofs.csv; columns: {}",
                                  by_input ? "inputs of inputs.csv" : "DOFs of dofs.csv")})});
    }
    speeds += "\n";
  }
  files.push_back({"speeds.csv", speeds});
  files.push_back({"dofs.csv", DofsCsv(first, vehicle)});
  files.push_back({"inputs.csv", InputsCsv(first, vehicle)});
  return files;
}

}  // namespace railfreq::report
