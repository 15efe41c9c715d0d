#pragma once

#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <vector>

namespace hes::pipeline {

// Strict text parsers for parameter values: the whole text must be consumed, so "12abc" or
// "nan" is refused rather than half-read. nullopt on any error.
std::optional<int> parseInt(const std::string& text);
std::optional<double> parseDouble(const std::string& text);  // finite numbers only
std::optional<bool> parseBool(const std::string& text);      // true/false/1/0/yes/no/on/off
// "i,j,k" or several separated by ';' or spaces: "1,2,3;4,5,6".
std::optional<std::vector<glm::ivec3>> parseIVec3List(const std::string& text);
std::optional<std::vector<glm::dvec3>> parseDVec3List(const std::string& text);
std::string formatIVec3List(const std::vector<glm::ivec3>& list);

}  // namespace hes::pipeline
