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
          where_(std::move(where)),
          detail_(std::move(what)) {}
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

// The file does not say something the reader needs, so the caller must give it: the sample
// rate (a text file without a time column and without a rate in its comments) or the unit of a
// time column whose values fit more than one unit. what() is problem() + "; set the sample rate"
// (or "; set the time unit") + ", or " + alternative() when there is one; a caller with its
// own name for the setting (the CLI's --rate, --time-unit) words the middle part itself.
class NeedsOptionError : public InputError {
public:
    enum class Option { SampleRate, TimeUnit };
    NeedsOptionError(std::string where, std::string problem, std::string alternative, Option option,
                     std::string likely = {})
        : InputError(
              std::move(where),
              problem +
                  (option == Option::SampleRate ? "; set the sample rate" : "; set the time unit") +
                  (alternative.empty() ? std::string() : ", or " + alternative)),
          problem_(std::move(problem)),
          alternative_(std::move(alternative)),
          likely_(std::move(likely)),
          option_(option) {}
    const std::string& problem() const noexcept { return problem_; }
    const std::string& alternative() const noexcept { return alternative_; }   // "" = none
    // The value the file suggests, if any (a time unit: "ms"); "" = none.
    const std::string& likely() const noexcept { return likely_; }
    Option option() const noexcept { return option_; }

private:
    std::string problem_;
    std::string alternative_;
    std::string likely_;
    Option option_;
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

}   // namespace gp
