#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <fstream>
#include <string>

#include "pipeline/io/MetaImage.h"
#include "sg/io/FileIO.h"

namespace hes::pipeline {

namespace {

// Shortest text that reads back as the same double, so a write/read round trip is exact.
std::string number(double v) {
  if (v == 0.0) v = 0.0;  // no "-0"
  std::array<char, 32> buf;
  auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  return std::string(buf.data(), end);
}

// ITK's letters name where each axis comes FROM: an i axis pointing to +x (patient left in LPS)
// runs from the right, "R"; so identity is "RAI". Empty when two axes share a dominant direction.
std::string anatomicalOrientation(const glm::dmat3& direction) {
  static constexpr std::array<std::array<char, 2>, 3> kLetters{
      {{'R', 'L'}, {'A', 'P'}, {'I', 'S'}}};
  std::string out;
  bool used[3] = {false, false, false};
  for (int axis = 0; axis < 3; ++axis) {
    const glm::dvec3 d = direction[axis];
    int best = 0;
    for (int c = 1; c < 3; ++c)
      if (std::abs(d[c]) > std::abs(d[best])) best = c;
    if (used[best]) return {};
    used[best] = true;
    out += kLetters[std::size_t(best)][d[best] < 0 ? 1 : 0];
  }
  return out;
}

std::optional<sg::Diagnostic> validate(const VolumeGeometry& g, std::size_t voxels,
                                       const std::string& name) {
  if (g.dims.x <= 0 || g.dims.y <= 0 || g.dims.z <= 0)
    return sg::Diagnostic::inFile(name, "cannot write an empty volume");
  if (voxels != g.voxelCount())
    return sg::Diagnostic::inFile(name, "the volume holds " + std::to_string(voxels) +
                                            " voxels, its dimensions say " +
                                            std::to_string(g.voxelCount()));
  for (int i = 0; i < 3; ++i) {
    if (!(g.spacing[i] > 0.0) || !std::isfinite(g.spacing[i]))
      return sg::Diagnostic::inFile(name, "the volume's spacing is not positive and finite");
    if (!std::isfinite(g.origin[i]))
      return sg::Diagnostic::inFile(name, "the volume's origin is not finite");
    for (int j = 0; j < 3; ++j)
      if (!std::isfinite(g.direction[i][j]))
        return sg::Diagnostic::inFile(name, "the volume's direction is not finite");
  }
  return std::nullopt;
}

std::string header(const VolumeGeometry& g, MetaElementType type, const std::string& dataFile,
                   const std::string& modality) {
  std::string h;
  auto line = [&h](const char* key, const std::string& value) {
    h += key;
    h += " = ";
    h += value;
    h += '\n';
  };
  auto triple = [](const glm::dvec3& v) {
    return number(v.x) + " " + number(v.y) + " " + number(v.z);
  };
  line("ObjectType", "Image");
  line("NDims", "3");
  line("BinaryData", "True");
  line("BinaryDataByteOrderMSB", std::endian::native == std::endian::big ? "True" : "False");
  line("CompressedData", "False");
  // Axis after axis, as itk::MetaImageIO reads it back (the direction's columns).
  line("TransformMatrix",
       triple(g.direction[0]) + " " + triple(g.direction[1]) + " " + triple(g.direction[2]));
  line("Offset", triple(g.origin));
  line("CenterOfRotation", "0 0 0");
  const std::string orientation = anatomicalOrientation(g.direction);
  if (!orientation.empty()) line("AnatomicalOrientation", orientation);
  for (const char* known : {"CT", "MR", "NM", "US"})
    if (modality == known) line("Modality", std::string("MET_MOD_") + known);
  line("ElementSpacing", triple(g.spacing));
  line("DimSize",
       std::to_string(g.dims.x) + " " + std::to_string(g.dims.y) + " " + std::to_string(g.dims.z));
  line("ElementType", std::string(elementTypeName(type)));
  line("ElementDataFile", dataFile);
  return h;
}

bool writeParts(const std::filesystem::path& path, std::string_view a, std::string_view b) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) return false;
  out.write(a.data(), std::streamsize(a.size()));
  out.write(b.data(), std::streamsize(b.size()));
  out.close();
  return bool(out);
}

template <class T>
std::optional<sg::Diagnostic> write(const Volume<T>& volume, MetaElementType type,
                                    const std::filesystem::path& path) {
  const std::string name = path.string();
  if (auto e = validate(volume.geometry, volume.voxels.size(), name)) return e;
  std::string ext = path.extension().string();
  for (char& c : ext)
    c = char(std::tolower(static_cast<unsigned char>(c)));
  if (ext != ".mha" && ext != ".mhd")
    return sg::Diagnostic::inFile(name, "a MetaImage file name must end in .mha or .mhd");
  const std::string_view data(reinterpret_cast<const char*>(volume.voxels.data()),
                              volume.voxels.size() * sizeof(T));
  std::error_code ec;
  if (ext == ".mha") {
    const auto tmp = sg::temporarySibling(path);
    if (!writeParts(tmp, header(volume.geometry, type, "LOCAL", volume.modality), data)) {
      std::filesystem::remove(tmp, ec);
      return sg::Diagnostic::inFile(name, "cannot write");
    }
    std::filesystem::rename(tmp, path, ec);
    if (ec) {
      std::filesystem::remove(tmp, ec);
      return sg::Diagnostic::inFile(name, "cannot write: " + ec.message());
    }
    return std::nullopt;
  }
  auto rawPath = path;
  rawPath.replace_extension(".raw");
  const auto tmpRaw = sg::temporarySibling(rawPath);
  const auto tmpHeader = sg::temporarySibling(path);
  auto fail = [&](const std::string& why) {
    std::filesystem::remove(tmpRaw, ec);
    std::filesystem::remove(tmpHeader, ec);
    return sg::Diagnostic::inFile(name, why);
  };
  if (!writeParts(tmpRaw, data, {})) return fail("cannot write " + rawPath.string());
  if (!writeParts(tmpHeader,
                  header(volume.geometry, type, rawPath.filename().string(), volume.modality), {}))
    return fail("cannot write");
  std::filesystem::rename(tmpRaw, rawPath, ec);
  if (ec) return fail("cannot write " + rawPath.string() + ": " + ec.message());
  std::filesystem::rename(tmpHeader, path, ec);
  if (ec) {
    const std::string why = ec.message();
    std::filesystem::remove(rawPath, ec);
    return fail("cannot write: " + why);
  }
  return std::nullopt;
}

template <class T>
std::optional<sg::Diagnostic> guardedWrite(const Volume<T>& volume, MetaElementType type,
                                           const std::filesystem::path& path) {
  try {
    return write(volume, type, path);
  } catch (const std::exception& e) {
    return sg::Diagnostic::inFile(path.string(), std::string("cannot write: ") + e.what());
  }
}

}  // namespace

std::optional<sg::Diagnostic> writeMetaImage(const ImageVolume& volume,
                                             const std::filesystem::path& path) {
  return guardedWrite(volume, MetaElementType::Float, path);
}

std::optional<sg::Diagnostic> writeMetaImage(const LabelVolume& volume,
                                             const std::filesystem::path& path) {
  return guardedWrite(volume, MetaElementType::UChar, path);
}

}  // namespace hes::pipeline
