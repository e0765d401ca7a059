// Error values and Result<T>: how every expected failure in dancecut is reported.
//
// The library does not throw across its API. A function that can fail for reasons outside the
// program (a bad file, a bad parameter) returns result<T>; a broken internal invariant is an
// assert. An error carries where it happened (file, 1-based line and column, 0 when unknown),
// what kind of failure it is, and a message that says what was found and what was expected.
#pragma once

#include <cassert>
#include <string>
#include <utility>
#include <variant>

namespace dancecut {

// What kind of failure an error is. The CLI maps `internal` and `runtime` to exit status 1, every
// other code to 2 (the user's input).
enum class error_code {
  io,        // a file could not be opened, read or written
  syntax,    // text that does not follow its format
  value,     // a well-formed value that is not allowed (NaN, frame time <= 0, ...)
  range,     // an index or a time outside what exists
  missing,   // something required is absent (a body role, a frame, a tempo)
  usage,     // a bad combination of options or parameters
  internal,  // a bug in dancecut
  runtime,   // the system failed an operation the input did not cause (disk full, I/O error)
};

struct error {
  error_code code = error_code::internal;
  std::string file;  // input the error is about; empty when not about a file
  int line = 0;      // 1-based; 0 when not known
  int column = 0;    // 1-based; 0 when not known
  std::string message;

  // "file:line:column: message", leaving out the parts that are unknown.
  std::string describe() const;
};

// Builds an error without a location.
error make_error(error_code code, std::string message);

// `e` about input `file`: its file set to `file` unless it already names one (an error from a
// nested read keeps the file it was about).
error with_file(error e, std::string file);

// A value or an error. Test it with `if (r)` or `r.ok()`, then use `*r`, `r->` or `r.value()`;
// use `r.error()` when it failed. Accessing the wrong alternative is an assert.
template <class T>
class [[nodiscard]] result {
 public:
  result(T value) : v_(std::in_place_index<0>, std::move(value)) {}
  result(dancecut::error e) : v_(std::in_place_index<1>, std::move(e)) {}

  bool ok() const noexcept { return v_.index() == 0; }
  explicit operator bool() const noexcept { return ok(); }

  T& value() & { assert(ok()); return std::get<0>(v_); }
  const T& value() const& { assert(ok()); return std::get<0>(v_); }
  T&& value() && { assert(ok()); return std::get<0>(std::move(v_)); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }
  T&& operator*() && { return std::move(*this).value(); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }

  const dancecut::error& error() const& { assert(!ok()); return std::get<1>(v_); }
  dancecut::error&& take_error() && { assert(!ok()); return std::get<1>(std::move(v_)); }

 private:
  std::variant<T, dancecut::error> v_;
};

// result of an operation with no value.
using status = result<std::monostate>;
inline status ok_status() { return std::monostate{}; }

}  // namespace dancecut
