// libFuzzer target: wheel and rail profile files (contact/profile_io.h), SIMPACK .prw/.prr and
// two-column, each made into a Profile (MakeProfile: visible part, interpolation) and sampled
// at a few points. The first byte chooses: bit 0 SIMPACK / two-column, bit 1 wheel / rail,
// bit 2 linear / monotone cubic, bits 3-4 mirror y / z (two-column). Documented:
// contact::ProfileError; anything else (and a NaN height or slope inside the profile) is a
// finding.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "fuzz_support.h"
#include "railfreq/contact/profile.h"
#include "railfreq/contact/profile_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace railfreq::contact;
  if (size < 1) return -1;
  const uint8_t mode = data[0];
  const std::string text(railfreq::fuzz::AsText(data + 1, size - 1));
  const bool simpack = (mode & 1) != 0;
  const ProfileKind kind = (mode & 2) != 0 ? ProfileKind::kRail : ProfileKind::kWheel;
  const ProfileInterpolation interpolation =
      (mode & 4) != 0 ? ProfileInterpolation::kLinear : ProfileInterpolation::kMonotoneCubic;
  try {
    ProfilePoints points;
    if (simpack) {
      points = ParseSimpackProfile(text, "fuzz.prw");
    } else {
      TwoColumnOptions options;
      options.mirror_y = (mode & 8) != 0;
      options.mirror_z = (mode & 16) != 0;
      points = ParseTwoColumnProfile(text, "fuzz.dat", options);
    }
    std::vector<std::string> notes;
    const Profile profile = MakeProfile(points, kind, interpolation, &notes);
    for (double t : {0.0, 0.25, 0.5, 0.75, 1.0}) {
      const double y = profile.y_min() + t * (profile.y_max() - profile.y_min());
      if (!profile.Contains(y)) continue;
      const ProfileSample s = profile.Evaluate(y);
      if (std::isnan(s.z_m) || std::isnan(s.slope)) {
        std::fprintf(stderr, "profile_fuzzer: NaN height or slope at y = %g m\n", y);
        std::abort();
      }
    }
  } catch (const ProfileError&) {
  }
  return 0;
}
