#pragma once

#include <memory>
#include <string>

namespace hes_test {

// A private X server (Xvfb) for tests of windows on a machine with no display: started on a free
// display number, stopped with the object. Windowed programs get DISPLAY=display().
class XvfbServer {
 public:
  // The server, or nullptr with `why` set (no Xvfb installed, or it did not start).
  static std::unique_ptr<XvfbServer> start(std::string& why,
                                           const std::string& screen = "1280x720x24");
  ~XvfbServer();
  XvfbServer(const XvfbServer&) = delete;
  XvfbServer& operator=(const XvfbServer&) = delete;

  const std::string& display() const { return display_; }  // ":N"
  std::string environment() const { return "DISPLAY=" + display_; }

 private:
  XvfbServer() = default;
  int pid_ = -1;
  std::string display_;
};

}  // namespace hes_test
