// toonalgo — the command line front end. Dispatches to one subcommand per file (commands.h).
#include "args.h"
#include "commands.h"

#include "toonalgo/core/error.h"
#include "toonalgo/core/limits.h"
#include "toonalgo/version.h"

#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>

namespace toonalgo::cli {

void refuseOverwrite(const std::string& output, const std::vector<std::string>& inputs)
{
    namespace fs = std::filesystem;
    std::error_code ec;
    for (const std::string& in : inputs)
        if (fs::exists(output, ec) && fs::equivalent(output, in, ec))
            throw Error("refusing to overwrite the input " + in + " (choose another output)");
}

// Every command takes `--limit name=value` (repeatable) and TOONALGO_LIMITS: applied here, before any
// reading, and removed from the arguments the command sees.
static Argv takeLimits(const Argv& in)
{
    setLimitsFromEnvironment();
    Argv out;
    for (size_t i = 0; i < in.size(); ++i) {
        if (in[i] == "--limit") {
            if (i + 1 >= in.size()) throw Error("--limit needs name=value (see 'toonalgo --limits')");
            setLimits(in[++i]);
        } else if (in[i].rfind("--limit=", 0) == 0) {
            setLimits(in[i].substr(8));
        } else {
            out.push_back(in[i]);
        }
    }
    return out;
}

}  // namespace toonalgo::cli

static void usage()
{
    std::cout << "usage: toonalgo <command> [options] [--limit name=value …]   (toonalgo <command> --help for details;\n"
                 "       toonalgo --limits lists the limits on input sizes)\n\ncommands:\n";
    for (const auto& c : toonalgo::cli::commands()) std::printf("  %-10s %s\n", c.name, c.summary);
}

int main(int argc, char** argv)
{
    using namespace toonalgo::cli;
    if (argc < 2) {
        usage();
        return 2;
    }
    const std::string name = argv[1];
    if (name == "-h" || name == "--help" || name == "help") {
        usage();
        return 0;
    }
    if (name == "--limits") {  // manuals/reliability.md
        for (const auto& l : toonalgo::limitList()) std::printf("  %-14s %14lld  %s\n", l.name.c_str(), static_cast<long long>(l.value), l.what.c_str());
        return 0;
    }
    if (name == "--version") {
        std::cout << "toonalgo " << TOONALGO_VERSION_STRING << "\n";
        return 0;
    }
    Argv args;
    try {
        args = takeLimits(Argv(argv + 2, argv + argc));
    } catch (const toonalgo::Error& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 2;
    }
    for (const auto& c : commands()) {
        if (name != c.name) continue;
        try {
            return c.run(args);
        } catch (const UsageError& e) {
            std::cerr << "error: " << e.message << "\n";
            return 2;
        } catch (const toonalgo::Error& e) {
            std::cerr << "error: " << e.what() << "\n";
            return 1;
        } catch (const std::bad_alloc&) {
            std::cerr << "error: out of memory\n";
            return 1;
        } catch (const std::exception& e) {
            std::cerr << "error: internal error: " << e.what() << "\n";
            return 3;
        }
    }
    std::cerr << "error: unknown command '" << name << "' (see 'toonalgo --help')\n";
    return 2;
}
