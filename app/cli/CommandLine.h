// SPDX-License-Identifier: Apache-2.0
// Command-line options of one snapid command: parsing, typed values and the generated --help.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace snapid::cli {

/// Bad usage: exit status 2 with one line on stderr.
class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct OptionSpec {
    std::string name;      ///< without dashes: "t-span"
    std::string valueName; ///< "S"; empty for a flag
    std::string help;
};

class CommandLine {
public:
    CommandLine(std::string command, std::string synopsis, std::string description,
                std::vector<std::string> positionals, std::vector<OptionSpec> options);

    /// Parses argv[first..argc). Throws UsageError for an unknown option, a missing value or a
    /// wrong number of positional arguments. Returns false when --help was given.
    bool parse(int argc, char** argv, int first);

    bool has(const std::string& name) const;
    std::string value(const std::string& name, const std::string& fallback = "") const;
    std::optional<std::string> optionalValue(const std::string& name) const;
    double number(const std::string& name, double fallback) const;
    std::optional<double> optionalNumber(const std::string& name) const;
    int integer(const std::string& name, int fallback) const;
    /// A whole number in 0..2^64-1 written in decimal digits (seeds: a model stores 64 bits);
    /// throws UsageError naming the option and the range otherwise.
    std::uint64_t unsignedInteger(const std::string& name, std::uint64_t fallback) const;
    const std::string& positional(size_t i) const { return _positionalValues.at(i); }
    size_t positionalCount() const { return _positionalValues.size(); }

    std::string help() const;
    const std::string& command() const { return _command; }

private:
    const OptionSpec* find(const std::string& name) const;
    std::string _command;
    std::string _synopsis;
    std::string _description;
    std::vector<std::string> _positionals;
    std::vector<OptionSpec> _options;
    std::map<std::string, std::string> _values;
    std::vector<std::string> _positionalValues;
};

/// Call right after constructing a Q(Core|Gui)Application, which sets the user's locale (a
/// comma-decimal one turns printf's "1.83" into "1,83"): the command's output keeps '.' (the
/// POSIX advice of Qt's QCoreApplication documentation).
void keepCNumericLocale();

/// Parses a number; throws UsageError naming the option when it is not a finite number.
double parseNumber(const std::string& text, const std::string& option);

} // namespace snapid::cli
