#pragma once

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <variant>

#include "pipeline/io/MetaImage.h"

namespace metaimage_test {

// Voxel buffers use their own allocator; compare their contents as plain vectors.
template <class T, class A>
std::vector<T> asVector(const std::vector<T, A>& v) {
  return std::vector<T>(v.begin(), v.end());
}

inline void writeBytes(const std::filesystem::path& file, const std::string& bytes) {
  std::ofstream out(file, std::ios::binary);
  out.write(bytes.data(), std::streamsize(bytes.size()));
}

template <class T>
std::string bytesOf(const std::vector<T>& values, bool bigEndian = false) {
  std::string out;
  for (const T& v : values) {
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    if (bigEndian) std::reverse(b, b + sizeof(T));
    out.append(b, sizeof(T));
  }
  return out;
}

// A header as ITK writes one, with `extra` lines before ElementDataFile.
inline std::string header(const std::string& dims, const std::string& type,
                          const std::string& extra = "", const std::string& dataFile = "LOCAL") {
  return "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\n"
         "CompressedData = False\nTransformMatrix = 1 0 0 0 1 0 0 0 1\nOffset = 0 0 0\n"
         "ElementSpacing = 1 1 1\nDimSize = " +
         dims + "\n" + extra + "ElementType = " + type + "\nElementDataFile = " + dataFile + "\n";
}

template <class T>
T valueOr(std::variant<T, sg::Diagnostic>&& r) {
  if (auto* e = std::get_if<sg::Diagnostic>(&r)) ADD_FAILURE() << e->format();
  return std::holds_alternative<T>(r) ? std::get<T>(r) : T{};
}

// The error's text, or a test failure when the read succeeded.
template <class T>
std::string errorOf(std::variant<T, sg::Diagnostic>&& r) {
  if (auto* e = std::get_if<sg::Diagnostic>(&r)) return e->format();
  ADD_FAILURE() << "read succeeded where it must fail";
  return {};
}

}  // namespace metaimage_test
