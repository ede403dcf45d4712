#pragma once
/// railfreq-timesim's command line (CLI11) and run: reads the general vehicle deck, runs
/// studies::RunTimesim with the options, prints the report (a progress bar on stderr when it
/// is a terminal) and writes studies::TimesimOutputFiles into --out (default
/// ./<deck-stem>.out/). Exit codes as app::RunReportingErrors (0, 1 usage, 2 deck, 3 numerical).

namespace railfreq::app {

int TimesimCommand(int argc, char** argv);

}  // namespace railfreq::app
