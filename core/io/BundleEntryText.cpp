#include "io/BundleEntryText.h"

#include <algorithm>

#include "io/SceneFileEdit.h"
#include "scene/BundleSections.h"
#include "scene/YamlReader.h"

namespace mex::bundletext {

namespace {

constexpr std::size_t npos = std::string::npos;

/// Sets \p error to \p message and returns false.
bool refuse(std::string* error, const std::string& message) {
    if (error)
        *error = message;
    return false;
}

std::size_t indentOf(const std::string& s) {
    const std::size_t i = s.find_first_not_of(' ');
    return i == npos ? s.size() : i;
}

/// Whether \p body holds only blanks or a comment.
bool noContent(const std::string& body) {
    const std::size_t i = body.find_first_not_of(" \t\r");
    return i == npos || body[i] == '#';
}

}  // namespace

std::string eolOf(const std::string& text) {
    const std::size_t nl = text.find('\n');
    return nl != npos && nl > 0 && text[nl - 1] == '\r' ? "\r\n" : "\n";
}

std::vector<Line> linesOf(const std::string& text, std::size_t from, std::size_t to) {
    std::vector<Line> out;
    for (std::size_t pos = from; pos < to;) {
        const std::size_t nl = text.find('\n', pos);
        Line l;
        l.begin = pos;
        l.end = nl == npos || nl >= to ? to : nl + 1;
        std::size_t body = l.end;
        if (body > pos && text[body - 1] == '\n')
            body -= (body - 1 > pos && text[body - 2] == '\r') ? 2 : 1;
        l.body = text.substr(pos, body - pos);
        l.eol = text.substr(body, l.end - body);
        out.push_back(l);
        pos = l.end;
    }
    return out;
}

std::size_t commentStart(const std::string& body) {
    char quote = 0, last = ':';  // last: the previous character that is not a blank
    for (std::size_t i = 0; i < body.size(); ++i) {
        const char c = body[i];
        if (quote) {
            if (c == '\\' && quote == '"')
                ++i;
            else if (c == quote)
                quote = 0;
        } else if ((c == '\'' || c == '"') && std::string(":[{,-").find(last) != npos) {
            quote = c;
        } else if (c == '#' && (i == 0 || body[i - 1] == ' ' || body[i - 1] == '\t')) {
            std::size_t start = i;
            while (start > 0 && (body[start - 1] == ' ' || body[start - 1] == '\t'))
                --start;
            return start;
        }
        if (c != ' ' && c != '\t')
            last = c;
    }
    return body.size();
}

std::string headValue(const std::string& head) {
    const std::size_t key = std::string("bundles:").size();
    const std::string v = head.substr(key, std::max(commentStart(head), key) - key);
    const std::size_t b = v.find_first_not_of(" \t");
    return b == npos ? std::string() : v.substr(b, v.find_last_not_of(" \t") + 1 - b);
}

bool locate(const std::string& text, Entries* e, std::string* error, bool* flow) {
    YAML::Node root;
    try {
        root = YAML::Load(text);
    } catch (const YAML::Exception& ex) {
        return refuse(error, std::string("the scene is not valid YAML: ") + ex.what());
    }
    if (!root.IsMap())
        return refuse(error, "the scene file is not a YAML map");
    e->section = findBundlesSection(text);
    if (!e->section.found())
        return true;
    e->lines = linesOf(text, e->section.begin, e->section.end);
    const std::string value = headValue(e->lines[0].body);
    if (value == "[]")
        return true;
    const auto notBlock = [&](const std::string& why) {
        if (flow)
            *flow = !value.empty();
        return refuse(error, "the bundles section is not a block list (" + why + ")");
    };
    if (!value.empty())
        return notBlock("it is in flow form");
    bool dashes = false;
    for (std::size_t i = 1; i < e->lines.size(); ++i) {
        const std::string& b = e->lines[i].body;
        if (noContent(b))
            continue;
        const std::size_t ind = indentOf(b);
        const bool dash = b[ind] == '-' && (ind + 1 == b.size() || b[ind + 1] == ' ');
        if (!dashes && dash)
            e->indent = ind;
        dashes = dashes || dash;
        if (dash && ind == e->indent)
            e->first.push_back(i);
        else if (!dashes || ind <= e->indent)
            return notBlock("line " + std::to_string(i + 1) + " of it");
    }
    for (std::size_t k = 0; k < e->first.size(); ++k) {
        std::size_t last = k + 1 < e->first.size() ? e->first[k + 1] : e->lines.size();
        while (last - 1 > e->first[k] && noContent(e->lines[last - 1].body) &&
               indentOf(e->lines[last - 1].body) <= e->indent)
            --last;
        e->last.push_back(last);
    }
    const YAML::Node list = root["bundles"];
    if (!list.IsSequence() || list.size() != e->first.size())
        return notBlock("its entries are not one per dash");
    const auto base = static_cast<std::size_t>(std::count(
        text.begin(), text.begin() + static_cast<std::ptrdiff_t>(e->section.begin), '\n'));
    for (std::size_t k = 0; k < e->first.size(); ++k) {
        const YAML::Node n = list[k];
        const auto line = static_cast<std::size_t>(std::max(0, n.Mark().line));
        if (line < base + e->first[k] || line >= base + e->last[k])
            return notBlock("entry " + std::to_string(k + 1) + " is not where its dash is");
        const bool named = n.IsMap() && n["name"] && n["name"].IsScalar();
        e->names.push_back(named ? n["name"].Scalar() : std::string());
        e->nodes.push_back(n);
    }
    return true;
}

std::vector<std::optional<BundleSpec>> readEntries(const std::vector<YAML::Node>& nodes,
                                                   const Scene& scene, Diagnostics& d) {
    Scene scratch = scene;
    scratch.bundles.clear();
    YamlReader reader(scene.path.empty() ? "scene" : scene.path, "", d);
    BundleSections sections(reader, scratch);
    std::vector<std::optional<BundleSpec>> out;
    for (const YAML::Node& n : nodes) {
        const std::size_t before = scratch.bundles.size();
        sections.bundle(n);
        out.push_back(scratch.bundles.size() > before ? std::optional(scratch.bundles.back())
                                                      : std::nullopt);
    }
    return out;
}

Written writtenLines(const BundleSpec& b, const Scene& scene) {
    Written w;
    std::string ignored;
    const std::string yaml = bundleToYaml(b, scene, &ignored, "\n", "");
    for (const Line& l : linesOf(yaml, 0, yaml.size())) {
        const std::string& t = l.body;
        if (t.rfind("- name: ", 0) == 0)
            w.name = t.substr(2);
        else if (t.rfind("    - ", 0) == 0)
            w.levels.push_back(t.substr(6));
        else if (t.rfind("  expected: ", 0) == 0)
            w.expected = t.substr(2);
        else if (t.rfind("  samples: ", 0) == 0)
            w.samples = t.substr(2);
    }
    return w;
}

std::string mergeEntry(const std::vector<Line>& block, const Written& was, const Written& now,
                       const std::string& eol) {
    enum class Kind { Keep, Name, Levels, Level, Expected, Samples };
    const std::string& head = block[0].body;
    const std::size_t keyCol = head.find_first_not_of(' ', indentOf(head) + 1);
    if (keyCol == npos)
        return {};
    std::vector<Kind> kinds;
    std::vector<std::size_t> levelLines;
    std::string levelIndent;
    bool inLevels = false, levelsInline = false;
    for (std::size_t j = 0; j < block.size(); ++j) {
        const std::string& b = block[j].body;
        std::string content = b.substr(0, commentStart(b));
        content.erase(content.find_last_not_of(" \t") + 1);
        const std::size_t ind = j == 0 ? keyCol : indentOf(b);
        Kind kind = Kind::Keep;
        if (j > 0 && noContent(b)) {
            // a comment or blank line: kept where it is
        } else if (ind == keyCol && content.size() > keyCol) {
            const std::size_t colon = content.find(':', keyCol);
            const bool key =
                colon != npos && (colon + 1 == content.size() || content[colon + 1] == ' ');
            const std::string name = key ? content.substr(keyCol, colon - keyCol) : "";
            std::string value = key ? content.substr(colon + 1) : "";
            value.erase(0, value.find_first_not_of(' '));
            const bool list = value.size() >= 2 && value.front() == '[' && value.back() == ']';
            if (name == "name" && !value.empty())
                kind = Kind::Name;
            else if (name == "levels" && (value.empty() || list))
                kind = Kind::Levels;
            else if (name == "expected" && list)
                kind = Kind::Expected;
            else if (name == "samples" && list)
                kind = Kind::Samples;
            else
                return {};
            inLevels = kind == Kind::Levels && value.empty();
            levelsInline = levelsInline || (kind == Kind::Levels && !value.empty());
        } else if (inLevels && ind > keyCol && content.compare(ind, 3, "- [") == 0 &&
                   content.back() == ']') {
            kind = Kind::Level;
            if (levelLines.empty())
                levelIndent = b.substr(0, ind);
            levelLines.push_back(j);
        } else {
            return {};
        }
        kinds.push_back(kind);
    }
    if (levelIndent.empty())
        levelIndent = std::string(keyCol + 2, ' ');
    const bool levelsSame = was.levels == now.levels;
    // A level still there keeps its line (the i-th level line is was.levels[i]).
    std::vector<bool> used(levelLines.size(), false);
    const auto levels = [&] {
        std::string s;
        for (const std::string& t : now.levels) {
            std::size_t i = 0;
            while (i < levelLines.size() &&
                   (used[i] || i >= was.levels.size() || was.levels[i] != t))
                ++i;
            if (i < levelLines.size())
                used[i] = true;
            s += (i < levelLines.size() ? block[levelLines[i]].body : levelIndent + "- " + t) + eol;
        }
        return s;
    };
    std::string out;
    std::size_t insertAt = 0;     // after the entry's last key or level
    std::size_t comments = npos;  // where the comment lines at key column just before begin
    bool levelsDone = false, sawExpected = false, sawSamples = false;
    for (std::size_t j = 0; j < block.size(); ++j) {
        const std::string& keep = block[j].body;
        const std::string lineEol = block[j].eol.empty() ? eol : block[j].eol;
        const std::string prefix = keep.substr(0, keyCol);
        const std::string tail = keep.substr(commentStart(keep));
        switch (kinds[j]) {
            case Kind::Keep:
                if (indentOf(keep) != keyCol || keep.size() == keyCol)
                    comments = npos;
                else if (comments == npos)
                    comments = out.size();
                out += keep + lineEol;
                continue;
            case Kind::Name:
                out += (was.name == now.name ? keep : prefix + now.name + tail) + lineEol;
                break;
            case Kind::Levels:
                if (levelsSame || (!levelsInline && !levelLines.empty() && !now.levels.empty())) {
                    out += keep + lineEol;
                } else {
                    out +=
                        prefix + (now.levels.empty() ? "levels: []" : "levels:") + tail + lineEol;
                    out += levels();
                    levelsDone = true;
                }
                break;
            case Kind::Level:
                if (levelsSame)
                    out += keep + lineEol;
                else if (!levelsDone)
                    out += levels();
                levelsDone = true;
                break;
            case Kind::Expected:
            case Kind::Samples: {
                const bool expected = kinds[j] == Kind::Expected;
                (expected ? sawExpected : sawSamples) = true;
                const std::string& text = expected ? now.expected : now.samples;
                if (!text.empty())
                    out +=
                        (text == (expected ? was.expected : was.samples) ? keep
                                                                         : prefix + text + tail) +
                        lineEol;
                else if (comments != npos)
                    out.erase(comments);  // the comment about a list that goes goes with it
                break;
            }
        }
        comments = npos;
        insertAt = out.size();
    }
    const std::string keyIndent(keyCol, ' ');
    std::string missing;
    if (!sawExpected && !now.expected.empty())
        missing += keyIndent + now.expected + eol;
    if (!sawSamples && !now.samples.empty())
        missing += keyIndent + now.samples + eol;
    out.insert(insertAt, missing);
    if (block.back().eol.empty() && out.size() >= eol.size())
        out.erase(out.size() - eol.size());
    return out;
}

}  // namespace mex::bundletext
