// railfreq-stability: linear stability of a general vehicle deck (README "railfreq-stability").
// Thin front-end: the command line is railfreq::app::StabilityCommand, the run studies::RunStability.
#include "app/stability_command.h"

int main(int argc, char** argv) { return railfreq::app::StabilityCommand(argc, argv); }
