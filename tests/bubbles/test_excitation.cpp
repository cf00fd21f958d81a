// Excitation of bubble events: a pinch-off rings, an open cavity or the initial
// air does not, coalescence follows the smaller parent, pops are quiet, and
// storms at the resolution limit ring no more than once per retrigger interval.
#include <doctest/doctest.h>

#include <cmath>
#include <stdexcept>

#include <vector>

#include "minnaert/acoustics/BubbleAcoustics.h"
#include "minnaert/bubbles/EventAcoustics.h"
#include "minnaert/bubbles/Excitation.h"
#include "minnaert/engine/Config.h"

using namespace mn;
using namespace mn::bubbles;

namespace {
BubbleEvent event(BubbleEventKind kind, std::uint32_t id, double t, float radius, float depth, std::uint32_t other = 0,
                  std::uint8_t flags = 0) {
    BubbleEvent e;
    e.kind = kind;
    e.bubbleId = id;
    e.otherId = other;
    e.time = t;
    e.radius = radius;
    e.depth = depth;
    e.flags = flags;
    e.position = {0.1f * float(id % 7), 0.1f, 0.0f};
    return e;
}
}  // namespace

TEST_CASE("Excitation: a submerged birth rings fully, an open cavity and the initial air do not") {
    Excitation x;
    CHECK(x.factor(event(BubbleEventKind::Created, 1, 0.1, 0.002f, 0.05f)) == 1.0f);
    // centre less than a radius below the surface: an open cavity, and its pop is silent too
    CHECK(x.factor(event(BubbleEventKind::Created, 2, 0.1, 0.02f, 0.015f)) == 0.0f);
    CHECK(x.factor(event(BubbleEventKind::Popped, 2, 0.2, 0.02f, 0.0f, 0, kAtSurface)) == 0.0f);
    // the scene's initial air: no pinch-off, but a real bubble that pops
    CHECK(x.factor(event(BubbleEventKind::Created, 3, 0.0, 0.02f, 0.1f, 0, kInitial)) == 0.0f);
    CHECK(x.factor(event(BubbleEventKind::Popped, 3, 0.5, 0.02f, 0.0f, 0, kAtSurface)) == x.config().popped);
    // a pop at the surface is quiet against the ring; one under water (vanished) is silent
    CHECK(x.factor(event(BubbleEventKind::Popped, 1, 0.3, 0.002f, 0.001f, 0, kAtSurface)) < 0.2f);
    CHECK(x.factor(event(BubbleEventKind::Created, 4, 0.3, 0.002f, 0.05f)) == 1.0f);
    CHECK(x.factor(event(BubbleEventKind::Popped, 4, 0.6, 0.002f, 0.05f)) == 0.0f);
    CHECK(x.tracked() == 0);  // every ended bubble is forgotten
}

TEST_CASE("Excitation: coalescence scales with the smaller parent (Czerski 2011)") {
    Excitation x;
    x.factor(event(BubbleEventKind::Created, 1, 0.0, 0.004f, 0.1f));
    x.factor(event(BubbleEventKind::Created, 2, 0.0, 0.002f, 0.1f));
    // 4 mm absorbs 2 mm: R = cbrt(64 + 8) mm, the smaller parent is 2 mm
    BubbleEvent m = event(BubbleEventKind::Merged, 1, 1.0, float(std::cbrt(72.0)) * 1e-3f, 0.1f, 2);
    m.otherRadius = 0.002f;
    CHECK(x.factor(m) == doctest::Approx(x.config().merged * 2.0 / std::cbrt(72.0)).epsilon(1e-4));
    // the same merge the other way round (the big one absorbed): still the 2 mm parent
    Excitation y;
    y.factor(event(BubbleEventKind::Created, 1, 0.0, 0.002f, 0.1f));
    y.factor(event(BubbleEventKind::Created, 2, 0.0, 0.004f, 0.1f));
    m.otherRadius = 0.004f;
    CHECK(y.factor(m) == doctest::Approx(y.config().merged * 2.0 / std::cbrt(72.0)).epsilon(1e-3));
}

TEST_CASE("Excitation: a flickering cluster rings at most once per retrigger interval") {
    Excitation x;
    const double dt = 1.0 / 30;
    int rings = 0;
    if (x.factor(event(BubbleEventKind::Created, 1, 0.0, 0.02f, 0.1f)) > 0) ++rings;
    std::uint32_t next = 2;
    // split off a fragment and merge it back, every frame, for 3 s
    for (int f = 1; f <= 90; ++f) {
        const double t = f * dt;
        const std::uint32_t frag = next++;
        BubbleEvent s = event(BubbleEventKind::Split, frag, t, 0.01f, 0.1f, 1);
        s.otherRadius = 0.02f;
        if (x.factor(s) > 0) ++rings;
        BubbleEvent m = event(BubbleEventKind::Merged, 1, t + 0.5 * dt, 0.021f, 0.1f, frag);
        m.otherRadius = 0.01f;
        if (x.factor(m) > 0) ++rings;
    }
    const double seconds = 90 * dt;
    CHECK(rings >= 2);  // it does ring again once the interval has passed
    CHECK(rings <= 1 + int(std::ceil(seconds / x.config().retrigger)));
    CHECK(x.tracked() == 1);
}

TEST_CASE("Excitation: a pocket found again where one just popped is the same air") {
    Excitation x;
    BubbleEvent a = event(BubbleEventKind::Created, 1, 0.0, 0.02f, 0.05f);
    CHECK(x.factor(a) == 1.0f);
    BubbleEvent pop = a;
    pop.kind = BubbleEventKind::Popped;
    pop.time = 0.1;
    pop.flags = kAtSurface;
    CHECK(x.factor(pop) > 0.0f);
    // the same place 0.05 s later: silent, and so is its next pop
    BubbleEvent again = a;
    again.bubbleId = 2;
    again.time = 0.15;
    CHECK(x.factor(again) == 0.0f);
    BubbleEvent pop2 = again;
    pop2.kind = BubbleEventKind::Popped;
    pop2.time = 0.2;
    pop2.flags = kAtSurface;
    CHECK(x.factor(pop2) == 0.0f);
    // 0.5 m away at once, or the same place a second later: a new pinch-off
    BubbleEvent far = a;
    far.bubbleId = 3;
    far.time = 0.21;
    far.position = a.position + Vec3f{0.5f, 0, 0};
    CHECK(x.factor(far) == 1.0f);
    BubbleEvent later = a;
    later.bubbleId = 4;
    later.time = 1.2;
    CHECK(x.factor(later) == 1.0f);
    // sub-grid bubbles are spawned by the model, never re-found
    BubbleEvent sub = event(BubbleEventKind::Created, 0x80000001u, 0.16, 0.001f, 0.05f, 0, kSubgrid);
    sub.position = a.position;
    CHECK(x.factor(sub) == 1.0f);
}

TEST_CASE("Excitation: bad settings name the field") {
    ExcitationConfig c;
    c.merged = -1;
    CHECK_THROWS_WITH_AS(Excitation{c}, doctest::Contains("merged"), std::invalid_argument);
    c = {};
    c.retrigger = -0.1;
    CHECK_THROWS_WITH_AS(Excitation{c}, doctest::Contains("retrigger"), std::invalid_argument);
}

TEST_CASE("endedBubble: a burst, an escaped void and an absorbed bubble stop ringing; a handed-over one rings on") {
    CHECK(endedBubble(event(BubbleEventKind::Popped, 5, 1.0, 0.01f, 0.0f, 0, kAtSurface)) == 5);
    CHECK(endedBubble(event(BubbleEventKind::Popped, 5, 1.0, 0.01f, 0.1f)) == 5);  // resolved, vanished: its air escaped
    CHECK(endedBubble(event(BubbleEventKind::Popped, 5, 1.0, 0.01f, 0.1f, 0, kHandedOver)) == 0);
    CHECK(endedBubble(event(BubbleEventKind::Popped, 0x80000005u, 1.0, 1e-3f, 0.1f, 0, kSubgrid)) == 0);  // dissolved
    CHECK(endedBubble(event(BubbleEventKind::Popped, 0x80000005u, 1.0, 1e-3f, 0.0f, 0, kSubgrid | kAtSurface)) ==
          0x80000005u);
    CHECK(endedBubble(event(BubbleEventKind::Merged, 5, 1.0, 0.01f, 0.1f, 9)) == 9);
    CHECK(endedBubble(event(BubbleEventKind::Created, 5, 1.0, 0.01f, 0.1f)) == 0);
    CHECK(endedBubble(event(BubbleEventKind::Split, 6, 1.0, 0.01f, 0.1f, 5)) == 0);
}

TEST_CASE("maxAmplitude caps an event's amplitude after its excitation; small bubbles keep theirs") {
    acoustics::AcousticsConfig c;
    c.amplitudeScale = 1.8;
    c.maxAmplitude = 0.35;
    const acoustics::BubbleAcoustics ac(c);
    Excitation ex{ExcitationConfig{}};
    std::vector<BubbleEvent> events = {event(BubbleEventKind::Created, 1, 0.1, 0.017f, 0.05f),
                                       event(BubbleEventKind::Created, 2, 0.1, 0.0004f, 0.05f)};
    fillAcoustics(ac, events, &ex);
    // R = 17 mm: 1.8 x 17 = 30.6 uncapped; 0.4 mm: 0.72, also above the ceiling.
    CHECK(events[0].amplitude == doctest::Approx(0.35f));
    CHECK(events[1].amplitude == doctest::Approx(0.35f));
    std::vector<BubbleEvent> tiny = {event(BubbleEventKind::Created, 3, 0.1, 0.0001f, 0.05f)};
    fillAcoustics(ac, tiny, &ex);
    CHECK(tiny[0].amplitude == doctest::Approx(1.8f * 0.1f * ExcitationConfig{}.created));
    // The pitch is the radius's whatever the ceiling.
    acoustics::AcousticsConfig open = c;
    open.maxAmplitude = 0;
    std::vector<BubbleEvent> again = {event(BubbleEventKind::Created, 4, 0.1, 0.017f, 0.05f)};
    Excitation ex2{ExcitationConfig{}};
    fillAcoustics(acoustics::BubbleAcoustics(open), again, &ex2);
    CHECK(again[0].amplitude > 30.0f);
    CHECK(again[0].frequency == doctest::Approx(events[0].frequency));
    // 0 < maxAmplitude < minAmplitude is refused.
    auto bad = ConfigReader::fromString(R"({"acoustics": {"maxAmplitude": 0.0001}})");
    CHECK_THROWS_AS(acoustics::readAcousticsConfig(bad), ConfigError);
}
