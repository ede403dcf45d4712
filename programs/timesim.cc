// railfreq-timesim: nonlinear time integration of a general vehicle deck (README "railfreq-timesim").
// Thin front-end: the command line is railfreq::app::TimesimCommand, the run studies::RunTimesim.
#include "app/timesim_command.h"

int main(int argc, char** argv) { return railfreq::app::TimesimCommand(argc, argv); }
