#pragma once
/// railfreq-psd's command line (CLI11) and run: reads the general vehicle deck, runs
/// studies::RunPsd (--track and --speed over the deck's PSD and SPEED cards), prints the
/// report and writes studies::PsdResults into --out (default ./<deck-stem>.out/).
/// Exit codes as app::RunReportingErrors (0, 1 usage, 2 deck, 3 numerical).

namespace railfreq::app {

int PsdCommand(int argc, char** argv);

}  // namespace railfreq::app
