// Live sound under load: the worker policy, and the short form of the loaded
// benchmark (bench_audio --loaded): a shipped scene stepping on every worker while
// its events play through the clock-paced device, with no underrun.
#include <doctest/doctest.h>

#include <string>

#include "AppOptions.h"
#include "AudioLoadRun.h"
#include <minnaert/runtime/AudioPipeline.h>
#include <minnaert/runtime/Scene.h>

#if MN_HAVE_AUDIO && MN_HAVE_SPH

using namespace mn;
using namespace mn::app;
using namespace mn::runtime;

namespace {
const std::string kScenes = std::string(MN_SOURCE_DIR) + "/scenes/";
}

TEST_CASE(
    "audio load: with live sound, one core is left to the audio thread only where it cannot be real-time") {
    Scene scene;
    scene.path = "policy_test";
    scene.run.threads = 0;
    // Headless (offline sound): every worker, nothing probed.
    WorkerPolicy w = liveWorkerPolicy(scene, false);
    CHECK(w.workers == 0);
    CHECK_FALSE(w.liveSound);
    CHECK(w.text().find("no live sound") != std::string::npos);
    // Live with the priority policy off: one core left (when there is more than one).
    scene.modules.audio.threadPriority = audio::ThreadPriority::Normal;
    w = liveWorkerPolicy(scene, true);
    CHECK(w.liveSound);
    if (w.hardware > 1) {
        CHECK(w.workers == w.hardware - 1);
        CHECK(w.reserved);
        CHECK(w.text().find("one core left to the audio thread") != std::string::npos);
    }
    // Live, real-time where allowed: every core when SCHED_FIFO is granted.
    scene.modules.audio.threadPriority = audio::ThreadPriority::Realtime;
    w = liveWorkerPolicy(scene, true);
    MESSAGE(w.text());
    const bool fifo = w.audioThread.rfind("SCHED_FIFO", 0) == 0;
    CHECK(w.workers == (fifo || w.hardware == 1 ? 0u : w.hardware - 1));
    // An explicit worker count is kept.
    scene.run.threads = 3;
    CHECK(liveWorkerPolicy(scene, true).workers == 3);
    // No live sound when the scene has none.
    scene.modules.audio.output = audio::OutputKind::None;
    CHECK_FALSE(liveWorkerPolicy(scene, true).liveSound);
}

TEST_CASE(
    "audio load: short form, dam_break on every worker for 4 s of live sound through the paced device, no "
    "underrun") {
    AudioLoadOptions o;
    o.scene = kScenes + "dam_break.json";
    o.seconds = 4;
    o.device = "paced";
    const AudioLoadResult r = runAudioLoad(o);
    const AudioPipeline::LiveFigures& f = r.audio;
    MESSAGE(f.device << "; " << r.policy << "; load " << r.loadMean << "; callbacks " << f.callbacks
                     << ", late callbacks " << f.lateCallbacks << ", events " << f.eventsPushed << ", late "
                     << f.late << ", p99 " << 1e3 * f.latencyP99 << " ms, wake-up max " << 1e3 * f.wakeMax
                     << " ms");
    REQUIRE(f.live);
    CHECK(f.paced);
    CHECK(r.frames >= 1);
    CHECK(r.workers >= 1);
    CHECK(f.callbacks >= std::uint64_t(0.9 * r.wall / f.bufferSeconds));
    CHECK(f.underruns() == 0);
    CHECK(f.eventsDropped == 0);
    if (f.latencyCount > 0) CHECK(f.latencyP99 <= 0.015);
    CHECK(double(f.late) <= 0.01 * double(f.eventsPushed));
}

#endif
