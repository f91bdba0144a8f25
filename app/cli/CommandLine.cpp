// SPDX-License-Identifier: Apache-2.0
#include "CommandLine.h"

#include "method/NumberText.h"

#include <cerrno>
#include <clocale>
#include <charconv>
#include <limits>
#include <system_error>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace snapid::cli {

CommandLine::CommandLine(std::string command, std::string synopsis, std::string description,
                         std::vector<std::string> positionals, std::vector<OptionSpec> options)
    : _command(std::move(command)), _synopsis(std::move(synopsis)),
      _description(std::move(description)), _positionals(std::move(positionals)),
      _options(std::move(options)) {
    _options.push_back({"help", "", "show this help and exit"});
}

const OptionSpec* CommandLine::find(const std::string& name) const {
    for (const auto& o : _options)
        if (o.name == name) return &o;
    return nullptr;
}

bool CommandLine::parse(int argc, char** argv, int first) {
    for (int i = first; i < argc; ++i) {
        std::string arg = argv[i];
        if (arg.size() > 2 && arg.rfind("--", 0) == 0) {
            std::string name = arg.substr(2);
            std::optional<std::string> inlineValue;
            if (auto eq = name.find('='); eq != std::string::npos) {
                inlineValue = name.substr(eq + 1);
                name = name.substr(0, eq);
            }
            const OptionSpec* spec = find(name);
            if (!spec) throw UsageError("unknown option --" + name + " (see 'snapid " + _command + " --help')");
            if (name == "help") return false;
            if (spec->valueName.empty()) {
                if (inlineValue) throw UsageError("option --" + name + " takes no value");
                _values[name] = "1";
            } else if (inlineValue) {
                _values[name] = *inlineValue;
            } else {
                if (i + 1 >= argc) throw UsageError("option --" + name + " needs a value " + spec->valueName);
                _values[name] = argv[++i];
            }
        } else if (arg == "-h") {
            return false;
        } else if (arg.size() > 1 && arg[0] == '-' && !(std::isdigit(static_cast<unsigned char>(arg[1])) || arg[1] == '.')) {
            // Short options: only -o (output) is offered, as an alias where a command has --output.
            if (arg == "-o" && find("output")) {
                if (i + 1 >= argc) throw UsageError("option -o needs a value");
                _values["output"] = argv[++i];
            } else {
                throw UsageError("unknown option " + arg + " (see 'snapid " + _command + " --help')");
            }
        } else {
            _positionalValues.push_back(arg);
        }
    }
    size_t required = 0;
    for (const auto& p : _positionals)
        if (p.front() != '[') ++required;
    if (_positionalValues.size() < required || _positionalValues.size() > _positionals.size()) {
        std::string names;
        for (const auto& p : _positionals) names += (names.empty() ? "" : " ") + p;
        throw UsageError("'snapid " + _command + "' takes " + (names.empty() ? "no arguments" : names) +
                         ", got " + std::to_string(_positionalValues.size()) + " argument(s)");
    }
    return true;
}

bool CommandLine::has(const std::string& name) const { return _values.count(name) != 0; }

std::string CommandLine::value(const std::string& name, const std::string& fallback) const {
    auto it = _values.find(name);
    return it == _values.end() ? fallback : it->second;
}

std::optional<std::string> CommandLine::optionalValue(const std::string& name) const {
    auto it = _values.find(name);
    if (it == _values.end()) return std::nullopt;
    return it->second;
}

void keepCNumericLocale() { std::setlocale(LC_NUMERIC, "C"); }

double parseNumber(const std::string& text, const std::string& option) {
    const auto v = parseNumberText(text); // '.' whatever the locale a QCoreApplication set
    if (!v) throw UsageError("option --" + option + ": '" + text + "' is not a number");
    return *v;
}

double CommandLine::number(const std::string& name, double fallback) const {
    auto v = optionalNumber(name);
    return v ? *v : fallback;
}

std::optional<double> CommandLine::optionalNumber(const std::string& name) const {
    auto it = _values.find(name);
    if (it == _values.end()) return std::nullopt;
    return parseNumber(it->second, name);
}

int CommandLine::integer(const std::string& name, int fallback) const {
    auto it = _values.find(name);
    if (it == _values.end()) return fallback;
    const double v = parseNumber(it->second, name);
    if (v != std::floor(v) || std::abs(v) > 1e9)
        throw UsageError("option --" + name + ": '" + it->second + "' is not a whole number");
    return static_cast<int>(v);
}

std::uint64_t CommandLine::unsignedInteger(const std::string& name, std::uint64_t fallback) const {
    auto it = _values.find(name);
    if (it == _values.end()) return fallback;
    const std::string& text = it->second;
    std::uint64_t v = 0;
    const char* last = text.data() + text.size();
    const auto [end, error] = std::from_chars(text.data(), last, v);
    // from_chars takes no sign, so "-1" and "+1" fail here instead of wrapping around.
    if (text.empty() || error != std::errc() || end != last)
        throw UsageError("option --" + name + ": '" + text + "' is not a whole number in 0.." +
                         std::to_string(std::numeric_limits<std::uint64_t>::max()));
    return v;
}

std::string CommandLine::help() const {
    std::ostringstream out;
    out << "Usage: snapid " << _command << (_synopsis.empty() ? "" : " " + _synopsis) << "\n\n"
        << _description << "\n\nOptions:\n";
    for (const auto& o : _options) {
        std::string left = "  --" + o.name + (o.valueName.empty() ? "" : " " + o.valueName);
        if (o.name == "output") left = "  -o, --output " + o.valueName;
        out << left;
        if (left.size() < 30) out << std::string(30 - left.size(), ' ');
        else out << "\n" << std::string(30, ' ');
        out << o.help << "\n";
    }
    return out.str();
}

} // namespace snapid::cli
