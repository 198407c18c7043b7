#include "scene/IniFile.h"

#include <algorithm>
#include <cctype>
#include <set>
#include <sstream>

namespace mex {

namespace {

std::string trim(const std::string& s) {
    const auto blank = [](unsigned char c) { return std::isspace(c) != 0; };
    auto b = std::find_if_not(s.begin(), s.end(), blank);
    auto e = std::find_if_not(s.rbegin(), s.rend(), blank).base();
    return b < e ? std::string(b, e) : std::string();
}

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

}  // namespace

const IniSection* IniFile::section(const std::string& name) const {
    for (const IniSection& s : sections)
        if (s.name == name)
            return &s;
    return nullptr;
}

const IniEntry* IniFile::find(const std::string& sectionName, const std::string& key) const {
    for (const IniEntry& e : entries)
        if (e.section == sectionName && e.key == key)
            return &e;
    return nullptr;
}

IniFile readIni(const std::string& text, const std::string& file, Diagnostics& diagnostics) {
    IniFile ini;
    std::istringstream in(text);
    std::string raw;
    std::string current;
    bool inSection = false;
    std::set<std::pair<std::string, std::string>> seen;
    int last = -1;  // index of the entry an indented line continues
    for (int line = 1; std::getline(in, raw); ++line) {
        if (!raw.empty() && raw.back() == '\r')
            raw.pop_back();
        const std::string t = trim(raw);
        if (t.empty() || t[0] == ';' || t[0] == '#') {
            if (t.empty())
                last = -1;
            continue;
        }
        const SourceLocation at{file, line, 1};
        if (last >= 0 && std::isspace(static_cast<unsigned char>(raw[0]))) {
            std::string& value = ini.entries[last].value;
            value += value.empty() ? t : " " + t;
            continue;
        }
        last = -1;
        if (t.front() == '[') {
            if (t.back() != ']' || t.size() < 3) {
                diagnostics.error(at, "a section header must read [name]: '" + t + "'");
                continue;
            }
            current = lower(trim(t.substr(1, t.size() - 2)));
            inSection = true;
            if (ini.section(current))
                diagnostics.error(at, "section [" + current + "] is given twice");
            else
                ini.sections.push_back({current, line});
            continue;
        }
        const std::size_t eq = t.find_first_of("=:");
        if (eq == std::string::npos || eq == 0) {
            diagnostics.error(at,
                              "expected 'key = value' or a [section] header, found '" + t + "'");
            continue;
        }
        if (!inSection) {
            diagnostics.error(at,
                              "'" + trim(t.substr(0, eq)) + "' comes before any [section] header");
            continue;
        }
        IniEntry e{current, lower(trim(t.substr(0, eq))), trim(t.substr(eq + 1)), line};
        if (!seen.insert({e.section, e.key}).second) {
            diagnostics.error(at, "key '" + e.key + "' is given twice in [" + e.section + "]");
            continue;
        }
        ini.entries.push_back(std::move(e));
        last = static_cast<int>(ini.entries.size()) - 1;
    }
    return ini;
}

}  // namespace mex
