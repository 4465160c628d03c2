#include <doctest/doctest.h>

#include "campath/keyframe_list.h"

using campath::Keyframe;
using campath::KeyframeList;

namespace {
Keyframe withVelocity(double v) {
    Keyframe k;
    k.velocity = v;
    return k;
}
std::vector<double> velocities(const KeyframeList& list) {
    std::vector<double> out;
    for (const Keyframe& k : list.keys()) out.push_back(k.velocity);
    return out;
}
}  // namespace

TEST_CASE("keyframe list: empty list has no current item and refuses navigation") {
    KeyframeList list;
    CHECK(list.empty());
    CHECK(list.current() == KeyframeList::npos);
    CHECK_FALSE(list.first());
    CHECK_FALSE(list.previous());
    CHECK_FALSE(list.next());
    CHECK_FALSE(list.last());
    CHECK_FALSE(list.removeCurrent());
    CHECK_FALSE(list.setCurrent(0));
}

TEST_CASE("keyframe list: insert goes after the current key and becomes current") {
    KeyframeList list;
    CHECK(list.insert(withVelocity(1)) == 0);
    CHECK(list.insert(withVelocity(2)) == 1);
    CHECK(list.insert(withVelocity(3)) == 2);
    CHECK(velocities(list) == std::vector<double>{1, 2, 3});
    REQUIRE(list.setCurrent(0));
    CHECK(list.insert(withVelocity(9)) == 1);
    CHECK(list.current() == 1);
    CHECK(velocities(list) == std::vector<double>{1, 9, 2, 3});
}

TEST_CASE("keyframe list: insert empty keyframe is all zero after the current one") {
    KeyframeList list({withVelocity(1), withVelocity(2)});
    CHECK(list.current() == 0);
    CHECK(list.insertEmpty() == 1);
    const Keyframe& k = list[1];
    CHECK(k.position == glm::dvec3(0.0));
    CHECK(k.lookAt == glm::dvec3(0.0));
    CHECK(k.velocity == 0.0);
    CHECK(k.tangentLength == 0.0);
    CHECK(k.roll == 0.0);
    CHECK(k.fov == 60.0);
    CHECK(list.size() == 3);
}

TEST_CASE("keyframe list: delete makes the next current, or the previous when it was last") {
    KeyframeList list({withVelocity(1), withVelocity(2), withVelocity(3)});
    REQUIRE(list.setCurrent(1));
    CHECK(list.removeCurrent());
    CHECK(velocities(list) == std::vector<double>{1, 3});
    CHECK(list.current() == 1);  // the next one (3)
    CHECK(list.removeCurrent());
    CHECK(velocities(list) == std::vector<double>{1});
    CHECK(list.current() == 0);  // it was last: the previous one
    CHECK(list.removeCurrent());
    CHECK(list.empty());
    CHECK(list.current() == KeyframeList::npos);
}

TEST_CASE("keyframe list: first, previous, next, last") {
    KeyframeList list({withVelocity(1), withVelocity(2), withVelocity(3)});
    CHECK(list.last());
    CHECK(list.current() == 2);
    CHECK_FALSE(list.next());
    CHECK(list.current() == 2);
    CHECK(list.previous());
    CHECK(list.current() == 1);
    CHECK(list.first());
    CHECK(list.current() == 0);
    CHECK_FALSE(list.previous());
    CHECK(list.next());
    CHECK(list.current() == 1);
}
