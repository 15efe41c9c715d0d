#include "render/StatisticsLines.h"

#include <cstdio>

namespace hes::render {
namespace {

std::string format(const char* label, const char* valueFormat, auto value) {
  char text[96];
  char number[48];
  std::snprintf(number, sizeof(number), valueFormat, value);
  std::snprintf(text, sizeof(text), "%-11s%10s", label, number);
  return text;
}

// 12000 -> "12,000": triangle counts are read at a glance.
std::string grouped(unsigned long long value) {
  std::string digits = std::to_string(value);
  for (int i = int(digits.size()) - 3; i > 0; i -= 3)
    digits.insert(std::size_t(i), ",");
  return digits;
}

}  // namespace

std::vector<std::string> statisticsLines(const FrameStatistics& frame, double frameMs) {
  std::vector<std::string> lines;
  lines.push_back(format("Frame", "%.2f ms", frameMs));
  if (frameMs > 0.0)
    lines.push_back(format("Rate", "%.1f fps", 1000.0 / frameMs));
  else
    lines.push_back(format("Rate", "%s", "-"));
  lines.push_back(format("Triangles", "%s", grouped(frame.triangles).c_str()));
  lines.push_back(format("Draw calls", "%zu", frame.drawCalls));
  lines.push_back(format("Objects", "%zu", frame.drawItems));
  lines.push_back(format("Programs", "%zu", frame.programChanges));
  lines.push_back(format("Textures", "%zu", frame.textureBinds));
  return lines;
}

}  // namespace hes::render
