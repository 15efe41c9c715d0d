#pragma once

#include <glm/glm.hpp>
#include <string>
#include <variant>

namespace sg {

using UniformValue =
    std::variant<bool, int, float, glm::vec2, glm::vec3, glm::vec4, glm::mat3, glm::mat4>;

struct Uniform {
  std::string name;
  UniformValue value;
};

}  // namespace sg
