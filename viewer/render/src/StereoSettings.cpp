#include "render/StereoSettings.h"

#include <array>
#include <utility>

namespace hes::render {
namespace {

constexpr std::array<std::pair<StereoMode, std::string_view>, 6> kNames{{
    {StereoMode::Mono, "mono"},
    {StereoMode::Anaglyph, "anaglyph"},
    {StereoMode::SideBySide, "side-by-side"},
    {StereoMode::OverUnder, "over-under"},
    {StereoMode::Interlaced, "interlaced"},
    {StereoMode::QuadBuffer, "quad-buffer"},
}};

}  // namespace

std::optional<StereoMode> parseStereoMode(std::string_view name) {
  for (const auto& [mode, text] : kNames)
    if (text == name) return mode;
  return std::nullopt;
}

std::string_view stereoModeName(StereoMode mode) {
  for (const auto& [m, text] : kNames)
    if (m == mode) return text;
  return "unknown";
}

std::string stereoModeNames() {
  std::string out;
  for (const auto& [mode, text] : kNames) {
    if (!out.empty()) out += ", ";
    out += text;
  }
  return out;
}

}  // namespace hes::render
