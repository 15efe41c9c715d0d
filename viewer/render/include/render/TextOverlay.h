#pragma once

#include <glm/glm.hpp>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace hes::render {

class GlyphAtlas;

// A rectangle in framebuffer pixels, origin at the top-left corner, y down.
struct ScreenBox {
  glm::vec2 topLeft{0.0f};
  glm::vec2 size{0.0f};
};

struct PanelStyle {
  glm::vec4 text{1.0f};
  glm::vec4 background{0.0f, 0.0f, 0.0f, 0.6f};  // translucent: the model shows through
  std::optional<float> padding;                  // around the lines; a third of the pixel size
};

// Screen text over a rendered frame: statistics, help, kiosk messages. Printable ASCII of one
// monospaced font, rasterized once by FreeType into a GL_R8 atlas, drawn as alpha-blended
// textured quads in framebuffer pixels with built-in shaders (it needs nothing from shaders/).
// Per frame: begin(), add text and panels, draw() after the scene; one buffer upload and one
// draw call for the whole batch. draw() puts back every piece of GL state it changes (program,
// vertex array, array buffer, active texture, unit 0's texture and sampler, viewport, polygon
// mode, colour mask, blend on/off, function and equation, depth/cull/scissor/stencil tests), so
// the renderer's next frame is the same with or without the overlay. It draws over the whole
// framebuffer (viewport 0,0 to the size given to begin()), whatever viewport a stereo eye left.
// Make the GL context current at creation, for every call and for destruction.
class TextOverlay {
 public:
  static constexpr const char* kDefaultFontFile =
      "/usr/share/fonts/truetype/dejavu/DejaVuSansMono.ttf";

  // The font is `fontFile`, or else $HES_FONT, or else kDefaultFontFile. Fails, with the reason
  // (naming the file), when the font cannot be loaded or the GL objects cannot be made; callers
  // go on without text.
  static std::variant<std::unique_ptr<TextOverlay>, std::string> create(int pixelSize,
                                                                        std::string fontFile = {});
  ~TextOverlay();
  TextOverlay(const TextOverlay&) = delete;
  TextOverlay& operator=(const TextOverlay&) = delete;

  // Starts a new batch for a framebuffer of this size, dropping anything not drawn.
  void begin(glm::ivec2 framebufferSize);
  // Text whose first line's top-left corner is at `topLeft` (rounded to whole pixels, so that
  // glyphs stay crisp); '\n' starts a new line.
  void addText(glm::vec2 topLeft, std::string_view text, glm::vec4 colour = glm::vec4(1.0f));
  // A filled rectangle (blended like text).
  void addRect(const ScreenBox& box, glm::vec4 colour);
  // Lines over a background box; returns the box.
  ScreenBox addPanel(glm::vec2 topLeft, const std::vector<std::string>& lines,
                     const PanelStyle& style = {});
  // Draws the batch into the bound framebuffer over what is there, then empties it.
  void draw();

  // The box that holds every pixel addText() would change for `text` at (0, 0).
  glm::vec2 measure(std::string_view text) const;
  // The size of the box addPanel() would draw.
  glm::vec2 panelSize(const std::vector<std::string>& lines, const PanelStyle& style = {}) const;
  float lineHeight() const;
  int pixelSize() const { return pixelSize_; }
  const std::string& fontFile() const { return fontFile_; }
  // Quads waiting for draw() (glyphs and rectangles).
  std::size_t pendingQuads() const { return vertices_.size() / kFloatsPerQuad; }

 private:
  static constexpr std::size_t kFloatsPerQuad = 6 * 8;  // two triangles of position, uv, colour

  TextOverlay() = default;
  float padding(const PanelStyle& style) const;
  void addQuad(glm::vec2 topLeft, glm::vec2 size, glm::vec2 uvTopLeft, glm::vec2 uvSize,
               glm::vec4 colour);

  std::unique_ptr<GlyphAtlas> atlas_;
  int pixelSize_ = 0;
  std::string fontFile_;
  glm::ivec2 framebufferSize_{0};
  std::vector<float> vertices_;
  unsigned program_ = 0;
  unsigned vertexArray_ = 0;
  unsigned buffer_ = 0;
  unsigned texture_ = 0;
  int screenSizeLocation_ = -1;
};

}  // namespace hes::render
