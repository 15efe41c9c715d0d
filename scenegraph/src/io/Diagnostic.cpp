#include "sg/io/Diagnostic.h"

namespace sg {

std::string Diagnostic::format() const {
  std::string out = file.empty() ? std::string("<input>") : file;
  if (line > 0) {
    out += ':' + std::to_string(line);
    if (column > 0) out += ':' + std::to_string(column);
  } else if (byteOffset >= 0) {
    out += ": byte " + std::to_string(byteOffset);
  }
  out += ": ";
  out += message;
  return out;
}

}  // namespace sg
