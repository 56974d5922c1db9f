#include "core/FieldIO.hpp"

#include "core/Dictionary.hpp"
#include "core/Error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace msph {

namespace {

std::string header(const std::string& object, const std::string& className, bool binary) {
    return "FoamFile\n{\n    version     2.0;\n    format      " + std::string(binary ? "binary" : "ascii") +
           ";\n    class       " + className + ";\n    object      " + object + ";\n}\n\n";
}

int componentsOf(const std::string& className) {
    if (className == "scalarField" || className == "labelField") return 1;
    if (className == "vector2DField") return 2;
    if (className == "vectorField") return 3;
    return 0;
}

void writeBytes(const std::string& path, const std::string& head, const void* data, std::size_t bytes,
                const std::string& asciiBody) {
    const std::string tmp = path + ".tmp";
    {
        std::ofstream out(tmp, std::ios::binary);
        if (!out) fatalInput(path, 0, "", "cannot open for writing");
        out << head;
        if (data) out.write(static_cast<const char*>(data), static_cast<std::streamsize>(bytes));
        out << asciiBody << ")\n";
        if (!out) fatalInput(path, 0, "", "write failed (disk full?)");
    }
    std::filesystem::rename(tmp, path);
}

}  // namespace

void writeFileAtomic(const std::string& path, const std::string& text) {
    const std::string tmp = path + ".tmp";
    {
        std::ofstream out(tmp);
        if (!out) fatalInput(path, 0, "", "cannot open for writing");
        out << text;
        if (!out) fatalInput(path, 0, "", "write failed (disk full?)");
    }
    std::filesystem::rename(tmp, path);
}

void writeField(const std::string& path, const std::string& object, const std::string& className,
                const double* values, std::size_t count, int components, bool binary, int precision) {
    std::string head = header(object, className, binary) + std::to_string(count) + "\n(";
    if (binary) {
        writeBytes(path, head, values, count * components * sizeof(double), "");
        return;
    }
    std::string body = "\n";
    body.reserve(count * components * (precision + 8));
    char buf[64];
    for (std::size_t i = 0; i < count; ++i) {
        if (components > 1) body += '(';
        for (int c = 0; c < components; ++c) {
            std::snprintf(buf, sizeof buf, c ? " %.*g" : "%.*g", precision, values[i * components + c]);
            body += buf;
        }
        body += components > 1 ? ")\n" : "\n";
    }
    writeBytes(path, head, nullptr, 0, body);
}

void writeLabelField(const std::string& path, const std::string& object, const std::int64_t* values,
                     std::size_t count, bool binary) {
    std::string head = header(object, "labelField", binary) + std::to_string(count) + "\n(";
    if (binary) {
        writeBytes(path, head, values, count * sizeof(std::int64_t), "");
        return;
    }
    std::string body = "\n";
    for (std::size_t i = 0; i < count; ++i) body += std::to_string(values[i]) + "\n";
    writeBytes(path, head, nullptr, 0, body);
}

FieldData readField(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) fatalInput(path, 0, "", "cannot open field file");
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string text = ss.str();

    const std::size_t fh = text.find("FoamFile");
    const std::size_t close = fh == std::string::npos ? fh : text.find('}', fh);
    if (close == std::string::npos) fatalInput(path, 1, "FoamFile", "missing FoamFile header");
    const Dictionary head = Dictionary::parse(text.substr(0, close + 1), path).subDict("FoamFile");
    FieldData f;
    f.className = head.get<std::string>("class");
    f.components = componentsOf(f.className);
    if (!f.components) head.fatal(head.entry("class"), "unknown field class '" + f.className + "'");
    const bool binary = head.getOrDefault<std::string>("format", "ascii") == "binary";
    const bool label = f.className == "labelField";

    const char* p = text.c_str() + close + 1;
    const char* end = text.c_str() + text.size();
    // the line of a position, for messages (counted only when one is needed)
    // (trailing white space is not counted: an early end names the last line read)
    auto lineOf = [&](const char* at) {
        while (at > text.c_str() && std::isspace(static_cast<unsigned char>(at[-1]))) --at;
        return 1 + static_cast<int>(std::count(text.c_str(), at, '\n'));
    };
    char* next = nullptr;
    const long long count = std::strtoll(p, &next, 10);
    if (next == p || count < 0) fatalInput(path, lineOf(p), "", "expected the number of values after the header");
    p = next;
    while (p < end && std::isspace(static_cast<unsigned char>(*p))) ++p;
    if (p >= end || *p != '(') fatalInput(path, lineOf(p), "", "expected '(' after the number of values");
    ++p;
    const std::size_t n = static_cast<std::size_t>(count) * f.components;
    if (binary) {
        const std::size_t bytes = n * (label ? sizeof(std::int64_t) : sizeof(double));
        if (static_cast<std::size_t>(end - p) < bytes + 1) fatalInput(path, 0, "", "file is truncated");
        if (label) {
            f.labels.resize(n);
            std::memcpy(f.labels.data(), p, bytes);
        } else {
            f.values.resize(n);
            std::memcpy(f.values.data(), p, bytes);
        }
        p += bytes;
    } else {
        if (label) f.labels.reserve(n); else f.values.reserve(n);
        for (std::size_t i = 0; i < n; ++i) {
            while (p < end && (std::isspace(static_cast<unsigned char>(*p)) || *p == '(' || *p == ')')) ++p;
            const double v = std::strtod(p, &next);
            if (next == p)
                fatalInput(path, lineOf(p), "", "expected " + std::to_string(count) + " values, found only " +
                                                    std::to_string(i / f.components));
            if (!std::isfinite(v))  // strtod takes nan and inf: a field value never is
                fatalInput(path, lineOf(next), "", "value " + std::to_string(i / f.components) + " is '" +
                                                    std::string(p, static_cast<std::size_t>(next - p)) + "', not a finite number");
            p = next;
            if (label) f.labels.push_back(static_cast<std::int64_t>(v)); else f.values.push_back(v);
        }
        if (f.components > 1 && n > 0) {  // the last vector's ')'
            while (p < end && std::isspace(static_cast<unsigned char>(*p))) ++p;
            if (p < end && *p == ')') ++p;
        }
    }
    while (p < end && std::isspace(static_cast<unsigned char>(*p))) ++p;
    if (p >= end || *p != ')') fatalInput(path, lineOf(p), "", "expected ')' closing the list (wrong count?)");
    if (binary)
        for (std::size_t i = 0; i < f.values.size(); ++i)
            if (!std::isfinite(f.values[i]))
                fatalInput(path, 0, "", "binary value " + std::to_string(i / f.components) + " is not a finite number");
    return f;
}

}  // namespace msph
