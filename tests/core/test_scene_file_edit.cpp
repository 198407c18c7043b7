// Edits of a scene file's text: replaceBundles() rewrites the `bundles:`
// section, replaceBundle() and writeBundleEdits() only the entries that
// changed, keeping every other byte (other bundles, comments, the rest of the
// file). Checked on every shipped scene and on the Solovey tee as reported.
#include <QtTest>

#include "SceneTextUtil.h"
#include "TestUtil.h"
#include "io/SceneFileEdit.h"
#include "io/SceneWriter.h"

using namespace mex;
using namespace mex::test;

class TestSceneFileEdit : public QObject {
    Q_OBJECT

  private slots:
    // --- one writer ---

    void sceneToYamlWritesBundlesAsTheFileEditDoes() {
        for (const std::string& path : editedScenes()) {
            Diagnostics d;
            const Scene s = loadScene(path, d);
            const std::string text = sceneToYaml(s);
            const TextSection section = findBundlesSection(text);
            QVERIFY2(section.found(), path.c_str());
            std::string error;
            QCOMPARE(text.substr(section.begin, section.end - section.begin),
                     bundlesToYaml(s.bundles, s, &error));
        }
    }

    // --- replaceBundles: the whole section ---

    void replaceAppendsWhenAbsent() {
        const std::string text = std::string("# no bundles here\nname: plain\n") + kRobots +
                                 "explorer: {minima: 2}  # keep me\n";
        const Scene scene = test::sceneFromText(text);
        QVERIFY(!findBundlesSection(text).found());
        BundleSpec b = scene.fullBundle();
        b.name = "only-a";
        b.levels.insert(b.levels.begin(),
                        LevelSpec{{scene.fullBundle().levels[0].components[0]}, {}});
        std::string error;
        const std::string out = replaceBundles(text, {b}, scene, &error);
        QVERIFY2(!out.empty(), error.c_str());
        QCOMPARE(out.substr(0, text.size()), text);
        QCOMPARE(out.substr(text.size()), bundlesToYaml({b}, scene, &error));
        const Scene back = test::sceneFromText(out);
        QCOMPARE(back.bundles.size(), std::size_t(1));
        QVERIFY(sameBundle(back.bundles[0], b));
        // A file without a final line break gets one before the section.
        std::string unterminated = text;
        unterminated.pop_back();
        QCOMPARE(replaceBundles(unterminated, {b}, scene, &error), out);
        // replaceBundle() appends the same way.
        QCOMPARE(replaceBundle(text, "only-a", b, scene, &error), out);
        // Nothing to write and nothing there: the text is unchanged.
        QCOMPARE(replaceBundles(text, {}, scene, &error), text);
    }

    void replaceInTheMiddleWithComments() {
        const std::string text = kCommented;
        const Scene scene = test::sceneFromText(text);
        QCOMPARE(scene.bundles.size(), std::size_t(2));
        const TextSection s = findBundlesSection(text);
        QVERIFY(s.found());
        QCOMPARE(s.begin, text.find("bundles:"));
        QCOMPARE(s.end, text.find("\n\n# explorer settings follow") + 1);
        const std::string head = text.substr(0, s.begin);
        const std::string tail = text.substr(s.end);
        QCOMPARE(tail, std::string("\n# explorer settings follow\nexplorer: {minima: 3}\n"
                                   "# trailing comment\n"));
        // Rewrite: drop "one", add a two-level one with a sphere proxy and per-level lists.
        BundleSpec proxy;
        proxy.name = "a proxy";
        ComponentSpec pa = scene.fullBundle().levels[0].components[0];
        pa.geometry.kind = GeometrySpec::Kind::Sphere;
        pa.geometry.radius = 0.04;
        proxy.levels = {LevelSpec{{pa}, {}}, scene.fullBundle().levels[0]};
        proxy.expected = {1, 2};
        proxy.samples = {300, 600};
        std::string error;
        const std::string out = replaceBundles(text, {scene.bundles[1], proxy}, scene, &error);
        QVERIFY2(!out.empty(), error.c_str());
        QCOMPARE(out, head + bundlesToYaml({scene.bundles[1], proxy}, scene, &error) + tail);
        QVERIFY(out.find("name: 'a proxy'") != std::string::npos);
        const Scene back = test::sceneFromText(out);
        QCOMPARE(back.bundles.size(), std::size_t(2));
        QVERIFY(sameBundle(back.bundles[0], scene.bundles[1]));
        QVERIFY(sameBundle(back.bundles[1], proxy));
    }

    void replaceRejectsWhatWouldNotLoad() {
        const std::string text = kCommented;
        const Scene scene = test::sceneFromText(text);
        std::string error;
        const auto refused = [&error](const std::string& out, const char* why) {
            return out.empty() && error.find(why) != std::string::npos;
        };
        BundleSpec b = scene.bundles[0];
        b.expected = {1, 2, 3};
        const char* counts = "'expected' has 3 counts for 2 levels";
        QVERIFY2(refused(replaceBundles(text, {b}, scene, &error), counts), error.c_str());
        QVERIFY2(refused(replaceBundle(text, "one", b, scene, &error), counts), error.c_str());
        b.expected.clear();
        b.samples = {100};
        QVERIFY2(refused(replaceBundles(text, {b}, scene, &error),
                         "'samples' has 1 budgets for 2 levels"),
                 error.c_str());
        QVERIFY(refused(replaceBundles(text, {scene.bundles[0], scene.bundles[0]}, scene, &error),
                        "duplicate"));
        // Renaming "one" to "two", which is taken: the loader's message.
        b = scene.bundles[0];
        b.name = "two";
        QVERIFY2(
            refused(replaceBundle(text, "one", b, scene, &error), "duplicate bundle name 'two'"),
            error.c_str());
        b = scene.bundles[0];
        b.levels.insert(b.levels.begin(), LevelSpec{});
        QVERIFY(refused(replaceBundles(text, {b}, scene, &error), "level 1 has no robots"));
        // An empty list of bundles leaves an empty section, which loads (as "full").
        const std::string none = replaceBundles(text, {}, scene, &error);
        QVERIFY(none.find("bundles: []\n\n# explorer") != std::string::npos);
        QCOMPARE(test::sceneFromText(none).bundles.size(), std::size_t(1));
    }

    void replaceKeepsCrLf() {
        const std::string text = kCommented;
        std::string crlf;
        for (char c : text)
            crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
        const Scene scene = test::sceneFromText(text);
        BundleSpec two = scene.bundles[1];
        two.levels.insert(two.levels.begin(), two.levels.front());
        std::string error;
        for (const std::string& out : {replaceBundles(crlf, {scene.bundles[1]}, scene, &error),
                                       replaceBundle(crlf, "two", two, scene, &error)}) {
            QVERIFY2(!out.empty(), error.c_str());
            for (std::size_t i = 0; i < out.size(); ++i)
                if (out[i] == '\n')
                    QVERIFY(i > 0 && out[i - 1] == '\r');
            QVERIFY(out.find("# explorer settings follow\r\nexplorer:") != std::string::npos);
        }
    }

    // --- replaceBundle: one entry ---

    void everyShippedBundleReplacedByItselfKeepsTheFile() {
        for (const std::string& path : editedScenes()) {
            const std::string text = readFile(path);
            const Scene scene = loadAs(text, path);
            std::string error;
            for (const BundleSpec& b : scene.bundles) {
                const std::string out = replaceBundle(text, b.name, b, scene, &error);
                QVERIFY2(out == text, (path + ", bundle " + b.name + ": " + error).c_str());
            }
            QCOMPARE(writeBundleEdits(text, scene.bundles, scene.bundles, scene, &error), text);
        }
    }

    void removingALevelChangesOnlyThatBundlesLines() {
        int checked = 0;
        for (const std::string& path : editedScenes()) {
            const std::string text = readFile(path);
            const std::vector<std::string> before = linesOf(text);
            const Scene scene = loadAs(text, path);
            for (const BundleSpec& b : scene.bundles) {
                const auto [first, last] = blockOf(before, b.name);
                for (std::size_t p = 0; p + 1 < b.levels.size(); ++p) {
                    const std::string where =
                        path + ", bundle " + b.name + ", level " + std::to_string(p + 1);
                    BundleSpec edited = b;
                    edited.levels.erase(edited.levels.begin() + static_cast<long>(p));
                    for (std::vector<int>* list : {&edited.expected, &edited.samples})
                        if (!list->empty())
                            list->erase(list->begin() + static_cast<long>(p));
                    std::string error;
                    const std::string out = replaceBundle(text, b.name, edited, scene, &error);
                    QVERIFY2(!out.empty(), (where + ": " + error).c_str());
                    // Every line outside the entry is where it was.
                    const std::vector<std::string> after = linesOf(out);
                    QVERIFY2(first < last && after.size() < before.size(), where.c_str());
                    const std::size_t removed = before.size() - after.size();
                    for (std::size_t i = 0; i < before.size(); ++i)
                        if (i < first || i >= last)
                            QCOMPARE(after[i < first ? i : i - removed], before[i]);
                    // The entry keeps its comments; the level and its entries are gone.
                    const auto [f2, l2] = blockOf(after, b.name);
                    QVERIFY2(f2 == first && l2 == last - removed, where.c_str());
                    for (std::size_t i = first; i < last; ++i) {
                        const std::size_t hash = before[i].find(" #");
                        if (hash != std::string::npos)
                            QVERIFY2(out.find(before[i].substr(hash)) != std::string::npos,
                                     (where + ": " + before[i]).c_str());
                    }
                    const Scene back = loadAs(out, path);
                    const BundleSpec* read = back.bundle(b.name);
                    QVERIFY2(read && sameBundle(*read, edited), where.c_str());
                    ++checked;
                }
            }
        }
        QVERIFY(checked >= 8);
    }

    void soloveyTeeRemoveLevel2Of321AsReported() {
        // The tee as it shipped with its per-level budgets, which the report was about.
        const std::string path = test::dataPath("solovey_tee_level_budgets.yaml");
        const std::string text = readFile(path);
        const Scene scene = loadAs(text, path);
        BundleSpec b = *scene.bundle("321");
        QCOMPARE(b.levels.size(), std::size_t(3));
        b.levels.erase(b.levels.begin() + 1);  // [disk1, disk2]
        b.expected = {1, 2};
        b.samples = {5000, 40000};
        std::string error;
        const std::string out = replaceBundle(text, "321", b, scene, &error);
        QVERIFY2(!out.empty(), error.c_str());
        const std::string was =
            "  - name: '321'\n    levels:\n      - [disk1]\n"
            "      - [disk1, disk2]\n"
            "    expected: [1, 1, 2]   # paper: two on the full problem\n"
            "    samples: [5000, 20000, 40000]\n";
        const std::string now =
            "  - name: '321'\n    levels:\n      - [disk1]\n"
            "    expected: [1, 2]   # paper: two on the full problem\n"
            "    samples: [5000, 40000]\n";
        const std::size_t at = text.find(was);
        QVERIFY(at != std::string::npos);
        QCOMPARE(out, text.substr(0, at) + now + text.substr(at + was.size()));
        QVERIFY(out.find("    expected: [1, 1, 1]   # paper: one minimum per level\n"
                         "    samples: [5000, 20000, 40000]\n  - name: '321'") !=
                std::string::npos);
        // An added level has no count or budget: the lists go, the comment with them.
        BundleSpec added = *scene.bundle("321");
        added.levels.insert(added.levels.begin(), added.levels.front());
        added.expected.clear();
        added.samples.clear();
        const std::string out2 = replaceBundle(text, "321", added, scene, &error);
        QVERIFY2(!out2.empty(), error.c_str());
        QVERIFY(out2.find("      - [disk1]\n      - [disk1]\n      - [disk1, disk2]\n"
                          "explorer:") != std::string::npos);
        QVERIFY(out2.find("# paper: one minimum per level") != std::string::npos);
    }

    // Deleting a sequence anywhere in the list (#16): after[i] comes from
    // before[origins[i]]; the entries no origin names go, the rest stay
    // byte for byte, renamed ones in place; bad origins are refused.
    void deletedSequenceLeavesOnlyItsEntry() {
        // The tee as it shipped with its per-level budgets, which the report was about.
        const std::string path = test::dataPath("solovey_tee_level_budgets.yaml");
        const std::string text = readFile(path);
        const Scene scene = loadAs(text, path);
        const std::vector<BundleSpec> before = scene.bundles;
        QCOMPARE(before.size(), std::size_t(2));
        std::string error;
        const std::string out =
            writeBundleEdits(text, before, {before[1]}, std::vector<int>{1}, scene, &error);
        QVERIFY2(!out.empty(), error.c_str());
        const std::size_t head = text.find("bundles:\n") + 9, tail = text.find("  - name: '321'");
        QCOMPARE(out, text.substr(0, head) + text.substr(tail));
        // The first one deleted and the second renamed, in place.
        BundleSpec renamed = before[1];
        renamed.name = "three-two-one";
        const std::string out2 =
            writeBundleEdits(text, before, {renamed}, std::vector<int>{1}, scene, &error);
        QVERIFY2(!out2.empty(), error.c_str());
        QVERIFY(out2.find("name: three-two-one") != std::string::npos);
        QVERIFY(out2.find("name: '123'") == std::string::npos);
        QVERIFY(out2.find("# paper: two on the full problem") != std::string::npos);
        // Nothing deleted, nothing changed: the text as it was.
        QCOMPARE(writeBundleEdits(text, before, before, std::vector<int>{0, 1}, scene, &error),
                 text);
        // An origin named twice or out of range is an error, not a guess.
        error.clear();
        QVERIFY(
            writeBundleEdits(text, before, before, std::vector<int>{1, 1}, scene, &error).empty());
        QVERIFY(!error.empty());
        QVERIFY(writeBundleEdits(text, before, {before[0]}, std::vector<int>{5}, scene, &error)
                    .empty());
    }

    void commentAboutADroppedListGoesWithIt() {
        const std::string path = test::sourcePath("scenes/drone_manipulators.yaml");
        // The shipped scene with a commented per-level budget, as it had one
        // before the stopping rule.
        std::string text = readFile(path);
        const std::string expected =
            "    expected: [5, 2, 4]   # paper: 5 arm minima, drone "
            "above/below, 4 rotations\n";
        QVERIFY(text.find(expected) != std::string::npos);
        text.insert(text.find(expected) + expected.size(),
                    "    # Samples per expansion on each level: the arm level is cheap to\n"
                    "    # sample; the 17- and 20-dof levels cost 10-20x more per sample.\n"
                    "    samples: [2000, 700, 700]\n");
        const Scene scene = loadAs(text, path);
        BundleSpec b = scene.bundles[0];
        b.levels.insert(b.levels.begin(), b.levels.front());
        b.samples.clear();
        b.expected = {5, 5, 2, 4};
        std::string error;
        const std::string out = replaceBundle(text, b.name, b, scene, &error);
        QVERIFY2(!out.empty(), error.c_str());
        const std::size_t samples = text.find("    # Samples per expansion");
        const std::size_t end = text.find("# Level 1 samples");
        QVERIFY(samples != std::string::npos && end != std::string::npos);
        std::string want = text.substr(0, samples);
        const std::string arms = "      - [arm1, arm2]\n";
        want.insert(want.find(arms) + arms.size(), arms);
        want.replace(want.find("expected: [5, 2, 4]"), 19, "expected: [5, 5, 2, 4]");
        QCOMPARE(out, want + text.substr(end));
    }

    void editedEntryKeepsItsCommentsAndNewOnesGoLast() {
        const std::string text = kCommented;
        const Scene scene = test::sceneFromText(text);
        BundleSpec one = scene.bundles[0];
        one.levels.push_back(one.levels.back());  // [a], full, full: all written
        one.expected = {1, 2, 3};
        std::string error;
        const std::string out = replaceBundle(text, "one", one, scene, &error);
        QVERIFY2(!out.empty(), error.c_str());
        QCOMPARE(out, std::string(text).replace(text.find("      - [a]   # just a\n") + 23, 0,
                                                "      - [a, b]\n      - [a, b]\n"
                                                "    expected: [1, 2, 3]\n"));
        // A new bundle goes at the end of the section, before the blank line.
        BundleSpec fresh = scene.fullBundle();
        fresh.name = "fresh";
        const std::string out2 = replaceBundle(text, "", fresh, scene, &error);
        QCOMPARE(out2, std::string(text).replace(text.find("\n\n# explorer"), 1,
                                                 "\n  - name: fresh\n    levels: []\n"));
        // writeBundleEdits: a rename keeps the entry's place, a removal takes
        // it out with the lines before it.
        BundleSpec renamed = scene.bundles[1];
        renamed.name = "b-only";
        const std::string out3 =
            writeBundleEdits(text, scene.bundles, {scene.bundles[0], renamed}, scene, &error);
        QCOMPARE(out3, std::string(text).replace(text.find("name: two"), 9, "name: b-only"));
        const std::string out4 =
            writeBundleEdits(text, scene.bundles, {scene.bundles[0]}, scene, &error);
        QCOMPARE(out4, std::string(text).replace(
                           text.find("\n  - name: two"),
                           std::string("\n  - name: two\n    levels: [[b]]\n").size(), ""));
        QCOMPARE(test::sceneFromText(out4).bundles.size(), std::size_t(1));
    }

    void flowSectionIsRewrittenWhole() {
        const std::string text = std::string("name: flow\n") + kRobots +
                                 "bundles: [{name: x, levels: [[a]]}]\nexplorer: {minima: 2}\n";
        const Scene scene = test::sceneFromText(text);
        BundleSpec x = scene.bundles[0];
        x.levels.erase(x.levels.begin());
        std::string error;
        QVERIFY(replaceBundle(text, "x", x, scene, &error).empty());
        QVERIFY2(error.find("flow form") != std::string::npos, error.c_str());
        const std::string out = writeBundleEdits(text, scene.bundles, {x}, scene, &error);
        QCOMPARE(out, replaceBundles(text, {x}, scene, &error));
    }
};

QTEST_APPLESS_MAIN(TestSceneFileEdit)
#include "test_scene_file_edit.moc"
