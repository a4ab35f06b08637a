#include "io/simvascular_bc.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/error.hpp"

namespace tunica::io {

namespace {

// The file's lines, blank ones dropped, each with its 1-based number.
struct Lines {
  std::string file;
  std::vector<std::pair<int, std::string>> rows;
  size_t next = 0;

  bool done() const { return next >= rows.size(); }
  std::string where() const {
    return "line " + std::to_string(done() ? (rows.empty() ? 1 : rows.back().first) : rows[next].first);
  }
  // The next line's numbers; exactly `count` of them, else InputError naming `what`.
  std::vector<double> numbers(size_t count, const std::string& what) {
    if (done()) throw InputError(file, where(), "the file ends where " + what + " was expected");
    std::istringstream in(rows[next].second);
    std::vector<double> v;
    std::string token;
    while (in >> token) {
      char* end = nullptr;
      const double x = std::strtod(token.c_str(), &end);
      if (!end || *end != '\0' || !std::isfinite(x))
        throw InputError(file, where(), "'" + token + "' is not a number (" + what + ")");
      v.push_back(x);
    }
    if (v.size() != count)
      throw InputError(file, where(), "expected " + std::to_string(count) + " number(s) (" + what + "), found " +
                                          std::to_string(v.size()));
    ++next;
    return v;
  }
};

Lines read_lines(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file, "", "cannot read the RCR file");
  Lines l{file, {}, 0};
  std::string line;
  for (int n = 1; std::getline(in, line); ++n)
    if (line.find_first_not_of(" \t\r") != std::string::npos) l.rows.push_back({n, line});
  return l;
}

RcrtEntry read_entry(Lines& l) {
  RcrtEntry e;
  e.line = l.rows[l.next].first;
  const double points = l.numbers(1, "the number of distal-pressure points")[0];
  if (!(points >= 1) || points != std::floor(points))
    throw InputError(l.file, "line " + std::to_string(e.line), "the number of distal-pressure points must be a whole number >= 1");
  const std::string at = l.where();
  e.R_p = l.numbers(1, "R_p")[0];
  e.C = l.numbers(1, "C")[0];
  e.R_d = l.numbers(1, "R_d")[0];
  if (!(e.R_p >= 0)) throw InputError(l.file, at, "R_p must be >= 0");
  if (!(e.C > 0)) throw InputError(l.file, at, "C (the line after R_p) must be > 0");
  if (!(e.R_d > 0)) throw InputError(l.file, at, "R_d (two lines after R_p) must be > 0");
  for (int k = 0; k < int(points); ++k) {
    const std::string here = l.where();
    const std::vector<double> tp = l.numbers(2, "time and distal pressure");
    if (k == 0) e.P_d = tp[1];
    else if (tp[1] != e.P_d)
      throw InputError(l.file, here, "a distal pressure that changes in time is not supported (" + std::to_string(tp[1]) +
                                         " after " + std::to_string(e.P_d) + "): give it constant");
  }
  return e;
}

}  // namespace

std::vector<RcrtEntry> read_rcrt(const std::string& file) {
  Lines l = read_lines(file);
  const double most = l.numbers(1, "the largest number of distal-pressure points (the first line)")[0];
  if (!(most >= 1)) throw InputError(file, "line " + std::to_string(l.rows[0].first), "the first line must be >= 1");
  std::vector<RcrtEntry> out;
  while (!l.done()) out.push_back(read_entry(l));
  if (out.empty()) throw InputError(file, l.where(), "no RCR outlet in the file");
  return out;
}

}  // namespace tunica::io
