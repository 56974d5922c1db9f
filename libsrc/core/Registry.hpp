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
#include <set>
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
        dict.fatal(where, "unknown " + singular() + " '" + name + "'" + didYouMean(name, names()) + "\n" + validList());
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

// The distinct values of one '/'-separated field of a table's keys.
//- For tables keyed "<a>/<b>/..." (compiled variants).
template <class Table>
std::set<std::string> keyField(const Table& table, int field) {
    std::set<std::string> values;
    for (const std::string& key : table.names()) {
        std::size_t start = 0;
        for (int i = 0; i < field; ++i) start = key.find('/', start) + 1;
        values.insert(key.substr(start, key.find('/', start) - start));
    }
    return values;
}

// Error unless `name` is among `valid`, listing them.
inline void checkName(const Dictionary& dict, const Entry& where, const std::string& what, const std::string& plural,
               const std::string& name, const std::set<std::string>& valid, const std::string& library) {
    if (valid.count(name)) return;
    std::string list = "Valid " + plural + " are:";
    for (const auto& v : valid) list += " " + v;
    if (valid.empty()) list += " (none: load " + library + " in system/controlDict libs)";
    dict.fatal(where, "unknown " + what + " '" + name + "'" + didYouMean(name, {valid.begin(), valid.end()}) + "\n" + list);
}

//- Registers at static-initialisation time of the library that defines it.
template <class Factory>
struct Registrar {
    Registrar(Registry<Factory>& registry, const std::string& name, Factory factory) {
        registry.add(name, std::move(factory));
    }
};

}  // namespace msph
