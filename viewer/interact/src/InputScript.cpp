#include "interact/InputScript.h"

#include <cmath>
#include <optional>

#include "interact/Keys.h"
#include "sg/io/FileIO.h"
#include "sg/io/TextScanner.h"

namespace hes::interact {
namespace {

constexpr double kLongestScript = 24.0 * 3600.0;
constexpr double kFarthestPixel = 1.0e6;

std::optional<MouseButton> buttonNamed(std::string_view name) {
  if (name == "left") return MouseButton::Left;
  if (name == "middle") return MouseButton::Middle;
  if (name == "right") return MouseButton::Right;
  return std::nullopt;
}

// Parses one line's words after the time; empty on success, otherwise the reason.
class LineParser {
 public:
  LineParser(sg::TextScanner& scanner, std::string_view lineText, std::uint32_t line)
      : scanner_(scanner), text_(lineText), line_(line) {}

  std::optional<sg::Diagnostic> parse(std::vector<ScriptStep>& out, double previousTime) {
    sg::TextScanner words(text_, scanner_.fileName());
    const std::string_view timeWord = words.token();
    auto time = number(timeWord);
    if (!time || *time < 0.0 || *time > kLongestScript)
      return error(words,
                   "a time in seconds (0 to 86400) expected, not '" + std::string(timeWord) + "'");
    if (*time < previousTime) return error(words, "times must not decrease");
    const std::string_view verb = words.token();
    ScriptStep step;
    step.time = *time;
    if (verb == "key" || verb == "keydown" || verb == "keyup") {
      const std::string_view name = words.token();
      const NamedKey named = keyFromName(name);
      if (named.codes.empty()) return error(words, "unknown key '" + std::string(name) + "'");
      const int code = named.codes.front();
      if (verb != "keyup") {
        step.event = InputEvent::keyPress(code, *time);
        out.push_back(step);
      }
      if (verb != "keydown") {
        step.event = InputEvent::keyRelease(code, *time);
        out.push_back(step);
      }
    } else if (verb == "char") {
      const std::string_view c = words.token();
      if (c.size() != 1 || static_cast<unsigned char>(c[0]) < 0x21 ||
          static_cast<unsigned char>(c[0]) > 0x7e)
        return error(words, "one printable ASCII character expected, not '" + std::string(c) + "'");
      step.kind = ScriptStep::Kind::Character;
      step.character = static_cast<unsigned char>(c[0]);
      out.push_back(step);
    } else if (verb == "press" || verb == "release") {
      const std::string_view name = words.token();
      const auto button = buttonNamed(name);
      if (!button)
        return error(words, "left, middle or right expected, not '" + std::string(name) + "'");
      double x = 0, y = 0;
      if (auto why = point(words, x, y)) return why;
      step.event = verb == "press" ? InputEvent::buttonPress(*button, x, y, *time)
                                   : InputEvent::buttonRelease(*button, x, y, *time);
      out.push_back(step);
    } else if (verb == "move") {
      double x = 0, y = 0;
      if (auto why = point(words, x, y)) return why;
      step.event = InputEvent::mouseMove(x, y, *time);
      out.push_back(step);
    } else if (verb == "scroll") {
      double dx = 0, dy = 0;
      if (auto why = point(words, dx, dy)) return why;
      step.event = InputEvent::scroll(dx, dy, *time);
      out.push_back(step);
    } else if (verb == "screenshot") {
      const std::string_view path = words.token();
      if (path.empty()) return error(words, "screenshot needs a file name");
      step.kind = ScriptStep::Kind::Screenshot;
      step.path = std::string(path);
      out.push_back(step);
    } else if (verb == "quit") {
      step.kind = ScriptStep::Kind::Quit;
      out.push_back(step);
    } else if (verb == "await") {
      step.kind = ScriptStep::Kind::Await;
      out.push_back(step);
    } else {
      return error(words, "unknown step '" + std::string(verb) +
                              "' (key, keydown, keyup, char, press, release, move, scroll, "
                              "screenshot, await, quit)");
    }
    if (!words.atEnd()) return error(words, "unexpected '" + std::string(words.token()) + "'");
    return std::nullopt;
  }

 private:
  static std::optional<double> number(std::string_view word) {
    sg::TextScanner s(word, "");
    auto value = s.number();
    if (!value || !s.atEnd() || !std::isfinite(*value)) return std::nullopt;
    return value;
  }
  std::optional<sg::Diagnostic> point(sg::TextScanner& words, double& x, double& y) {
    for (double* out : {&x, &y}) {
      const std::string_view word = words.token();
      auto value = number(word);
      if (!value || std::abs(*value) > kFarthestPixel)
        return error(words, "a number expected, not '" + std::string(word) + "'");
      *out = *value;
    }
    return std::nullopt;
  }
  sg::Diagnostic error(const sg::TextScanner& words, std::string message) const {
    const sg::Diagnostic at = words.errorAtToken("");
    return sg::Diagnostic::at(scanner_.fileName(), line_, at.column, std::move(message));
  }

  sg::TextScanner& scanner_;
  std::string_view text_;
  std::uint32_t line_;
};

}  // namespace

std::variant<InputScript, sg::Diagnostic> InputScript::parse(std::string_view text,
                                                             const std::string& fileName) {
  InputScript script;
  sg::TextScanner scanner(text, fileName);
  while (scanner.offset() < text.size()) {
    const std::uint32_t line = scanner.lineNumber();
    std::string_view content = scanner.line();
    if (const auto hash = content.find('#'); hash != std::string_view::npos)
      content = content.substr(0, hash);
    if (content.find_first_not_of(" \t\r") == std::string_view::npos) continue;
    LineParser parser(scanner, content, line);
    const double previous = script.steps_.empty() ? 0.0 : script.steps_.back().time;
    if (auto why = parser.parse(script.steps_, previous)) return *why;
  }
  return script;
}

std::variant<InputScript, sg::Diagnostic> InputScript::load(const std::string& fileName) {
  auto bytes = sg::readFileBytes(fileName, 16u << 20);
  if (auto* why = std::get_if<sg::Diagnostic>(&bytes)) return *why;
  return parse(std::get<std::string>(bytes), fileName);
}

std::vector<ScriptStep> InputScript::takeDue(double now) {
  std::vector<ScriptStep> due;
  while (next_ < steps_.size() && steps_[next_].time <= now)
    due.push_back(steps_[next_++]);
  return due;
}

}  // namespace hes::interact
