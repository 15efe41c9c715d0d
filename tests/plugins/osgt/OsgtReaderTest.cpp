#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "OsgtReader.h"
#include "OsgtTestText.h"
#include "OsgtWriter.h"
#include "hes_test/SceneCompare.h"
#include "sg/nodes/Camera.h"
#include "sg/nodes/Geometry.h"
#include "sg/nodes/HapticNode.h"
#include "sg/nodes/Switch.h"
#include "sg/nodes/Transform.h"
#include "sg/state/StateSet.h"

namespace {

using hes_test::osgtText;
using hes_test::readOsgtText;

template <class T>
const T& as(const sg::ref_ptr<sg::Node>& node) {
  auto* p = dynamic_cast<const T*>(node.get());
  EXPECT_NE(p, nullptr) << "wrong node type";
  return *p;
}

bool hasWarning(const sg::NodeResult& result, const std::string& text, std::uint32_t line) {
  for (const auto& w : result.warnings)
    if (w.message.find(text) != std::string::npos && (line == 0 || w.line == line)) return true;
  return false;
}

// What osgconv 3.6.5 writes for a two-triangle PLY square.
const char* kPlySquare = R"(osg::Geode {
  UniqueID 1 
  Drawables 1 {
    osg::Geometry {
      UniqueID 2 
      UseVertexBufferObjects TRUE 
      PrimitiveSetList 1 {
        osg::DrawElementsUShort {
          UniqueID 3 
          BufferObject TRUE {
            osg::ElementBufferObject {
              UniqueID 4 
              Target 34963 
            }
          }
          Mode TRIANGLES 
          vector 6 {
            0 1 2 0 
            2 3 
          }
        }
      }
      VertexArray TRUE {
        osg::Vec3Array {
          UniqueID 5 
          BufferObject TRUE {
            osg::VertexBufferObject {
              UniqueID 6 
            }
          }
          Binding BIND_PER_VERTEX 
          vector 4 {
            0 0 0 
            1 0 0 
            1 1 0 
            0 1 0 
          }
        }
      }
      NormalArray TRUE {
        osg::Vec3Array {
          UniqueID 7 
          BufferObject TRUE {
            osg::VertexBufferObject {
              UniqueID 6 
            }
          }
          Binding BIND_PER_VERTEX 
          vector 4 {
            0 0 1 
            0 0 1 
            0 0 1 
            0 0 1 
          }
        }
      }
    }
  }
})";

TEST(OsgtReader, ReadsWhatOsgconvWritesForAPlySquare) {
  sg::NodeResult result = readOsgtText(osgtText(kPlySquare));
  ASSERT_TRUE(result.ok()) << result.message();
  EXPECT_TRUE(result.warnings.empty());
  const auto& geode = as<sg::Group>(result.object());
  ASSERT_EQ(geode.children.size(), 1u);
  const auto& g = as<sg::Geometry>(geode.children[0]);
  EXPECT_EQ(g.vertices, (std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}));
  EXPECT_EQ(g.normals, std::vector<glm::vec3>(4, glm::vec3(0, 0, 1)));
  EXPECT_EQ(g.normalBinding, sg::Binding::PerVertex);
  ASSERT_EQ(g.primitives.size(), 1u);
  EXPECT_EQ(g.primitives[0].mode, sg::PrimitiveMode::Triangles);
  EXPECT_EQ(g.primitives[0].indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}));
  EXPECT_EQ(g.validate(), "");
}

TEST(OsgtReader, ReadsEveryArrayAndPrimitiveSetKind) {
  // Laid out as osgconv writes a geometry built with these OpenSceneGraph types.
  const std::string text = osgtText(R"(osg::Geometry {
  UniqueID 4
  Name "geom"
  NodeMask 0xfffffffe
  NodeMask 0xfffffffe
  PrimitiveSetList 4 {
    osg::DrawArrays {
      UniqueID 5
      First 1
      Count 2
    }
    osg::DrawElementsUByte {
      UniqueID 6
      Mode LINES
      vector 2 {
        0 2
      }
    }
    osg::DrawElementsUInt {
      UniqueID 7
      Mode GL_TRIANGLE_STRIP
      vector 3 { 0 1 2 }
    }
    osg::DrawArrayLengths {
      UniqueID 8
      Mode TRIANGLE_FAN
      First 0
      vector 1 { 3 }
    }
  }
  VertexArray TRUE {
    osg::Vec3dArray {
      UniqueID 14
      Binding BIND_PER_VERTEX
      vector 3 {
        0 0 0
        1 0 0
        0 1 0.1
      }
    }
  }
  NormalArray TRUE {
    osg::Vec3Array {
      UniqueID 16
      Binding BIND_OVERALL
      vector 1 {
        0 0 1
      }
    }
  }
  ColorArray TRUE {
    osg::Vec4ubArray {
      UniqueID 17
      Binding BIND_PER_VERTEX
      vector 3 {
        255 0 51 255
        0 0 0 0
        255 255 255 255
      }
    }
  }
  TexCoordArrayList 3 {
    osg::FloatArray {
      UniqueID 18
      Binding BIND_PER_VERTEX
      vector 3 {
        0.5 0.25 1e-20
      }
    }
    NULL
    osg::Vec4Array {
      UniqueID 19
      Binding BIND_PER_VERTEX
      vector 3 {
        1 2 3 4
        5 6 7 8
        9 10 11 12
      }
    }
  }
})");
  sg::NodeResult result = readOsgtText(text);
  ASSERT_TRUE(result.ok()) << result.message();
  const auto& g = as<sg::Geometry>(result.object());
  EXPECT_EQ(g.name, "geom");
  EXPECT_EQ(g.nodeMask, 0xfffffffeu);
  EXPECT_EQ(g.vertices[2], glm::vec3(0, 1, 0.1f));
  ASSERT_EQ(g.primitives.size(), 4u);
  EXPECT_EQ(g.primitives[0].mode, sg::PrimitiveMode::Points);  // OSG leaves out Mode POINTS
  EXPECT_FALSE(g.primitives[0].indexed());
  EXPECT_EQ(g.primitives[0].first, 1u);
  EXPECT_EQ(g.primitives[0].count, 2u);
  EXPECT_EQ(g.primitives[1].mode, sg::PrimitiveMode::Lines);
  EXPECT_EQ(g.primitives[1].indices, (std::vector<std::uint32_t>{0, 2}));
  EXPECT_EQ(g.primitives[2].mode, sg::PrimitiveMode::TriangleStrip);
  EXPECT_EQ(g.primitives[3].mode, sg::PrimitiveMode::TriangleFan);
  EXPECT_EQ(g.primitives[3].count, 3u);
  EXPECT_EQ(g.normalBinding, sg::Binding::Overall);
  EXPECT_EQ(g.normals, std::vector<glm::vec3>{glm::vec3(0, 0, 1)});
  ASSERT_EQ(g.colors.size(), 3u);
  EXPECT_EQ(g.colors[0], glm::vec4(1, 0, 0.2f, 1));  // unsigned bytes are normalised
  ASSERT_EQ(g.texCoords.size(), 3u);
  EXPECT_EQ(g.texCoords[0][1], glm::vec2(0.25f, 0));
  EXPECT_TRUE(g.texCoords[1].empty());
  EXPECT_EQ(g.texCoords[2][2], glm::vec2(9, 10));
  EXPECT_EQ(g.validate(), "");
}

TEST(OsgtReader, MatrixRowsAreOsgRowVectorsWithTranslationLast) {
  // What osgconv writes for osg::Matrixd::translate(1,2,3) * osg::Matrixd::scale(1,1,2).
  const std::string text = osgtText(R"(osg::MatrixTransform {
  UniqueID 5
  Matrix {
    1 0 0 0
    0 1 0 0
    0 0 2 0
    1 2 6 1
  }
})");
  sg::NodeResult result = readOsgtText(text);
  ASSERT_TRUE(result.ok()) << result.message();
  const auto& t = as<sg::Transform>(result.object());
  const glm::dvec4 moved = t.matrix * glm::dvec4(0, 0, 0, 1);
  EXPECT_EQ(moved, glm::dvec4(1, 2, 6, 1));
  EXPECT_EQ(t.matrix * glm::dvec4(0, 0, 1, 0), glm::dvec4(0, 0, 2, 0));
}

TEST(OsgtReader, SwitchValuesStayWithTheirChildrenWhenOneIsSkipped) {
  const std::string text = osgtText(R"(osg::Switch {
  UniqueID 1
  Children 3 {
    osg::Group { UniqueID 2 Name "a" }
    osgSim::LightPointNode { UniqueID 3 LightPointList 1 { osgSim::LightPoint { } } }
    osg::Group { UniqueID 4 Name "c" }
  }
  NewChildDefaultValue FALSE
  ValueList 3 {
    TRUE TRUE FALSE
  }
})");
  sg::NodeResult result = readOsgtText(text);
  ASSERT_TRUE(result.ok()) << result.message();
  const auto& sw = as<sg::Switch>(result.object());
  ASSERT_EQ(sw.children.size(), 2u);
  EXPECT_EQ(sw.children[1]->name, "c");
  EXPECT_TRUE(sw.childEnabled(0));
  EXPECT_FALSE(sw.childEnabled(1));
  EXPECT_TRUE(hasWarning(result, "osgSim::LightPointNode", 9));
}

TEST(OsgtReader, UnknownClassIsSkippedWholeWithAWarningNamingItsLine) {
  const std::string text = osgtText(R"(osg::Group {
  UniqueID 1
  Children 3 {
    sg::HapticNode {
      UniqueID 2
      Children 1 {
        osg::Geometry { UniqueID 3 }
      }
      Material { Youngs 5 }
    }
    osg::Group {
      UniqueID 4
      Name "kept"
    }
    osgText::Text { UniqueID 5 Text "a } b" }
  }
})");
  sg::NodeResult result = readOsgtText(text);
  ASSERT_TRUE(result.ok()) << result.message();
  const auto& root = as<sg::Group>(result.object());
  ASSERT_EQ(root.children.size(), 1u);
  EXPECT_EQ(root.children[0]->name, "kept");
  EXPECT_TRUE(hasWarning(result, "sg::HapticNode", 8));
  EXPECT_TRUE(hasWarning(result, "osgText::Text", 19));
  EXPECT_EQ(result.warnings[0].file, "test.osgt");
}

TEST(OsgtReader, UnknownFieldsInsideKnownClassesAreSkipped) {
  const std::string text = osgtText(R"(osg::Group {
  UniqueID 1
  InitialBound {
    Center 0 0 0
    Radius 1
  }
  UpdateCallback TRUE {
    osg::AnimationPathCallback { UniqueID 9 Pivot 0 0 0 }
  }
  CullingActive FALSE
  SomeFutureField 1 2 "three" FOUR
  Name "after"
  DataVariance DYNAMIC
  Children 1 {
    osg::Node {
      UniqueID 2
      Descriptions 2 { "a" "b" }
      NodeMask 0x7
    }
  }
})");
  sg::NodeResult result = readOsgtText(text);
  ASSERT_TRUE(result.ok()) << result.message();
  const auto& root = as<sg::Group>(result.object());
  EXPECT_EQ(root.name, "after");
  ASSERT_EQ(root.children.size(), 1u);
  EXPECT_EQ(root.children[0]->nodeMask, 0x7u);
}

TEST(OsgtReader, SharedUniqueIdsBecomeSharedObjects) {
  const std::string text = osgtText(R"(osg::Group {
  UniqueID 1
  Children 3 {
    osg::Geometry {
      UniqueID 2
      StateSet TRUE {
        osg::StateSet {
          UniqueID 3
          UniformList 1 {
            osg::Uniform {
              UniqueID 4
              Name "k"
              Type FLOAT
              NumElements 1
              Elements TRUE ArrayID 1 FloatArray 1 {
                0.25
              }
            }
            Value OFF
          }
        }
      }
      VertexArray TRUE {
        osg::Vec3Array {
          UniqueID 5
          vector 1 { 1 2 3 }
        }
      }
    }
    osg::Geometry {
      UniqueID 2
    }
    osg::Group {
      UniqueID 6
      StateSet TRUE {
        osg::StateSet {
          UniqueID 3
        }
      }
    }
  }
})");
  sg::NodeResult result = readOsgtText(text);
  ASSERT_TRUE(result.ok()) << result.message();
  const auto& root = as<sg::Group>(result.object());
  ASSERT_EQ(root.children.size(), 3u);
  EXPECT_EQ(root.children[0].get(), root.children[1].get());
  ASSERT_TRUE(root.children[2]->stateSet);
  EXPECT_EQ(root.children[2]->stateSet.get(), root.children[0]->stateSet.get());
  const sg::Uniform* k = root.children[2]->stateSet->findUniform("k");
  ASSERT_NE(k, nullptr);
  EXPECT_EQ(std::get<float>(k->value), 0.25f);
}

TEST(OsgtReader, ReadsStateSetsAsOsgconvWritesThem) {
  const std::string text = osgtText(R"(osg::Group {
  UniqueID 1
  StateSet TRUE {
    osg::StateSet {
      UniqueID 7
      ModeList 1 {
        GL_LIGHTING OFF
      }
      AttributeList 2 {
        osg::Material {
          UniqueID 20
          Ambient TRUE Front 0.2 0.2 0.2 1 Back 0.2 0.2 0.2 1
        }
        Value OFF
        osg::Program {
          UniqueID 8
          Name "prog"
          Shaders 2 {
            osg::Shader {
              UniqueID 9
              Type VERTEX
              ShaderSource 3 {
                "void main() {"
                "  gl_Position = vec4(\"x\\y\");"
                "}"
              }
            }
            osg::Shader {
              UniqueID 10
              Type TESSEVALUATION
              ShaderSource 1 {
                "void main(){}"
              }
            }
          }
          GeometryVerticesOut GL_GEOMETRY_VERTICES_OUT_EXT 1
          GeometryInputType GL_GEOMETRY_INPUT_TYPE_EXT 4
          FeedBackVaryingsName 0 {
          }
          FeedBackMode 35981
          BindUniformBlock 0 {
          }
        }
        Value OFF
      }
      TextureModeList 2 {
        Data 0
        Data 1 {
          GL_TEXTURE_2D ON
        }
      }
      TextureAttributeList 2 {
        Data 0
        Data 1 {
          osg::Texture2D {
            UniqueID 11
            WRAP_S CLAMP_TO_BORDER
            WRAP_T CLAMP
            WRAP_R MIRROR
            MIN_FILTER NEAREST_MIPMAP_LINEAR
            MAG_FILTER LINEAR_MIPMAP_NEAREST
            Swizzle RGBA
            Image TRUE {
              ClassName osg::Image
              UniqueID 12
              FileName "pix.png"
              WriteHint 0 0
              Origin 0
              Size 2 2 1
              InternalTextureFormat 6407
              PixelFormat 6407
              DataType 5121
              Packing 1
              AllocationMode 1
              Data 1 {
                "AAAAAAAAAAAAAAAA
" }
              DataVariance STATIC
            }
          }
          Value OFF
        }
      }
      UniformList 9 {
        osg::Uniform { UniqueID 13 Name "b" Type BOOL NumElements 1
          Elements TRUE ArrayID 1 IntArray 1 { 1 } }
        Value OFF
        osg::Uniform { UniqueID 14 Name "i" Type INT NumElements 1
          Elements TRUE ArrayID 2 IntArray 1 { -3 } }
        Value OFF
        osg::Uniform { UniqueID 15 Name "v2" Type FLOAT_VEC2 NumElements 1
          Elements TRUE ArrayID 3 FloatArray 2 { 1 2 } }
        Value OFF
        osg::Uniform { UniqueID 16 Name "v3" Type FLOAT_VEC3 NumElements 1
          Elements TRUE ArrayID 4 FloatArray 3 { 1 2 3 } }
        Value OFF
        osg::Uniform { UniqueID 17 Name "v4" Type FLOAT_VEC4 NumElements 1
          Elements TRUE ArrayID 5 FloatArray 4 { 1 2 3 4 } }
        Value OFF
        osg::Uniform { UniqueID 18 Name "m4" Type FLOAT_MAT4 NumElements 1
          Elements TRUE ArrayID 6 FloatArray 16 { 1 0 0 0 0 1 0 0 0 0 1 0 5 6 7 1 } }
        Value OFF
        osg::Uniform { UniqueID 19 Name "m3" Type FLOAT_MAT3 NumElements 1
          Elements TRUE ArrayID 7 FloatArray 9 { 1 2 3 4 5 6 7 8 9 } }
        Value OFF
        osg::Uniform { UniqueID 21 Name "tex0" Type SAMPLER_2D NumElements 1
          Elements TRUE ArrayID 8 IntArray 1 { 0 } }
        Value OFF
        osg::Uniform { UniqueID 22 Name "iv" Type INT_VEC2 NumElements 1
          Elements TRUE ArrayID 9 IntArray 2 { 1 2 } }
        Value OFF
      }
    }
  }
})");

  sg::NodeResult result = readOsgtText(text);
  ASSERT_TRUE(result.ok()) << result.message();
  const sg::StateSet& s = *result.object()->stateSet;
  EXPECT_EQ(s.program.name, "prog");
  ASSERT_EQ(s.program.shaders.size(), 2u);
  EXPECT_EQ(s.program.shaders[0].stage, sg::ShaderStage::Vertex);
  EXPECT_EQ(s.program.shaders[0].source, "void main() {\n  gl_Position = vec4(\"x\\y\");\n}\n");
  EXPECT_EQ(s.program.shaders[1].stage, sg::ShaderStage::TessEvaluation);
  ASSERT_EQ(s.textures.size(), 1u);
  const sg::Texture& t = s.textures.at(1);
  EXPECT_EQ(t.wrapS, sg::Wrap::ClampToBorder);
  EXPECT_EQ(t.wrapT, sg::Wrap::ClampToEdge);
  EXPECT_EQ(t.wrapR, sg::Wrap::MirroredRepeat);
  EXPECT_EQ(t.minFilter, sg::Filter::NearestMipmapLinear);
  EXPECT_EQ(t.magFilter, sg::Filter::LinearMipmapNearest);
  ASSERT_TRUE(t.image);
  EXPECT_EQ(t.image->fileName, "pix.png");
  EXPECT_TRUE(t.image->empty());
  EXPECT_EQ(std::get<bool>(s.findUniform("b")->value), true);
  EXPECT_EQ(std::get<int>(s.findUniform("i")->value), -3);
  EXPECT_EQ(std::get<glm::vec2>(s.findUniform("v2")->value), glm::vec2(1, 2));
  EXPECT_EQ(std::get<glm::vec3>(s.findUniform("v3")->value), glm::vec3(1, 2, 3));
  EXPECT_EQ(std::get<glm::vec4>(s.findUniform("v4")->value), glm::vec4(1, 2, 3, 4));
  EXPECT_EQ(std::get<glm::mat4>(s.findUniform("m4")->value),
            glm::translate(glm::mat4(1.0f), glm::vec3(5, 6, 7)));
  EXPECT_EQ(std::get<glm::mat3>(s.findUniform("m3")->value)[1], glm::vec3(4, 5, 6));
  EXPECT_EQ(std::get<int>(s.findUniform("tex0")->value), 0);
  EXPECT_EQ(s.findUniform("iv"), nullptr);
  EXPECT_TRUE(hasWarning(result, "INT_VEC2", 0));
  EXPECT_TRUE(hasWarning(result, "osg::Material", 0));
}

// Found by fuzz_osgt: a float uniform's value past a float's range read as inf, which the
// writer refuses; such a uniform is skipped with a warning, and what was read writes back.
TEST(OsgtReader, SkipsAFloatUniformPastAFloatsRange) {
  const std::string text = osgtText(R"(osg::Group {
  UniqueID 1
  StateSet TRUE {
    osg::StateSet {
      UniqueID 2
      UniformList 2 {
        osg::Uniform { UniqueID 3 Name "huge" Type FLOAT_MAT3 NumElements 1
          Elements TRUE ArrayID 1 FloatArray 9 { 1 0 0 0 1 0 3e300 0 1 } }
        Value OFF
        osg::Uniform { UniqueID 4 Name "fine" Type FLOAT NumElements 1
          Elements TRUE ArrayID 2 FloatArray 1 { 0.5 } }
        Value OFF
      }
    }
  }
})");
  sg::NodeResult result = readOsgtText(text);
  ASSERT_TRUE(result.ok()) << result.message();
  EXPECT_TRUE(hasWarning(result, "uniform 'huge' skipped: a value is not a finite float", 0));
  const sg::StateSet& s = *result.object()->stateSet;
  EXPECT_EQ(s.findUniform("huge"), nullptr);
  ASSERT_NE(s.findUniform("fine"), nullptr);
  EXPECT_TRUE(std::holds_alternative<std::string>(hes::osgt::formatOsgt(*result.object(), {})));
}

// GL_CULL_FACE and osg::CullFace as OpenSceneGraph 3.6 writes them: the mode switches culling,
// the attribute (Mode left out when BACK) says which faces; flags may be joined by '|'.
TEST(OsgtReader, ReadsFaceCullingAsOsgconvWritesIt) {
  const auto cullingOf = [](const std::string& modes, const std::string& attributes) {
    const std::string text = osgtText(
        "osg::Group {\n  UniqueID 1\n  StateSet TRUE {\n"
        "    osg::StateSet {\n      UniqueID 2\n" +
        modes + attributes + "    }\n  }\n}\n");
    sg::NodeResult result = readOsgtText(text);
    EXPECT_TRUE(result.ok()) << result.message();
    EXPECT_TRUE(result.warnings.empty()) << result.warnings.front().format();
    return result.ok() ? result.object()->stateSet->faceCulling : std::nullopt;
  };
  const std::string on = "      ModeList 1 {\n        GL_CULL_FACE ON \n      }\n";
  const auto cullFace = [](const std::string& mode) {
    return "      AttributeList 1 {\n        osg::CullFace {\n          UniqueID 3 \n" + mode +
           "        }\n        Value OFF \n      }\n";
  };
  EXPECT_EQ(cullingOf(on, cullFace("")), sg::FaceCulling::Back);
  EXPECT_EQ(cullingOf(on, ""), sg::FaceCulling::Back);  // OpenGL's glCullFace default
  EXPECT_EQ(cullingOf(on, cullFace("          Mode FRONT \n")), sg::FaceCulling::Front);
  EXPECT_EQ(cullingOf(on, cullFace("          Mode FRONT_AND_BACK \n")),
            sg::FaceCulling::FrontAndBack);
  EXPECT_EQ(cullingOf("      ModeList 2 {\n        GL_LIGHTING OFF\n"
                      "        GL_CULL_FACE ON|OVERRIDE\n      }\n",
                      cullFace("          Mode FRONT\n")),
            sg::FaceCulling::Front);
  EXPECT_EQ(cullingOf("      ModeList 1 {\n        GL_CULL_FACE OFF|PROTECTED\n      }\n",
                      cullFace("          Mode FRONT\n")),
            sg::FaceCulling::Off);
  // The attribute alone does nothing; an inherited mode is the parent's.
  EXPECT_EQ(cullingOf("", cullFace("          Mode FRONT\n")), std::nullopt);
  EXPECT_EQ(cullingOf("      ModeList 1 {\n        GL_CULL_FACE INHERIT\n      }\n", ""),
            std::nullopt);
}

TEST(OsgtReader, WarnsOfFaceCullingItCannotRead) {
  const std::string text = osgtText(R"(osg::Group {
  UniqueID 1
  StateSet TRUE {
    osg::StateSet {
      UniqueID 2
      ModeList 1 {
        GL_CULL_FACE MAYBE
      }
      AttributeList 1 {
        osg::CullFace {
          UniqueID 3
          Mode SIDEWAYS
        }
        Value OFF
      }
    }
  }
})");
  sg::NodeResult result = readOsgtText(text);
  ASSERT_TRUE(result.ok()) << result.message();
  EXPECT_TRUE(hasWarning(result, "GL_CULL_FACE value 'MAYBE' not understood", 11))
      << (result.warnings.empty() ? "no warnings" : result.warnings.front().format());
  EXPECT_TRUE(hasWarning(result, "unknown CullFace mode", 16));
  EXPECT_FALSE(result.object()->stateSet->faceCulling.has_value());
}

TEST(OsgtReader, CameraTakesItsViewportFromTheSharedObject) {
  const std::string text = osgtText(R"(osg::Camera {
  UniqueID 1
  StateSet TRUE {
    osg::StateSet {
      UniqueID 2
      AttributeList 1 {
        osg::Viewport {
          UniqueID 3
          Area 0 0 640 480
        }
        Value OFF
      }
    }
  }
  ClearColor 0.1 0.2 0.3 1
  ClearAccum 0 0 0 1
  Viewport TRUE {
    osg::Viewport {
      UniqueID 3
    }
  }
  ProjectionMatrix {
    2 0 0 0
    0 3 0 0
    0 0 -1 -1
    0 0 -2 0
  }
  ViewMatrix {
    1 0 0 0
    0 1 0 0
    0 0 1 0
    0 0 -5 1
  }
  RenderOrder POST_RENDER 0
  InheritanceMask COMPUTE_NEAR_FAR_MODE|CULLING_MODE
})");
  sg::NodeResult result = readOsgtText(text);
  ASSERT_TRUE(result.ok()) << result.message();
  const auto& c = as<sg::Camera>(result.object());
  EXPECT_EQ(c.viewport, glm::ivec4(0, 0, 640, 480));
  EXPECT_EQ(c.clearColor, glm::vec4(0.1f, 0.2f, 0.3f, 1));
  EXPECT_EQ(c.viewMatrix[3], glm::dvec4(0, 0, -5, 1));
  EXPECT_EQ(c.projectionMatrix[2], glm::dvec4(0, 0, -1, -1));
  EXPECT_TRUE(result.warnings.empty());
}

TEST(OsgtReader, GroupMarkedInUserDataIsAHapticNode) {
  const std::string text = osgtText(R"(osg::Group {
  UniqueID 1
  Name "liver"
  UserDataContainer TRUE {
    osg::DefaultUserDataContainer {
      UniqueID 2
      UDC_UserObjects 3 {
        osg::DoubleValueObject {
          UniqueID 3
          Name "hes.youngsModulusKPa"
          Value 13
        }
        osg::StringValueObject {
          UniqueID 4
          Name "hes.class"
          Value "HapticNode"
        }
        osg::Vec3dValueObject {
          UniqueID 5
          Name "other"
          Value 1 2 3
        }
      }
    }
  }
  Children 1 {
    osg::Node { UniqueID 6 }
  }
})");
  sg::NodeResult result = readOsgtText(text);
  ASSERT_TRUE(result.ok()) << result.message();
  const auto& h = as<sg::HapticNode>(result.object());
  EXPECT_EQ(h.name, "liver");
  EXPECT_EQ(h.material.youngsModulusKPa, 13.0);
  EXPECT_EQ(h.material.poissonRatio, sg::TissueMaterial{}.poissonRatio);  // absent: default
  EXPECT_EQ(h.children.size(), 1u);
}

TEST(OsgtReader, GroupWithoutTheMarkerStaysAGroup) {
  const std::string text = osgtText(R"(osg::Group {
  UniqueID 1
  UserDataContainer TRUE {
    osg::DefaultUserDataContainer {
      UniqueID 2
      UDC_UserObjects 1 {
        osg::DoubleValueObject { UniqueID 3 Name "hes.youngsModulusKPa" Value 13 }
      }
    }
  }
})");
  sg::NodeResult result = readOsgtText(text);
  ASSERT_TRUE(result.ok()) << result.message();
  const sg::Node& root = *result.object();
  EXPECT_EQ(typeid(root), typeid(sg::Group));
}

TEST(OsgtReader, MissingImageKeepsItsFileNameWithAWarning) {
  const std::string text = osgtText(R"(osg::Node {
  UniqueID 1
  StateSet TRUE {
    osg::StateSet {
      UniqueID 2
      TextureAttributeList 1 {
        Data 1 {
          osg::Texture2D {
            UniqueID 3
            Image TRUE {
              ClassName osg::Image
              UniqueID 4
              FileName "no-such-image.png"
              WriteHint 2 2
            }
          }
          Value OFF
        }
      }
    }
  }
})");
  sg::NodeResult result = hes::osgt::readOsgt(text, "/nonexistent-folder/a.osgt", {});
  ASSERT_TRUE(result.ok()) << result.message();
  const sg::Texture& t = result.object()->stateSet->textures.at(0);
  ASSERT_TRUE(t.image);
  EXPECT_EQ(t.image->fileName, "no-such-image.png");
  EXPECT_TRUE(t.image->empty());
  EXPECT_TRUE(hasWarning(result, "no-such-image.png", 14));
}

TEST(OsgtReader, GeometryCanBeTheRoot) {
  sg::NodeResult result = readOsgtText(
      hes_test::triangleGeometry("osg::DrawArrays { UniqueID 3 Mode TRIANGLES Count 3 }"));
  ASSERT_TRUE(result.ok()) << result.message();
  EXPECT_EQ(as<sg::Geometry>(result.object()).triangleCount(), 1u);
}

TEST(OsgtReader, UnsupportedPrimitiveModeIsSkippedWithAWarning) {
  sg::NodeResult result = readOsgtText(
      hes_test::triangleGeometry("osg::DrawArrays { UniqueID 3 Mode PATCHES Count 3 }\n"
                                 "osg::DrawArrays { UniqueID 4 Mode TRIANGLES Count 3 }"));
  ASSERT_TRUE(result.ok()) << result.message();
  EXPECT_EQ(as<sg::Geometry>(result.object()).primitives.size(), 1u);
  EXPECT_TRUE(hasWarning(result, "PATCHES", 0));
}

TEST(OsgtReader, AttributeArrayOfTheWrongLengthIsDroppedWithAWarning) {
  const std::string text = osgtText(R"(osg::Geometry {
  UniqueID 1
  VertexArray TRUE { osg::Vec3Array { UniqueID 2 Binding BIND_PER_VERTEX vector 2 { 0 0 0 1 1 1 } } }
  NormalArray TRUE { osg::Vec3Array { UniqueID 3 Binding BIND_PER_VERTEX vector 3 { 0 0 1 0 0 1 0 0 1 } } }
})");
  sg::NodeResult result = readOsgtText(text);
  ASSERT_TRUE(result.ok()) << result.message();
  const auto& g = as<sg::Geometry>(result.object());
  EXPECT_TRUE(g.normals.empty());
  EXPECT_EQ(g.validate(), "");
  EXPECT_TRUE(hasWarning(result, "NormalArray", 8));
}

}  // namespace
