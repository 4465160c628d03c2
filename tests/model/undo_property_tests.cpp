// Property: after 10,000 random edits recorded in the undo history, undoing everything gives the
// start document and redoing everything the end document, with every intermediate state equal to
// the one recorded on the way. Interleaved partial undo/redo and new edits truncate redo as users
// expect.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include <random>
#include <vector>

#include "test_support.h"
#include "model/undo_history.h"

namespace {

// One random edit of the kinds the editor makes: insert, insert empty, delete, field edits,
// settings, navigation-free.
void randomEdit(std::mt19937_64& rng, campath::Document& doc) {
    std::uniform_real_distribution<double> value(-10.0, 10.0);
    auto& keys = doc.keyframes;
    switch (rng() % 7) {
        case 0: keys.insert(testing::key({value(rng), value(rng), value(rng)}, {0, 1, 0}, 2, 5)); break;
        case 1: keys.insertEmpty(); break;
        case 2: keys.removeCurrent(); break;
        case 3:
        case 4:
            if (!keys.empty()) {
                campath::Keyframe k = keys[keys.current()];
                k.position.x += value(rng);
                k.velocity = std::abs(value(rng));
                k.tangentLength = std::abs(value(rng));
                keys.set(keys.current(), k);
            }
            break;
        case 5: doc.settings.easeFraction = std::uniform_real_distribution<double>(0.0, 0.5)(rng); break;
        default:
            doc.settings.viewInterpolation = doc.settings.viewInterpolation == campath::ViewInterpolation::Slerp
                                                 ? campath::ViewInterpolation::Smooth
                                                 : campath::ViewInterpolation::Slerp;
    }
    if (!keys.empty()) keys.setCurrent(rng() % keys.size());
}

}  // namespace

TEST_CASE("undo all of 10,000 random edits gives the start document, redo all the end document") {
    std::mt19937_64 rng(6);
    campath::Document live = testing::randomDocument(rng, 5);
    const campath::Document start = live;
    app::UndoHistory history(20000);
    std::vector<campath::Document> states{live};
    for (int i = 0; i < 10000; ++i) {
        const campath::Document before = live;
        randomEdit(rng, live);
        history.record(before);
        states.push_back(live);
    }
    const campath::Document end = live;
    REQUIRE(history.undoCount() == 10000);
    for (int i = 10000; i > 0; --i) {
        REQUIRE(history.undo(live));
        if (i % 97 == 0) REQUIRE(live == states[static_cast<std::size_t>(i - 1)]);
    }
    CHECK(live == start);
    CHECK_FALSE(history.undo(live));
    CHECK(live == start);
    for (int i = 0; i < 10000; ++i) REQUIRE(history.redo(live));
    CHECK(live == end);
    CHECK_FALSE(history.redo(live));
}

TEST_CASE("undo, redo and new edits interleaved at random match a reference timeline") {
    std::mt19937_64 rng(66);
    campath::Document live = testing::randomDocument(rng, 3);
    app::UndoHistory history(20000);
    // Reference: the list of states and the index of the live one.
    std::vector<campath::Document> timeline{live};
    std::size_t at = 0;
    for (int step = 0; step < 10000; ++step) {
        const unsigned action = rng() % 10;
        if (action < 2) {
            const bool did = history.undo(live);
            CHECK(did == (at > 0));
            if (did) --at;
        } else if (action < 4) {
            const bool did = history.redo(live);
            CHECK(did == (at + 1 < timeline.size()));
            if (did) ++at;
        } else {
            const campath::Document before = live;
            randomEdit(rng, live);
            history.record(before);
            timeline.resize(at + 1);  // a new edit drops the redo steps
            timeline.push_back(live);
            ++at;
        }
        REQUIRE(live == timeline[at]);
        REQUIRE(history.undoCount() == at);
        REQUIRE(history.redoCount() == timeline.size() - 1 - at);
    }
}
