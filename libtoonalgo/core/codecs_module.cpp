#include "codecs_module.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <vector>

#ifndef TOONALGO_CODECS_MODULE_NAME
#define TOONALGO_CODECS_MODULE_NAME "libtoonalgo_opencv_codecs.so"
#endif
#ifndef TOONALGO_INSTALL_MODULE_DIR
#define TOONALGO_INSTALL_MODULE_DIR ""
#endif

namespace toonalgo {
namespace {

std::vector<std::string> candidatePaths()
{
    std::vector<std::string> paths;
    if (const char* forced = std::getenv("TOONALGO_CODECS_MODULE"); forced && *forced) {
        paths.emplace_back(forced);
        return paths;  // an explicit choice is the only one
    }
    // The object that holds this code: a module's own file, or the executable (whose name dladdr may
    // give relative or empty, hence /proc/self/exe).
    Dl_info self{};
    std::filesystem::path object;
    if (dladdr(reinterpret_cast<void*>(&opencvCodecsRead), &self) && self.dli_fname && self.dli_fname[0] == '/')
        object = self.dli_fname;
    else {
        std::error_code ec;
        object = std::filesystem::canonical("/proc/self/exe", ec);
    }
    if (!object.empty()) {
        const std::filesystem::path dir = object.parent_path();
        paths.push_back((dir / TOONALGO_CODECS_MODULE_NAME).string());
        paths.push_back((dir / ".." / "lib" / "toonalgo" / TOONALGO_CODECS_MODULE_NAME).string());
    }
    if (*TOONALGO_INSTALL_MODULE_DIR)
        paths.push_back(std::string(TOONALGO_INSTALL_MODULE_DIR) + "/" + TOONALGO_CODECS_MODULE_NAME);
    paths.emplace_back(TOONALGO_CODECS_MODULE_NAME);
    return paths;
}

}  // namespace

CodecsRead opencvCodecsRead(std::string& why)
{
    static std::once_flag once;
    static CodecsRead read = nullptr;
    static std::string failure;
    std::call_once(once, [] {
        std::string tried;
        for (const std::string& path : candidatePaths()) {
            void* module = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
            if (!module) {
                tried += (tried.empty() ? "" : "; ") + std::string(dlerror());
                continue;
            }
            read = reinterpret_cast<CodecsRead>(dlsym(module, "toonalgo_codecs_read"));
            if (read) return;
            tried += "; " + path + " has no toonalgo_codecs_read";
            dlclose(module);
        }
        failure = "reading formats other than PNG needs " TOONALGO_CODECS_MODULE_NAME " (tried: " + tried + ")";
    });
    why = failure;
    return read;
}

}  // namespace toonalgo
