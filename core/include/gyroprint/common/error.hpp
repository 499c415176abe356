#pragma once
// Error types of the core. Every rejection of user data is an InputError that names
// where (file, line or dataset) and what was expected, so the CLI and GUI can show it as is.
#include <stdexcept>
#include <string>

namespace gp {

// Bad recording or bad file: the user's data cannot be used as given.
class InputError : public std::runtime_error {
public:
    InputError(std::string where, std::string what)
        : std::runtime_error(where.empty() ? what : where + ": " + what),
          where_(std::move(where)), detail_(std::move(what)) {}
    const std::string& where() const noexcept { return where_; }
    const std::string& detail() const noexcept { return detail_; }

private:
    std::string where_;
    std::string detail_;
};

// libhdf5 (in the helper process) stopped answering on this file. Reading the same file again
// (e.g. as a recording after a failed probe) would only wait as long again: callers pass it on.
class HangError : public InputError {
public:
    using InputError::InputError;
};

// Settings that cannot work together (e.g. a tau list beyond the data length).
class SettingsError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

// Thrown when a CancelToken is triggered; the computation leaves no partial result.
class Cancelled : public std::runtime_error {
public:
    Cancelled() : std::runtime_error("cancelled") {}
};

} // namespace gp
