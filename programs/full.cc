// railfreq-full: program FULL (TSC report §4). Thin front-end: the physics is in
// railfreq::tsc::RunFull, the contract in railfreq::app::ProgramMain.
#include "app/default_decks.h"
#include "railfreq/tsc/full/full_deck.h"
#include "railfreq/tsc/full/full_program.h"
#include "app/program_main.h"

int main(int argc, char** argv) {
  using namespace railfreq::app;
  using namespace railfreq::tsc;
  ProgramSpec spec;
  spec.name = "full";
  spec.description =
      "FULL: vertical frequency response of a rigid car body on two trucks to a sinusoidal "
      "rail surface irregularity (TSC report §4): transmissibilities, displacement and "
      "acceleration responses and acceleration spectra for up to 7 secondary damping ratios.";
  spec.default_deck_name = kFullDefaultDeckName;
  spec.default_deck_text = kFullDefaultDeck;
  spec.run = [&](const std::optional<std::filesystem::path>& deck, std::ostream& out,
                 railfreq::core::PhaseTimings* timings) {
    const FullInputs inputs = timings->Time("setup", [&] {
      return deck ? ReadFullDeck(*deck)
                  : ParseFullDeck(kFullDefaultDeck, std::string("<embedded>/") +
                                                        kFullDefaultDeckName + ".deck");
    });
    const FullRun run = timings->Time("solve", [&] { return RunFull(inputs); });
    timings->Time("output", [&] { PrintFullReport(out, inputs, run); });
    return run.results;
  };
  return ProgramMain(argc, argv, spec);
}
