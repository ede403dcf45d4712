#pragma once
/// Transitional: the atomic output writer is core::WriteOutputFiles (core/atomic_output.h).
/// These names keep the callers that still say report::OutputFile / report::WriteOutputFiles
/// (programs/stability.cc, programs/timesim.cc, studies/, tsc/, sweep/) working until they
/// include core/atomic_output.h themselves.
#include "railfreq/core/atomic_output.h"

namespace railfreq::report {

using core::OutputFile;
using core::WriteFileAtomically;
using core::WriteOutputFiles;

}  // namespace railfreq::report
