// railfreq-sweep: parameter studies of a stability quantity of a general-vehicle deck.
// Thin front-end: the command line, exit codes and orchestration are
// railfreq::app::SweepCommand (app/sweep_command.h); the sweep machinery is railfreq::sweep.
#include "app/sweep_command.h"

int main(int argc, char** argv) { return railfreq::app::SweepCommand(argc, argv); }
