#include "core/atomic_output.hpp"

#include <sys/resource.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "core/error.hpp"

namespace fs = std::filesystem;

namespace tunica {

OutputSet::~OutputSet() {
  if (committed_) return;
  // Failed run: leave nothing behind (no final names, no temporaries).
  for (const auto& t : temps_) {
    std::error_code ec;
    fs::remove_all(t, ec);
  }
}

std::string OutputSet::add(const std::string& final_path) {
  auto it = std::find(finals_.begin(), finals_.end(), final_path);
  if (it != finals_.end()) return temps_[it - finals_.begin()];
  const fs::path p(final_path);
  if (!p.parent_path().empty()) fs::create_directories(p.parent_path());
  // Same folder (atomic rename), hidden, unique per process, extension kept
  // so that writers choosing the format from it still work.
  const std::string name = "." + p.stem().string() + ".tmp." + std::to_string(::getpid()) +
                           p.extension().string();
  const std::string temp = (p.parent_path() / name).string();
  std::error_code ec;
  fs::remove_all(temp, ec);  // a stale one from a crashed run with the same pid
  finals_.push_back(final_path);
  temps_.push_back(temp);
  committed_ = false;
  return temp;
}

void OutputSet::commit() {
  // Check first, so that a missing output commits none of them.
  for (size_t i = 0; i < temps_.size(); ++i) {
    if (!fs::exists(temps_[i]))
      throw std::runtime_error("output " + finals_[i] + " was never written (" + temps_[i] +
                               " missing)");
    if (!fs::is_directory(temps_[i])) check_complete(temps_[i]);
    else
      for (const auto& e : fs::recursive_directory_iterator(temps_[i]))
        if (e.is_regular_file()) check_complete(e.path().string());
  }
  for (size_t i = 0; i < temps_.size(); ++i) {
    // rename() replaces a file but not a non-empty folder (multi-file outputs).
    if (fs::is_directory(finals_[i])) fs::remove_all(finals_[i]);
    fs::rename(temps_[i], finals_[i]);
  }
  committed_ = true;
}

std::string final_name(const std::string& file) {
  const fs::path p(file);
  const std::string name = p.filename().string();
  const size_t tmp = name.rfind(".tmp.");
  if (name.empty() || name[0] != '.' || tmp == std::string::npos || tmp == 0) return file;
  const std::string rest = name.substr(tmp + 5);  // "<pid>" or "<pid>.ext"
  const size_t dot = rest.find('.');
  const std::string pid = rest.substr(0, dot);
  if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos) return file;
  const std::string ext = dot == std::string::npos ? "" : rest.substr(dot);
  return (p.parent_path() / (name.substr(1, tmp - 1) + ext)).string();
}

void write_error(const std::string& file, const std::string& reason) {
  const int e = errno;
  const std::string why = !reason.empty() ? reason : e ? std::strerror(e) : "the write failed";
  throw InputError(final_name(file), "", "cannot write: " + why + " (a full disk, a file size limit or no permission?)");
}

void check_complete(const std::string& file) {
  std::error_code ec;
  const auto size = fs::file_size(file, ec);
  if (ec) write_error(file, "the file was not written");
  // A write past the limit fails (EFBIG): a file at the limit was cut short.
  rlimit limit{};
  if (::getrlimit(RLIMIT_FSIZE, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY && size >= limit.rlim_cur)
    write_error(file, "it reached the file size limit (ulimit -f " + std::to_string(limit.rlim_cur / 1024) + ")");
  // A disk with no block left most likely refused part of it (ENOSPC);
  // root may use the reserved blocks, others only the available ones.
  struct statvfs fsys {};
  const std::string folder = fs::path(file).parent_path().empty() ? "." : fs::path(file).parent_path().string();
  if (::statvfs(folder.c_str(), &fsys) == 0 && (::geteuid() == 0 ? fsys.f_bfree : fsys.f_bavail) == 0)
    write_error(file, "the disk is full");
}

void close_checked(std::ofstream& out, const std::string& file) {
  errno = 0;
  out.close();
  if (!out) write_error(file);
}

void write_text_file(const std::string& file, const std::string& text) {
  errno = 0;
  std::ofstream out(file, std::ios::binary);
  if (!out) write_error(file);
  out << text;
  close_checked(out, file);
}

}  // namespace tunica
