#pragma once

#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "interact/InputEvent.h"
#include "sg/io/Diagnostic.h"

namespace hes::interact {

// A recorded session for hes-view --script: input events and commands at times (seconds after
// the first frame), replayed through the same path as a person's input, for demonstrations and
// for tests of the windowed viewer. One step per line, '#' starts a comment:
//   TIME key NAME            press and release (NAME as keyFromName reads it)
//   TIME keydown NAME | keyup NAME
//   TIME char C              a typed character, e.g. '?'
//   TIME press BUTTON X Y | release BUTTON X Y   (left, middle, right; window pixels)
//   TIME move X Y
//   TIME scroll DX DY
//   TIME screenshot FILE     writes the frame drawn at that time
//   TIME await               stops the script's clock until the pipeline run started from the
//                            window (Enter in the seed view) has ended, however long it takes
//   TIME quit
// Times never decrease.
struct ScriptStep {
  enum class Kind { Event, Character, Screenshot, Await, Quit };
  Kind kind = Kind::Event;
  double time = 0.0;
  InputEvent event;        // Kind::Event (its time is `time`)
  unsigned character = 0;  // Kind::Character
  std::string path;        // Kind::Screenshot
};

class InputScript {
 public:
  static std::variant<InputScript, sg::Diagnostic> parse(std::string_view text,
                                                         const std::string& fileName);
  static std::variant<InputScript, sg::Diagnostic> load(const std::string& fileName);

  const std::vector<ScriptStep>& steps() const { return steps_; }
  // The steps due at `now` (relative to the script's start) not yet taken.
  std::vector<ScriptStep> takeDue(double now);
  bool finished() const { return next_ >= steps_.size(); }

 private:
  std::vector<ScriptStep> steps_;
  std::size_t next_ = 0;
};

}  // namespace hes::interact
