#include "pipeline/stage/Parameters.h"

#include <charconv>
#include <cmath>
#include <sstream>

namespace hes::pipeline {
namespace {

std::string trimmed(const std::string& text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string::npos) return {};
  const auto last = text.find_last_not_of(" \t");
  return text.substr(first, last - first + 1);
}

// Splits on ','; each part must be a whole number.
template <class T, int N>
std::optional<glm::vec<N, T>> parseTuple(const std::string& text) {
  glm::vec<N, T> out{};
  std::size_t start = 0;
  for (int n = 0; n < N; ++n) {
    const auto comma = text.find(',', start);
    const bool last = n == N - 1;
    if (last != (comma == std::string::npos)) return std::nullopt;
    const auto part = text.substr(start, last ? std::string::npos : comma - start);
    if constexpr (std::is_same_v<T, int>) {
      auto v = parseInt(part);
      if (!v) return std::nullopt;
      out[n] = *v;
    } else {
      auto v = parseDouble(part);
      if (!v) return std::nullopt;
      out[n] = *v;
    }
    start = comma + 1;
  }
  return out;
}

}  // namespace

std::optional<int> parseInt(const std::string& raw) {
  const auto text = trimmed(raw);
  int value = 0;
  const auto* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec != std::errc() || ptr != end) return std::nullopt;
  return value;
}

std::optional<double> parseDouble(const std::string& raw) {
  const auto text = trimmed(raw);
  double value = 0;
  const auto* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec != std::errc() || ptr != end || !std::isfinite(value)) {
    return std::nullopt;
  }
  return value;
}

std::optional<bool> parseBool(const std::string& raw) {
  const auto text = trimmed(raw);
  if (text == "true" || text == "1" || text == "yes" || text == "on") return true;
  if (text == "false" || text == "0" || text == "no" || text == "off") return false;
  return std::nullopt;
}

template <class T>
static std::optional<std::vector<glm::vec<3, T>>> parseList(const std::string& raw) {
  std::vector<glm::vec<3, T>> out;
  std::string text = raw;
  for (char& c : text)
    c = c == ';' ? ' ' : c;
  std::istringstream in(text);
  std::string item;
  while (in >> item) {
    auto v = parseTuple<T, 3>(item);
    if (!v) return std::nullopt;
    out.push_back(*v);
  }
  return out;
}

std::optional<std::vector<glm::ivec3>> parseIVec3List(const std::string& text) {
  return parseList<int>(text);
}

std::optional<std::vector<glm::dvec3>> parseDVec3List(const std::string& text) {
  return parseList<double>(text);
}

std::string formatIVec3List(const std::vector<glm::ivec3>& list) {
  std::string out;
  for (const auto& v : list) {
    if (!out.empty()) out += ';';
    out += std::to_string(v.x) + ',' + std::to_string(v.y) + ',' + std::to_string(v.z);
  }
  return out;
}

}  // namespace hes::pipeline
