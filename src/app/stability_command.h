#pragma once
/// railfreq-stability's command line (CLI11) and run: reads the general vehicle deck (or the
/// embedded Manchester benchmark vehicle 1 deck without DECK), runs studies::RunStability,
/// prints the report, writes studies::StabilityOutputFiles into --out (default
/// ./<deck-stem>.out/) and the HTML report (--report; always for the embedded deck or with
/// --time-domain). Exit codes as app::RunReportingErrors (0, 1 usage, 2 deck, 3 numerical).

namespace railfreq::app {

int StabilityCommand(int argc, char** argv);

}  // namespace railfreq::app
