// provenance.json: what an output folder was made from (issue 27 D7), so a
// result can be traced and a stale one detected. run_tool (core/tool.hpp)
// records every tool that ran with an output folder, one entry per tool:
//   {"tunica-mesh": {"version": "0.9.0 (git a90461f)",
//                    "command": ["--case", "cases/t/case.yaml", ...],
//                    "inputs": {"runs/t/coarse/lumen.vtp": "<sha256>", ...},
//                    "case": {"file": ..., "level": ..., "variant": ...,
//                             "sections": {"mesh": "<sha256>", ...},
//                             "files": {"cases/t/pulse-flow.csv": "<sha256>"}}}}
// inputs: the command line's values that are files or folders (each file
// under a folder); case.sections: the digest of each top-level section's
// stamp (section_stamp: sha256sum of make's .sections/<name>.yaml);
// case.files: the files and folders case.yaml names (waveform tables,
// segmentations).
// No time stamps: the same inputs give the same bytes. Tools in one folder
// (mesh and centerlines) merge their entries under a lock. docs/reliability.md.
#pragma once
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace tunica {

class CaseConfig;

/// SHA-256 of a file's bytes, 64 hex digits (OpenSSL); InputError naming
/// the file if it cannot be read.
std::string file_sha256(const std::string& path);
/// SHA-256 of a string.
std::string text_sha256(const std::string& text);

/// The project version and, where the build had git, `git describe`.
std::string provenance_version();

/// The stamp of one top-level section, as tunica-config writes it for make:
/// a comment naming the section, case file and variant, then the section's
/// normalized YAML (the variant applied, level maps kept).
std::string section_stamp(const CaseConfig& config, const std::string& name);

/// A digest of what a run of the parsed `app` is made from: its provenance
/// entry (version, command but --resume and --restart, inputs, case) as
/// SHA-256; a checkpoint marked with it belongs to the same run
/// (tunica-solve --resume).
std::string inputs_digest(const CLI::App& app);

/// Merges `entry` under the key `tool` into folder/file_name (a JSON
/// object; one that does not parse is started again), atomically, under a
/// lock on folder/.provenance.lock: two tools of one folder may run at once.
void merge_tool_entry(const std::string& folder, const std::string& file_name, const std::string& tool,
                      const nlohmann::json& entry);
/// False on the ranks but the first of an MPI launch (which writes for all).
bool is_first_rank();
/// The value of the app's --out option ("" without one).
std::string out_option(const CLI::App& app);

/// After a successful run of `tool` with the parsed `app`: when the app has
/// an --out option naming a folder, merges the tool's entry into that
/// folder's provenance.json (atomically, under a lock). --case, --level and
/// --variant, where the app has them, give the case part.
void record_provenance(const std::string& tool, const CLI::App& app);

}  // namespace tunica
