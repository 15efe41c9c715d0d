#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

#include "pipeline/io/MetaImage.h"
#include "sg/io/FileIO.h"

#ifdef HES_HAVE_ZLIB
#include <zlib.h>
#endif

namespace hes::pipeline {

namespace {

// Voxels decoded from anywhere (LOCAL, an external file, zlib) as one byte run, with where the
// run starts so that errors can name a byte offset in the file.
struct RawData {
  std::string file;
  // Where the voxels lie in fileBytes or decoded; offsets, not a view, so that moving the
  // strings (small ones live inside the object) keeps this valid.
  std::size_t begin = 0;
  std::size_t length = 0;
  std::int64_t fileOffset = 0;  // -1: bytes are decompressed, offsets count in the stream
  std::string fileBytes;        // the file that holds the voxels
  std::string decoded;          // the decompressed voxels

  std::string_view bytes() const {
    return std::string_view(fileOffset >= 0 ? fileBytes : decoded).substr(begin, length);
  }
};

// zlib can expand at most about 1032:1; a DimSize beyond that is a lie, caught before allocating.
constexpr std::uint64_t kMaxCompressionRatio = 1032;
constexpr std::uint64_t kMaxDecodedBytes = std::uint64_t(16) << 30;

std::optional<sg::Diagnostic> inflateData(std::string_view in, std::uint64_t expected,
                                          const std::string& file, std::int64_t start,
                                          std::string& out) {
#ifdef HES_HAVE_ZLIB
  if (expected > std::uint64_t(in.size()) * kMaxCompressionRatio + 1024 ||
      expected > kMaxDecodedBytes)
    return sg::Diagnostic::atByte(file, start,
                                  "DimSize needs " + std::to_string(expected) +
                                      " bytes, more than " + std::to_string(in.size()) +
                                      " compressed bytes can hold");
  // The buffer grows with what the stream really holds, so a small file that claims a huge
  // DimSize fails on its own bytes instead of first allocating (and zeroing) all of it.
  out.assign(std::size_t(std::min<std::uint64_t>(expected, std::uint64_t(in.size()) * 4 + 65536)),
             '\0');
  z_stream zs{};
  // 15 + 32: zlib or gzip stream, detected from its header.
  if (inflateInit2(&zs, 15 + 32) != Z_OK)
    return sg::Diagnostic::atByte(file, start, "cannot start zlib");
  std::size_t inPos = 0;
  std::size_t outPos = 0;
  int rc = Z_OK;
  while (rc == Z_OK && outPos < expected) {
    if (outPos == out.size())
      out.resize(std::size_t(std::min<std::uint64_t>(expected, std::uint64_t(out.size()) * 2)));
    const std::size_t inChunk = std::min<std::size_t>(in.size() - inPos, 1u << 30);
    const std::size_t outChunk = std::min<std::size_t>(out.size() - outPos, 1u << 30);
    zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(in.data() + inPos));
    zs.avail_in = uInt(inChunk);
    zs.next_out = reinterpret_cast<Bytef*>(out.data() + outPos);
    zs.avail_out = uInt(outChunk);
    rc = inflate(&zs, Z_NO_FLUSH);
    inPos += inChunk - zs.avail_in;
    outPos += outChunk - zs.avail_out;
    // No progress for want of room or input: more of either follows in the next chunk, unless
    // the input is used up (a truncated stream, reported below).
    if (rc == Z_BUF_ERROR) {
      if (inPos == in.size()) break;
      rc = Z_OK;
    }
  }
  inflateEnd(&zs);
  if (rc != Z_OK && rc != Z_STREAM_END && rc != Z_BUF_ERROR)
    return sg::Diagnostic::atByte(
        file, start + std::int64_t(inPos),
        "corrupt compressed data (zlib error " + std::to_string(rc) + ")");
  if (outPos < expected)
    return sg::Diagnostic::atByte(file, start + std::int64_t(inPos),
                                  "truncated compressed data: it gives " + std::to_string(outPos) +
                                      " of the " + std::to_string(expected) +
                                      " bytes DimSize needs");
  return std::nullopt;
#else
  (void)in;
  (void)expected;
  (void)out;
  return sg::Diagnostic::atByte(file, start, "compressed data, and this build of HES has no zlib");
#endif
}

// Finds the voxel bytes: after the header (LOCAL, `headerBytes`) or in the data file.
std::optional<sg::Diagnostic> locateData(const MetaImageHeader& h,
                                         const std::filesystem::path& headerPath,
                                         std::string&& headerBytes, RawData& raw) {
  const std::string headerName = headerPath.string();
  const glm::ivec3 d = h.geometry.dims;
  const std::uint64_t count = std::uint64_t(d.x) * std::uint64_t(d.y);
  if (count > std::numeric_limits<std::uint64_t>::max() / 8 / std::uint64_t(d.z))
    return sg::Diagnostic::at(headerName, h.dataFileLine, 1, "DimSize is impossibly large");
  const std::uint64_t expected = count * std::uint64_t(d.z) * elementSize(h.elementType);

  std::string_view file;
  std::int64_t start = 0;
  if (h.local()) {
    raw.file = headerName;
    raw.fileBytes = std::move(headerBytes);
    file = raw.fileBytes;
    start = std::int64_t(h.dataOffset);
  } else {
    std::filesystem::path dataPath(h.dataFile);
    if (dataPath.is_relative()) dataPath = headerPath.parent_path() / dataPath;
    raw.file = dataPath.string();
    std::error_code ec;
    if (!std::filesystem::exists(dataPath, ec))
      return sg::Diagnostic::at(headerName, h.dataFileLine, 1,
                                "the data file " + raw.file + " does not exist");
    // A header naming itself would give its own text as voxels; ITK writes LOCAL for that.
    if (dataPath.lexically_normal() == headerPath.lexically_normal() ||
        std::filesystem::equivalent(dataPath, headerPath, ec))
      return sg::Diagnostic::at(headerName, h.dataFileLine, 1,
                                "ElementDataFile names this header file itself (LOCAL is the "
                                "way to keep the voxels in it)");
    // A device or a pipe (/dev/zero, a FIFO) has no size to check against DimSize and may
    // never end or block on open.
    if (!std::filesystem::is_regular_file(dataPath, ec) &&
        !std::filesystem::is_directory(dataPath, ec))
      return sg::Diagnostic::at(headerName, h.dataFileLine, 1,
                                "the data file " + raw.file + " is not a regular file");
    auto bytes = sg::readFileBytes(dataPath);
    if (auto* e = std::get_if<sg::Diagnostic>(&bytes)) return *e;
    raw.fileBytes = std::move(std::get<std::string>(bytes));
    file = raw.fileBytes;
    if (h.headerSize > 0) start = h.headerSize;
    if (h.headerSize == -1 && !h.compressed)
      start = std::int64_t(file.size()) - std::int64_t(expected);
    if (start < 0 || std::uint64_t(start) > file.size())
      return sg::Diagnostic::atByte(raw.file, std::int64_t(file.size()),
                                    "truncated data: the file has " + std::to_string(file.size()) +
                                        " bytes, " + std::to_string(expected) + " needed");
  }
  const std::uint64_t available = file.size() - std::size_t(start);

  if (!h.compressed) {
    if (available < expected)
      return sg::Diagnostic::atByte(raw.file, std::int64_t(file.size()),
                                    "truncated data: DimSize and ElementType need " +
                                        std::to_string(expected) + " bytes from byte " +
                                        std::to_string(start) + ", the file holds " +
                                        std::to_string(available));
    raw.begin = std::size_t(start);
    raw.length = std::size_t(expected);
    raw.fileOffset = start;
    return std::nullopt;
  }
  std::uint64_t compressedSize = available;
  if (h.compressedDataSize) {
    if (*h.compressedDataSize > available)
      return sg::Diagnostic::atByte(raw.file, std::int64_t(file.size()),
                                    "truncated data: CompressedDataSize is " +
                                        std::to_string(*h.compressedDataSize) +
                                        " bytes, the file holds " + std::to_string(available));
    compressedSize = *h.compressedDataSize;
  }
  if (auto e = inflateData(file.substr(std::size_t(start), std::size_t(compressedSize)), expected,
                           raw.file, start, raw.decoded))
    return e;
  raw.fileBytes.clear();
  raw.fileBytes.shrink_to_fit();
  raw.begin = 0;
  raw.length = raw.decoded.size();
  raw.fileOffset = -1;
  return std::nullopt;
}

template <class T>
T loadElement(const char* p, bool swap) {
  std::array<char, sizeof(T)> b;
  std::memcpy(b.data(), p, sizeof(T));
  if (swap) std::reverse(b.begin(), b.end());
  T v;
  std::memcpy(&v, b.data(), sizeof(T));
  return v;
}

// Calls sink(index, value) for every voxel, with the value as its stored type; stops at the
// first false.
template <class Sink>
bool forEachVoxel(const MetaImageHeader& h, std::string_view bytes, Sink&& sink) {
  const bool swap = h.byteOrderMSB != (std::endian::native == std::endian::big);
  const std::size_t size = elementSize(h.elementType);
  const std::size_t n = bytes.size() / size;
  const char* p = bytes.data();
  auto run = [&](auto tag) {
    using T = decltype(tag);
    for (std::size_t i = 0; i < n; ++i)
      if (!sink(i, loadElement<T>(p + i * sizeof(T), swap))) return false;
    return true;
  };
  switch (h.elementType) {
    case MetaElementType::UChar:
      return run(std::uint8_t{});
    case MetaElementType::Char:
      return run(std::int8_t{});
    case MetaElementType::UShort:
      return run(std::uint16_t{});
    case MetaElementType::Short:
      return run(std::int16_t{});
    case MetaElementType::UInt:
      return run(std::uint32_t{});
    case MetaElementType::Int:
      return run(std::int32_t{});
    case MetaElementType::Float:
      return run(float{});
    case MetaElementType::Double:
      return run(double{});
  }
  return false;
}

struct Loaded {
  MetaImageHeader header;
  RawData raw;
};

// The header file's bytes when the caller has them (the FromMemory reads); nullopt: read `path`.
using Source = std::optional<std::string_view>;

std::variant<Loaded, sg::Diagnostic> load(const std::filesystem::path& path, Source source) {
  const std::string name = path.string();
  std::string bytes;
  if (source) {
    bytes = std::string(*source);
  } else {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) return sg::Diagnostic::inFile(name, "does not exist");
    auto read = sg::readFileBytes(path);
    if (auto* e = std::get_if<sg::Diagnostic>(&read)) return *e;
    bytes = std::move(std::get<std::string>(read));
  }
  Loaded out;
  auto parsed = parseMetaImageHeader(bytes, name);
  if (auto* e = std::get_if<sg::Diagnostic>(&parsed)) return *e;
  out.header = std::move(std::get<MetaImageHeader>(parsed));
  if (auto e = locateData(out.header, path, std::move(bytes), out.raw)) return *e;
  return out;
}

std::variant<sg::ref_ptr<ImageVolume>, sg::Diagnostic> readImage(const std::filesystem::path& path,
                                                                 Source source) {
  auto loaded = load(path, source);
  if (auto* e = std::get_if<sg::Diagnostic>(&loaded)) return *e;
  const Loaded& l = std::get<Loaded>(loaded);
  auto volume = ImageVolume::create();
  volume->geometry = l.header.geometry;
  volume->modality = l.header.modality;
  volume->voxels.resize(volume->geometry.voxelCount());
  float* out = volume->voxels.data();
  const std::string_view bytes = l.raw.bytes();
  const bool native = l.header.byteOrderMSB == (std::endian::native == std::endian::big);
  if (l.header.elementType == MetaElementType::Float && native) {
    std::memcpy(out, bytes.data(), bytes.size());  // what HES itself writes: no conversion
    return volume;
  }
  forEachVoxel(l.header, l.raw.bytes(), [out](std::size_t i, auto v) {
    out[i] = static_cast<float>(v);
    return true;
  });
  return volume;
}

std::variant<sg::ref_ptr<LabelVolume>, sg::Diagnostic> readLabel(const std::filesystem::path& path,
                                                                 Source source) {
  auto loaded = load(path, source);
  if (auto* e = std::get_if<sg::Diagnostic>(&loaded)) return *e;
  const Loaded& l = std::get<Loaded>(loaded);
  auto volume = LabelVolume::create();
  volume->geometry = l.header.geometry;
  volume->modality = l.header.modality;
  volume->voxels.resize(volume->geometry.voxelCount());
  std::uint8_t* out = volume->voxels.data();
  std::size_t bad = 0;
  double badValue = 0.0;
  const bool ok = forEachVoxel(l.header, l.raw.bytes(), [&](std::size_t i, auto v) {
    if constexpr (std::is_floating_point_v<decltype(v)>) {
      if (!(v >= 0) || std::trunc(v) != v || !std::isfinite(v)) {
        bad = i;
        badValue = double(v);
        return false;
      }
    }
    out[i] = v != 0 ? 1 : 0;
    return true;
  });
  if (!ok) {
    const std::string what = "is not a mask: voxel " + std::to_string(bad) + " holds " +
                             std::to_string(badValue) + ", not a whole non-negative label value";
    const std::size_t at = bad * elementSize(l.header.elementType);
    if (l.raw.fileOffset >= 0)
      return sg::Diagnostic::atByte(l.raw.file, l.raw.fileOffset + std::int64_t(at), what);
    return sg::Diagnostic::inFile(
        l.raw.file, what + " (byte " + std::to_string(at) + " of the decompressed data)");
  }
  return volume;
}

template <class Read>
auto guarded(const std::filesystem::path& path, Source source, Read&& read)
    -> decltype(read(path, source)) {
  try {
    return read(path, source);
  } catch (const std::exception& e) {
    return sg::Diagnostic::inFile(path.string(), std::string("cannot read: ") + e.what());
  }
}

}  // namespace

std::variant<sg::ref_ptr<ImageVolume>, sg::Diagnostic> readImageVolume(
    const std::filesystem::path& path) {
  return guarded(path, std::nullopt, readImage);
}

std::variant<sg::ref_ptr<LabelVolume>, sg::Diagnostic> readLabelVolume(
    const std::filesystem::path& path) {
  return guarded(path, std::nullopt, readLabel);
}

std::variant<sg::ref_ptr<ImageVolume>, sg::Diagnostic> readImageVolumeFromMemory(
    std::string_view bytes, const std::filesystem::path& path) {
  return guarded(path, bytes, readImage);
}

std::variant<sg::ref_ptr<LabelVolume>, sg::Diagnostic> readLabelVolumeFromMemory(
    std::string_view bytes, const std::filesystem::path& path) {
  return guarded(path, bytes, readLabel);
}

}  // namespace hes::pipeline
