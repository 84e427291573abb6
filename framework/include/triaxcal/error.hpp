#pragma once
/// One exception hierarchy, rooted in std::runtime_error. Errors read like compiler errors:
/// `file:line:col: path: message`.
#include <stdexcept>
#include <string>
#include <vector>

#include "triaxcal/abi.hpp"

namespace triaxcal {

/// Where something came from in a source file (1-based line and column; 0 = unknown).
struct TRIAXCAL_API source_location {
    std::string file;
    int line = 0;
    int column = 0;
    std::string str() const;  ///< "file:line:col" (omitting unknown parts)
};

/// One problem found in an input file, with the dotted path of the offending key.
struct TRIAXCAL_API diagnostic {
    source_location where;
    std::string path;     ///< e.g. "mountings[2].alpha_deg"
    std::string message;
    std::string str() const;  ///< "file:line:col: path: message"
};

class TRIAXCAL_API error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// A file was refused; carries every diagnostic found in one pass.
class TRIAXCAL_API validation_error : public error {
public:
    explicit validation_error(std::vector<diagnostic> diagnostics);
    const std::vector<diagnostic>& diagnostics() const noexcept { return diagnostics_; }

private:
    std::vector<diagnostic> diagnostics_;
};

/// A plugin could not be found, loaded, checked or called. The message names the file(s).
class TRIAXCAL_API plugin_error : public error {
public:
    using error::error;
};

/// An instrument failed or reported a fault. `instrument` is the role or id that failed.
class TRIAXCAL_API instrument_error : public error {
public:
    instrument_error(std::string instrument, const std::string& message);
    const std::string& instrument() const noexcept { return instrument_; }

private:
    std::string instrument_;
};

/// The data cannot support the requested analysis (rank-deficient positions, too few records…).
class TRIAXCAL_API analysis_error : public error {
public:
    using error::error;
};

/// The run was stopped by the operator or a signal.
class TRIAXCAL_API aborted : public error {
public:
    using error::error;
};

}  // namespace triaxcal
