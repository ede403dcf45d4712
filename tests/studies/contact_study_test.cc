// RunContact in Δr mode at the amplitude that reaches the end of the Δr table (issue 15
// item 7): the value is right (an odd linear Δr: tan γe = λ) or absent (empty CSV field, no
// tan_gamma_e in results.json, status out_of_range), never 0 with "infinite_wavelength".
#include "railfreq/studies/contact_study.h"

#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace railfreq::studies {
namespace {

// Δr = f(y) on −6.8 … 6.8 mm every 0.1 mm.
template <typename F>
contact::DeltaRFunction Table(F f) {
  std::vector<double> y, dr;
  for (int i = -68; i <= 68; ++i) {
    y.push_back(i * 1e-4);
    dr.push_back(f(i * 1e-4));
  }
  return contact::DeltaRFunction(y, dr);
}

// The equivalent_conicity.csv row of the last amplitude.
std::string LastConicityRow(const ContactRun& run) {
  for (const auto& f : run.files) {
    if (f.name != "equivalent_conicity.csv") continue;
    std::istringstream in(f.content);
    std::string line, last;
    while (std::getline(in, line)) last = line;
    return last;
  }
  return "";
}

TEST(ContactStudyTest, AmplitudeAtTheTableEndIsRightOrAbsent) {
  ContactRunInputs in;
  in.amplitudes_m = {0.0068};
  // Odd within 1e-10 m: the turning points are the table's ends.
  in.delta_r = Table([](double y) { return 0.4 * y + 1e-10; });
  const ContactRun odd = RunContact(in);
  ASSERT_EQ(odd.kinematic.size(), 1u);
  EXPECT_EQ(odd.kinematic[0].status, contact::ConicityStatus::kOk);
  EXPECT_NEAR(odd.kinematic[0].tan_gamma_e, 0.2, 1e-9);
  EXPECT_EQ(odd.results.extra["equivalent_conicity"][0]["status"], "ok");
  // Asymmetric: the oscillation needs Δr beyond the table.
  in.delta_r = Table([](double y) { return 0.4 * y + 10.0 * y * y; });
  const ContactRun asym = RunContact(in);
  const auto& j = asym.results.extra["equivalent_conicity"][0];
  EXPECT_EQ(j["status"], "out_of_range");
  EXPECT_FALSE(j.contains("tan_gamma_e")) << j.dump();
  EXPECT_EQ(LastConicityRow(asym).substr(0, 11), "6.8,,,out_o") << LastConicityRow(asym);
}

}  // namespace
}  // namespace railfreq::studies
