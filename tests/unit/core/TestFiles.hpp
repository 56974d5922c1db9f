// Test helper: a fresh temporary directory with files written into it.
#pragma once

#include <filesystem>
#include <fstream>
#include <random>
#include <string>

namespace msph::test {

class TempDir {
public:
    TempDir() {
        std::random_device rd;
        path_ = std::filesystem::temp_directory_path() / ("msphTest-" + std::to_string(rd()) + std::to_string(rd()));
        std::filesystem::create_directories(path_);
    }
    ~TempDir() { std::filesystem::remove_all(path_); }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;

    std::string write(const std::string& relative, const std::string& text) const {
        const auto p = path_ / relative;
        std::filesystem::create_directories(p.parent_path());
        std::ofstream(p) << text;
        return p.string();
    }
    std::string path(const std::string& relative = "") const { return (path_ / relative).string(); }

private:
    std::filesystem::path path_;
};

//- The message of the FatalError thrown by f ("" if none).
template <class F>
std::string errorOf(F&& f) {
    try {
        f();
    } catch (const std::exception& e) {
        return e.what();
    }
    return "";
}

inline std::string firstLine(const std::string& s) { return s.substr(0, s.find('\n')); }

}  // namespace msph::test
