// Status and Result<T>: the one error type at every module boundary.
//
// A Status is OK or carries a code and a message for a person to read. Messages name
// the thing that failed and what is wrong with it ("a01_s01_e01_sdepth.mat: truncated:
// element of 118023 bytes, file ends after 3000"). Foreign errors (errno, OpenNI2,
// SQLite, matio) are translated into a Status in exactly one place each.
// Nothing in the per-frame path throws; bugs are asserts.
//
// Thread-safety: values; safe to copy between threads.
#pragma once

#include <cassert>
#include <string>
#include <utility>
#include <variant>

namespace depthcap {

enum class StatusCode {
  kOk = 0,
  kInvalidArgument,  // the caller's input is unacceptable (a bad option, a bad value)
  kNotFound,         // a file, device, key or motion that does not exist
  kCorruption,       // data that exists but is malformed (truncated, wrong type, bad hash)
  kIOError,          // the OS or a device failed (read, write, socket, USB)
  kNotSupported,     // valid but not handled (a format version, a pixel format)
  kBusy,             // temporarily unavailable (a locked database, a device in use)
};

// Short lower-case name of a code ("corruption"), for messages and logs.
const char* StatusCodeName(StatusCode code);

class Status {
 public:
  Status() = default;  // OK
  static Status Ok() { return Status(); }
  static Status InvalidArgument(std::string msg) { return {StatusCode::kInvalidArgument, std::move(msg)}; }
  static Status NotFound(std::string msg) { return {StatusCode::kNotFound, std::move(msg)}; }
  static Status Corruption(std::string msg) { return {StatusCode::kCorruption, std::move(msg)}; }
  static Status IOError(std::string msg) { return {StatusCode::kIOError, std::move(msg)}; }
  static Status NotSupported(std::string msg) { return {StatusCode::kNotSupported, std::move(msg)}; }
  static Status Busy(std::string msg) { return {StatusCode::kBusy, std::move(msg)}; }

  bool ok() const { return code_ == StatusCode::kOk; }
  StatusCode code() const { return code_; }
  const std::string& message() const { return message_; }

  // "corruption: <message>", or "ok".
  std::string ToString() const;

  // The same code with "<prefix>: " put before the message, for adding context
  // (usually the file name) as an error travels up.
  Status WithContext(const std::string& prefix) const;

 private:
  Status(StatusCode code, std::string msg) : code_(code), message_(std::move(msg)) {}
  StatusCode code_ = StatusCode::kOk;
  std::string message_;
};

// A value or the Status that explains why there is none.
// REQUIRES: a Result is never built from an OK Status.
template <typename T>
class Result {
 public:
  Result(T value) : v_(std::move(value)) {}        // NOLINT: implicit by design
  Result(Status status) : v_(std::move(status)) {  // NOLINT: implicit by design
    assert(!std::get<Status>(v_).ok());
  }

  bool ok() const { return std::holds_alternative<T>(v_); }
  // OK when a value is present.
  Status status() const { return ok() ? Status::Ok() : std::get<Status>(v_); }

  // REQUIRES: ok().
  T& value() & {
    assert(ok());
    return std::get<T>(v_);
  }
  const T& value() const& {
    assert(ok());
    return std::get<T>(v_);
  }
  T&& value() && {
    assert(ok());
    return std::get<T>(std::move(v_));
  }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }

 private:
  std::variant<T, Status> v_;
};

}  // namespace depthcap

// Returns early from the enclosing function when `expr` (a Status) is not OK.
#define DEPTHCAP_RETURN_IF_ERROR(expr)                   \
  do {                                                   \
    ::depthcap::Status depthcap_status_ = (expr);        \
    if (!depthcap_status_.ok()) return depthcap_status_; \
  } while (0)
