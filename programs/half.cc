// railfreq-half: program HALF (TSC report §7). Thin front-end: the physics is in
// railfreq::tsc::RunHalf, the contract in railfreq::app::ProgramMain.
#include "railfreq/tsc/half/half_deck.h"
#include "railfreq/tsc/half/half_program.h"
#include "app/program_main.h"

int main(int argc, char** argv) {
  using namespace railfreq::app;
  using namespace railfreq::tsc;
  ProgramSpec spec;
  spec.name = "half";
  spec.description =
      "HALF: vertical wheel-rail forces, track deflections and vehicle responses of a half car "
      "and one truck on a rail on a visco-elastic foundation, under a sinusoidal rail surface "
      "irregularity (TSC report §7); with the deck card PSD, the response to random vertical "
      "track (PSDs of y1...y4, F1, F2, delta1, delta2, rms, octave bands, ride table).";
  spec.run = [](const std::optional<std::filesystem::path>& deck, std::ostream& out,
                railfreq::core::PhaseTimings* timings) {
    const HalfInputs inputs = timings->Time("setup", [&] { return ReadHalfDeck(*deck); });
    const HalfRun run = timings->Time("solve", [&] { return RunHalf(inputs); });
    timings->Time("output", [&] { PrintHalfReport(out, inputs, run); });
    return run.results;
  };
  return ProgramMain(argc, argv, spec);
}
