#include "ImageMeasures.h"

#include <cmath>
#include <cstdlib>

namespace hes_test {

ImageMeasures ImageMeasures::of(const sg::Image& image, glm::ivec3 background, int tolerance) {
  ImageMeasures m;
  double count = 0, sumL = 0, sumL2 = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p =
          image.data.data() + std::size_t(y) * image.rowBytes() + std::size_t(x) * 3;
      const glm::ivec3 c(p[0], p[1], p[2]);
      const glm::ivec3 d = glm::abs(c - background);
      if (d.x <= tolerance && d.y <= tolerance && d.z <= tolerance) continue;
      ++count;
      m.centroid += glm::dvec2(x, y);
      m.meanColor += glm::dvec3(c);
      const double l = 0.2126 * c.x + 0.7152 * c.y + 0.0722 * c.z;
      sumL += l;
      sumL2 += l * l;
    }
  }
  if (count > 0) {
    m.coverage = count / (double(image.width) * image.height);
    m.centroid /= count;
    m.meanColor /= count;
    const double mean = sumL / count;
    m.luminanceStdDev = std::sqrt(std::max(0.0, sumL2 / count - mean * mean));
  }
  return m;
}

double differentFraction(const sg::Image& a, const sg::Image& b, int tolerance) {
  if (a.width != b.width || a.height != b.height || a.data.size() != b.data.size()) return 1.0;
  std::size_t different = 0;
  for (std::size_t i = 0; i + 2 < a.data.size(); i += 3) {
    for (int k = 0; k < 3; ++k) {
      if (std::abs(int(a.data[i + k]) - int(b.data[i + k])) > tolerance) {
        ++different;
        break;
      }
    }
  }
  return double(different) / (double(a.width) * a.height);
}

}  // namespace hes_test
