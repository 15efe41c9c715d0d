#include "ProgramCache.h"

#include "render/AttributeLocations.h"
#include "render/DeferredShaderPlan.h"

namespace hes::render {
namespace {

GLenum glStage(sg::ShaderStage stage) {
  switch (stage) {
    case sg::ShaderStage::Vertex:
      return GL_VERTEX_SHADER;
    case sg::ShaderStage::Fragment:
      return GL_FRAGMENT_SHADER;
    case sg::ShaderStage::Geometry:
      return GL_GEOMETRY_SHADER;
    default:
      return 0;  // tessellation and compute need GL 4; not in a 3.3 renderer
  }
}

std::string contentKey(const sg::Program& program) {
  std::string key = program.name;
  for (const sg::Shader& shader : program.shaders) {
    key += '\n';
    key += char('0' + int(shader.stage));
    key += shader.name;
    key += '\0';
    key += shader.source;
  }
  return key;
}

std::string infoLog(GLuint object, bool isProgram) {
  GLint length = 0;
  if (isProgram)
    glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length);
  else
    glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
  std::string log(std::size_t(length > 0 ? length : 0), '\0');
  if (length > 0) {
    if (isProgram)
      glGetProgramInfoLog(object, length, nullptr, log.data());
    else
      glGetShaderInfoLog(object, length, nullptr, log.data());
  }
  while (!log.empty() && (log.back() == '\0' || log.back() == '\n'))
    log.pop_back();
  return log;
}

constexpr const char* kBuiltinNames[] = {BuiltinUniform::kModelMatrix,
                                         BuiltinUniform::kViewMatrix,
                                         BuiltinUniform::kProjectionMatrix,
                                         BuiltinUniform::kModelViewMatrix,
                                         BuiltinUniform::kModelViewProjectionMatrix,
                                         BuiltinUniform::kNormalMatrix,
                                         BuiltinUniform::kAttributeMask,
                                         BuiltinUniform::kTextureMask,
                                         BuiltinUniform::kSceneCenter,
                                         BuiltinUniform::kSceneRadius,
                                         BuiltinUniform::kViewportSize,
                                         BuiltinUniform::kSpecularEnabled,
                                         BuiltinUniform::kNormalMapEnabled,
                                         BuiltinUniform::kIndentCenter,
                                         BuiltinUniform::kIndentDirection,
                                         BuiltinUniform::kIndentDepth,
                                         BuiltinUniform::kIndentTipRadius};
static_assert(std::size(kBuiltinNames) == std::size_t(Builtin::Count));

}  // namespace

ProgramCache::ProgramCache(ShaderLibrary library) : library_(std::move(library)) {}

namespace {

void deleteProgram(const GlProgram& program) {
  glDeleteProgram(program.id);
  if (program.resolve) glDeleteProgram(program.resolve->id);
}

// The built-in locations and the active uniforms of a linked program.
void introspect(GlProgram& out) {
  for (std::size_t i = 0; i < std::size_t(Builtin::Count); ++i)
    out.builtins[i] = glGetUniformLocation(out.id, kBuiltinNames[i]);
  GLint count = 0;
  glGetProgramiv(out.id, GL_ACTIVE_UNIFORMS, &count);
  for (GLint i = 0; i < count; ++i) {
    char name[256];
    GLsizei length = 0;
    GLint size = 0;
    GLenum type = 0;
    glGetActiveUniform(out.id, GLuint(i), sizeof(name), &length, &size, &type, name);
    std::string uniformName(name, std::size_t(length));
    // Arrays report "name[0]"; a state set names the array.
    if (auto bracket = uniformName.find('['); bracket != std::string::npos)
      uniformName.resize(bracket);
    out.uniforms[uniformName] = {glGetUniformLocation(out.id, name), type};
  }
}

GLuint compileStage(GLenum stage, const std::string& source, std::string& error) {
  const GLuint id = glCreateShader(stage);
  const char* text = source.c_str();
  glShaderSource(id, 1, &text, nullptr);
  glCompileShader(id);
  GLint ok = GL_FALSE;
  glGetShaderiv(id, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    error = infoLog(id, false);
    glDeleteShader(id);
    return 0;
  }
  return id;
}

// The resolve program of a deferred plan; null (and `error`) when it does not build.
std::unique_ptr<GlProgram> buildResolve(const std::string& name, const DeferredShaderPlan& plan,
                                        std::string& error) {
  const GLuint vertex = compileStage(GL_VERTEX_SHADER, kDeferredResolveVertex, error);
  if (!vertex) return nullptr;
  const GLuint fragment = compileStage(GL_FRAGMENT_SHADER, plan.resolveFragment, error);
  if (!fragment) {
    glDeleteShader(vertex);
    return nullptr;
  }
  auto out = std::make_unique<GlProgram>();
  out->name = name + " (deferred)";
  out->id = glCreateProgram();
  glAttachShader(out->id, vertex);
  glAttachShader(out->id, fragment);
  glLinkProgram(out->id);
  glDeleteShader(vertex);
  glDeleteShader(fragment);
  GLint ok = GL_FALSE;
  glGetProgramiv(out->id, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    error = infoLog(out->id, true);
    glDeleteProgram(out->id);
    return nullptr;
  }
  introspect(*out);
  return out;
}

}  // namespace

ProgramCache::~ProgramCache() {
  if (default_) deleteProgram(*default_);
  for (auto& [key, program] : programs_)
    if (program) deleteProgram(*program);
}

bool ProgramCache::initialize(std::string& error) {
  // Interleaved capture with gl_SkipComponents and sampler buffers of RGBA32F need OpenGL 4.0.
  deferredCapable_ = epoxy_gl_version() >= 40;
  sg::Program program;
  program.name = "default";
  program.shaders = {{sg::ShaderStage::Vertex, "default.vert", ""},
                     {sg::ShaderStage::Fragment, "default.frag", ""}};
  default_ = build(program, error);
  return default_ != nullptr;
}

const GlProgram& ProgramCache::get(const sg::Program* program) {
  if (!program || program->empty()) return *default_;
  std::string key = contentKey(*program);
  auto found = programs_.find(key);
  if (found == programs_.end()) {
    std::string error;
    auto built = build(*program, error);
    if (!built)
      warnings_.push_back("program '" + program->name + "': " + error +
                          "; drawing with the default program");
    found = programs_.emplace(std::move(key), std::move(built)).first;
  }
  return found->second ? *found->second : *default_;
}

std::vector<std::string> ProgramCache::takeWarnings() {
  return std::exchange(warnings_, {});
}

std::unique_ptr<GlProgram> ProgramCache::build(const sg::Program& program,
                                               std::string& error) const {
  std::vector<GLuint> shaders;
  std::string vertexSource, fragmentSource;
  int vertexShaders = 0, fragmentShaders = 0, otherShaders = 0;
  auto cleanup = [&shaders] {
    for (GLuint s : shaders)
      glDeleteShader(s);
  };
  for (const sg::Shader& shader : program.shaders) {
    const GLenum stage = glStage(shader.stage);
    if (stage == 0) {
      error = std::string(sg::toString(shader.stage)) + " shaders need more than OpenGL 3.3";
      cleanup();
      return nullptr;
    }
    std::string source = shader.source;
    if (source.empty()) {
      auto loaded = library_.load(shader.name, error);
      if (!loaded) {
        cleanup();
        return nullptr;
      }
      source = std::move(*loaded);
    }
    if (stage == GL_VERTEX_SHADER) {
      ++vertexShaders;
      vertexSource = source;
    } else if (stage == GL_FRAGMENT_SHADER) {
      ++fragmentShaders;
      fragmentSource = source;
    } else {
      ++otherShaders;
    }
    std::string log;
    const GLuint id = compileStage(stage, source, log);
    if (!id) {
      const std::string what = shader.name.empty()
                                   ? std::string(sg::toString(shader.stage)) + " shader source"
                                   : shader.name;
      error = what + " does not compile: " + log;
      cleanup();
      return nullptr;
    }
    shaders.push_back(id);
  }
  // One vertex and one fragment shader: the program may be shaded deferred, for which it is
  // linked to capture its vertex outputs (this changes nothing for a plain draw).
  std::optional<DeferredShaderPlan> plan;
  if (deferredCapable_ && vertexShaders == 1 && fragmentShaders == 1 && otherShaders == 0)
    plan = planDeferredShading(vertexSource, fragmentSource);
  const auto link = [&](bool capture) {
    auto linked = std::make_unique<GlProgram>();
    linked->name = program.name;
    linked->id = glCreateProgram();
    for (GLuint s : shaders)
      glAttachShader(linked->id, s);
    if (capture) {
      std::vector<const char*> names;
      for (const std::string& n : plan->captureNames)
        names.push_back(n.c_str());
      glTransformFeedbackVaryings(linked->id, GLsizei(names.size()), names.data(),
                                  GL_INTERLEAVED_ATTRIBS);
    }
    glLinkProgram(linked->id);
    GLint ok = GL_FALSE;
    glGetProgramiv(linked->id, GL_LINK_STATUS, &ok);
    if (ok != GL_TRUE) {
      error = "does not link: " + infoLog(linked->id, true);
      glDeleteProgram(linked->id);
      return std::unique_ptr<GlProgram>();
    }
    return linked;
  };
  std::unique_ptr<GlProgram> out;
  if (plan) out = link(true);
  if (out) {
    std::string why;
    out->resolve = buildResolve(program.name, *plan, why);
    if (out->resolve) out->captureStride = plan->stride();
  } else {
    out = link(false);
  }
  cleanup();  // a linked program keeps what it needs
  if (!out) return nullptr;
  introspect(*out);
  return out;
}

}  // namespace hes::render
