#pragma once

#include <cstddef>
#include <filesystem>
#include <future>
#include <utility>
#include <vector>

#include "sg/core/ref_ptr.h"
#include "sg/io/Diagnostic.h"
#include "sg/io/ReadResult.h"
#include "sg/state/Image.h"

namespace hes::osgt {

// Decodes the image files of a scene on threads of their own while the text is still being
// parsed: a scene's textures take far longer than its text, and each can have a core.
class OsgtImageLoader {
 public:
  OsgtImageLoader() = default;
  OsgtImageLoader(const OsgtImageLoader&) = delete;
  OsgtImageLoader& operator=(const OsgtImageLoader&) = delete;
  // Waits for decodes still running (a parse that failed leaves them unclaimed).
  ~OsgtImageLoader() = default;

  // Starts reading `path` through sg::Registry::instance(). `image` is the object the scene
  // already refers to: finish() gives it the pixels, and it keeps its fileName. `where` is the
  // place in the file a failure is reported at, `warningIndex` its place among the warnings.
  void start(sg::ref_ptr<sg::Image> image, std::filesystem::path path, sg::Diagnostic where,
             std::size_t warningIndex);

  // Waits for every decode and fills the images. Returns, for each image that could not be
  // read, the warning and its index among the warnings (in the order started). Rethrows what a
  // decode threw.
  std::vector<std::pair<std::size_t, sg::Diagnostic>> finish();

 private:
  struct Pending {
    sg::ref_ptr<sg::Image> image;
    std::filesystem::path path;
    sg::Diagnostic where;
    std::size_t warningIndex = 0;
    std::future<sg::ImageResult> result;
  };
  std::vector<Pending> pending_;
  std::size_t waited_ = 0;  // pending_[0, waited_) are known to be done
};

}  // namespace hes::osgt
