#include "sg/io/Options.h"

#include <charconv>

namespace sg {

std::optional<std::string> Options::get(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::string Options::getString(const std::string& name, const std::string& fallback) const {
  auto v = get(name);
  return v ? *v : fallback;
}

double Options::getDouble(const std::string& name, double fallback) const {
  auto v = get(name);
  if (!v) return fallback;
  double result = fallback;
  auto [ptr, ec] = std::from_chars(v->data(), v->data() + v->size(), result);
  return ec == std::errc() && ptr == v->data() + v->size() ? result : fallback;
}

bool Options::getBool(const std::string& name, bool fallback) const {
  auto v = get(name);
  if (!v) return fallback;
  if (*v == "1" || *v == "true" || *v == "on" || *v == "yes" || v->empty()) return true;
  if (*v == "0" || *v == "false" || *v == "off" || *v == "no") return false;
  return fallback;
}

}  // namespace sg
