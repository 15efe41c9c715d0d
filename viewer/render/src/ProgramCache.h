#pragma once

#include <memory>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

#include "GlProgram.h"
#include "render/ShaderLibrary.h"
#include "sg/state/Program.h"

namespace hes::render {

// GL programs by content (name and each shader's name or source), so state sets that name the
// same program share one. A program that does not load, compile or link is reported once and
// replaced by the default program.
class ProgramCache {
 public:
  explicit ProgramCache(ShaderLibrary library);
  ~ProgramCache();
  ProgramCache(const ProgramCache&) = delete;
  ProgramCache& operator=(const ProgramCache&) = delete;

  // Builds the default program (default.vert, default.frag); false with `error` set on failure.
  bool initialize(std::string& error);
  // The GL program for a scene program; null means the default one.
  const GlProgram& get(const sg::Program* program);
  const GlProgram& defaultProgram() const { return *default_; }
  std::size_t size() const { return programs_.size(); }

  // New warnings since the last call.
  std::vector<std::string> takeWarnings();

 private:
  std::unique_ptr<GlProgram> build(const sg::Program& program, std::string& error) const;

  ShaderLibrary library_;
  std::unique_ptr<GlProgram> default_;
  // Null entries are programs that failed: they draw with the default.
  std::unordered_map<std::string, std::unique_ptr<GlProgram>> programs_;
  std::vector<std::string> warnings_;
  bool deferredCapable_ = false;
};

}  // namespace hes::render
