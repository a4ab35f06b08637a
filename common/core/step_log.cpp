#include "core/step_log.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "core/atomic_output.hpp"
#include "core/progress.hpp"

namespace tunica {
namespace {

StepLog* g_current = nullptr;

double mb(std::int64_t bytes) { return std::round(double(bytes) / 1048576.0 * 10) / 10; }

}  // namespace

std::int64_t resident_bytes() {
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  if (!(statm >> pages >> resident)) return 0;
  return std::int64_t(resident) * ::sysconf(_SC_PAGESIZE);
}

std::int64_t physical_memory_bytes() {
  return std::int64_t(::sysconf(_SC_PHYS_PAGES)) * ::sysconf(_SC_PAGESIZE);
}

std::string format_bytes(std::int64_t bytes) {
  char buf[32];
  if (bytes >= (std::int64_t(1) << 30))
    std::snprintf(buf, sizeof buf, "%.2f GB", double(bytes) / double(std::int64_t(1) << 30));
  else
    std::snprintf(buf, sizeof buf, "%.0f MB", double(bytes) / 1048576.0);
  return buf;
}

std::int64_t parse_bytes(const std::string& text) {
  std::istringstream in(text);
  double value = 0;
  std::string unit;
  if (!(in >> value) || !(value > 0)) throw std::invalid_argument("not a positive amount of memory");
  in >> unit;
  std::string rest;
  if (in >> rest) throw std::invalid_argument("one number and one unit expected");
  // GB and GiB alike: binary units, as top and ps report memory.
  double scale = 0;
  if (unit == "GB" || unit == "GiB" || unit == "G") scale = double(std::int64_t(1) << 30);
  else if (unit == "MB" || unit == "MiB" || unit == "M") scale = 1048576.0;
  else throw std::invalid_argument("unit '" + unit + "': use MB or GB");
  return std::int64_t(value * scale);
}

StepLog::StepLog(std::string tool, std::int64_t max_bytes, double heartbeat_seconds)
    : tool_(std::move(tool)),
      max_bytes_(max_bytes),
      heartbeat_(heartbeat_seconds),
      start_(std::chrono::steady_clock::now()) {
  g_current = this;
  watcher_ = std::thread([this] { watch(); });
}

StepLog::~StepLog() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  watcher_.join();
  if (g_current == this) g_current = nullptr;
}

StepLog* StepLog::current() { return g_current; }

StepLog::Scope StepLog::mark(const std::string& name) { return Scope(g_current, name); }

StepLog::Scope::Scope(StepLog* log, const std::string& name) : log_(log) {
  if (log_) record_ = log_->begin(name);
}

void StepLog::Scope::then(const std::string& name) {
  StepLog* log = log_ ? log_ : g_current;
  close();
  log_ = log;
  if (log_) record_ = log_->begin(name);
}

void StepLog::Scope::close() {
  if (log_) log_->end(record_);
  log_ = nullptr;
}

size_t StepLog::begin(const std::string& name) {
  std::lock_guard<std::mutex> lock(mutex_);
  records_.push_back({name, 0, resident_bytes()});
  open_.push_back({records_.size() - 1, std::chrono::steady_clock::now()});
  last_line_ = open_.back().start;
  std::cerr << ("[tunica] " + tool_ + ": " + name + " ...\n") << std::flush;
  return records_.size() - 1;
}

void StepLog::end(size_t record) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = std::find_if(open_.begin(), open_.end(), [&](const Open& o) { return o.record == record; });
  if (it == open_.end()) return;
  Record& r = records_[record];
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - it->start).count();
  r.peak_bytes = std::max(r.peak_bytes, resident_bytes());
  std::cerr << ("[tunica] " + tool_ + ": " + r.name + " done, " + format_seconds(r.seconds) + ", peak memory " +
                format_bytes(r.peak_bytes) + "\n")
            << std::flush;
  open_.erase(it);
  // An enclosing step saw this step's peak too.
  for (const Open& o : open_) records_[o.record].peak_bytes = std::max(records_[o.record].peak_bytes, r.peak_bytes);
  last_line_ = std::chrono::steady_clock::now();
}

// Samples the resident memory twice a second: each open step keeps its peak,
// past the bound the process ends (from this thread: the main one may be deep
// inside gmsh), and every `heartbeat_` without a line one is written.
void StepLog::watch() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!wake_.wait_for(lock, std::chrono::milliseconds(500), [this] { return stop_; })) {
    const std::int64_t now_bytes = resident_bytes();
    for (const Open& o : open_) records_[o.record].peak_bytes = std::max(records_[o.record].peak_bytes, now_bytes);
    const std::string step = open_.empty() ? std::string("(between steps)") : records_[open_.back().record].name;
    if (max_bytes_ > 0 && now_bytes > max_bytes_) {
      std::cerr << ("[tunica] " + tool_ + ": error: " + step + ": memory " + format_bytes(now_bytes) +
                    " is past the bound of " + format_bytes(max_bytes_) +
                    " (mesh.max_memory); stopped before the machine swaps. Coarser sizes "
                    "(mesh.size, lumen.surface_size) or a larger bound.\n")
                << std::flush;
      std::_Exit(2);
    }
    const auto now = std::chrono::steady_clock::now();
    if (open_.empty() || now - last_line_ < heartbeat_) continue;
    last_line_ = now;
    const double in_step = std::chrono::duration<double>(now - open_.back().start).count();
    std::cerr << ("[tunica] " + tool_ + ": " + step + ": running, " + format_seconds(in_step) + " (" +
                  format_seconds(std::chrono::duration<double>(now - start_).count()) + " in all), memory " +
                  format_bytes(now_bytes) + "\n")
              << std::flush;
  }
}

void StepLog::write_json(const std::string& file) const {
  nlohmann::json steps = nlohmann::json::array();
  std::int64_t peak = 0;
  for (const auto& r : records_) {
    steps.push_back({{"step", r.name}, {"seconds", std::round(r.seconds * 100) / 100}, {"peak_memory_mb", mb(r.peak_bytes)}});
    peak = std::max(peak, r.peak_bytes);
  }
  nlohmann::json j = {{"tool", tool_},
                      {"steps", steps},
                      {"seconds", std::round(std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count() * 100) / 100},
                      {"peak_memory_mb", mb(peak)},
                      {"max_memory_mb", max_bytes_ > 0 ? nlohmann::json(mb(max_bytes_)) : nlohmann::json(nullptr)}};
  OutputSet out;
  write_text_file(out.add(file), j.dump(1) + "\n");
  out.commit();
}

}  // namespace tunica
