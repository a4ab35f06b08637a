#include "core/provenance.hpp"

#include <CLI/CLI.hpp>
#include <fcntl.h>
#include <openssl/evp.h>
#include <sys/file.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "core/atomic_output.hpp"
#include "core/config.hpp"
#include "core/error.hpp"

namespace fs = std::filesystem;

namespace tunica {
namespace {

// One SHA-256 over chunks fed by `feed` (OpenSSL's EVP interface).
template <class Feed>
std::string sha256(Feed feed) {
  EVP_MD_CTX* ctx = EVP_MD_CTX_new();
  EVP_DigestInit_ex(ctx, EVP_sha256(), nullptr);
  feed([&](const char* data, size_t n) { EVP_DigestUpdate(ctx, data, n); });
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int len = 0;
  EVP_DigestFinal_ex(ctx, digest, &len);
  EVP_MD_CTX_free(ctx);
  std::string hex;
  char b[3];
  for (unsigned i = 0; i < len; ++i) std::snprintf(b, sizeof b, "%02x", digest[i]), hex += b;
  return hex;
}

// A file or each file under a folder (sorted, at most kMaxFiles), by path.
constexpr size_t kMaxFiles = 2000;
// A file, or the files under a folder but those under `outputs` (the
// tool's own: tunica-report's folder inside the run it reads).
void add_path(const fs::path& p, nlohmann::json& files, const fs::path& outputs = {}) {
  if (fs::is_regular_file(p)) {
    files[p.lexically_normal().string()] = file_sha256(p.string());
    return;
  }
  std::set<fs::path> under;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(p, fs::directory_options::skip_permission_denied);
       it != fs::recursive_directory_iterator(); ++it) {
    if (under.size() == kMaxFiles) break;  // a folder this large is named, not read whole
    if (!outputs.empty() && it->is_directory() && fs::equivalent(it->path(), outputs, ec)) {
      it.disable_recursion_pending();
      continue;
    }
    if (it->is_regular_file()) under.insert(it->path());
  }
  for (const fs::path& f : under) files[f.lexically_normal().string()] = file_sha256(f.string());
}

// Every scalar of the case that names a file or folder beside case.yaml.
void add_named_files(const CaseConfig& config, const YAML::Node& n, nlohmann::json& files) {
  if (n.IsMap())
    for (const auto& kv : n) add_named_files(config, kv.second, files);
  else if (n.IsSequence())
    for (const auto& item : n) add_named_files(config, item, files);
  else if (n.IsScalar() && !n.Scalar().empty() && n.Scalar().find('\n') == std::string::npos) {
    const fs::path p = config.resolve(n.Scalar());
    std::error_code ec;
    if (fs::exists(p, ec) && fs::absolute(p) != fs::absolute(config.file()) && fs::absolute(p) != fs::absolute(config.folder()))
      add_path(p, files);
  }
}

nlohmann::json case_entry(const std::string& file, const std::string& level, const std::string& variant) {
  const CaseConfig config = CaseConfig::load(file, level, variant);
  nlohmann::json c = {{"file", config.file()}, {"level", level}, {"variant", variant}};
  c["sections"] = nlohmann::json::object();
  for (const std::string& name : case_sections())
    if (config.section(name).defined()) c["sections"][name] = text_sha256(section_stamp(config, name));
  c["files"] = nlohmann::json::object();
  add_named_files(config, config.root().yaml(), c["files"]);
  for (const std::string& base : config.bases()) add_path(base, c["files"]);  // extends
  return c;
}

std::string option_value(const CLI::App& app, const std::string& name) {
  const CLI::Option* o = app.get_option_no_throw(name);
  return o && o->count() > 0 && !o->results().empty() ? o->results().front() : "";
}

}  // namespace

std::string file_sha256(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot be read (for its checksum)");
  return sha256([&](auto update) {
    char buffer[1 << 16];
    while (in.read(buffer, sizeof buffer) || in.gcount() > 0) update(buffer, size_t(in.gcount()));
  });
}

std::string text_sha256(const std::string& text) {
  return sha256([&](auto update) { update(text.data(), text.size()); });
}

void merge_tool_entry(const std::string& folder_name, const std::string& file_name, const std::string& tool,
                      const nlohmann::json& entry) {
  const fs::path folder = folder_name;
  const int lock = ::open((folder / ".provenance.lock").c_str(), O_CREAT | O_RDWR, 0644);
  if (lock >= 0) ::flock(lock, LOCK_EX);
  nlohmann::json all = nlohmann::json::object();
  const fs::path file = folder / file_name;
  if (std::ifstream in(file); in) {
    try {
      all = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception&) {
      all = nlohmann::json::object();  // not ours: start again
    }
    if (!all.is_object()) all = nlohmann::json::object();
  }
  all[tool] = entry;
  OutputSet out;
  write_text_file(out.add(file.string()), all.dump(2) + "\n");
  out.commit();
  if (lock >= 0) ::close(lock);  // releases the lock
}


const char* git_describe();  // generated: CMakeLists.txt, core/git_describe.cpp.in

std::string provenance_version() {
  const std::string git = git_describe();
  return std::string(TUNICA_VERSION) + (git.empty() ? "" : " (git " + git + ")");
}

std::string section_stamp(const CaseConfig& config, const std::string& name) {
  YAML::Emitter e;
  e << config.section(name).yaml();
  return std::string("# ") + name + " of " + config.file() +
         (config.variant().empty() ? "" : " (variant " + config.variant() + ")") + "\n" + e.c_str() + "\n";
}

namespace {

// The entry of a tool's run: version, command, inputs, case (see the header).
nlohmann::json provenance_entry(const CLI::App& app) {
  nlohmann::json entry = {{"version", provenance_version()}};
  entry["command"] = nlohmann::json::array();
  entry["inputs"] = nlohmann::json::object();
  const std::string out = option_value(app, "--out");
  const fs::path outputs = !out.empty() && fs::is_directory(out) ? fs::path(out) : fs::path();
  for (const CLI::Option* o : app.get_options()) {
    if (o->count() == 0 || o->get_name() == "--help" || o->get_name() == "--version") continue;
    if (o->get_items_expected_max() == 0) {  // a flag
      entry["command"].push_back(o->get_name());
      continue;
    }
    for (const std::string& v : o->results()) {
      entry["command"].push_back(o->get_name());
      entry["command"].push_back(v);
      if (o->get_name() != "--out" && fs::exists(v)) add_path(v, entry["inputs"], outputs);
    }
  }
  const std::string case_file = option_value(app, "--case");
  if (!case_file.empty()) {
    const std::string level = option_value(app, "--level");
    entry["case"] = case_entry(case_file, level.empty() ? "coarse" : level, option_value(app, "--variant"));
  }
  return entry;
}

}  // namespace

std::string inputs_digest(const CLI::App& app) {
  nlohmann::json entry = provenance_entry(app);
  nlohmann::json command = nlohmann::json::array();  // how to go on is not what the run is made from
  for (const auto& word : entry["command"])
    if (word != "--resume" && word != "--restart") command.push_back(word);
  entry["command"] = command;
  return text_sha256(entry.dump());
}

bool is_first_rank() {
  for (const char* rank : {"OMPI_COMM_WORLD_RANK", "PMI_RANK"})  // the launchers' rank variables
    if (const char* r = std::getenv(rank); r && std::string(r) != "0") return false;
  return true;
}

std::string out_option(const CLI::App& app) { return option_value(app, "--out"); }

void record_provenance(const std::string& tool, const CLI::App& app) {
  if (!is_first_rank()) return;  // under MPI the first rank writes for all
  const std::string out = option_value(app, "--out");
  if (out.empty() || !fs::is_directory(out)) return;
  merge_tool_entry(out, "provenance.json", tool, provenance_entry(app));
}

}  // namespace tunica
