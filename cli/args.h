// cli/args.h — the option parser every subcommand uses (declare options, parse, --help).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace toonalgo::cli {

// Thrown for usage mistakes: main prints "error: …" and exits 2.
struct UsageError {
    std::string message;
};

class Args {
public:
    Args(std::string command, std::string synopsis, std::string description);

    // Declares a flag (no value) or an option taking a value. `names` like "-o,--output".
    void flag(const std::string& names, const std::string& help);
    void option(const std::string& names, const std::string& valueName, const std::string& help,
                const std::string& defaultValue = "");
    // Positional arguments: at least `min`, at most `max` (−1: unlimited).
    void positionals(const std::string& name, int min, int max, const std::string& help);

    // Returns false when --help was printed (the caller then exits 0). Throws UsageError.
    bool parse(const std::vector<std::string>& argv);

    bool has(const std::string& name) const;  // flag set or option given
    std::string get(const std::string& name) const;  // value or default (the last one when repeated)
    // The value of an option the command cannot run without; UsageError "missing -o OUT (see … --help)".
    std::string required(const std::string& name) const;
    std::vector<std::string> all(const std::string& name) const;  // every value of a repeated option
    double number(const std::string& name) const;    // parsed, UsageError naming the option if not a number
    int integer(const std::string& name) const;
    // A comma-separated list of integers ≥ minimum ("1,5,9"); UsageError naming the option otherwise.
    std::vector<int> integers(const std::string& name, int minimum) const;
    // The value of an option that must be one of `choices`; UsageError listing them otherwise.
    std::string choice(const std::string& name, const std::vector<std::string>& choices) const;
    const std::vector<std::string>& inputs() const { return positional_; }
    std::string help() const;

private:
    struct Spec {
        std::vector<std::string> names;
        std::string valueName, help, defaultValue;
        bool takesValue = false;
    };
    const Spec* find(const std::string& name) const;
    std::string key(const Spec& s) const { return s.names.back(); }

    std::string command_, synopsis_, description_;
    std::vector<Spec> specs_;
    std::string posName_, posHelp_;
    int posMin_ = 0, posMax_ = 0;
    std::map<std::string, std::vector<std::string>> values_;
    std::vector<std::string> positional_;
};

}  // namespace toonalgo::cli
