// Edits of the selected keys (model/selection_edits.h): delete, duplicate, copy / cut / paste
// through a fake clipboard, set a field for all, reverse; each one undo step.
#include <doctest/doctest.h>

#include <random>
#include <string>
#include <utility>
#include <vector>

#include "campath/scene_file.h"
#include "model/document_edits.h"
#include "model/editor_state.h"
#include "model/selection_edits.h"
#include "model_fixtures.h"

using campath::Document;
using campath::Keyframe;
using Indices = std::vector<std::size_t>;

namespace {

// Keys told apart by their x (4 * i) and velocity (1 + i).
Document numberedPath(int n) {
    std::vector<Keyframe> keys;
    for (int i = 0; i < n; ++i) {
        Keyframe k;
        k.position = {4.0 * i, 2.0, 0.0};
        k.lookAt = {4.0 * i + 1.0, 2.0, 1.0};
        k.velocity = 1.0 + i;
        k.tangentLength = 3.0;
        keys.push_back(k);
    }
    return model_test::documentOf(std::move(keys));
}

app::EditorState stateWith(int n) { return model_test::editorWith(numberedPath(n)); }

// Each key's number in numberedPath (its x / 4).
std::vector<int> order(const app::EditorState& s) {
    std::vector<int> out;
    for (const Keyframe& k : s.document.keyframes.keys()) out.push_back(static_cast<int>(k.position.x / 4.0));
    return out;
}

struct FakeClipboard : app::Clipboard {
    std::string content;
    std::string text() override { return content; }
    void setText(const std::string& t) override { content = t; }
};

}  // namespace

TEST_CASE("selection edits: delete and duplicate the selection, one undo step each") {
    struct Case {
        int keys;
        Indices selected;
        bool duplicate;
        std::vector<int> expected;
        Indices expectedSelection;
        std::size_t expectedCurrent;
    };
    const std::vector<Case> cases = {
        {6, {1, 2, 4}, false, {0, 3, 5}, {1}, 1},
        {6, {5}, false, {0, 1, 2, 3, 4}, {4}, 4},  // the last key: the previous becomes current
        {3, {0, 1, 2}, false, {}, {}, campath::KeyframeList::npos},
        {5, {1, 3}, true, {0, 1, 2, 3, 1, 3, 4}, {4, 5}, 4},
        {4, {3}, true, {0, 1, 2, 3, 3}, {4}, 4},
    };
    for (const Case& c : cases) {
        CAPTURE(c.keys);
        CAPTURE(c.duplicate);
        app::EditorState s = stateWith(c.keys);
        app::selectKeyframes(s, c.selected);
        const Document before = s.document;
        if (c.duplicate) app::duplicateSelection(s);
        else app::deleteSelection(s);
        CHECK(order(s) == c.expected);
        CHECK(s.selection.indices() == c.expectedSelection);
        CHECK(s.document.keyframes.current() == c.expectedCurrent);
        CHECK(s.path.keyframeCount() == s.document.keyframes.size());
        CHECK_FALSE(s.statusMessage.empty());
        REQUIRE(app::undoEdit(s));
        CHECK(s.document == before);
        CHECK_FALSE(s.history.canUndo());
    }
}

TEST_CASE("selection edits: copy two keys, paste them, the document has them twice") {
    app::EditorState s = stateWith(5);
    FakeClipboard clip;
    app::selectKeyframes(s, {1, 3});
    app::copySelection(s, clip);
    CHECK(s.statusMessage == "copied 2 keys to the clipboard");
    CHECK_FALSE(s.history.canUndo());  // copying is not an edit
    // The clipboard holds a scene file with just those keys.
    const campath::LoadResult parsed = campath::parseScene(clip.content, "clip");
    REQUIRE(parsed.document);
    REQUIRE(parsed.document->keyframes.size() == 2);
    CHECK(parsed.document->keyframes[0] == s.document.keyframes[1]);
    CHECK(parsed.document->keyframes[1] == s.document.keyframes[3]);

    app::selectKeyframe(s, 4);
    REQUIRE(app::pasteKeyframes(s, clip));
    CHECK(order(s) == std::vector<int>{0, 1, 2, 3, 4, 1, 3});
    CHECK(s.selection.indices() == Indices{5, 6});
    CHECK(s.document.keyframes.current() == 5);
    CHECK(s.statusMessage == "pasted 2 keys after key 5");
    app::undoEdit(s);
    CHECK(order(s) == std::vector<int>{0, 1, 2, 3, 4});

    // Cut: copied and deleted in one step; paste into an empty document.
    app::selectKeyframes(s, {0, 2});
    app::cutSelection(s, clip);
    CHECK(order(s) == std::vector<int>{1, 3, 4});
    app::EditorState other = stateWith(0);
    REQUIRE(app::pasteKeyframes(other, clip));
    CHECK(order(other) == std::vector<int>{0, 2});
}

TEST_CASE("selection edits: pasting text that is not a keyframe list is refused with the parse error") {
    struct Case {
        std::string text;
        std::string status;
    };
    const std::vector<Case> cases = {
        {"", "paste refused: the clipboard has no text"},
        {"hello", "paste refused: clipboard:1:1: "},
        {R"({"version": 1, "keyframes": [{"position": [0, 0]}]})", "paste refused: "},
        {R"({"version": 1, "keyframes": []})", "paste refused: the clipboard's scene has no keyframes"},
    };
    for (const Case& c : cases) {
        CAPTURE(c.text);
        app::EditorState s = stateWith(3);
        FakeClipboard clip;
        clip.content = c.text;
        const Document before = s.document;
        CHECK_FALSE(app::pasteKeyframes(s, clip));
        CHECK(s.document == before);
        CHECK_FALSE(s.history.canUndo());
        CHECK(s.statusMessage.rfind(c.status, 0) == 0);
        CHECK(s.statusMessage.size() > std::string("paste refused: ").size());
    }
}

TEST_CASE("selection edits: set a field for all selected keys, 'mixed' before") {
    struct Case {
        app::KeyField field;
        double value;
        double expected;  // after clamping
    };
    const std::vector<Case> cases = {
        {app::KeyField::Velocity, 2.5, 2.5},
        {app::KeyField::Velocity, -3.0, 0.0},
        {app::KeyField::TangentLength, 7.0, 7.0},
        {app::KeyField::Fov, 500.0, 179.0},
        {app::KeyField::Roll, -15.0, -15.0},
    };
    for (const Case& c : cases) {
        CAPTURE(app::keyFieldName(c.field));
        app::EditorState s = stateWith(6);
        app::selectKeyframes(s, {0, 2, 5});
        if (c.field == app::KeyField::Velocity) CHECK_FALSE(app::commonFieldValue(s, c.field).has_value());
        const Document before = s.document;
        app::setFieldForSelection(s, c.field, c.value);
        REQUIRE(app::commonFieldValue(s, c.field).has_value());
        CHECK(*app::commonFieldValue(s, c.field) == c.expected);
        for (std::size_t i : {1u, 3u, 4u}) CHECK(s.document.keyframes[i] == before.keyframes[i]);
        REQUIRE(app::undoEdit(s));
        CHECK(s.document == before);
    }
    app::EditorState s = stateWith(3);
    const Document before = s.document;
    app::setFieldForSelection(s, app::KeyField::Position, 1.0);
    app::setFieldForSelection(s, app::KeyField::Fov, std::nan(""));
    CHECK(s.document == before);
}

TEST_CASE("selection edits: reverse order; twice is the identity (random selections)") {
    app::EditorState s = stateWith(6);
    s.document.keyframes.set(1, [&] { Keyframe k = s.document.keyframes[1]; k.duration = 1.5; return k; }());
    s.document.keyframes.set(2, [&] { Keyframe k = s.document.keyframes[2]; k.duration = 2.5; return k; }());
    s.document.keyframes.set(3, [&] { Keyframe k = s.document.keyframes[3]; k.duration = 3.5; return k; }());
    app::rebuildPath(s);
    app::selectKeyframes(s, {1, 2, 3});
    app::reverseSelection(s);
    CHECK(order(s) == std::vector<int>{0, 3, 2, 1, 4, 5});
    // The run's inner segments keep their durations reversed (2->3 was 2.5, now 3->2), the run's
    // last place keeps the outgoing one (3.5).
    CHECK(s.document.keyframes[1].duration == 2.5);
    CHECK(s.document.keyframes[2].duration == 1.5);
    CHECK(s.document.keyframes[3].duration == 3.5);
    CHECK(s.selection.indices() == Indices{1, 2, 3});

    std::mt19937 rng(18);
    for (int trial = 0; trial < 50; ++trial) {
        app::EditorState r = stateWith(2 + static_cast<int>(rng() % 10));
        Indices pick;
        for (std::size_t i = 0; i < r.document.keyframes.size(); ++i)
            if (rng() % 2) pick.push_back(i);
        app::selectKeyframes(r, pick);
        const Document before = r.document;
        app::reverseSelection(r);
        app::reverseSelection(r);
        CHECK(r.document.keyframes.keys() == before.keyframes.keys());
    }
}
