#include "OsgtReader.h"

#include <glm/gtc/type_ptr.hpp>
#include <new>
#include <string>

#include "OsgtGeometryReader.h"
#include "OsgtReadContext.h"
#include "OsgtStateSetReader.h"
#include "sg/nodes/Camera.h"
#include "sg/nodes/Geometry.h"
#include "sg/nodes/Group.h"
#include "sg/nodes/HapticNode.h"
#include "sg/nodes/Switch.h"
#include "sg/nodes/Transform.h"

namespace hes::osgt {

namespace {

bool isNodeClass(OsgtClass cls) {
  switch (cls) {
    case OsgtClass::Node:
    case OsgtClass::Group:
    case OsgtClass::Geode:
    case OsgtClass::MatrixTransform:
    case OsgtClass::Switch:
    case OsgtClass::Camera:
    case OsgtClass::Geometry:
      return true;
    default:
      return false;
  }
}

// What the fields of one node object said, gathered before the sg node is made: which sg class
// an osg::Group becomes depends on its user data, which may come after other fields.
struct NodeFields {
  std::string name;
  std::uint32_t nodeMask = 0xffffffffu;
  sg::ref_ptr<sg::StateSet> stateSet;
  std::shared_ptr<const OsgtUserValues> user;
  std::vector<sg::ref_ptr<sg::Node>> children;  // null where a child was skipped
  std::vector<bool> values;
  glm::dmat4 matrix{1.0};
  glm::dmat4 viewMatrix{1.0};
  glm::dmat4 projectionMatrix{1.0};
  std::optional<glm::vec4> clearColor;
  std::shared_ptr<const glm::ivec4> viewport;
};

class NodeReader {
 public:
  explicit NodeReader(OsgtReadContext& context) : context_(context), states_(context) {}

  sg::ref_ptr<sg::Node> readNodeObject(std::string_view where);

 private:
  bool readCommonField(const OsgtToken& field, OsgtClass cls, NodeFields& fields);
  void readChildren(std::string_view what, NodeFields& fields);
  void readValueList(NodeFields& fields);
  glm::dmat4 readMatrix(std::string_view what);
  std::shared_ptr<const OsgtUserValues> readUserDataContainer();
  void readValueObject(OsgtUserValues& values);
  void expectClose(std::string_view what);
  sg::ref_ptr<sg::Node> makeGroup(const OsgtObjectHeader& header, NodeFields& fields);
  sg::TissueMaterial readMaterial(const OsgtUserValues& user, const OsgtToken& at);

  OsgtReadContext& context_;
  OsgtStateSetReader states_;
};

void NodeReader::expectClose(std::string_view what) {
  OsgtToken close = context_.tokens.next();
  if (close.kind != OsgtToken::Kind::Close)
    context_.fail(close, "expected '}' after " + std::string(what) + ", found " + close.describe());
}

sg::ref_ptr<sg::Node> NodeReader::readNodeObject(std::string_view where) {
  OsgtObjectHeader header = context_.beginObject(where);
  OsgtReadContext::Nesting nesting(context_, header.classToken);
  sg::ref_ptr<sg::Node> node;
  if (context_.reuse(header, node)) return node;
  const OsgtClass cls = classOf(header.className());
  if (!isNodeClass(cls)) {
    context_.skipUnknownObject(header, where);
    return nullptr;
  }
  NodeFields fields;
  OsgtGeometryReader geometry(context_);
  while (true) {
    OsgtToken token = context_.tokens.next();
    if (token.kind == OsgtToken::Kind::Close) break;
    if (token.kind == OsgtToken::Kind::End)
      context_.fail(token, "unbalanced braces: the file ends inside " +
                               header.classToken.describe() + " begun at line " +
                               std::to_string(header.classToken.line));
    if (token.kind == OsgtToken::Kind::Open) {
      context_.skipBlockBody(token);
      continue;
    }
    if (token.kind != OsgtToken::Kind::Word) continue;
    if (readCommonField(token, cls, fields)) continue;
    if (cls == OsgtClass::Geometry && geometry.readField(token)) continue;
    context_.skipFieldValue();
  }

  switch (cls) {
    case OsgtClass::Node:
      node = sg::Node::create();
      break;
    case OsgtClass::Geometry: {
      auto g = sg::Geometry::create();
      geometry.finish(header.classToken, *g, fields.user.get());
      node = g;
      break;
    }
    case OsgtClass::MatrixTransform: {
      auto t = sg::Transform::create();
      t->matrix = fields.matrix;
      node = t;
      break;
    }
    case OsgtClass::Switch: {
      auto s = sg::Switch::create();
      for (std::size_t i = 0; i < fields.children.size(); ++i)
        if (fields.children[i])
          s->addChild(fields.children[i], i >= fields.values.size() || fields.values[i]);
      fields.children.clear();
      node = s;
      break;
    }
    case OsgtClass::Camera: {
      auto c = sg::Camera::create();
      c->viewMatrix = fields.viewMatrix;
      c->projectionMatrix = fields.projectionMatrix;
      if (fields.clearColor) c->clearColor = *fields.clearColor;
      if (fields.viewport) c->viewport = *fields.viewport;
      node = c;
      break;
    }
    default:
      node = makeGroup(header, fields);
      break;
  }
  if (auto* group = dynamic_cast<sg::Group*>(node.get()))
    for (auto& child : fields.children)
      if (child) group->addChild(std::move(child));
  node->name = std::move(fields.name);
  node->nodeMask = fields.nodeMask;
  node->stateSet = std::move(fields.stateSet);
  context_.define(header, node);
  return node;
}

sg::ref_ptr<sg::Node> NodeReader::makeGroup(const OsgtObjectHeader& header, NodeFields& fields) {
  const std::string* hesClass = fields.user ? fields.user->text("hes.class") : nullptr;
  if (hesClass && *hesClass == "HapticNode") {
    auto haptic = sg::HapticNode::create();
    haptic->material = readMaterial(*fields.user, header.classToken);
    return haptic;
  }
  if (hesClass)
    context_.warn(header.classToken,
                  "unknown HES class '" + *hesClass + "'; read as a plain group");
  return sg::Group::create();
}

sg::TissueMaterial NodeReader::readMaterial(const OsgtUserValues& user, const OsgtToken& at) {
  sg::TissueMaterial material;
  const auto take = [&](const char* key, double& into, double low, double high) {
    const double* value = user.number(key);
    if (!value) return;
    if (*value < low || *value > high) {
      context_.warn(at, std::string(key) + " = " + std::to_string(*value) +
                            " is not a plausible tissue value; the default is kept");
      return;
    }
    into = *value;
  };
  take("hes.youngsModulusKPa", material.youngsModulusKPa, 1e-6, 1e9);
  take("hes.poissonRatio", material.poissonRatio, 0.0, 0.5);
  take("hes.damping", material.damping, 0.0, 1e9);
  return material;
}

bool NodeReader::readCommonField(const OsgtToken& field, OsgtClass cls, NodeFields& fields) {
  const std::string_view name = field.word;
  const bool isGroup = cls != OsgtClass::Node && cls != OsgtClass::Geometry;
  if (name == "Name") {
    fields.name = context_.readString("Name");
  } else if (name == "NodeMask") {
    fields.nodeMask = context_.readHex("NodeMask");
  } else if (name == "StateSet") {
    if (context_.openOptionalObject("StateSet")) {
      if (auto stateSet = states_.readStateSetObject()) fields.stateSet = stateSet;
      expectClose("the StateSet");
    }
  } else if (name == "UserDataContainer") {
    if (context_.openOptionalObject("UserDataContainer")) {
      fields.user = readUserDataContainer();
      expectClose("the UserDataContainer");
    }
  } else if (isGroup && (name == "Children" || name == "Drawables")) {
    readChildren(name, fields);
  } else if (cls == OsgtClass::Switch && name == "ValueList") {
    readValueList(fields);
  } else if (cls == OsgtClass::MatrixTransform && name == "Matrix") {
    fields.matrix = readMatrix("Matrix");
  } else if (cls == OsgtClass::Camera && name == "ViewMatrix") {
    fields.viewMatrix = readMatrix("ViewMatrix");
  } else if (cls == OsgtClass::Camera && name == "ProjectionMatrix") {
    fields.projectionMatrix = readMatrix("ProjectionMatrix");
  } else if (cls == OsgtClass::Camera && name == "ClearColor") {
    glm::vec4 color;
    for (int i = 0; i < 4; ++i)
      color[i] = context_.readFloat("ClearColor");
    fields.clearColor = color;
  } else if (cls == OsgtClass::Camera && name == "Viewport") {
    if (context_.openOptionalObject("Viewport")) {
      OsgtObjectHeader header = context_.beginObject("Viewport");
      if (classOf(header.className()) == OsgtClass::Viewport)
        fields.viewport = states_.readViewportObject(header);
      else
        context_.skipUnknownObject(header, "Viewport");
      expectClose("the Viewport");
    }
  } else {
    return false;
  }
  return true;
}

void NodeReader::readChildren(std::string_view what, NodeFields& fields) {
  const std::uint32_t count = context_.readCount(what);
  if (!context_.openListAfterCount(count, "for " + std::string(what))) return;
  while (context_.tokens.peek().kind != OsgtToken::Kind::Close)
    fields.children.push_back(readNodeObject(what));
  context_.tokens.next();
}

void NodeReader::readValueList(NodeFields& fields) {
  const std::uint32_t count = context_.readCount("ValueList");
  if (!context_.openListAfterCount(count, "for ValueList")) return;
  fields.values.clear();
  while (context_.tokens.peek().kind != OsgtToken::Kind::Close)
    fields.values.push_back(context_.readBool("ValueList"));
  context_.tokens.next();
}

glm::dmat4 NodeReader::readMatrix(std::string_view what) {
  // OpenSceneGraph writes its row-vector Matrixd row by row, which is the order GLM stores a
  // column-vector matrix in: the translation is the fourth group of four either way.
  context_.expectOpen("for " + std::string(what));
  glm::dmat4 m(1.0);
  double* p = glm::value_ptr(m);
  for (int i = 0; i < 16; ++i) {
    if (context_.tokens.peek().kind == OsgtToken::Kind::Close)
      context_.fail(context_.tokens.peek(),
                    std::string(what) + " has " + std::to_string(i) + " of its 16 numbers");
    p[i] = context_.readDouble(what);
  }
  expectClose("the 16 numbers of " + std::string(what));
  return m;
}

std::shared_ptr<const OsgtUserValues> NodeReader::readUserDataContainer() {
  OsgtObjectHeader header = context_.beginObject("UserDataContainer");
  std::shared_ptr<const OsgtUserValues> reused;
  if (context_.reuse(header, reused)) return reused;
  if (classOf(header.className()) != OsgtClass::UserDataContainer) {
    context_.skipUnknownObject(header, "UserDataContainer");
    return nullptr;
  }
  auto values = std::make_shared<OsgtUserValues>();
  while (true) {
    OsgtToken token = context_.tokens.next();
    if (token.kind == OsgtToken::Kind::Close) break;
    if (token.kind == OsgtToken::Kind::End)
      context_.fail(token, "unbalanced braces: the file ends inside " +
                               header.classToken.describe() + " begun at line " +
                               std::to_string(header.classToken.line));
    if (token.kind == OsgtToken::Kind::Open) {
      context_.skipBlockBody(token);
    } else if (token.isWord("UDC_UserObjects")) {
      const std::uint32_t count = context_.readCount("UDC_UserObjects");
      if (context_.openListAfterCount(count, "for UDC_UserObjects")) {
        while (context_.tokens.peek().kind != OsgtToken::Kind::Close)
          readValueObject(*values);
        context_.tokens.next();
      }
    } else if (token.kind == OsgtToken::Kind::Word) {
      context_.skipFieldValue();
    }
  }
  context_.define(header, std::shared_ptr<const OsgtUserValues>(values));
  return values;
}

void NodeReader::readValueObject(OsgtUserValues& values) {
  OsgtObjectHeader header = context_.beginObject("a user value");
  std::shared_ptr<const OsgtUserValues> reused;
  if (context_.reuse(header, reused)) {
    if (reused)
      values.values.insert(values.values.end(), reused->values.begin(), reused->values.end());
    return;
  }
  if (classOf(header.className()) != OsgtClass::ValueObject) {
    context_.skipUnknownObject(header, "UDC_UserObjects");
    return;
  }
  const std::string_view cls = header.className();
  std::string name;
  std::optional<std::variant<double, std::string>> value;
  while (true) {
    OsgtToken token = context_.tokens.next();
    if (token.kind == OsgtToken::Kind::Close) break;
    if (token.kind == OsgtToken::Kind::End)
      context_.fail(token, "unbalanced braces: the file ends inside " +
                               header.classToken.describe() + " begun at line " +
                               std::to_string(header.classToken.line));
    if (token.kind == OsgtToken::Kind::Open) {
      context_.skipBlockBody(token);
    } else if (token.isWord("Name")) {
      name = context_.readString("Name");
    } else if (token.isWord("Value")) {
      if (cls == "osg::StringValueObject")
        value = context_.readString("Value");
      else if (cls == "osg::BoolValueObject")
        value = context_.readBool("Value") ? 1.0 : 0.0;
      else
        value = context_.readDouble("Value");
    } else if (token.kind == OsgtToken::Kind::Word) {
      context_.skipFieldValue();
    }
  }
  // A value object is shared through its own UniqueID as a one-entry list.
  auto single = std::make_shared<OsgtUserValues>();
  if (value) single->values.emplace_back(name, *value);
  values.values.insert(values.values.end(), single->values.begin(), single->values.end());
  context_.define(header, std::shared_ptr<const OsgtUserValues>(single));
}

void readHeader(OsgtReadContext& context) {
  const OsgtToken first = context.tokens.next();
  const OsgtToken second = context.tokens.next();
  if (!first.isWord("#Ascii") || !second.isWord("Scene"))
    context.fail(first, "not an OpenSceneGraph ASCII scene: missing the '#Ascii Scene' header");
  OsgtToken version = context.tokens.next();
  if (!version.isWord("#Version"))
    context.fail(version, "expected '#Version' after '#Ascii Scene', found " + version.describe());
  context.readUInt32("#Version");
  OsgtToken generator = context.tokens.next();
  if (!generator.isWord("#Generator"))
    context.fail(generator,
                 "expected '#Generator' after '#Version', found " + generator.describe());
  // Exactly two tokens follow #Generator; OpenSceneGraph reads them blindly.
  for (int i = 0; i < 2; ++i) {
    OsgtToken token = context.tokens.next();
    if (token.kind != OsgtToken::Kind::Word && token.kind != OsgtToken::Kind::String)
      context.fail(token, "expected two words after '#Generator', found " + token.describe());
  }
}

}  // namespace

sg::NodeResult readOsgt(std::string_view text, const std::string& fileName,
                        const sg::Options& options) {
  OsgtReadContext context(text, fileName, options);
  try {
    readHeader(context);
    NodeReader reader(context);
    const OsgtToken rootToken = context.tokens.peek();
    if (rootToken.kind == OsgtToken::Kind::End)
      context.fail(rootToken, "the file has a header but no scene");
    sg::ref_ptr<sg::Node> root = reader.readNodeObject("the scene root");
    const OsgtToken& after = context.tokens.peek();
    if (after.kind == OsgtToken::Kind::Close)
      context.fail(after, "unbalanced braces: '}' without a matching '{'");
    if (after.kind != OsgtToken::Kind::End)
      context.warn(after, "content after the root object ignored");
    if (!root)
      context.fail(rootToken,
                   "the root object " + rootToken.describe() + " is not a scene node HES reads");
    context.finishImageLoads();
    return sg::NodeResult::loaded(root, context.takeWarnings());
  } catch (const OsgtError& e) {
    return sg::NodeResult::failure(e.diagnostic, context.takeWarnings());
  } catch (const std::bad_alloc&) {
    return sg::NodeResult::failure(sg::Diagnostic::inFile(fileName, "out of memory"),
                                   context.takeWarnings());
  } catch (const std::exception& e) {
    return sg::NodeResult::failure(sg::Diagnostic::inFile(fileName, e.what()),
                                   context.takeWarnings());
  }
}

}  // namespace hes::osgt
