// railfreq-lateral: program LATERAL (TSC report §6). Thin front-end: the physics is in
// railfreq::tsc::RunLateral, the contract in railfreq::app::ProgramMain.
#include "railfreq/tsc/lateral/lateral_deck.h"
#include "railfreq/tsc/lateral/lateral_program.h"
#include "app/program_main.h"

int main(int argc, char** argv) {
  using namespace railfreq::app;
  using namespace railfreq::tsc;
  ProgramSpec spec;
  spec.name = "lateral";
  spec.description =
      "LATERAL: lateral frequency response of a 15-DOF rail vehicle (rigid car body, two "
      "trucks, four wheelsets with linear creep and gravitational stiffness) to sinusoidal "
      "track alignment (IOPT 1) or cross-level (IOPT 2) irregularities, with the complex "
      "eigenvalues at the deck's speed (TSC report §6); with the deck card PSD, the response to "
      "random alignment and cross-level (PSDs, rms, octave bands, lateral ride table).";
  spec.run = [](const std::optional<std::filesystem::path>& deck, std::ostream& out,
                railfreq::core::PhaseTimings* timings) {
    const LateralInputs inputs = timings->Time("setup", [&] { return ReadLateralDeck(*deck); });
    const LateralRun run = timings->Time("solve", [&] { return RunLateral(inputs); });
    timings->Time("output", [&] { PrintLateralReport(out, inputs, run); });
    return run.results;
  };
  return ProgramMain(argc, argv, spec);
}
