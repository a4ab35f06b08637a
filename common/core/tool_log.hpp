// tool-log.json: how each tool's last run in an output folder went, for
// the case report (issue 29 D3): its wall time, peak memory and warnings.
//   {"tunica-mesh": {"seconds": 41.2, "peak_memory_mb": 812.5,
//                    "warnings": ["3 elements across the wall were asked; ..."]}}
// Times differ from run to run, so they are kept out of provenance.json
// (whose bytes follow from the inputs alone). Under MPI: the first rank's
// time and memory.
#pragma once
#include <cstddef>
#include <string>

namespace CLI {
class App;
}

namespace tunica {

/// The process's peak resident memory so far (bytes; getrusage).
long long peak_resident_bytes();

/// After a successful run of `tool` that took `seconds`: merges its entry
/// (the seconds, the peak memory, logged_warnings() from the
/// `first_warning`-th on: the run's) into tool-log.json of
/// the --out folder, or of the folder of an --out file (tunica-prestress'
/// prestress.h5), unless that folder is hidden (make's .sections/).
/// Nothing without an --out.
void record_run_log(const std::string& tool, const CLI::App& app, double seconds, size_t first_warning = 0);

}  // namespace tunica
