#include "io/SceneFileEdit.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <optional>

#include "io/BundleEntryText.h"

namespace mex {

using namespace bundletext;

namespace {

/// Sets \p error to \p message and returns the empty string that signals failure.
std::string fail(std::string* error, const std::string& message) {
    if (error)
        *error = message;
    return {};
}

bool blankLine(const std::string& text, std::size_t from, std::size_t to) {
    for (std::size_t i = from; i < to; ++i)
        if (text[i] != ' ' && text[i] != '\t' && text[i] != '\r')
            return false;
    return true;
}

/// One change to a file's bundles.
struct Edit {
    std::string oldName;       ///< The entry it replaces or removes; empty: a new entry.
    const BundleSpec* bundle;  ///< What to write; null: remove the entry.
};

/// \p text with \p edits made, checked as replaceBundle() documents.
std::string applyEdits(const std::string& text, const std::vector<Edit>& edits, const Scene& scene,
                       std::string* error, bool* flow = nullptr) {
    Entries e;
    if (!locate(text, &e, error, flow))
        return {};
    const std::string eol = eolOf(text), indent(e.indent, ' ');
    Diagnostics ignored;
    const std::vector<std::optional<BundleSpec>> old = readEntries(e.nodes, scene, ignored);
    // Entries in place go last to first, so that each edit leaves the bytes of
    // the entries before it where they were; new ones are appended after.
    std::vector<std::pair<int, const Edit*>> inPlace;
    std::vector<const Edit*> appended;
    for (const Edit& edit : edits) {
        const int k = edit.oldName.empty() ? -1 : e.indexOf(edit.oldName);
        if (k >= 0)
            inPlace.emplace_back(k, &edit);
        else if (edit.bundle)
            appended.push_back(&edit);
    }
    std::sort(inPlace.begin(), inPlace.end(),
              [](const auto& a, const auto& b) { return a.first > b.first; });
    std::string out = text;
    std::size_t entries = e.first.size() + appended.size();
    for (std::size_t i = 0; i < inPlace.size(); ++i) {
        const auto [k, edit] = inPlace[i];
        if (i > 0 && inPlace[i - 1].first == k)
            return fail(error, "bundle '" + edit->oldName + "' is edited twice");
        const std::size_t first = e.first[k], last = e.last[k];
        std::string entry;
        if (edit->bundle) {
            entry = bundleToYaml(*edit->bundle, scene, error, eol, indent);
            if (entry.empty())
                return {};
            std::string unused;
            if (old[k] && bundleToYaml(*old[k], scene, &unused, eol, indent) == entry)
                continue;  // the entry reads back as the bundle: its text stays
            const std::vector<Line> block(e.lines.begin() + first, e.lines.begin() + last);
            const std::string merged = old[k] ? mergeEntry(block, writtenLines(*old[k], scene),
                                                           writtenLines(*edit->bundle, scene), eol)
                                              : std::string();
            if (!merged.empty())
                entry = merged;
        } else {
            --entries;
        }
        std::size_t from = e.lines[first].begin;
        if (!edit->bundle)  // a removed entry takes the comment and blank lines before it along
            from = e.lines[k > 0 ? e.last[k - 1] : 1].begin;
        out.replace(from, e.lines[last - 1].end - from, entry);
    }
    for (const Edit* edit : appended) {
        const std::string entry = bundleToYaml(*edit->bundle, scene, error, eol, indent);
        if (entry.empty())
            return {};
        const TextSection s = findBundlesSection(out);
        const std::vector<Line> head =
            s.found() ? linesOf(out, s.begin, s.end) : std::vector<Line>{};
        if (!s.found()) {
            out += (!out.empty() && out.back() != '\n' ? eol : "") + "bundles:" + eol + entry;
        } else if (headValue(head[0].body) == "[]") {
            const std::string& h = head[0].body;
            out.replace(head[0].begin, head[0].end - head[0].begin,
                        "bundles:" + h.substr(commentStart(h)) + eol + entry);
        } else {
            out.insert(s.end, (s.end == out.size() && out.back() != '\n' ? eol : "") + entry);
        }
    }
    const TextSection s = findBundlesSection(out);
    if (entries == 0 && s.found() && headValue(linesOf(out, s.begin, s.end)[0].body).empty())
        out.replace(s.begin, std::string("bundles:").size(), "bundles: []");
    // What the scene loader reads from the result: every entry, the edited ones as written.
    Entries check;
    std::string why;
    if (!locate(out, &check, &why))
        return fail(error, "the edited scene does not read back: " + why);
    Diagnostics d;
    const std::vector<std::optional<BundleSpec>> back = readEntries(check.nodes, scene, d);
    if (d.hasErrors())
        return fail(error, d.all().front().message);
    if (check.first.size() != entries)
        return fail(error, "the edited scene has " + std::to_string(check.first.size()) +
                               " bundles instead of " + std::to_string(entries));
    for (const Edit& edit : edits) {
        if (!edit.bundle)
            continue;
        const int k = check.indexOf(edit.bundle->name);
        std::string a, b;
        if (k < 0 || !back[k] ||
            bundleToYaml(*back[k], scene, &a) != bundleToYaml(*edit.bundle, scene, &b))
            return fail(error, "bundle '" + edit.bundle->name + "' does not read back as written");
    }
    return out;
}

}  // namespace

TextSection findBundlesSection(const std::string& text) {
    TextSection section;
    const std::string key = "bundles:";
    std::size_t contentEnd = std::string::npos;  // end of the section's last content line
    for (std::size_t pos = 0; pos < text.size();) {
        const std::size_t nl = text.find('\n', pos);
        const std::size_t lineEnd = nl == std::string::npos ? text.size() : nl + 1;
        const std::size_t textEnd = nl == std::string::npos ? text.size() : nl;
        if (!section.found()) {
            if (text.compare(pos, key.size(), key) == 0) {
                const std::size_t after = pos + key.size();
                const char next = after < text.size() ? text[after] : '\n';
                if (next == ' ' || next == '\t' || next == '\r' || next == '\n') {
                    section.begin = pos;
                    contentEnd = lineEnd;
                }
            }
        } else {
            const char first = text[pos];
            const bool marker =
                text.compare(pos, 3, "---") == 0 || text.compare(pos, 3, "...") == 0;
            if (first == ' ' || first == '\t' || (first == '-' && !marker)) {
                if (!blankLine(text, pos, textEnd))
                    contentEnd = lineEnd;
            } else if (first != '#' && first != '\n' && first != '\r') {
                break;  // a top-level key or a document marker
            }
        }
        pos = lineEnd;
    }
    if (section.found())
        section.end = contentEnd;
    return section;
}

std::string replaceBundles(const std::string& sceneText, const std::vector<BundleSpec>& bundles,
                           const Scene& scene, std::string* error) {
    const TextSection section = findBundlesSection(sceneText);
    const std::string eol = eolOf(sceneText);
    std::string result;
    if (section.found()) {
        const std::string yaml = bundlesToYaml(bundles, scene, error, eol);
        if (yaml.empty())
            return {};
        result = sceneText.substr(0, section.begin) + yaml + sceneText.substr(section.end);
    } else if (bundles.empty()) {
        result = sceneText;
    } else {
        const std::string yaml = bundlesToYaml(bundles, scene, error, eol);
        if (yaml.empty())
            return {};
        result = sceneText;
        if (!result.empty() && result.back() != '\n')
            result += eol;
        result += yaml;
    }
    try {
        const YAML::Node root = YAML::Load(result);
        if (!root.IsMap())
            return fail(error, "the scene file is not a YAML map");
        const YAML::Node written = root["bundles"];
        if (!bundles.empty() || section.found()) {
            if (!written || !written.IsSequence() || written.size() != bundles.size())
                return fail(error, "the bundles written do not read back as a list of " +
                                       std::to_string(bundles.size()));
            for (std::size_t i = 0; i < bundles.size(); ++i)
                if (!written[i].IsMap() || !written[i]["name"] ||
                    written[i]["name"].as<std::string>() != bundles[i].name)
                    return fail(error, "bundle '" + bundles[i].name + "' does not read back");
        }
    } catch (const YAML::Exception& e) {
        return fail(error, std::string("the edited scene is not valid YAML: ") + e.what());
    }
    return result;
}

std::string replaceBundle(const std::string& sceneText, const std::string& oldName,
                          const BundleSpec& bundle, const Scene& scene, std::string* error) {
    return applyEdits(sceneText, {Edit{oldName, &bundle}}, scene, error);
}

std::string writeBundleEdits(const std::string& sceneText, const std::vector<BundleSpec>& before,
                             const std::vector<BundleSpec>& after, const Scene& scene,
                             std::string* error) {
    std::vector<int> origins;
    for (std::size_t i = 0; i < after.size(); ++i)
        origins.push_back(i < before.size() ? static_cast<int>(i) : -1);
    return writeBundleEdits(sceneText, before, after, origins, scene, error);
}

std::string writeBundleEdits(const std::string& sceneText, const std::vector<BundleSpec>& before,
                             const std::vector<BundleSpec>& after, const std::vector<int>& origins,
                             const Scene& scene, std::string* error) {
    if (origins.size() != after.size())
        return fail(error, "internal: one origin per edited bundle expected");
    std::vector<bool> kept(before.size(), false);
    std::vector<Edit> edits;
    for (std::size_t i = 0; i < after.size(); ++i) {
        const int from = origins[i];
        if (from >= static_cast<int>(before.size()) || (from >= 0 && kept[from]))
            return fail(error, "internal: bundle origins out of range or repeated");
        const std::string now = bundleToYaml(after[i], scene, error);
        if (now.empty())
            return {};
        if (from >= 0) {
            kept[from] = true;
            std::string unused;
            if (bundleToYaml(before[from], scene, &unused) == now)
                continue;
        }
        edits.push_back({from >= 0 ? before[from].name : std::string(), &after[i]});
    }
    for (std::size_t j = 0; j < before.size(); ++j)
        if (!kept[j])
            edits.push_back({before[j].name, nullptr});
    if (edits.empty())
        return sceneText;
    bool flow = false;
    const std::string out = applyEdits(sceneText, edits, scene, error, &flow);
    return out.empty() && flow ? replaceBundles(sceneText, after, scene, error) : out;
}

}  // namespace mex
