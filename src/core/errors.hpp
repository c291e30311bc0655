#pragma once
// Error types that carry where a problem was found, so a user can fix the input.
#include <stdexcept>
#include <string>

namespace seakeep {

/// Where in an input file something was found. Line and column are 1-based; 0 means unknown.
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
  std::string field;  ///< key path ("loading.mass_kg") or column name; empty if none applies
};

/// Bad input: a file that cannot be read, a malformed line, an unknown key, an
/// unphysical value. The program exits with code 2 and writes no output files.
class InputError : public std::runtime_error {
 public:
  InputError(SourceLocation where, const std::string& message);
  const SourceLocation& where() const { return where_; }
  const std::string& detail() const { return detail_; }

 private:
  SourceLocation where_;
  std::string detail_;
};

/// A geometric operation that cannot produce a valid result (a waterline below the keel
/// everywhere, a mesh that clips to nothing). Exit code 4.
class GeometryError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// An iteration that did not meet its tolerance. Exit code 3.
class ConvergenceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A problem too large for the machine (its dense systems would not fit in the free
/// memory). Found before the work starts. Exit code 5.
class ResourceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace seakeep
