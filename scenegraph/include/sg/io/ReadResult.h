#pragma once

#include <string>
#include <utility>
#include <vector>

#include "sg/core/ref_ptr.h"
#include "sg/io/Diagnostic.h"

namespace sg {

class Node;
class Image;

// NotHandled means "this plugin does not do that" and lets the registry try another; an Error is
// final and is never turned into NotHandled.
enum class ReadStatus { Loaded, NotHandled, NotFound, Error };

template <class T>
class ReadResult {
 public:
  static ReadResult loaded(ref_ptr<T> object, std::vector<Diagnostic> warnings = {}) {
    ReadResult r(ReadStatus::Loaded);
    r.object_ = std::move(object);
    r.warnings = std::move(warnings);
    return r;
  }
  static ReadResult notHandled(Diagnostic why) {
    ReadResult r(ReadStatus::NotHandled);
    r.error_ = std::move(why);
    return r;
  }
  static ReadResult notFound(std::string file) {
    ReadResult r(ReadStatus::NotFound);
    r.error_ = Diagnostic::inFile(std::move(file), "no such file");
    return r;
  }
  static ReadResult failure(Diagnostic error, std::vector<Diagnostic> warnings = {}) {
    ReadResult r(ReadStatus::Error);
    r.error_ = std::move(error);
    r.warnings = std::move(warnings);
    return r;
  }

  ReadStatus status() const { return status_; }
  bool ok() const { return status_ == ReadStatus::Loaded; }
  const ref_ptr<T>& object() const { return object_; }
  const Diagnostic& error() const { return error_; }
  std::string message() const { return error_.format(); }

  std::vector<Diagnostic> warnings;

 private:
  explicit ReadResult(ReadStatus status) : status_(status) {}
  ReadStatus status_;
  ref_ptr<T> object_;
  Diagnostic error_;
};

using NodeResult = ReadResult<Node>;
using ImageResult = ReadResult<Image>;

enum class WriteStatus { Written, NotHandled, Error };

class WriteResult {
 public:
  static WriteResult written() { return WriteResult(WriteStatus::Written, {}); }
  static WriteResult notHandled(Diagnostic why) {
    return WriteResult(WriteStatus::NotHandled, std::move(why));
  }
  static WriteResult failure(Diagnostic error) {
    return WriteResult(WriteStatus::Error, std::move(error));
  }

  WriteStatus status() const { return status_; }
  bool ok() const { return status_ == WriteStatus::Written; }
  const Diagnostic& error() const { return error_; }
  std::string message() const { return error_.format(); }

  std::vector<Diagnostic> warnings;

 private:
  WriteResult(WriteStatus status, Diagnostic error) : status_(status), error_(std::move(error)) {}
  WriteStatus status_;
  Diagnostic error_;
};

const char* toString(ReadStatus status);

}  // namespace sg
