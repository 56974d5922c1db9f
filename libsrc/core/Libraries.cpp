#include "core/Libraries.hpp"

#include "core/Dictionary.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include <dlfcn.h>

namespace msph {

namespace fs = std::filesystem;

namespace {
std::vector<std::string>& loaded() {
    static std::vector<std::string> libs;
    return libs;
}
}  // namespace

const std::vector<std::string>& loadedLibraries() { return loaded(); }

std::vector<std::string> librarySearchPath() {
    std::vector<std::string> dirs;
    Dl_info info;
    if (dladdr(reinterpret_cast<void*>(&librarySearchPath), &info) && info.dli_fname)
        dirs.push_back(fs::weakly_canonical(fs::path(info.dli_fname)).parent_path().string());
    if (const char* p = std::getenv("LD_LIBRARY_PATH")) {
        std::stringstream ss(p);
        std::string dir;
        while (std::getline(ss, dir, ':'))
            if (!dir.empty() && std::find(dirs.begin(), dirs.end(), dir) == dirs.end()) dirs.push_back(dir);
    }
    return dirs;
}

bool loadLibrary(const std::string& name, std::string& error) {
    if (std::find(loaded().begin(), loaded().end(), name) != loaded().end()) return true;
    std::string file = name;
    if (file.find('/') == std::string::npos) {
        if (file.rfind("lib", 0) != 0) file = "lib" + file;
        if (file.find(".so") == std::string::npos) file += ".so";
    }
    std::vector<std::string> candidates;
    if (name.find('/') != std::string::npos) {
        candidates.push_back(name);
    } else {
        for (const std::string& dir : librarySearchPath()) candidates.push_back((fs::path(dir) / file).string());
    }
    for (const std::string& path : candidates) {
        if (!fs::exists(path)) continue;
        if (dlopen(path.c_str(), RTLD_NOW | RTLD_GLOBAL)) {
            loaded().push_back(name);
            return true;
        }
        error = dlerror();
        return false;
    }
    error = "'" + file + "' not found in:";
    for (const std::string& dir : librarySearchPath()) error += " " + dir;
    return false;
}

void loadLibraries(const Dictionary& dict, const char* key) {
    if (!dict.found(key)) return;
    for (const std::string& lib : dict.getWordList(key)) {
        std::string error;
        if (!loadLibrary(lib, error)) dict.fatal(dict.entry(key), "cannot load library '" + lib + "': " + error);
    }
}

}  // namespace msph
