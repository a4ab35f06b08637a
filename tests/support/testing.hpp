// Shared helpers of the tests: temporary folders, running executables.
#pragma once
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

namespace tunica::testing {

inline std::string bin(const std::string& tool) { return std::string(TUNICA_BIN_DIR) + "/" + tool; }
/// SimVascular's demo project, carried by the repository (cases/simvascular-demo/README.md).
inline std::string demo_dir() { return std::string(TUNICA_SOURCE_DIR) + "/cases/simvascular-demo"; }

/// A fresh folder under the system temp dir, removed at the end of the test.
class TempDir {
 public:
  explicit TempDir(const std::string& name) {
    path_ = std::filesystem::temp_directory_path() /
            ("tunica-" + name + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter()++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    if (!std::getenv("TUNICA_KEEP_TEST_FILES")) std::filesystem::remove_all(path_);
  }
  std::string str() const { return path_.string(); }
  std::string operator/(const std::string& f) const { return (path_ / f).string(); }

 private:
  static int& counter() { static int c = 0; return c; }
  std::filesystem::path path_;
};

struct RunResult {
  int code = -1;
  std::string output;  // stdout + stderr
};

/// Runs a shell command, capturing its output and exit code.
/// The whole content of `file` ("" if it cannot be read).
inline std::string file_text(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline RunResult run(const std::string& command) {
  RunResult r;
  const std::string log = std::filesystem::temp_directory_path() /
                          ("tunica-run-" + std::to_string(::getpid()) + ".log");
  const int status = std::system((command + " >" + log + " 2>&1").c_str());
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.output = file_text(log);
  std::filesystem::remove(log);
  return r;
}

/// The last row of a CSV with a header (outlets.csv): column name -> value.
/// mpirun for `n` ranks (as root in CI containers too), and whether it exists.
inline bool have_mpirun() { return run("command -v mpirun").code == 0; }
inline std::string mpirun(int n) {
  return "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun --oversubscribe -np " + std::to_string(n) + " ";
}

/// The columns of a CSV file with a header line (outlets.csv, fsi.csv) by name, every row.
inline std::map<std::string, std::vector<double>> read_columns(const std::string& csv) {
  std::ifstream in(csv);
  std::string header, line;
  std::getline(in, header);
  std::vector<std::string> names;
  std::stringstream h(header);
  for (std::string n; std::getline(h, n, ',');) names.push_back(n);
  std::map<std::string, std::vector<double>> cols;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::stringstream l(line);
    size_t k = 0;
    for (std::string v; std::getline(l, v, ',') && k < names.size(); ++k) cols[names[k]].push_back(std::stod(v));
  }
  return cols;
}

inline std::map<std::string, double> last_row(const std::string& csv) {
  std::ifstream in(csv);
  std::string header, line, last;
  std::getline(in, header);
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  std::map<std::string, double> row;
  std::stringstream h(header), l(last);
  for (std::string name, value; std::getline(h, name, ',') && std::getline(l, value, ',');)
    row[name] = std::stod(value);
  return row;
}

/// Test-name suffix of a parameterized case ("t-junction" -> "t_junction").
inline std::string param_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string n = info.param;
  std::replace(n.begin(), n.end(), '-', '_');
  return n;
}

inline void write_file(const std::string& path, const std::string& text) {
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  std::ofstream(path) << text;
}

}  // namespace tunica::testing
