// The key selection (model/key_selection.h) and the edits that keep it valid and act on it
// (document_edits.h: clickKeyframe, selectKeyframes, selectionTargets, setKeyframes).
#include <doctest/doctest.h>

#include <algorithm>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "model/document_edits.h"
#include "model/editor_state.h"
#include "model/key_selection.h"
#include "model_fixtures.h"

using campath::Document;
using campath::Keyframe;
using app::KeySelection;
using app::SelectClick;
using Indices = std::vector<std::size_t>;

namespace {

Document straightPath(int n) {
    std::vector<Keyframe> keys;
    for (int i = 0; i < n; ++i) {
        Keyframe k;
        k.position = {4.0 * i, 2.0, 0.3 * (i % 3)};
        k.lookAt = {4.0 * i + 1.0, 2.0, 0.0};
        k.velocity = 2.0 + 0.5 * (i % 2);
        k.tangentLength = 3.0;
        keys.push_back(k);
    }
    return model_test::documentOf(std::move(keys));
}

app::EditorState stateWith(int n) { return model_test::editorWith(straightPath(n)); }

}  // namespace

TEST_CASE("key selection: clicks as in every view (plain, Shift, Ctrl)") {
    struct Step {
        std::size_t index;
        SelectClick kind;
        Indices expected;
    };
    const std::vector<std::vector<Step>> cases = {
        {{3, SelectClick::Replace, {3}}, {5, SelectClick::Replace, {5}}},
        {{2, SelectClick::Replace, {2}}, {5, SelectClick::Extend, {2, 3, 4, 5}}, {0, SelectClick::Extend, {0, 1, 2, 3, 4, 5}}},
        {{4, SelectClick::Replace, {4}}, {1, SelectClick::Toggle, {1, 4}}, {4, SelectClick::Toggle, {1}}, {1, SelectClick::Toggle, {}}},
        // Extend goes from the last plain or Ctrl click, and adds to what is selected.
        {{7, SelectClick::Replace, {7}}, {1, SelectClick::Toggle, {1, 7}}, {3, SelectClick::Extend, {1, 2, 3, 7}}},
        // Without an anchor Extend acts as a plain click.
        {{6, SelectClick::Extend, {6}}},
    };
    for (std::size_t c = 0; c < cases.size(); ++c) {
        KeySelection sel;
        for (std::size_t j = 0; j < cases[c].size(); ++j) {
            const Step& st = cases[c][j];
            sel.click(st.index, st.kind);
            INFO("case " << c << " step " << j);
            CHECK(sel.indices() == st.expected);
        }
    }
}

TEST_CASE("key selection: random operations match a std::set model and keep indices sorted and unique") {
    std::mt19937 rng(1234);
    for (int trial = 0; trial < 200; ++trial) {
        KeySelection sel;
        std::set<std::size_t> model;
        std::size_t count = 1 + rng() % 40;
        std::uint64_t lastRevision = sel.revision();
        for (int op = 0; op < 60; ++op) {
            const std::size_t i = rng() % count;
            const std::size_t j = rng() % count;
            const std::set<std::size_t> old = model;
            switch (rng() % 8) {
                case 0: sel.add(i); model.insert(i); break;
                case 1: sel.remove(i); model.erase(i); break;
                case 2: sel.addRange(i, j); for (std::size_t k = std::min(i, j); k <= std::max(i, j); ++k) model.insert(k); break;
                case 3: sel.selectOnly(i); model = {i}; break;
                case 4: sel.selectAll(count); model.clear(); for (std::size_t k = 0; k < count; ++k) model.insert(k); break;
                case 5: {  // insert a key at i
                    sel.onInserted(i);
                    std::set<std::size_t> m;
                    for (std::size_t k : model) m.insert(k >= i ? k + 1 : k);
                    model = m;
                    ++count;
                    break;
                }
                case 6: {  // erase key i
                    sel.onErased(i);
                    std::set<std::size_t> m;
                    for (std::size_t k : model)
                        if (k != i) m.insert(k > i ? k - 1 : k);
                    model = m;
                    if (count > 1) --count;
                    sel.clampTo(count);
                    std::erase_if(model, [count](std::size_t k) { return k >= count; });
                    break;
                }
                case 7: sel.clear(); model.clear(); break;
            }
            REQUIRE(sel.indices() == Indices(model.begin(), model.end()));
            // The revision moves exactly when the set changed (shifts count as changes).
            if (model != old) CHECK(sel.revision() != lastRevision);
            lastRevision = sel.revision();
            for (std::size_t k = 0; k < count + 2; ++k) CHECK(sel.contains(k) == (model.count(k) == 1));
        }
    }
}

TEST_CASE("edits: clicks select and make current; box select keeps or moves the current key") {
    app::EditorState s = stateWith(8);
    CHECK(s.selection.indices() == Indices{0});  // a new document selects its current key
    app::clickKeyframe(s, 2, SelectClick::Replace);
    app::clickKeyframe(s, 5, SelectClick::Extend);
    CHECK(s.selection.indices() == Indices{2, 3, 4, 5});
    CHECK(s.document.keyframes.current() == 5);
    app::clickKeyframe(s, 3, SelectClick::Toggle);  // deselected: the current key stays
    CHECK(s.document.keyframes.current() == 5);
    CHECK(app::selectionTargets(s) == Indices{2, 4, 5});
    app::clickKeyframe(s, 99, SelectClick::Replace);  // out of range: ignored
    CHECK(app::selectionTargets(s) == Indices{2, 4, 5});

    app::selectKeyframes(s, {6, 1, 42});
    CHECK(s.selection.indices() == Indices{1, 6});
    CHECK(s.document.keyframes.current() == 1);
    app::selectKeyframes(s, {3}, /*add=*/true);
    CHECK(s.selection.indices() == Indices{1, 3, 6});
    CHECK(s.document.keyframes.current() == 1);
    app::selectKeyframes(s, {});
    CHECK(app::selectionTargets(s) == Indices{1});  // nothing selected: the current key
    // Navigation and selection are not edits.
    CHECK(s.history.revision() == s.savedRevision);
}

TEST_CASE("edits: structural edits and undo keep the selection pointing at valid keys") {
    app::EditorState s = stateWith(6);
    app::selectKeyframes(s, {0, 1, 2, 3, 4, 5});
    app::selectKeyframe(s, 5);
    app::deleteCurrentKeyframe(s);
    CHECK(s.document.keyframes.size() == 5);
    CHECK(s.selection.indices() == Indices{s.document.keyframes.current()});
    app::selectKeyframes(s, {1, 2, 3});
    app::undoEdit(s);  // the key is back: only the current key is selected
    CHECK(s.document.keyframes.size() == 6);
    CHECK(s.selection.indices() == Indices{s.document.keyframes.current()});
    for (std::size_t k : s.selection.indices()) CHECK(k < s.document.keyframes.size());
    // A value edit's undo keeps the selection.
    app::selectKeyframes(s, {1, 3});
    Keyframe k = s.document.keyframes[1];
    k.velocity = 7.0;
    app::setKeyframe(s, 1, k);
    app::undoEdit(s);
    CHECK(s.selection.indices() == Indices{1, 3});
    // A new document selects its first key; an empty one nothing.
    app::replaceDocument(s, Document{}, "");
    CHECK(s.selection.empty());
    CHECK(app::selectionTargets(s).empty());
}

TEST_CASE("edits: setKeyframes is one undo step and bakes the same path as one edit per key") {
    for (int n : {3, 12, 40}) {
        for (std::size_t changedKeys : {std::size_t(1), std::size_t(2), std::size_t(n)}) {
            app::EditorState batch = stateWith(n);
            app::EditorState single = stateWith(n);
            Indices idx;
            std::vector<Keyframe> keys;
            for (std::size_t j = 0; j < changedKeys; ++j) {
                const std::size_t i = (j * 5) % static_cast<std::size_t>(n);
                if (std::find(idx.begin(), idx.end(), i) != idx.end()) continue;
                Keyframe k = batch.document.keyframes[i];
                k.position += glm::dvec3(0.5, -1.0, 0.25);
                k.velocity += 1.0;
                idx.push_back(i);
                keys.push_back(k);
            }
            const std::uint64_t before = batch.history.revision();
            app::setKeyframes(batch, idx, keys);
            CHECK(batch.history.revision() == before + 1);
            app::beginWidgetEdit(single);
            for (std::size_t j = 0; j < idx.size(); ++j) app::setKeyframe(single, idx[j], keys[j]);
            app::endWidgetEdit(single);
            CHECK(batch.document == single.document);
            REQUIRE(batch.path.duration() == doctest::Approx(single.path.duration()).epsilon(1e-12));
            for (int j = 0; j <= 20; ++j) {
                const double t = batch.path.duration() * j / 20.0;
                const glm::dvec3 a = batch.path.evaluate(t).position, b = single.path.evaluate(t).position;
                CHECK(glm::length(a - b) < 1e-9);
            }
            // Equal keys change nothing and record nothing.
            const std::uint64_t after = batch.history.revision();
            app::setKeyframes(batch, idx, keys);
            CHECK(batch.history.revision() == after);
            app::undoEdit(batch);
            CHECK(batch.document == stateWith(n).document);
        }
    }
}
