#pragma once
/// The command line of railfreq-contact (programs/contact.cc is a call to this):
///   railfreq-contact --wheel FILE [--wheel-left FILE] --rail FILE [--rail-left FILE]
///                    --gauge MM --inclination 1/40 [options] [--out DIR]
///   railfreq-contact --delta-r FILE [--y-start MM --y-step MM] [options] [--out DIR]
/// Every option is described by --help. Lengths on the command line and in the files are in
/// mm; everything inside and in results.json is SI unless the key says _mm. The run itself
/// is studies::RunContact (studies/contact_study.h).
/// Exit codes (README's program contract): 0 success; 1 usage error (unknown or
/// inconsistent options, a value out of range, nan or inf: the message names the option) or
/// I/O error writing the outputs; 2 input file error ("file:line[:column]: error: …",
/// including a profile or Δr table beyond the readers' limits, profile_io.h, delta_r_io.h);
/// 3 numerical failure (contact search). Nothing is written unless the whole run succeeded.
/// Size limits checked before the search: --sample-step gives at most
/// contact::kMaxWheelSamples (1e5) samples per wheel, and positions × samples ≤ 5e7.
#include <ostream>

namespace railfreq::app {

int ContactProgramMain(int argc, char** argv, std::ostream& out, std::ostream& err);

}  // namespace railfreq::app
