#include <gtest/gtest.h>

#include "interact/InputEvent.h"
#include "interact/Keys.h"

#if __has_include(<GLFW/glfw3.h>)
#include <GLFW/glfw3.h>
// The window passes GLFW's ints through unchanged, so the copies must be GLFW's values.
static_assert(hes::interact::key::Space == GLFW_KEY_SPACE);
static_assert(hes::interact::key::D0 == GLFW_KEY_0 && hes::interact::key::D9 == GLFW_KEY_9);
static_assert(hes::interact::key::A == GLFW_KEY_A && hes::interact::key::Z == GLFW_KEY_Z);
static_assert(hes::interact::key::F == GLFW_KEY_F && hes::interact::key::Q == GLFW_KEY_Q);
static_assert(hes::interact::key::Escape == GLFW_KEY_ESCAPE);
static_assert(hes::interact::key::Enter == GLFW_KEY_ENTER);
static_assert(hes::interact::key::Tab == GLFW_KEY_TAB);
static_assert(hes::interact::key::Backspace == GLFW_KEY_BACKSPACE);
static_assert(hes::interact::key::Left == GLFW_KEY_LEFT && hes::interact::key::Up == GLFW_KEY_UP);
static_assert(hes::interact::key::F1 == GLFW_KEY_F1 && hes::interact::key::F12 == GLFW_KEY_F12);
static_assert(hes::interact::key::LeftShift == GLFW_KEY_LEFT_SHIFT);
static_assert(hes::interact::key::RightControl == GLFW_KEY_RIGHT_CONTROL);
static_assert(hes::interact::key::LeftAlt == GLFW_KEY_LEFT_ALT);
static_assert(hes::interact::key::RightSuper == GLFW_KEY_RIGHT_SUPER);
static_assert(hes::interact::key::Minus == GLFW_KEY_MINUS &&
              hes::interact::key::Equal == GLFW_KEY_EQUAL);
static_assert(hes::interact::mod::Shift == GLFW_MOD_SHIFT);
static_assert(hes::interact::mod::Control == GLFW_MOD_CONTROL);
static_assert(hes::interact::mod::Alt == GLFW_MOD_ALT);
static_assert(hes::interact::mod::Super == GLFW_MOD_SUPER);
static_assert(int(hes::interact::MouseButton::Left) == GLFW_MOUSE_BUTTON_LEFT);
static_assert(int(hes::interact::MouseButton::Right) == GLFW_MOUSE_BUTTON_RIGHT);
static_assert(int(hes::interact::MouseButton::Middle) == GLFW_MOUSE_BUTTON_MIDDLE);
#endif

namespace hes::interact {
namespace {

TEST(Keys, NamesParseCaseInsensitively) {
  EXPECT_EQ(keyFromName("q").codes, std::vector<int>{key::Q});
  EXPECT_EQ(keyFromName("Q").codes, std::vector<int>{key::Q});
  EXPECT_EQ(keyFromName("7").codes, std::vector<int>{key::D0 + 7});
  EXPECT_EQ(keyFromName("F1").codes, std::vector<int>{key::F1});
  EXPECT_EQ(keyFromName("f12").codes, std::vector<int>{key::F12});
  EXPECT_EQ(keyFromName("Escape").codes, std::vector<int>{key::Escape});
  EXPECT_EQ(keyFromName("esc").name, "escape");
  EXPECT_EQ(keyFromName("space").codes, std::vector<int>{key::Space});
}

TEST(Keys, ModifiersMatchEitherSide) {
  const NamedKey ctrl = keyFromName("Control");
  EXPECT_EQ(ctrl.name, "ctrl");
  EXPECT_EQ(ctrl.codes, (std::vector<int>{key::LeftControl, key::RightControl}));
  EXPECT_EQ(ctrl.modifierBit, mod::Control);
  EXPECT_TRUE(keyFromName("shift").isModifier());
  EXPECT_TRUE(keyFromName("alt").isModifier());
  EXPECT_TRUE(keyFromName("super").isModifier());
  EXPECT_FALSE(keyFromName("a").isModifier());
  EXPECT_EQ(modifierBitOfKey(key::RightAlt), mod::Alt);
  EXPECT_EQ(modifierBitOfKey(key::A), 0);
}

TEST(Keys, UnknownNamesHaveNoCodes) {
  for (const char* name : {"", "f0", "f13", "f01", "hyper", "qq", "!", "ctr", "f1x"})
    EXPECT_TRUE(keyFromName(name).codes.empty()) << name;
}

}  // namespace
}  // namespace hes::interact
