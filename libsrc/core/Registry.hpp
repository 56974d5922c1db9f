// mSPH: run-time selection tables.
//
// A model family owns one Registry (declared as a static function of its base
// class and defined in that library's .cpp, so it exists once per process);
// each model registers itself from its own source file with a Registrar.
// Lookup failures print, OpenFOAM-style, the bad name and the sorted valid ones.
#pragma once

#include "core/Dictionary.hpp"
#include "core/Libraries.hpp"

#include <map>
#include <string>
#include <vector>

namespace msph {

template <class Factory>
class Registry {
public:
    //- family: the plural used in messages, e.g. "kernels".
    explicit Registry(std::string family) : family_(std::move(family)) {}

    void add(const std::string& name, Factory factory) {
        if (!table_.emplace(name, std::move(factory)).second)
            fatalCode("duplicate registration of '" + name + "' among " + family_);
    }

    const Factory* find(const std::string& name) const {
        auto it = table_.find(name);
        return it == table_.end() ? nullptr : &it->second;
    }

    //- The factory for the word at dict.key, or an error naming file, line,
    //  key, then the valid names and the libraries loaded.
    const Factory& lookup(const Dictionary& dict, std::string_view key) const {
        const std::string name = dict.get<std::string>(key);
        return lookup(name, dict, dict.entry(key));
    }

    const Factory& lookup(const std::string& name, const Dictionary& dict, const Entry& where) const {
        if (const Factory* f = find(name)) return *f;
        dict.fatal(where, "unknown " + singular() + " '" + name + "'\n" + validList());
    }

    std::vector<std::string> names() const {
        std::vector<std::string> n;
        for (const auto& [k, v] : table_) n.push_back(k);
        return n;
    }

    std::string validList() const {
        std::string s = "Valid " + family_ + " are:";
        for (const auto& [k, v] : table_) s += " " + k;
        if (table_.empty()) s += " (none)";
        s += "\nLibraries loaded:";
        for (const std::string& lib : loadedLibraries()) s += " " + lib;
        if (loadedLibraries().empty()) s += " (none: add them to 'libs' in system/controlDict)";
        return s;
    }

    const std::string& family() const { return family_; }

private:
    std::string singular() const {
        return !family_.empty() && family_.back() == 's' ? family_.substr(0, family_.size() - 1) : family_;
    }
    std::string family_;
    std::map<std::string, Factory> table_;
};

//- Registers at static-initialisation time of the library that defines it.
template <class Factory>
struct Registrar {
    Registrar(Registry<Factory>& registry, const std::string& name, Factory factory) {
        registry.add(name, std::move(factory));
    }
};

}  // namespace msph
