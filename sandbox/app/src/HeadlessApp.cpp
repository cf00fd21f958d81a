#include "HeadlessApp.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include <minnaert/engine/Config.h>
#include <minnaert/engine/Trace.h>
#include <minnaert/audio/WavFile.h>
#if MN_HAVE_RENDER
#include <minnaert/render/OrbitCamera.h>
#endif

#include "AppOptions.h"
#include <minnaert/runtime/BubblePipeline.h>
#include "ExitCode.h"
#include "FrameRenderer.h"
#include "Interrupt.h"
#include "Progress.h"
#include <minnaert/runtime/SceneRunner.h>
#include "output/BubbleEventCsv.h"
#include <minnaert/runtime/Plausibility.h>
#include "output/MetricsWriter.h"
#include "output/Mp4Encoder.h"
#include "output/SoundReport.h"
#include "output/OutputDir.h"
#include <minnaert/runtime/OutputError.h>
#include "output/VtuWriter.h"

namespace mn::app {
using namespace mn::runtime;
namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

// Intervals in whole frames (at least one), so captures land on frame ends.
std::uint64_t everyFrames(double interval, double frameDt) {
    return std::max<std::uint64_t>(1, std::uint64_t(std::llround(interval / frameDt)));
}

struct RunState {
    std::string status = "ok";
    std::string error;
    int exitCode = kExitOk;
    std::vector<std::string> warnings;
    std::uint64_t pngFrames = 0, snapshots = 0;
    double simulationWall = 0, outputWall = 0, renderWall = 0;
};

}  // namespace

int runHeadless(const Scene& scene, const AppOptions& options) {
    const RunConfig& run = scene.run;
    const OutputConfig& oc = run.output;
    RunState st;

    std::optional<OutputDir> out;
    try {
        out.emplace(oc.dir);
        out->clearPrevious();
    } catch (const OutputError& e) {
        std::cerr << "minnaert-sandbox: " << e.what() << '\n';
        return kExitDeviceOrOutput;
    }

    std::unique_ptr<SceneRunner> runner;
    try {
        // Frames asked for: render.prepare builds the pictures' CPU side in the frame graph.
        runner = std::make_unique<SceneRunner>(
            scene, RunnerOptions{.audio = oc.wav ? AudioPipeline::Mode::Offline : AudioPipeline::Mode::None,
                                 .frames = oc.framesEvery > 0});
    } catch (const ConfigError& e) {
        std::cerr << "minnaert-sandbox: " << e.what() << '\n';
        return kExitBadInput;
    } catch (const OutputError& e) {  // the audio output for sound.wav cannot be opened
        std::cerr << "minnaert-sandbox: " << e.what() << '\n';
        return kExitDeviceOrOutput;
    } catch (const std::exception& e) {
        std::cerr << "minnaert-sandbox: " << scene.path << ": the scene could not be set up: " << e.what() << '\n';
        return kExitSimulationFailed;
    }
    std::unique_ptr<audio::WavWriter> wav;
    std::unique_ptr<SoundAnalyzer> sound;  // sound_report.json
    std::unique_ptr<BubbleEventCsv> csv;
    std::unique_ptr<PvdIndex> pvd;
    std::unique_ptr<FrameRenderer> renderer;
    try {
        if (oc.wav) {
            sound = std::make_unique<SoundAnalyzer>(runner->audio().sampleRate(), run.frameDt());
            try {
                // 16-bit PCM, its header current after every frame (an interrupted run leaves a valid file).
                wav = std::make_unique<audio::WavWriter>(out->file("sound.wav"), runner->audio().channels(),
                                                         runner->audio().sampleRate(),
                                                         audio::WavFormat{.pcm16 = true, .headerAlwaysCurrent = true});
            } catch (const std::runtime_error& e) {
                throw OutputError(e.what());
            }
        }
        if (oc.bubbleEvents) csv = std::make_unique<BubbleEventCsv>(out->file("bubble_events.csv"));
        if (oc.snapshotsEvery > 0) pvd = std::make_unique<PvdIndex>(out->file("particles.pvd"));
    } catch (const OutputError& e) {
        std::cerr << "minnaert-sandbox: " << e.what() << '\n';
        return kExitDeviceOrOutput;
    }
    if (oc.framesEvery > 0) {
        std::string why;
        renderer = FrameRenderer::createHeadless(scene, &why);
        if (!renderer) {
            // Frames were asked for: a run without them is not the run asked for (exit 4).
#if MN_HAVE_RENDER
            std::cerr << "minnaert-sandbox: cannot make PNG frames (" << scene.modules.render.width << " x "
                      << scene.modules.render.height << ", " << scene.modules.render.samples
                      << " samples): " << why << "; --frames-every 0 runs without frames\n";
            return kExitDeviceOrOutput;
#else
            st.warnings.push_back("no PNG frames: " + why);
            std::cerr << "minnaert-sandbox: warning: no PNG frames: " << why << '\n';
#endif
        }
    }

    // metrics.json exists from the start ("status": "running"), padded, so that its
    // final version can take the same disk blocks when the disk is full by then.
    if (oc.metrics) {
        try {
            reserveMetricsFile(out->file("metrics.json"), run.name, scene.path);
        } catch (const OutputError& e) {
            std::cerr << "minnaert-sandbox: " << e.what() << '\n';
            return kExitDeviceOrOutput;
        }
    }
    // The trace goes to disk frame by frame (every event kept, whatever the run's length).
    std::unique_ptr<TraceFile> traceFile;
    if (oc.trace) {
        traceFile = std::make_unique<TraceFile>(runner->engine().trace(), out->file("trace.json"));
        if (!traceFile->ok()) {
            std::cerr << "minnaert-sandbox: " << traceFile->error() << '\n';
            return kExitDeviceOrOutput;
        }
        // After every step, not only every frame: a frame of a big scene records more
        // events on one lane than a lane holds.
        runner->setStepHook([t = traceFile.get()] { t->drain(); });
    }

#if MN_HAVE_RENDER
    {
        // The listener sits at the scene's camera, so stereo matches the picture.
        const render::OrbitCamera cam(scene.modules.render.camera);
        const Vec3f e = cam.eye(), f = cam.forward(), u = cam.up();
        const float p[3] = {e.x, e.y, e.z}, fw[3] = {f.x, f.y, f.z}, up[3] = {u.x, u.y, u.z};
        runner->audio().setListener(p, fw, up);
    }
#endif
    const double frameDt = run.frameDt();
    const std::uint64_t frames = std::max<std::uint64_t>(
        1, std::uint64_t(std::ceil(run.duration / frameDt - 1e-9)));
    const std::uint64_t pngEvery = everyFrames(oc.framesEvery, frameDt);
    const std::uint64_t snapEvery = everyFrames(oc.snapshotsEvery, frameDt);

    std::cerr << describeScene(scene) << "\n  headless: " << frames << " frames, outputs in "
              << oc.dir << "/\n";
    if (wav) std::cerr << "  sound: " << runner->audio().description() << '\n';
    for (const std::string& k : scene.ignoredSections)
        std::cerr << "  note: section '" << k << "' ignored (its module is not built)\n";

    Progress progress(double(frames) * frameDt, !options.quiet);
    ParticleSnapshot snap;
    std::vector<float> audio;
    const auto t0 = Clock::now();

    auto writeSnapshot = [&]() {
        runner->snapshot(snap);
        writeVtu(out->snapshotPath(int(st.snapshots)), snap);
        pvd->add(runner->time(), out->snapshotRelative(int(st.snapshots)));
        ++st.snapshots;
    };

    // Frame k of the PNGs (and of the MP4, shown at k / fps) is the state at t = k x pngEvery x frameDt,
    // starting with the initial state, so that a voice (placed at its event's simulation time) sounds
    // when the MP4 shows the frame that first has the bubble, not one frame later.
    auto writePngFrame = [&]() {
        const auto r0 = Clock::now();
        renderer->renderAndSave(*runner, out->framePath(int(st.pngFrames)));
        st.renderWall += seconds(Clock::now() - r0);
        ++st.pngFrames;
    };

    try {
        if (pvd) writeSnapshot();  // the initial state
        if (renderer) writePngFrame();
        for (std::uint64_t f = 0; f < frames; ++f) {
            if (interruptRequested()) {
                st.status = "interrupted";
                st.exitCode = kExitInterrupted;
                break;
            }
            const std::uint64_t done = f + 1;
            if (renderer) renderer->beforeFrame(*runner, done % pngEvery == 0);
            const auto s0 = Clock::now();
            try {
                runner->advanceFrame();
            } catch (...) {
                st.simulationWall += seconds(Clock::now() - s0);
                throw;
            }
            const auto s1 = Clock::now();
            st.simulationWall += seconds(s1 - s0);

            if (wav) {
                // What the report knows of the simulation: the voices it asked for and the
                // impacts that entrained air (sound_report.json).
                for (const AudioPipeline::VoiceSpan& v : runner->audio().lastVoiceSpans())
                    sound->addVoice(v.start, v.end);
                if (runner->bubbles())
                    for (double t : runner->bubbles()->impactTimes()) sound->addImpact(t);
                runner->audio().renderTo(runner->time(), audio);
                try {
                    wav->write(audio);
                } catch (const std::runtime_error& e) {
                    throw OutputError(e.what());
                }
                sound->addSamples(audio);
                sound->setLimiter(runner->audio().limitedFrames());
            }
            if (csv) {
                for (const BubbleEventRow& r : runner->frameEvents()) csv->add(r);
                csv->flush();
            }
            if (traceFile && !traceFile->drain()) throw OutputError(traceFile->error());  // also after the frame systems
            if (renderer && done % pngEvery == 0) writePngFrame();
            if (pvd && done % snapEvery == 0) writeSnapshot();
            st.outputWall += seconds(Clock::now() - s1);

            std::ostringstream extra;
            extra << runner->particleCount() << " particles, " << runner->bubbleCount()
                  << " bubbles, " << runner->totalEvents() << " events";
            progress.update(double(done) * frameDt, extra.str());
        }
    } catch (const SimulationError& e) {
        st.status = "failed";
        st.error = e.what();
        st.exitCode = kExitSimulationFailed;
    } catch (const OutputError& e) {
        st.status = "failed";
        st.error = e.what();
        st.exitCode = kExitDeviceOrOutput;
    } catch (const std::exception& e) {
        st.status = "failed";
        st.error = e.what();
        st.exitCode = kExitSimulationFailed;
    }
    const double wall = seconds(Clock::now() - t0);
    progress.finish("");
    if (!st.error.empty()) std::cerr << "minnaert-sandbox: run " << st.status << " at t = "
                                     << runner->time() << " s: " << st.error << '\n';
    if (st.status == "interrupted")
        std::cerr << "minnaert-sandbox: interrupted at t = " << runner->time()
                  << " s; finalising outputs\n";

    // Finalise: every output is valid whatever happened above.
    int finalCode = st.exitCode;
    auto noteOutputError = [&](const std::exception& e) {
        std::cerr << "minnaert-sandbox: " << e.what() << '\n';
        if (finalCode == kExitOk) finalCode = kExitDeviceOrOutput;
    };
    try {
        if (wav) wav->close();
        if (csv) csv->flush();
    } catch (const std::exception& e) {
        noteOutputError(e);
    }
    std::optional<SoundFigures> soundFigures;
    if (sound) {
        soundFigures = sound->figures();
        try {
            writeJsonFile(out->file("sound_report.json"), sound->report());
        } catch (const std::exception& e) {
            noteOutputError(e);
        }
    }
    FrameCost frameCost;
    std::size_t diffuse = 0;
    const bool drew = renderer != nullptr;
    if (renderer) frameCost = renderer->cost(), diffuse = renderer->diffuseParticles();
    renderer.reset();

    const double simTime = runner->time();
    std::string mp4Path;
    if (oc.mp4 != "off" && st.pngFrames >= 2 && st.status != "failed") {
        if (ffmpegAvailable()) {
            std::string err;
            const double fps = 1.0 / (double(pngEvery) * frameDt);
            if (encodeMp4(out->file("frames/frame_%05d.png"), fps,
                          wav && pngEvery == 1 ? wav->path() : std::string(), out->file("run.mp4"),
                          &err))
                mp4Path = out->file("run.mp4");
            else
                st.warnings.push_back("no MP4: " + err);
        } else {
            st.warnings.push_back("no MP4: ffmpeg is not on PATH");
        }
    }

    // The trace before metrics.json: on a full disk, its removed temporary file frees space.
    bool traceWritten = false;
    if (traceFile) {
        runner->setStepHook({});
        runner->audio().stop();  // its thread records into the trace: the last events in
        std::string err;
        traceWritten = traceFile->finish(&err);
        if (!traceWritten) noteOutputError(OutputError(out->file("trace.json") + ": " + err));
    }
    // A run that left the plausible range says so (the sweep's stability classifier
    // and the density error): status "implausible", with the reasons as warnings.
    Plausibility& plausibility = runner->plausibility();
    if (st.status == "ok" && !plausibility.plausible()) {
        st.status = "implausible";
        for (const std::string& p : plausibility.problems()) {
            st.warnings.push_back(p);
            std::cerr << "minnaert-sandbox: warning: " << p << '\n';
        }
    }
    for (const std::string& w : scene.warnings) st.warnings.insert(st.warnings.begin(), w);
    if (oc.metrics) {
        nlohmann::json m;
        m["scene"] = run.name;
        m["sceneFile"] = scene.path;
        m["status"] = st.status;
        m["exitCode"] = st.exitCode;
        if (!st.error.empty()) m["error"] = st.error;
        m["mode"] = "headless";
        m["modules"] = builtModules();
        m["threads"] = runner->threadCount();
        m["frameRate"] = run.frameRate;
        m["frames"] = runner->frameIndex();
        m["steps"] = runner->engine().stepCount();
        m["simulatedTime"] = simTime;
        m["wallTime"] = wall;
        m["simulationWallTime"] = st.simulationWall;
        m["outputWallTime"] = st.outputWall;
        m["renderWallTime"] = st.renderWall;
        m["realTimeFactor"] = wall > 0 ? simTime / wall : 0.0;
        m["simulationRealTimeFactor"] = st.simulationWall > 0 ? simTime / st.simulationWall : 0.0;
        m["systems"] = timingsToJson(runner->engine().timings());
        if (frameCost.frames() > 0) m["frameCost"] = frameCost.json();
        m["counts"] = runner->statsJson();
        if (drew) m["counts"]["diffuse"] = diffuse;
        m["audio"] = runner->audio().description();
        m["estimate"] = {{"particles", scene.estimate.total()}, {"bytes", scene.estimate.bytes}};
        m["outputs"] = {{"dir", oc.dir},
                        {"pngFrames", st.pngFrames},
                        {"framesEvery", double(pngEvery) * frameDt},
                        {"snapshots", st.snapshots},
                        {"snapshotsEvery", double(snapEvery) * frameDt},
                        {"wavSamples", wav ? wav->framesWritten() : 0},
                        {"sampleRate", wav ? wav->sampleRate() : 0},
                        {"wavPeak", wav ? wav->peak() : 0.0f},
                        {"bubbleEvents", csv ? csv->rows() : 0},
                        {"mp4", mp4Path}};
        m["stability"] = plausibility.json();
        if (oc.trace) {
            const Trace& tr = runner->engine().trace();
            nlohmann::json lanes = nlohmann::json::array();
            for (std::size_t l = 0; l < tr.laneCount(); ++l) lanes.push_back(tr.laneName(l));
            m["trace"] = {{"file", traceWritten ? out->file("trace.json") : std::string()},
                          {"recordedEvents", tr.recordedEvents()},
                          {"writtenEvents", traceFile ? traceFile->written() : 0},
                          {"droppedEvents", tr.droppedEvents()},
                          {"lanes", lanes}};
            if (tr.droppedEvents() > 0)
                st.warnings.push_back("the trace dropped " + std::to_string(tr.droppedEvents()) + " events");
        }
        m["peakResidentBytes"] = peakResidentBytes();
        m["warnings"] = st.warnings;
        try {
            writeMetricsFile(out->file("metrics.json"), m);
        } catch (const std::exception& e) {
            noteOutputError(e);
        }
    }

    std::ostringstream summary;
    summary.precision(3);
    summary << "simulated " << simTime << " s in " << wall << " s (x" << (wall > 0 ? simTime / wall : 0)
            << " real time) on " << runner->threadCount() << " thread(s)\n"
            << "outputs in " << std::filesystem::absolute(oc.dir).lexically_normal().string() << "/:";
    if (st.pngFrames) summary << "\n  frames/frame_*.png   " << st.pngFrames << " PNG frames";
    if (frameCost.frames() > 0) summary << "\n  per frame (mean ms)  " << frameCost.summary();
    if (wav)
        summary << "\n  sound.wav            " << double(wav->framesWritten()) / wav->sampleRate()
                << " s, " << wav->sampleRate() << " Hz, peak " << wav->peak();
    if (soundFigures) {
        const SoundFigures& f = *soundFigures;
        summary << "\n  sound_report.json    ";
        if (std::isfinite(f.peakDb)) summary << "peak " << f.peakDb << " dBFS";
        else summary << "silent";
        if (f.loudnessLufs) summary << ", " << *f.loudnessLufs << " LUFS";
        summary << ", " << f.impactsHeard << "/" << f.impacts.size() << " impacts heard, "
                << (f.ok ? "checks pass" : "checks FAIL (see the file)");
    }
    if (oc.trace) summary << "\n  trace.json           thread trace (ui.perfetto.dev, chrome://tracing)";
    if (oc.metrics) summary << "\n  metrics.json         timings, counts, real-time factor";
    if (csv) summary << "\n  bubble_events.csv    " << csv->rows() << " bubble events";
    if (pvd) summary << "\n  particles.pvd        " << st.snapshots << " snapshots (ParaView)";
    if (!mp4Path.empty()) summary << "\n  run.mp4              frames and sound";
    for (const std::string& w : st.warnings) summary << "\n  note: " << w;
    std::cout << summary.str() << std::endl;
    return finalCode;
}

}  // namespace mn::app
