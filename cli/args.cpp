#include "args.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <sstream>

namespace toonalgo::cli {

Args::Args(std::string command, std::string synopsis, std::string description)
    : command_(std::move(command)), synopsis_(std::move(synopsis)), description_(std::move(description))
{
    flag("-h,--help", "show this help and exit");
}

static std::vector<std::string> splitNames(const std::string& names)
{
    std::vector<std::string> out;
    std::stringstream ss(names);
    std::string n;
    while (std::getline(ss, n, ',')) out.push_back(n);
    return out;
}

void Args::flag(const std::string& names, const std::string& help) { specs_.push_back({splitNames(names), "", help, "", false}); }

void Args::option(const std::string& names, const std::string& valueName, const std::string& help, const std::string& def)
{
    specs_.push_back({splitNames(names), valueName, help, def, true});
}

void Args::positionals(const std::string& name, int min, int max, const std::string& help)
{
    posName_ = name;
    posMin_ = min;
    posMax_ = max;
    posHelp_ = help;
}

const Args::Spec* Args::find(const std::string& name) const
{
    for (const Spec& s : specs_)
        for (const std::string& n : s.names)
            if (n == name) return &s;
    return nullptr;
}

bool Args::parse(const std::vector<std::string>& argv)
{
    const std::string seeHelp = " (see 'toonalgo " + command_ + " --help')";
    for (size_t i = 0; i < argv.size(); ++i) {
        std::string a = argv[i];
        if (a.size() > 1 && a[0] == '-' && !(std::isdigit(static_cast<unsigned char>(a[1])) || a[1] == '.')) {
            std::string value;
            bool inlineValue = false;
            const size_t eq = a.find('=');
            if (a.rfind("--", 0) == 0 && eq != std::string::npos) {
                value = a.substr(eq + 1);
                a = a.substr(0, eq);
                inlineValue = true;
            }
            const Spec* s = find(a);
            if (!s) throw UsageError{"unknown option " + a + seeHelp};
            if (key(*s) == "--help") {
                std::cout << help();
                return false;
            }
            if (s->takesValue) {
                if (!inlineValue) {
                    if (i + 1 >= argv.size()) throw UsageError{"option " + a + " needs a value" + seeHelp};
                    value = argv[++i];
                }
                values_[key(*s)].push_back(value);
            } else {
                if (inlineValue) throw UsageError{"option " + a + " takes no value" + seeHelp};
                values_[key(*s)].push_back("1");
            }
        } else {
            positional_.push_back(a);
        }
    }
    if (static_cast<int>(positional_.size()) < posMin_)
        throw UsageError{"missing " + posName_ + seeHelp};
    if (posMax_ >= 0 && static_cast<int>(positional_.size()) > posMax_)
        throw UsageError{"too many arguments: '" + positional_[posMax_] + "'" + seeHelp};
    return true;
}

bool Args::has(const std::string& name) const
{
    const Spec* s = find(name);
    return s && values_.count(key(*s));
}

std::string Args::get(const std::string& name) const
{
    const Spec* s = find(name);
    if (!s) return "";
    auto it = values_.find(key(*s));
    return it == values_.end() ? s->defaultValue : it->second.back();
}

std::string Args::required(const std::string& name) const
{
    const Spec* s = find(name);
    if (s && !has(name))
        throw UsageError{"missing " + s->names.front() + " " + s->valueName + " (see 'toonalgo " + command_ + " --help')"};
    return get(name);
}

std::vector<std::string> Args::all(const std::string& name) const
{
    const Spec* s = find(name);
    if (!s) return {};
    auto it = values_.find(key(*s));
    return it == values_.end() ? std::vector<std::string>{} : it->second;
}

double Args::number(const std::string& name) const
{
    const std::string v = get(name);
    char* end = nullptr;
    const double x = std::strtod(v.c_str(), &end);
    if (v.empty() || *end != 0 || !std::isfinite(x)) throw UsageError{name + " expects a number, got '" + v + "'"};
    return x;
}

int Args::integer(const std::string& name) const
{
    const std::string v = get(name);
    char* end = nullptr;
    const long x = std::strtol(v.c_str(), &end, 10);
    if (v.empty() || *end != 0) throw UsageError{name + " expects an integer, got '" + v + "'"};
    return static_cast<int>(x);
}

std::vector<int> Args::integers(const std::string& name, int minimum) const
{
    std::vector<int> out;
    std::stringstream ss(get(name));
    std::string item;
    while (std::getline(ss, item, ',')) {
        char* end = nullptr;
        const long k = std::strtol(item.c_str(), &end, 10);
        if (item.empty() || *end || k < minimum) throw UsageError{name + " expects numbers ≥ " + std::to_string(minimum) + ", got '" + item + "'"};
        out.push_back(static_cast<int>(k));
    }
    return out;
}

std::string Args::choice(const std::string& name, const std::vector<std::string>& choices) const
{
    const std::string v = get(name);
    if (std::find(choices.begin(), choices.end(), v) != choices.end()) return v;
    std::string list;
    for (const std::string& c : choices) list += (list.empty() ? "" : ", ") + c;
    throw UsageError{name + " must be one of " + list + ", not '" + v + "'"};
}

std::string Args::help() const
{
    std::ostringstream out;
    out << "usage: toonalgo " << command_ << " " << synopsis_ << "\n\n" << description_ << "\n\n";
    if (!posName_.empty()) out << "  " << posName_ << "\n      " << posHelp_ << "\n";
    for (const Spec& s : specs_) {
        std::string names;
        for (const std::string& n : s.names) names += (names.empty() ? "" : ", ") + n;
        if (s.takesValue) names += " " + s.valueName;
        out << "  " << names << "\n      " << s.help;
        if (!s.defaultValue.empty()) out << " (default: " << s.defaultValue << ")";
        out << "\n";
    }
    return out.str();
}

}  // namespace toonalgo::cli
