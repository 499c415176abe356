#pragma once
// Validators for numeric options. CLI11's PositiveNumber / NonNegativeNumber let "nan" and hex
// ("0x10" = 16) through and print their bounds as DBL_MAX in 310 digits; these accept plain
// decimal numbers only and say what was expected in words.
#include <CLI/CLI.hpp>

namespace gp::cli {

CLI::Validator positive_number();       // finite, > 0
CLI::Validator non_negative_number();   // finite, >= 0

}   // namespace gp::cli
