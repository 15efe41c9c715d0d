#include "SceneFiles.h"

namespace hes {

sg::ref_ptr<sg::Group> loadSceneFiles(sg::Registry& registry, const std::vector<std::string>& files,
                                      std::ostream& err) {
  auto root = sg::Group::create();
  bool ok = true;
  for (const std::string& file : files) {
    sg::NodeResult result = registry.readNode(file);
    for (const sg::Diagnostic& warning : result.warnings)
      err << "hes-view: warning: " << warning.format() << "\n";
    if (!result.ok()) {
      err << "hes-view: " << result.message() << "\n";
      ok = false;
      continue;
    }
    root->addChild(result.object());
  }
  return ok ? root : sg::ref_ptr<sg::Group>();
}

}  // namespace hes
