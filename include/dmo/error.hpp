#pragma once
// Errors raised by the library: every message names where the problem is
// (file and line, or element/vertex index) and what it is.
#include <stdexcept>
#include <string>

namespace dmo {

/// Malformed or unsupported input (bad file, NaN coordinates, empty mesh, ...).
class InputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// Invalid options passed to the library or CLI.
class OptionError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// Failure to write an output file (permissions, disk full, ...).
class OutputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace dmo
