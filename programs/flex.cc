// railfreq-flex: program FLEX (TSC report §5). Thin front-end: the physics is in
// railfreq::tsc::RunFlex, the contract in railfreq::app::ProgramMain.
#include "railfreq/tsc/flex/flex_deck.h"
#include "railfreq/tsc/flex/flex_program.h"
#include "app/program_main.h"

int main(int argc, char** argv) {
  using namespace railfreq::app;
  using namespace railfreq::tsc;
  ProgramSpec spec;
  spec.name = "flex";
  spec.description =
      "FLEX: vertical frequency response of a flexible car body (first bending mode), two "
      "trucks and a hanging mass to a sinusoidal rail surface irregularity and wheel "
      "eccentricity (TSC report §5); with the deck card PSD, the response to random vertical "
      "track (PSDs, rms, octave bands, ride table).";
  spec.run = [](const std::optional<std::filesystem::path>& deck, std::ostream& out,
                railfreq::core::PhaseTimings* timings) {
    const FlexInputs inputs = timings->Time("setup", [&] { return ReadFlexDeck(*deck); });
    const FlexRun run = timings->Time("solve", [&] { return RunFlex(inputs); });
    timings->Time("output", [&] { PrintFlexReport(out, inputs, run); });
    return run.results;
  };
  return ProgramMain(argc, argv, spec);
}
