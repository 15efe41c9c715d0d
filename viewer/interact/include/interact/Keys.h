#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace hes::interact {

// Key codes and modifier bits with GLFW's values (GLFW_KEY_*, GLFW_MOD_*), so that the window
// passes GLFW's ints through unchanged; this library itself never includes GLFW.
namespace key {
inline constexpr int Unknown = -1;
inline constexpr int Space = 32;
inline constexpr int Apostrophe = 39;
inline constexpr int Comma = 44;
inline constexpr int Minus = 45;
inline constexpr int Period = 46;
inline constexpr int Slash = 47;
inline constexpr int D0 = 48;  // D0..D9 are 48..57
inline constexpr int D9 = 57;
inline constexpr int Semicolon = 59;
inline constexpr int Equal = 61;
inline constexpr int A = 65;  // A..Z are 65..90
inline constexpr int F = 70;
inline constexpr int Q = 81;
inline constexpr int Z = 90;
inline constexpr int LeftBracket = 91;
inline constexpr int Backslash = 92;
inline constexpr int RightBracket = 93;
inline constexpr int GraveAccent = 96;
inline constexpr int Escape = 256;
inline constexpr int Enter = 257;
inline constexpr int Tab = 258;
inline constexpr int Backspace = 259;
inline constexpr int Insert = 260;
inline constexpr int Delete = 261;
inline constexpr int Right = 262;
inline constexpr int Left = 263;
inline constexpr int Down = 264;
inline constexpr int Up = 265;
inline constexpr int PageUp = 266;
inline constexpr int PageDown = 267;
inline constexpr int Home = 268;
inline constexpr int End = 269;
inline constexpr int F1 = 290;  // F1..F12 are 290..301
inline constexpr int F12 = 301;
inline constexpr int LeftShift = 340;
inline constexpr int LeftControl = 341;
inline constexpr int LeftAlt = 342;
inline constexpr int LeftSuper = 343;
inline constexpr int RightShift = 344;
inline constexpr int RightControl = 345;
inline constexpr int RightAlt = 346;
inline constexpr int RightSuper = 347;
}  // namespace key

namespace mod {
inline constexpr int Shift = 0x1;
inline constexpr int Control = 0x2;
inline constexpr int Alt = 0x4;
inline constexpr int Super = 0x8;
}  // namespace mod

// The modifier bit a modifier key sets (LeftShift -> mod::Shift), 0 for other keys.
int modifierBitOfKey(int keyCode);

// One named key of a configuration: the codes that count as it (both sides for a modifier).
struct NamedKey {
  std::string name;        // as normalised: "ctrl", "q", "f1", "escape", "space", "7"
  std::vector<int> codes;  // any of these held counts
  int modifierBit = 0;     // non-zero for ctrl/alt/shift/super
  bool isModifier() const { return modifierBit != 0; }
};

// Parses a key name, case-insensitively: a letter, a digit, f1..f12, escape (esc), space, enter,
// tab, backspace, left/right/up/down, and the modifiers ctrl (control), alt, shift, super.
// Returns a NamedKey with no codes for an unknown name.
NamedKey keyFromName(std::string_view name);

}  // namespace hes::interact
