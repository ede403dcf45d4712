// LinearSystemFiles: the file set of one and of several speeds, the DOF and input tables with
// their units (from the vehicle's axes, written out here by hand), and the matrices read back
// by the test suite's own Matrix Market parser.
#include "railfreq/report/linear_system_export.h"

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/matrix_market_parse.h"

namespace railfreq::report {
namespace {

using model::Axis;

model::Vehicle TestVehicle() {
  model::Vehicle v;
  v.AddRigidBody("car", 1000.0, Eigen::Vector3d(100.0, 200.0, 300.0), Eigen::Vector3d::Zero(),
                 {Axis::kZ, Axis::kPitch, Axis::kYaw});
  v.AddInternalNode("damper.node", Axis::kY);
  v.AddTrackInput("ws1.vertical", 2.5, Axis::kZ);
  v.AddTrackInput("ws1.cross_level", 2.5, Axis::kRoll);
  return v;
}

// The car's z and pitch and the node (yaw left out, as a BLOCK would), at speed v.
linearize::LinearSystem TestSystem(const model::Vehicle& vehicle, double v) {
  linearize::LinearSystem s;
  s.dof_names = {vehicle.dofs()[0].name, vehicle.dofs()[1].name, vehicle.dofs()[3].name};
  s.input_names = {"ws1.vertical", "ws1.cross_level"};
  s.input_x_m = {2.5, 2.5};
  s.speed_mps = v;
  s.M = Eigen::Vector3d(1000.0, 200.0, 0.0).asDiagonal();
  s.C = Eigen::MatrixXd::Random(3, 3) * 1e4 / v;
  s.K = Eigen::MatrixXd::Random(3, 3) * 1e6;
  s.Ku = Eigen::MatrixXd::Random(3, 2) * 1e6;
  s.Cu = Eigen::MatrixXd::Random(3, 2) * 1e3;
  return s;
}

std::map<std::string, std::string> ByName(const std::vector<core::OutputFile>& files) {
  std::map<std::string, std::string> m;
  for (const core::OutputFile& f : files) m[f.name] = f.content;
  return m;
}

TEST(LinearSystemExportTest, OneSpeedWritesTheFiveMatricesAndTheirTables) {
  const model::Vehicle vehicle = TestVehicle();
  const linearize::LinearSystem s = TestSystem(vehicle, 55.5);
  const auto files = ByName(LinearSystemFiles({s}, vehicle));
  ASSERT_EQ(files.size(), 8u);
  EXPECT_EQ(files.at("dofs.csv"), "index,name,unit\n1,car.z,m\n2,car.pitch,rad\n3,damper.node,m\n");
  EXPECT_EQ(files.at("inputs.csv"),
            "index,name,x_m,unit\n1,ws1.vertical,2.5,m\n2,ws1.cross_level,2.5,rad\n");
  EXPECT_EQ(files.at("speeds.csv"), "speed_mps,M,C,K,Ku,Cu\n55.5,M.mtx,C.mtx,K.mtx,Ku.mtx,Cu.mtx\n");
  const std::map<std::string, const Eigen::MatrixXd*> matrices = {
      {"M.mtx", &s.M}, {"C.mtx", &s.C}, {"K.mtx", &s.K}, {"Ku.mtx", &s.Ku}, {"Cu.mtx", &s.Cu}};
  for (const auto& [name, matrix] : matrices) {
    const testing::ParsedMatrixMarket back = testing::ParseMatrixMarket(files.at(name));
    EXPECT_EQ(back.matrix, *matrix) << name;   // bit for bit
    ASSERT_FALSE(back.comments.empty());
    EXPECT_NE(back.comments[0].find("V = 55.5 m/s"), std::string::npos) << back.comments[0];
  }
  EXPECT_EQ(testing::ParseMatrixMarket(files.at("M.mtx")).entries, 2);   // the node has no mass
}

TEST(LinearSystemExportTest, SeveralSpeedsGetNumberedFilesInTheirOrder) {
  const model::Vehicle vehicle = TestVehicle();
  std::vector<linearize::LinearSystem> systems;
  for (int k = 0; k < 11; ++k) systems.push_back(TestSystem(vehicle, 10.0 + k));
  const auto files = ByName(LinearSystemFiles(systems, vehicle));
  EXPECT_EQ(files.size(), 5u * 11u + 3u);
  const std::string& speeds = files.at("speeds.csv");
  EXPECT_EQ(speeds.substr(0, speeds.find('\n', 23) + 1),
            "speed_mps,M,C,K,Ku,Cu\n10,M_01.mtx,C_01.mtx,K_01.mtx,Ku_01.mtx,Cu_01.mtx\n");
  EXPECT_NE(speeds.find("\n20,M_11.mtx,C_11.mtx,K_11.mtx,Ku_11.mtx,Cu_11.mtx\n"), std::string::npos);
  EXPECT_EQ(testing::ParseMatrixMarket(files.at("C_11.mtx")).matrix, systems[10].C);
  EXPECT_EQ(testing::ParseMatrixMarket(files.at("K_03.mtx")).matrix, systems[2].K);
}

TEST(LinearSystemExportTest, InconsistentSystemsAreRefused) {
  const model::Vehicle vehicle = TestVehicle();
  EXPECT_THROW(LinearSystemFiles({}, vehicle), std::invalid_argument);
  linearize::LinearSystem a = TestSystem(vehicle, 10.0), b = TestSystem(vehicle, 20.0);
  b.dof_names[2] = "car.yaw";
  EXPECT_THROW(LinearSystemFiles({a, b}, vehicle), std::invalid_argument);
  b.dof_names[2] = "no_such.dof";
  EXPECT_THROW(LinearSystemFiles({b}, vehicle), std::invalid_argument);
  a.input_names[0] = "no_such.input";
  EXPECT_THROW(LinearSystemFiles({a}, vehicle), std::invalid_argument);
}

}  // namespace
}  // namespace railfreq::report
