#pragma once

#include <map>
#include <optional>
#include <string>

namespace sg {

// Named settings passed to a reader or writer, as strings (osgDB's option string, typed on use).
// Unknown names are ignored by plugins that do not use them.
class Options {
 public:
  Options& set(const std::string& name, std::string value) {
    values_[name] = std::move(value);
    return *this;
  }
  bool has(const std::string& name) const { return values_.count(name) != 0; }
  std::optional<std::string> get(const std::string& name) const;
  std::string getString(const std::string& name, const std::string& fallback) const;
  double getDouble(const std::string& name, double fallback) const;
  bool getBool(const std::string& name, bool fallback) const;
  const std::map<std::string, std::string>& values() const { return values_; }

 private:
  std::map<std::string, std::string> values_;
};

}  // namespace sg
