// railfreq-contact: rigid wheel–rail contact geometry and EN 15302 equivalent conicity.
// Thin front-end: the command line is railfreq::app::ContactProgramMain (app/contact_program.h),
// the run railfreq::studies::RunContact (studies/contact_study.h), the physics
// railfreq::contact (contact_geometry.h, equivalent_conicity.h).
#include <iostream>

#include "app/contact_program.h"

int main(int argc, char** argv) {
  return railfreq::app::ContactProgramMain(argc, argv, std::cout, std::cerr);
}
