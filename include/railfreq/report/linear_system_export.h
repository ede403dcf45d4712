#pragma once
/// The linear system M q̈ + C q̇ + K q = Ku u + Cu u̇ (linearize/linear_system.h) of a
/// vehicle at one or more speeds as files for other tools (railfreq-stability
/// --export-matrices). SI units throughout.
///   M.mtx C.mtx K.mtx Ku.mtx Cu.mtx  report::MatrixMarketText of each matrix (one speed);
///                with several speeds one set per speed, M_<k>.mtx … (k = 1, 2, … in the
///                order given, zero-padded to one width). Rows of every matrix and columns
///                of M, C, K: the DOFs of dofs.csv; columns of Ku, Cu: the inputs of
///                inputs.csv. Entry (i, j) is the force (N) or moment (N m) on DOF i per
///                unit acceleration (M), velocity (C, Cu) or displacement (K, Ku) of DOF
///                or input j (m or rad); e.g. M in kg, kg m, kg m², K in N/m, N m/rad.
///   speeds.csv   speed_mps,M,C,K,Ku,Cu: each speed (m/s, shortest round-trip form) and the
///                names of its five files.
///   dofs.csv     index,name,unit: index = row/column in the .mtx files (1-based, as Matrix
///                Market), unit "m" (translations, modal coordinates, internal nodes along
///                an axis) or "rad" (rotations).
///   inputs.csv   index,name,x_m,unit: the column of Ku and Cu (1-based), the forward
///                position of the input point (m), unit "m" (vertical profile, alignment)
///                or "rad" (cross-level).
#include <string>
#include <vector>

#include "railfreq/core/atomic_output.h"
#include "railfreq/linearize/linear_system.h"
#include "railfreq/model/vehicle.h"

namespace railfreq::report {

/// The unit of a DOF's displacement: "rad" for roll, pitch and yaw axes, else "m".
std::string DofUnit(const model::Dof& dof);

/// The files above for `systems` (at least one; their DOFs and inputs a subset of
/// `vehicle`'s, matched by name, and the same in every system), for core::WriteOutputFiles.
/// @throws std::invalid_argument if `systems` is empty, their DOFs or inputs differ, a DOF
///         or input is not the vehicle's, or an entry is not finite.
std::vector<core::OutputFile> LinearSystemFiles(const std::vector<linearize::LinearSystem>& systems,
                                                const model::Vehicle& vehicle);

}  // namespace railfreq::report
