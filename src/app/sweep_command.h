#pragma once
/// railfreq-sweep's command line (CLI11) and run:
///   railfreq-sweep DECK --param NAME=RANGE [--param …] [--quantity critical_speed|min_damping@V]
///                  [--threads N] [--shard i/N] [--boundary VALUE] [--out DIR]
///   railfreq-sweep --merge DIR1 DIR2 … --out DIR [--boundary VALUE]
/// Ranges, plan, runner and outputs are railfreq::sweep; the quantity is
/// studies::EvaluateStabilityQuantity. Exit codes: 0 ok; 1 usage or I/O error (also
/// inconsistent or incomplete shards in --merge); 2 deck error (the first point's deck does
/// not read); 3 every point failed (the outputs are still written, with the messages).

namespace railfreq::app {

int SweepCommand(int argc, char** argv);

}  // namespace railfreq::app
