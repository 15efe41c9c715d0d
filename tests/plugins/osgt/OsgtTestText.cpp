#include "OsgtTestText.h"

#include "OsgtReader.h"

namespace hes_test {

std::string osgtText(const std::string& body) {
  return "#Ascii Scene \n#Version 161 \n#Generator OpenSceneGraph 3.6.5 \n\n" + body;
}

std::string triangleGeometry(const std::string& primitives, const std::string& vertices) {
  std::size_t count = 1;
  for (char c : vertices)
    count += c == '\n';
  return osgtText("osg::Geometry {\n  UniqueID 1\n  PrimitiveSetList 1 {\n" + primitives +
                  "\n  }\n  VertexArray TRUE {\n    osg::Vec3Array {\n      UniqueID 2\n"
                  "      Binding BIND_PER_VERTEX\n      vector " +
                  std::to_string(count) + " {\n" + vertices + "\n      }\n    }\n  }\n}\n");
}

sg::NodeResult readOsgtText(const std::string& text) {
  sg::Options options;
  options.set("osgt.loadImages", "false");
  return hes::osgt::readOsgt(text, "test.osgt", options);
}

}  // namespace hes_test
