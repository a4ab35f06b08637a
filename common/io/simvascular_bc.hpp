// SimVascular's boundary-condition files, as its GUI writes them for
// svSolver and svMultiPhysics users keep them:
// - rcrt.dat, the RCR outlets: a first line with the largest number of
//   distal-pressure points, then per outlet (no face names: the order of
//   SimVascular's RCR faces, sorted by name) the number n of points, R_p, C,
//   R_d, and n lines "time P_d". CGS units throughout.
// - the inflow .flow (two columns, time and flow along the face's outward
//   normal, so an inflow is negative) is a waveform table: solver/waveform.hpp
//   reads it as `type: simvascular`.
#pragma once
#include <string>
#include <vector>

namespace tunica::io {

struct RcrtEntry {
  double R_p = 0, C = 0, R_d = 0;  ///< dyn s/cm^5, cm^5/dyn, dyn s/cm^5
  double P_d = 0;                  ///< the distal pressure (dyn/cm^2), the same at every point
  int line = 0;                    ///< where the entry starts in the file (1-based)
};

/// The outlets of an rcrt.dat, in file order. InputError (file and line) for
/// a missing or non-numeric value, R_p < 0, C <= 0, R_d <= 0, fewer than 1
/// point, a distal pressure that changes in time (not supported: say so
/// rather than take its first value); text after the last outlet is read
/// as one more outlet and refused as such.
std::vector<RcrtEntry> read_rcrt(const std::string& file);

}  // namespace tunica::io
