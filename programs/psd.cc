// railfreq-psd: response of a general vehicle deck to random track (README "railfreq-psd").
// Thin front-end: the command line is railfreq::app::PsdCommand, the run studies::RunPsd.
#include "app/psd_command.h"

int main(int argc, char** argv) { return railfreq::app::PsdCommand(argc, argv); }
