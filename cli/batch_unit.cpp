// One unit: its files in the work folder, its done-record (what "finished" means, manuals/batch.md) and
// the runner that both back ends call.
#include "batch_unit.h"

#include "json_file.h"

#include "toonalgo/core/atomic_file.h"
#include "toonalgo/core/error.h"
#include "toonalgo/version.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

extern char** environ;

namespace fs = std::filesystem;

namespace toonalgo::cli::batch {
namespace {

uint64_t fnv1a(std::string_view bytes, uint64_t h = 1469598103934665603ull)
{
    for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
    return h;
}

std::string hex(uint64_t v, int digits)
{
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
    return std::string(buf + 16 - digits);
}

int64_t mtimeNs(const fs::path& p)
{
    std::error_code ec;
    return static_cast<int64_t>(fs::last_write_time(p, ec).time_since_epoch().count());
}

// {path, size, mtime, hash}: a file by its bytes, a folder by its files' names and bytes (sorted).
nlohmann::json fingerprint(const std::string& folder, const std::string& rel, bool withHash)
{
    const fs::path p = fs::path(folder) / rel;
    std::error_code ec;
    nlohmann::json f = {{"path", rel}};
    if (fs::is_directory(p, ec)) {
        std::vector<fs::path> files;
        for (const auto& e : fs::recursive_directory_iterator(p, ec))
            if (e.is_regular_file()) files.push_back(e.path());
        std::sort(files.begin(), files.end());
        uint64_t h = fnv1a("folder"), size = 0;
        int64_t newest = 0;
        for (const fs::path& x : files) {
            h = fnv1a(fs::relative(x, p).generic_string(), h);
            size += fs::file_size(x, ec);
            newest = std::max(newest, mtimeNs(x));
            if (withHash) h = fnv1a(readFile(x.string()), h);
        }
        f["size"] = size;
        f["mtime"] = newest;
        f["files"] = files.size();
        if (withHash) f["hash"] = hex(h, 16);
        return f;
    }
    if (!fs::exists(p, ec)) return f;
    f["size"] = fs::file_size(p, ec);
    f["mtime"] = mtimeNs(p);
    if (withHash) f["hash"] = hex(fnv1a(readFile(p.string())), 16);
    return f;
}

double now()
{
    return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

std::string hostName()
{
    char h[256] = {};
    ::gethostname(h, sizeof h - 1);
    return h;
}

// The last "error: …" line of a log (or its last line): what a failed unit says.
std::string lastError(const std::string& log)
{
    std::ifstream in(log);
    std::string line, last, error;
    while (std::getline(in, line)) {
        const size_t cr = line.rfind('\r');  // a progress bar's redraws
        if (cr != std::string::npos) line = line.substr(cr + 1);
        if (line.find_first_not_of(" \t") == std::string::npos) continue;
        last = line;
        if (line.rfind("error:", 0) == 0) error = line;
    }
    return error.empty() ? last : error;
}

void writeJson(const std::string& path, const nlohmann::json& j)
{
    std::error_code ec;
    fs::create_directories(fs::path(path).parent_path(), ec);
    writeFileAtomically(path, j.dump(1) + "\n");
}

// Moves the staged output over the final one: a file by rename, a folder by two renames.
void moveIntoPlace(const fs::path& staged, const fs::path& final)
{
    std::error_code ec;
    if (!fs::is_directory(staged)) {
        fs::rename(staged, final);
        return;
    }
    const fs::path old = final.string() + ".toonalgo-old";
    fs::remove_all(old, ec);
    if (fs::exists(final)) fs::rename(final, old);
    fs::rename(staged, final);
    fs::remove_all(old, ec);
}

}  // namespace

std::string unitKey(const Unit& unit)
{
    uint64_t h = fnv1a("unit");
    for (const std::string& a : unit.argv) h = fnv1a(a + '\0', h);
    std::string base = unit.output.empty() ? unit.argv[0] : fs::path(unit.output).filename().string();
    for (char& c : base)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_')) c = '_';
    return base + "-" + hex(h, 8);
}

std::string WorkFolder::unitFile(const Plan& plan, UnitId id) const
{
    return root + "/units/" + plan.stages[id.stage].name + "/" + std::to_string(id.index) + ".json";
}
std::string WorkFolder::record(const Plan& plan, UnitId id) const
{
    return root + "/records/" + plan.stages[id.stage].name + "/" + unitKey(plan.stages[id.stage].units[id.index]) + ".json";
}
std::string WorkFolder::log(const Plan& plan, UnitId id) const
{
    return root + "/logs/" + plan.stages[id.stage].name + "/" + unitKey(plan.stages[id.stage].units[id.index]) + ".log";
}

void writeUnitFile(const Plan& plan, const WorkFolder& work, UnitId id)
{
    const Unit& u = plan.stages[id.stage].units[id.index];
    nlohmann::json deps = nlohmann::json::array();
    for (const UnitId& d : u.deps) deps.push_back({{"unit", unitName(plan, d)}, {"record", work.record(plan, d)}});
    writeJson(work.unitFile(plan, id), {{"unit", unitName(plan, id)},
                                        {"folder", plan.folder},
                                        {"argv", u.argv},
                                        {"output_arg", u.outputArg},
                                        {"output", u.output},
                                        {"inputs", u.inputs},
                                        {"deps", deps},
                                        {"record", work.record(plan, id)},
                                        {"log", work.log(plan, id)}});
}

nlohmann::json finishedRecord(const Plan& plan, const WorkFolder& work, UnitId id)
{
    const Unit& u = plan.stages[id.stage].units[id.index];
    const std::string path = work.record(plan, id);
    std::error_code ec;
    const nlohmann::json r = readRecord(path);  // missing or damaged: run the unit again
    if (!r.is_object() || r.value("status", "") != "done" || r.value("command", nlohmann::json()) != nlohmann::json(u.argv) ||
        r.value("toonalgo", "") != TOONALGO_VERSION_STRING)
        return nullptr;
    if (!u.output.empty() && !fs::exists(fs::path(plan.folder) / u.output, ec)) return nullptr;
    const nlohmann::json& was = r["inputs"];
    if (!was.is_array() || was.size() != u.inputs.size()) return nullptr;
    for (size_t i = 0; i < u.inputs.size(); ++i) {
        const nlohmann::json quick = fingerprint(plan.folder, u.inputs[i], false);
        if (!quick.contains("size")) return nullptr;
        if (quick["size"] == was[i].value("size", nlohmann::json()) && quick["mtime"] == was[i].value("mtime", nlohmann::json()))
            continue;  // same size and time: taken as unchanged without reading it
        if (fingerprint(plan.folder, u.inputs[i], true)["hash"] != was[i].value("hash", nlohmann::json())) return nullptr;
    }
    return r;
}

void writeBlockedRecord(const Plan& plan, const WorkFolder& work, UnitId id, const std::string& why)
{
    const Unit& u = plan.stages[id.stage].units[id.index];
    writeJson(work.record(plan, id), {{"unit", unitName(plan, id)}, {"status", "blocked"}, {"command", u.argv},
                                      {"command_line", commandLine(u)}, {"error", why}, {"toonalgo", TOONALGO_VERSION_STRING}});
}

nlohmann::json readRecord(const std::string& path)
{
    std::error_code ec;
    if (!fs::exists(path, ec)) return nullptr;
    try {
        return readJsonDocument(path);
    } catch (const Error&) {
        return nullptr;
    }
}

int spawnToonalgo(const std::string& exe, const std::vector<std::string>& args, const std::string& output, bool bothStreams,
                  const std::string& folder)
{
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, output.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (bothStreams) posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
    if (!folder.empty()) posix_spawn_file_actions_addchdir_np(&actions, folder.c_str());
    std::vector<std::string> full = {"toonalgo"};
    full.insert(full.end(), args.begin(), args.end());
    std::vector<char*> cargv;
    for (std::string& a : full) cargv.push_back(a.data());
    cargv.push_back(nullptr);
    pid_t pid = 0;
    const int rc = posix_spawn(&pid, exe.c_str(), &actions, nullptr, cargv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    return rc == 0 ? pid : -1;
}

std::string selfExecutable()
{
    std::error_code ec;
    const fs::path p = fs::read_symlink("/proc/self/exe", ec);
    if (ec) throw Error("cannot find the toonalgo executable (/proc/self/exe): " + ec.message());
    return p.string();
}

int runUnitFile(const std::string& unitFile, const std::string& toonalgoExe)
{
    const nlohmann::json uf = readJsonDocument(unitFile);
    const std::string folder = uf.at("folder"), record = uf.at("record"), log = uf.at("log"), output = uf.at("output");
    Unit u;
    u.argv = uf.at("argv").get<std::vector<std::string>>();
    u.inputs = uf.at("inputs").get<std::vector<std::string>>();
    u.output = output;
    nlohmann::json r = {{"unit", uf.at("unit")}, {"command", u.argv}, {"command_line", commandLine(u)},
                        {"toonalgo", TOONALGO_VERSION_STRING}, {"host", hostName()}, {"log", log}};
    for (const auto& d : uf.at("deps")) {
        const nlohmann::json dr = readRecord(d.at("record"));
        if (!dr.is_object() || dr.value("status", "") != "done") {
            r["status"] = "blocked";
            r["error"] = "blocked: " + d.at("unit").get<std::string>() + " is not done";
            writeJson(record, r);
            return 1;
        }
    }
    r["inputs"] = nlohmann::json::array();
    for (const std::string& in : u.inputs) r["inputs"].push_back(fingerprint(folder, in, true));

    // Stage the output next to its final place (same file system: the move is a rename).
    std::vector<std::string> argv = u.argv;
    const int outArg = uf.at("output_arg");
    std::error_code ec;
    fs::path staging, finalOut;
    if (outArg >= 0) {
        finalOut = fs::path(folder) / output;
        staging = finalOut.parent_path() / (".toonalgo-tmp-" + unitKey(u));
        fs::remove_all(staging, ec);
        fs::create_directories(staging, ec);
        if (ec) throw Error("cannot create " + staging.string() + ": " + ec.message());
        argv[outArg] = fs::relative(staging / finalOut.filename(), folder).string();
    }
    fs::create_directories(fs::path(log).parent_path(), ec);

    const double started = now();
    const pid_t pid = spawnToonalgo(toonalgoExe, argv, log, true, folder);
    const int spawned = pid > 0 ? 0 : 1;
    int status = 0;
    rusage ru{};
    if (spawned == 0) ::wait4(pid, &status, 0, &ru);  // the command's own CPU time
    const double finished = now();
    const int exitCode = spawned != 0 ? 127 : WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    r["started"] = started;
    r["finished"] = finished;
    r["seconds"] = finished - started;
    r["cpu_seconds"] = ru.ru_utime.tv_sec + ru.ru_stime.tv_sec + 1e-6 * (ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
    r["exit_code"] = exitCode;
    std::string error;
    if (spawned != 0) error = "cannot start " + toonalgoExe;
    else if (exitCode != 0) error = lastError(log);
    if (error.empty() && outArg >= 0) {
        const fs::path staged = staging / finalOut.filename();
        if (!fs::exists(staged, ec)) error = "the command exited 0 but wrote no " + output;
        else {
            try {
                moveIntoPlace(staged, finalOut);
            } catch (const std::exception& e) {
                error = std::string("cannot move the output into place: ") + e.what();
            }
        }
    }
    if (outArg >= 0) fs::remove_all(staging, ec);
    if (!error.empty()) {
        if (exitCode != 0) error += " (exit " + std::to_string(exitCode) + ")";
        r["status"] = "failed";
        r["error"] = error;
    } else {
        r["status"] = "done";
        if (outArg >= 0) r["output"] = fingerprint(folder, output, false);
    }
    writeJson(record, r);
    return r["status"] == "done" ? 0 : 1;
}

}  // namespace toonalgo::cli::batch
