// mSPH: OpenFOAM-syntax dictionaries.
//
// Supported: FoamFile header, `key value;`, nested `{ }` dictionaries, `( )`
// lists, `//` and `/* */` comments, `#include "file"` (relative to the
// including file), `#includeEtc "file"` (searched in $MSPH_PROJECT_DIR/etc,
// then the installation's etc/), `$name` substitution (searched outwards
// through the enclosing dictionaries; `$name;` alone merges a dictionary).
// A keyword given twice overrides the first; two dictionaries merge.
// Every entry remembers its file and line, so a look-up error names both.
#pragma once

#include "core/Error.hpp"

#include <Eigen/Core>

#include <initializer_list>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace msph {

struct Token {
    enum class Kind { word, number, string, punctuation };
    Kind kind = Kind::word;
    std::string text;
    double number = 0;
    std::string file;
    int line = 0;

    bool isPunct(char c) const { return kind == Kind::punctuation && text.size() == 1 && text[0] == c; }
};

class Dictionary;

struct Entry {
    std::string keyword;
    std::string file;
    int line = 0;
    std::vector<Token> tokens;           // the value, when not a dictionary
    std::shared_ptr<Dictionary> dict;    // set for a sub-dictionary

    bool isDict() const { return dict != nullptr; }
    std::string valueText() const;       // the tokens joined by spaces
};

class Dictionary {
public:
    Dictionary() = default;
    Dictionary(std::string name, std::string file, int line);

    //- Read a file; a missing file is an error naming `what` (e.g. the case).
    static Dictionary read(const std::string& path);
    static Dictionary parse(const std::string& text, const std::string& fileName);

    //- Directories searched by #includeEtc, in order.
    static std::vector<std::string> etcDirectories();

    const std::string& name() const { return name_; }
    const std::string& file() const { return file_; }
    int line() const { return line_; }

    bool found(std::string_view key) const { return findEntry(key) != nullptr; }
    const Entry* findEntry(std::string_view key) const;
    const Entry& entry(std::string_view key) const;  // error if missing
    const std::vector<Entry>& entries() const { return entries_; }
    std::vector<std::string> keys() const;

    bool isDict(std::string_view key) const;
    const Dictionary& subDict(std::string_view key) const;
    //- The sub-dictionary, or an empty one when absent.
    const Dictionary& subDictOrEmpty(std::string_view key) const;

    template <class T> T get(std::string_view key) const;
    template <class T> T getOrDefault(std::string_view key, const T& value) const {
        return found(key) ? get<T>(key) : value;
    }
    //- A scalar that must be > 0 (or >= 0 when allowZero).
    double getPositive(std::string_view key, bool allowZero = false) const;
    double getPositiveOrDefault(std::string_view key, double value, bool allowZero = false) const;
    template <int N> Eigen::Matrix<double, N, 1> getVector(std::string_view key) const;
    //- A list of vectors '((x y) (x y) ...)'; may be empty '()'.
    template <int N> std::vector<Eigen::Matrix<double, N, 1>> getVectorList(std::string_view key) const;
    //- `( a b c )` of words.
    std::vector<std::string> getWordList(std::string_view key) const;
    std::vector<std::string> getWordListOrDefault(std::string_view key) const;

    //- Error for any keyword not in `valid` (FoamFile is always allowed).
    void checkKeys(std::initializer_list<std::string_view> valid) const;

    //- A user error located at this entry.
    [[noreturn]] void fatal(const Entry& e, const std::string& message) const;
    //- A user error located at this dictionary's opening.
    [[noreturn]] void fatal(const std::string& key, const std::string& message) const;

    //- Replaces an entry of the same keyword; a dictionary merges into one.
    void add(Entry e);

private:
    friend class DictionaryParser;
    std::string name_;
    std::string file_;
    int line_ = 0;
    std::vector<Entry> entries_;

    const Token& singleToken(const Entry& e, const char* expected) const;
};

template <> double Dictionary::get<double>(std::string_view key) const;
template <> int Dictionary::get<int>(std::string_view key) const;
template <> long Dictionary::get<long>(std::string_view key) const;
template <> bool Dictionary::get<bool>(std::string_view key) const;
template <> std::string Dictionary::get<std::string>(std::string_view key) const;

//- "; did you mean 'X'?" for the valid name X nearest to `name` (edit
//  distance, ignoring case, at most a third of its length and at least 2),
//  or "" when none is near: appended to "unknown ..." messages.
std::string didYouMean(const std::string& name, const std::vector<std::string>& valid);

extern template Eigen::Matrix<double, 2, 1> Dictionary::getVector<2>(std::string_view) const;
extern template std::vector<Eigen::Matrix<double, 2, 1>> Dictionary::getVectorList<2>(std::string_view) const;
extern template std::vector<Eigen::Matrix<double, 3, 1>> Dictionary::getVectorList<3>(std::string_view) const;
extern template Eigen::Matrix<double, 3, 1> Dictionary::getVector<3>(std::string_view) const;

}  // namespace msph
