// hes-view --script files: every step parses into the event or command it names, due steps come
// out in order once, and bad input is refused with the file, line and column.

#include <gtest/gtest.h>

#include "hes_test/TestEnvironment.h"
#include "interact/InputScript.h"
#include "interact/Keys.h"

namespace {

using hes::interact::InputEvent;
using hes::interact::InputScript;
using hes::interact::ScriptStep;
namespace key = hes::interact::key;

InputScript parsed(const std::string& text) {
  auto result = InputScript::parse(text, "s.txt");
  if (auto* why = std::get_if<sg::Diagnostic>(&result)) ADD_FAILURE() << why->format();
  return std::get_if<InputScript>(&result) ? std::get<InputScript>(result) : InputScript();
}

std::string error(const std::string& text) {
  auto result = InputScript::parse(text, "s.txt");
  if (auto* why = std::get_if<sg::Diagnostic>(&result)) return why->format();
  ADD_FAILURE() << "parsed: " << text;
  return {};
}

TEST(InputScript, ParsesEveryStep) {
  const InputScript script = parsed(
      "# comment line\n"
      "0.5 key w   # trailing comment\n"
      "\n"
      "1 keydown ctrl\n"
      "1 keyup CTRL\n"
      "1.5 press left 10 20\n"
      "1.6 move 30.5 40\n"
      "1.7 release right 30 40\n"
      "2 scroll 0 -1\n"
      "2.5 char ?\n"
      "3 screenshot out/a.png\n"
      "3.5 await\n"
      "4 quit\n");
  const auto& s = script.steps();
  ASSERT_EQ(s.size(), 12u);
  EXPECT_EQ(s[0].event.type, InputEvent::Type::KeyPress);
  EXPECT_EQ(s[0].event.key, key::A + ('w' - 'a'));
  EXPECT_EQ(s[1].event.type, InputEvent::Type::KeyRelease);
  EXPECT_DOUBLE_EQ(s[1].time, 0.5);
  EXPECT_EQ(s[2].event.type, InputEvent::Type::KeyPress);
  EXPECT_EQ(s[2].event.key, key::LeftControl);
  EXPECT_EQ(s[3].event.type, InputEvent::Type::KeyRelease);
  EXPECT_EQ(s[4].event.type, InputEvent::Type::ButtonPress);
  EXPECT_EQ(s[4].event.button, hes::interact::MouseButton::Left);
  EXPECT_DOUBLE_EQ(s[4].event.x, 10.0);
  EXPECT_DOUBLE_EQ(s[4].event.y, 20.0);
  EXPECT_EQ(s[5].event.type, InputEvent::Type::MouseMove);
  EXPECT_DOUBLE_EQ(s[5].event.x, 30.5);
  EXPECT_EQ(s[6].event.button, hes::interact::MouseButton::Right);
  EXPECT_EQ(s[7].event.type, InputEvent::Type::Scroll);
  EXPECT_DOUBLE_EQ(s[7].event.scrollY, -1.0);
  EXPECT_EQ(s[8].kind, ScriptStep::Kind::Character);
  EXPECT_EQ(s[8].character, unsigned('?'));
  EXPECT_EQ(s[9].kind, ScriptStep::Kind::Screenshot);
  EXPECT_EQ(s[9].path, "out/a.png");
  EXPECT_EQ(s[10].kind, ScriptStep::Kind::Await);
  EXPECT_DOUBLE_EQ(s[10].time, 3.5);
  EXPECT_EQ(s[11].kind, ScriptStep::Kind::Quit);
  EXPECT_DOUBLE_EQ(s[11].time, 4.0);
}

TEST(InputScript, TakesDueStepsOnceAndInOrder) {
  InputScript script = parsed("0 key a\n1 move 1 1\n1 move 2 2\n3 quit\n");
  EXPECT_EQ(script.takeDue(0.0).size(), 2u);  // press and release of a
  EXPECT_TRUE(script.takeDue(0.5).empty());
  const auto due = script.takeDue(2.0);
  ASSERT_EQ(due.size(), 2u);
  EXPECT_DOUBLE_EQ(due[0].event.x, 1.0);
  EXPECT_DOUBLE_EQ(due[1].event.x, 2.0);
  EXPECT_FALSE(script.finished());
  EXPECT_EQ(script.takeDue(10.0).size(), 1u);
  EXPECT_TRUE(script.finished());
  EXPECT_TRUE(script.takeDue(20.0).empty());
}

TEST(InputScript, AnEmptyScriptHasNoSteps) {
  EXPECT_TRUE(parsed("").steps().empty());
  EXPECT_TRUE(parsed("# nothing\n\n   \n").steps().empty());
}

TEST(InputScript, RefusesBadLinesNamingLineAndColumn) {
  EXPECT_EQ(error("0.1 key w\n0.2 jump 3\n").rfind("s.txt:2:5: unknown step 'jump'", 0), 0u)
      << error("0.1 key w\n0.2 jump 3\n");
  EXPECT_NE(error("x key w\n").find("s.txt:1:1: a time"), std::string::npos);
  EXPECT_NE(error("-1 key w\n").find("a time"), std::string::npos);
  EXPECT_NE(error("nan key w\n").find("a time"), std::string::npos);
  EXPECT_NE(error("1e300 key w\n").find("a time"), std::string::npos);
  EXPECT_NE(error("2 key w\n1 key w\n").find("s.txt:2:"), std::string::npos);
  EXPECT_NE(error("2 key w\n1 key w\n").find("decrease"), std::string::npos);
  EXPECT_NE(error("1 key nosuchkey\n").find("unknown key 'nosuchkey'"), std::string::npos);
  EXPECT_NE(error("1 key\n").find("unknown key"), std::string::npos);
  EXPECT_NE(error("1 press thumb 1 2\n").find("left, middle or right"), std::string::npos);
  EXPECT_NE(error("1 press left 1\n").find("a number expected"), std::string::npos);
  EXPECT_NE(error("1 move 1 inf\n").find("a number expected"), std::string::npos);
  EXPECT_NE(error("1 move 1 1e9\n").find("a number expected"), std::string::npos);
  EXPECT_NE(error("1 char ab\n").find("one printable"), std::string::npos);
  EXPECT_NE(error("1 screenshot\n").find("file name"), std::string::npos);
  EXPECT_NE(error("1 quit now\n").find("s.txt:1:8: unexpected 'now'"), std::string::npos)
      << error("1 quit now\n");
  EXPECT_NE(error(std::string("1 key \x01\xff\n")).find("unknown key"), std::string::npos);
}

TEST(InputScript, LoadNamesAMissingFile) {
  hes_test::TempDir dir;
  auto result = InputScript::load((dir / "none.txt").string());
  ASSERT_TRUE(std::holds_alternative<sg::Diagnostic>(result));
  EXPECT_NE(std::get<sg::Diagnostic>(result).format().find("none.txt"), std::string::npos);
  hes_test::writeText(dir / "ok.txt", "1 quit\n");
  auto ok = InputScript::load((dir / "ok.txt").string());
  ASSERT_TRUE(std::holds_alternative<InputScript>(ok));
  EXPECT_EQ(std::get<InputScript>(ok).steps().size(), 1u);
}

}  // namespace
