#include "scene/OmplAppPath.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace mex {

namespace {

struct Token {
    std::string text;
    int line = 0;
};

/// Words and brackets of \p text with their lines.
std::vector<Token> tokens(const std::string& text) {
    std::vector<Token> out;
    int line = 1;
    std::string word;
    int wordLine = 1;
    auto flush = [&] {
        if (!word.empty())
            out.push_back({word, wordLine});
        word.clear();
    };
    for (char c : text) {
        if (c == '[' || c == ']') {
            flush();
            out.push_back({std::string(1, c), line});
        } else if (c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == ',') {
            flush();
        } else {
            if (word.empty())
                wordLine = line;
            word += c;
        }
        if (c == '\n')
            ++line;
    }
    flush();
    return out;
}

bool toNumber(const std::string& s, double& out) {
    const char* b = s.c_str();
    char* e = nullptr;
    errno = 0;
    out = std::strtod(b, &e);
    return e != b && *e == '\0' && errno != ERANGE && std::isfinite(out);
}

[[noreturn]] void fail(const std::string& name, int line, const std::string& message) {
    Diagnostics d;
    d.error({name, line, 1}, message);
    throw LoadError(d);
}

void checkSize(const std::vector<double>& state, int reals, const std::string& name, int line) {
    if (static_cast<int>(state.size()) != reals)
        fail(name, line,
             "a state of the path has " + std::to_string(state.size()) +
                 " numbers; the problem's "
                 "configurations have " +
                 std::to_string(reals));
}

}  // namespace

std::vector<std::vector<double>> readOmplAppPath(const std::string& text, const std::string& name,
                                                 int reals) {
    const std::vector<Token> t = tokens(text);
    std::vector<std::vector<double>> states;
    const bool blocks =
        !t.empty() && (t[0].text == "Compound" || t[0].text.find("State") != std::string::npos);
    if (blocks) {
        // Words name the state types; numbers inside the brackets are the reals.
        std::vector<double> state;
        int depth = 0, opened = 0;
        for (const Token& k : t) {
            if (k.text == "[") {
                if (depth++ == 0)
                    opened = k.line;
            } else if (k.text == "]") {
                if (depth == 0)
                    fail(name, k.line, "']' closes no '['");
                if (--depth == 0) {
                    checkSize(state, reals, name, opened);
                    states.push_back(state);
                    state.clear();
                }
            } else {
                double v = 0;
                if (toNumber(k.text, v)) {
                    if (depth == 0)
                        fail(name, k.line, "number '" + k.text + "' outside a state's brackets");
                    state.push_back(v);
                } else if (k.text != "Compound" && k.text != "state" &&
                           k.text.find("State") == std::string::npos) {
                    fail(name, k.line, "'" + k.text + "' is neither a number nor a state type");
                }
            }
        }
        if (depth != 0)
            fail(name, opened, "the state opened here is not closed by ']'");
    } else {
        std::istringstream in(text);
        std::string line;
        for (int n = 1; std::getline(in, line); ++n) {
            std::vector<double> state;
            for (const Token& k : tokens(line)) {
                double v = 0;
                if (!toNumber(k.text, v))
                    fail(name, n, "'" + k.text + "' is not a number");
                state.push_back(v);
            }
            if (state.empty())
                continue;
            checkSize(state, reals, name, n);
            states.push_back(state);
        }
    }
    if (states.empty())
        fail(name, 1, "the path holds no state");
    return states;
}

std::vector<std::vector<double>> loadOmplAppPath(const std::string& path, int reals) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
        fail(path, 0, "cannot open path file");
    std::stringstream ss;
    ss << in.rdbuf();
    return readOmplAppPath(ss.str(), path, reals);
}

}  // namespace mex
