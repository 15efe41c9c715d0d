#include "OsgtImageLoader.h"

#include <algorithm>
#include <system_error>
#include <thread>

#include "sg/io/Registry.h"

namespace hes::osgt {

namespace {

std::size_t maxInFlight() {
  return std::max<std::size_t>(2, std::thread::hardware_concurrency());
}

}  // namespace

void OsgtImageLoader::start(sg::ref_ptr<sg::Image> image, std::filesystem::path path,
                            sg::Diagnostic where, std::size_t warningIndex) {
  // A scene with hundreds of textures gets a thread per core, not one per texture.
  while (pending_.size() - waited_ >= maxInFlight())
    pending_[waited_++].result.wait();
  // The Registry locks its plugin table while it finds (and first opens) the plugin; the
  // plugins' readers share no state between calls.
  auto decode = [path] { return sg::Registry::instance().readImage(path); };
  std::future<sg::ImageResult> result;
  try {
    result = std::async(std::launch::async, decode);
  } catch (const std::system_error&) {
    result = std::async(std::launch::deferred, decode);  // no thread to be had: in finish()
  }
  pending_.push_back(Pending{std::move(image), std::move(path), std::move(where), warningIndex,
                             std::move(result)});
}

std::vector<std::pair<std::size_t, sg::Diagnostic>> OsgtImageLoader::finish() {
  std::vector<std::pair<std::size_t, sg::Diagnostic>> failures;
  for (Pending& p : pending_) {
    sg::ImageResult loaded = p.result.get();
    if (!loaded.ok() || !loaded.object()) {
      sg::Diagnostic warning = std::move(p.where);
      warning.message = "cannot load image " + p.path.string() + ": " + loaded.message() +
                        "; the texture keeps only its file name";
      failures.emplace_back(p.warningIndex, std::move(warning));
      continue;
    }
    sg::Image& from = *loaded.object();
    sg::Image& to = *p.image;
    to.width = from.width;
    to.height = from.height;
    to.channels = from.channels;
    to.pixelType = from.pixelType;
    to.data = std::move(from.data);
  }
  pending_.clear();
  waited_ = 0;
  return failures;
}

}  // namespace hes::osgt
