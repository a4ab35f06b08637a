#include "data/segmentation.hpp"

namespace tunica::data {

std::string attribute(const Attributes& a, const std::string& name, const std::string& fallback) {
  for (const auto& [key, value] : a)
    if (key == name) return value;
  return fallback;
}

void set_attribute(Attributes& a, const std::string& name, const std::string& value) {
  for (auto& [key, old] : a)
    if (key == name) {
      old = value;
      return;
    }
  a.emplace_back(name, value);
}

}  // namespace tunica::data
