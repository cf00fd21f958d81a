// bench_audio: voices mixed per core in real time, the callback's share of its
// buffer period, push-to-first-sample latency through the SDL callback, offline
// rendering speed. Prints figures and writes CSV (default out/bench/audio.csv).
//
//   bench_audio [--csv PATH] [--seconds S] [--quick] [--interpolation none|linear|cubic]
//
// Loaded mode (docs/AUDIO.md "Under load"): live sound fed by a real simulation
// that keeps every worker busy, for S seconds of wall time (600 for the figure):
//
//   bench_audio --loaded [--seconds S] [--scene FILE] [--device paced|sdl] [--threads N]
//               [--priority realtime|raised|normal] [--buffer FRAMES] [--latency SECONDS]
//               [--label TEXT] [--csv PATH] [--strict]
//
// It prints underruns, xruns, late events and the latency from each event's due
// moment to its first sample (p50/p99/max), and appends one row to the CSV
// (default out/bench/audio_load.csv; sandbox/tools/audio_load_table.py makes the
// docs table from it). --strict: exit 1 unless 0 underruns (paced device: buffers
// it needed before the callback filled them), late events under 0.1 % and p99 <= 15 ms.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <atomic>
#include <filesystem>
#include <memory>
#include <fstream>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>

#include "minnaert/audio/AudioStream.h"
#include "minnaert/audio/Mixer.h"
#include "minnaert/audio/PacedOutput.h"
#include "minnaert/audio/SdlOutput.h"
#include "minnaert/audio/WavFileOutput.h"

#if MN_BENCH_AUDIO_LOADED
#include "AudioLoadRun.h"
#endif

using namespace mn;
using namespace mn::audio;

namespace {

double threadSeconds() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}
double wallSeconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

struct Row {
    std::string metric;
    int voices;
    double value;
    std::string unit;
};

VoiceEvent randomTone(std::mt19937& rng, double time) {
    std::uniform_real_distribution<float> u(0, 1);
    VoiceEvent e;
    e.time = time;
    e.frequency = 100.0f * std::pow(160.0f, u(rng));  // 100 Hz .. 16 kHz, log-uniform
    e.damping = 0.5f;                                 // long rings: the pool stays full while measured
    e.glide = 0.1f;
    e.amplitude = 0.01f + 0.02f * u(rng);
    e.position = {4 * u(rng) - 2, 0, -1 - 2 * u(rng)};
    return e;
}

struct MixResult {
    double cpuPerBuffer, cpuPerBufferMean;     // [s] fastest batch, mean
    double voicesPerCore, voicesPerCoreMean;   // voices mixed in real time by one core
};

// N sounding voices rendered through AudioStream::render (the callback's code path).
MixResult measureMix(int voices, double audioSeconds, int bufferFrames, Interpolation mode) {
    AudioConfig c;
    c.interpolation = mode;
    c.output = OutputKind::None;
    c.voices = voices;
    c.bufferFrames = bufferFrames;
    c.pendingCapacity = std::max(voices, 64);
    c.eventCapacity = voices * 2;
    AudioStream stream(c, std::make_shared<WaveBank>());
    std::mt19937 rng(42);
    for (int i = 0; i < voices; ++i) stream.push(randomTone(rng, 0.0));
    std::vector<float> out(2 * std::size_t(bufferFrames));
    // Warm-up: start every voice and pass the attack.
    for (int b = 0; b < 16; ++b) stream.render(out.data(), bufferFrames);
    if (stream.mixer().activeVoices() != voices)
        std::fprintf(stderr, "warning: %d of %d voices active\n", stream.mixer().activeVoices(), voices);
    // The machine is shared: time batches of 8 buffers and keep the fastest batch (the
    // uncontended cost) as well as the mean.
    const int buffers = std::max(8, int(audioSeconds * c.sampleRate / bufferFrames));
    double best = 1e30, total = 0;
    int batches = 0;
    for (int b = 0; b + 8 <= buffers; b += 8, ++batches) {
        const double t0 = threadSeconds();
        for (int k = 0; k < 8; ++k) stream.render(out.data(), bufferFrames);
        const double dt = (threadSeconds() - t0) / 8;
        best = std::min(best, dt);
        total += dt;
    }
    const double period = bufferFrames / double(c.sampleRate);
    const double active = stream.mixer().activeVoices();
    return {best, total / batches, active * period / best, active * period / (total / batches)};
}

}  // namespace

#if MN_BENCH_AUDIO_LOADED
namespace {

int loadedRun(mn::app::AudioLoadOptions o, std::string csv, std::string label, bool strict) {
    o.report = [](double wall, const mn::runtime::AudioPipeline::LiveFigures& f) {
        std::printf("  %6.0f s: callbacks %llu, underruns %llu, late callbacks %llu, events %llu, late %llu, p99 %.2f ms, max %.2f ms\n",
                    wall, (unsigned long long)f.callbacks, (unsigned long long)f.underruns(),
                    (unsigned long long)f.lateCallbacks, (unsigned long long)f.eventsPushed, (unsigned long long)f.late,
                    1e3 * f.latencyP99, 1e3 * f.latencyMax);
        std::fflush(stdout);
    };
    std::printf("== loaded: live sound fed by %s, every worker busy, %.0f s of wall time\n", o.scene.c_str(), o.seconds);
    std::fflush(stdout);
    mn::app::AudioLoadResult r;
    try {
        r = mn::app::runAudioLoad(o);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "bench_audio: %s\n", e.what());
        return 1;
    }
    const auto& f = r.audio;
    std::printf("device: %s\n%s\n", f.device.c_str(), r.policy.c_str());
    std::printf("simulation: %s on %u workers, %.1f s simulated in %.1f s (x%.3f real time), %llu frames, %llu restarts\n",
                r.scene.c_str(), r.workers, r.simulated, r.wall, r.simulated / r.wall, (unsigned long long)r.frames,
                (unsigned long long)r.restarts);
    std::printf("machine load (1-min average): %.2f at start, mean %.2f, max %.2f, %.2f at end, on %u hardware threads\n",
                r.loadStart, r.loadMean, r.loadMax, r.loadEnd, r.hardware);
    std::printf("callbacks %llu (mean %.1f us, max %.1f us, %llu over their period)\n", (unsigned long long)f.callbacks,
                1e6 * f.callbackMean, 1e6 * f.callbackMax, (unsigned long long)f.overruns);
    std::printf("underruns %llu (%s), late callbacks %llu (started more than 1.5 periods after the previous one)\n",
                (unsigned long long)f.underruns(),
                f.paced ? "buffers the paced device needed before the callback had filled them"
                        : "no device queue to observe: the late callbacks",
                (unsigned long long)f.lateCallbacks);
    std::printf("frames with sound: %llu behind real time (each starts when handed over), %llu ahead (held to maxLead)\n",
                (unsigned long long)f.framesBehind, (unsigned long long)f.framesAhead);
    std::printf("events %llu (voices started %llu, dropped %llu, pending queue full %llu), late %llu (%.3f %%) in %llu callbacks, reanchors %llu, corrections %llu\n",
                (unsigned long long)f.eventsPushed, (unsigned long long)f.voicesStarted,
                (unsigned long long)f.eventsDropped, (unsigned long long)f.pendingFull, (unsigned long long)f.late,
                100 * r.lateFraction(),
                (unsigned long long)f.lateShifts, (unsigned long long)f.reanchors, (unsigned long long)f.clockCorrections);
    std::printf("event -> output latency (due -> first sample, %.1f ms configured + buffer %.1f ms): p50 %.2f ms, p99 %.2f ms, max %.2f ms (%llu voices)\n",
                1e3 * f.latencySeconds, 1e3 * f.bufferSeconds, 1e3 * f.latencyP50, 1e3 * f.latencyP99,
                1e3 * f.latencyMax, (unsigned long long)f.latencyCount);
    std::printf("push -> output (with the event's place in its frame): p50 %.2f ms, p99 %.2f ms, max %.2f ms\n",
                1e3 * f.pushP50, 1e3 * f.pushP99, 1e3 * f.pushMax);
    if (o.device == "paced")
        std::printf("paced device: wake-up after its time p99 %.3f ms, p99.9 %.3f ms, max %.3f ms; %llu wake-ups over 1 ms late\n",
                    1e3 * f.wakeP99, 1e3 * f.wakeP999, 1e3 * f.wakeMax, (unsigned long long)f.wakesOver1ms);
    const bool pass = f.underruns() == 0 && r.lateFraction() < 1e-3 && f.latencyP99 <= 0.015 && f.latencyCount > 0;
    std::printf("criteria (0 underruns, late events < 0.1 %%, p99 <= 15 ms): %s\n", pass ? "pass" : "FAIL");

    const std::filesystem::path p(csv);
    if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
    const bool fresh = !std::filesystem::exists(p) || std::filesystem::file_size(p) == 0;
    std::ofstream out(csv, std::ios::app);
    if (fresh)
        out << "label,scene,device,seconds,hardware,workers,priority,buffer_frames,latency_ms,load_start,load_mean,"
               "load_max,callbacks,underruns,late_callbacks,overruns,events,late,late_pct,p50_ms,p99_ms,max_ms,push_p99_ms,"
               "callback_mean_us,callback_max_us,wake_p999_ms,wake_max_ms,sim_rtf,restarts,pass\n";
    std::string prio = f.priority;
    for (char& c : prio)
        if (c == ',') c = ';';
    for (char& c : label)
        if (c == ',') c = ';';
    char line[1024];
    std::snprintf(line, sizeof line,
                  "%s,%s,%s,%.0f,%u,%u,%s,%d,%.1f,%.2f,%.2f,%.2f,%llu,%llu,%llu,%llu,%llu,%llu,%.4f,%.2f,%.2f,%.2f,%.2f,%.1f,%.1f,%.3f,%.3f,%.4f,%llu,%d\n",
                  label.c_str(), r.scene.c_str(), o.device.c_str(), r.wall, r.hardware, r.workers, prio.c_str(),
                  int(std::lround(f.bufferSeconds * 48000)), 1e3 * f.latencySeconds, r.loadStart, r.loadMean, r.loadMax,
                  (unsigned long long)f.callbacks, (unsigned long long)f.underruns(), (unsigned long long)f.lateCallbacks,
                  (unsigned long long)f.overruns, (unsigned long long)f.eventsPushed, (unsigned long long)f.late,
                  100 * r.lateFraction(), 1e3 * f.latencyP50, 1e3 * f.latencyP99, 1e3 * f.latencyMax, 1e3 * f.pushP99,
                  1e6 * f.callbackMean, 1e6 * f.callbackMax, 1e3 * f.wakeP999, 1e3 * f.wakeMax, r.simulated / r.wall,
                  (unsigned long long)r.restarts, pass ? 1 : 0);
    out << line;
    std::printf("appended to %s\n", csv.c_str());
    return strict && !pass ? 1 : 0;
}

}  // namespace
#endif

int main(int argc, char** argv) {
    std::string csv = "out/bench/audio.csv";
    double seconds = 2.0;
    bool quick = false, loaded = false;
    Interpolation mode = Interpolation::Linear;
    std::string interpolation = "linear";
    CLI::App app{"bench_audio: voices mixed per core, callback share, latency, offline speed; "
                 "--loaded: live sound fed by a real simulation (docs/AUDIO.md \"Under load\")"};
    app.add_option("--csv", csv, "CSV output (default out/bench/audio.csv; --loaded: out/bench/audio_load.csv, appended)");
    CLI::Option* secondsOpt = app.add_option("--seconds", seconds, "audio seconds per measurement (--loaded: wall time, default 60)")
                                  ->check(CLI::Number)->check(CLI::Range(1e-3, 1e9));
    app.add_flag("--quick", quick, "0.5 s per measurement");
    app.add_option("--interpolation", interpolation, "wave-table interpolation")
        ->check(CLI::IsMember({"none", "linear", "cubic"}));
    CLI::Option* loadedOpt = app.add_flag("--loaded", loaded, "live sound fed by a simulation on every worker");
#if MN_BENCH_AUDIO_LOADED
    mn::app::AudioLoadOptions lo;
    std::string label;
    bool strict = false;
    int threads = 0, loadedBuffer = 0;
    double latency = 0;
    app.add_option("--scene", lo.scene, "--loaded: the scene that feeds the sound")->needs(loadedOpt);
    app.add_option("--device", lo.device, "--loaded: the live device")->needs(loadedOpt)->check(CLI::IsMember({"paced", "sdl"}));
    CLI::Option* threadsOpt = app.add_option("--threads", threads, "--loaded: workers (default: the scene's policy)")
                                  ->needs(loadedOpt)->check(CLI::Number)->check(CLI::Range(1, 1024));
    app.add_option("--priority", lo.priority, "--loaded: the audio thread's priority")
        ->needs(loadedOpt)->check(CLI::IsMember({"realtime", "raised", "normal"}));
    CLI::Option* bufferOpt = app.add_option("--buffer", loadedBuffer, "--loaded: audio.bufferFrames")
                                 ->needs(loadedOpt)->check(CLI::Number)->check(CLI::Range(16, 65536));
    CLI::Option* latencyOpt = app.add_option("--latency", latency, "--loaded: audio.latency [s]")
                                  ->needs(loadedOpt)->check(CLI::Number)->check(CLI::Range(0.0, 10.0));
    app.add_option("--label", label, "--loaded: the CSV row's label")->needs(loadedOpt);
    app.add_flag("--strict", strict, "--loaded: exit 1 unless 0 underruns, late < 0.1 %, p99 <= 15 ms")->needs(loadedOpt);
#endif
    CLI11_PARSE(app, argc, argv);
    if (loaded) {
#if MN_BENCH_AUDIO_LOADED
        lo.seconds = secondsOpt->count() ? seconds : 60;
        if (threadsOpt->count()) lo.threads = threads;
        if (bufferOpt->count()) lo.bufferFrames = loadedBuffer;
        if (latencyOpt->count()) lo.latency = latency;
        return loadedRun(lo, app.get_option("--csv")->count() ? csv : "out/bench/audio_load.csv", label, strict);
#else
        (void)loadedOpt;
        std::fprintf(stderr, "bench_audio: --loaded needs the sandbox app (MN_BUILD_APP) and its modules\n");
        return 2;
#endif
    }
    (void)secondsOpt;
    interpolationFromName(interpolation, mode);
    if (quick) seconds = 0.5;
    std::vector<Row> rows;
    const int bufferFrames = 256;
    const double period = bufferFrames / 48000.0;

    std::printf("== mixing (one thread, CPU time, 48 kHz stereo, %d-frame buffers, tones with glide, %s interpolation)\n",
                bufferFrames, interpolationName(mode));
    std::printf("%8s %12s %12s %10s %10s %14s %14s\n", "voices", "us/buf best", "us/buf mean", "share best",
                "share mean", "voices/core", "(from mean)");
    for (int n : {256, 1024, 4096, 16384}) {
        const double audio = seconds * std::min(1.0, 4096.0 / n) + 0.25;
        const MixResult r = measureMix(n, audio, bufferFrames, mode);
        const double share = r.cpuPerBuffer / period, shareMean = r.cpuPerBufferMean / period;
        std::printf("%8d %12.1f %12.1f %9.1f%% %9.1f%% %14.0f %14.0f\n", n, r.cpuPerBuffer * 1e6,
                    r.cpuPerBufferMean * 1e6, 100 * share, 100 * shareMean, r.voicesPerCore, r.voicesPerCoreMean);
        rows.push_back({"cpu_per_buffer_best", n, r.cpuPerBuffer * 1e6, "us"});
        rows.push_back({"cpu_per_buffer_mean", n, r.cpuPerBufferMean * 1e6, "us"});
        rows.push_back({"callback_share_best", n, share, "fraction of buffer period"});
        rows.push_back({"callback_share_mean", n, shareMean, "fraction of buffer period"});
        rows.push_back({"voices_per_core_realtime_best", n, r.voicesPerCore, "voices"});
        rows.push_back({"voices_per_core_realtime_mean", n, r.voicesPerCoreMean, "voices"});
    }

    std::printf("\n== event storm: pool of 4096 full, 512 new louder events per buffer (steals every one)\n");
    {
        AudioConfig c;
        c.output = OutputKind::None;
        c.voices = 4096;
        c.pendingCapacity = 8192;
        c.eventCapacity = 8192;
        AudioStream stream(c, std::make_shared<WaveBank>());
        std::mt19937 rng(4);
        for (int i = 0; i < c.voices; ++i) stream.push(randomTone(rng, 0.0));
        std::vector<float> out(2 * std::size_t(bufferFrames));
        for (int b = 0; b < 16; ++b) stream.render(out.data(), bufferFrames);
        double best = 1e30, total = 0;
        const int buffers = quick ? 40 : 200;
        for (int b = 0; b < buffers; ++b) {
            for (int k = 0; k < 512; ++k) {
                VoiceEvent e = randomTone(rng, 0.0);
                e.amplitude = 0.05f + 0.001f * float(b);  // louder than what sounds
                stream.push(e);
            }
            const double t0 = threadSeconds();
            stream.render(out.data(), bufferFrames);
            const double dt = threadSeconds() - t0;
            best = std::min(best, dt);
            total += dt;
        }
        const StreamStats st = stream.stats();
        std::printf("callback best %.0f us, mean %.0f us (%.0f%% of the period); stolen %llu, hard cuts %llu, culled %llu\n",
                    1e6 * best, 1e6 * total / buffers, 100 * total / buffers / period,
                    (unsigned long long)st.mixer.stolen, (unsigned long long)st.mixer.hardCuts,
                    (unsigned long long)st.mixer.culled);
        rows.push_back({"storm_callback_best", c.voices, 1e6 * best, "us"});
        rows.push_back({"storm_callback_mean", c.voices, 1e6 * total / buffers, "us"});
    }

    std::printf("\n== offline rendering to WAV (rain-like: 400 events/s, 4 kHz mean, damping 300/s)\n");
    {
        AudioConfig c;
        c.output = OutputKind::Wav;
        c.voices = 512;
        std::mt19937 rng(5);
        std::uniform_real_distribution<float> u(0, 1);
        const double dur = quick ? 2.0 : 10.0;
        std::vector<VoiceEvent> ev;
        for (double t = 0; t < dur; t += 1.0 / 400) {
            VoiceEvent e = randomTone(rng, t);
            e.damping = 300.0f * (0.5f + u(rng));
            e.amplitude = 0.05f + 0.2f * u(rng);
            ev.push_back(e);
        }
        const double w0 = wallSeconds();
        const auto out = renderOffline(c, WaveBank::makeDefault(c), ev, dur);
        const double wall = wallSeconds() - w0;
        std::printf("%.1f s of audio in %.3f s: %.0fx real time\n", dur, wall, dur / wall);
        rows.push_back({"offline_speed", c.voices, dur / wall, "x real time"});
    }

    // Latency: a simulation thread at 240 steps/s pushes 2 events per step, stamped with
    // sim time = wall time since start; the device pulls buffers. Two devices: a thread
    // paced by an absolute clock (what a hardware device does), and SDL's dummy driver.
    auto latencyRun = [&](const char* name, bool useSdl) {
        AudioConfig c;
        c.voices = 256;
        AudioStream stream(c, std::make_shared<WaveBank>());
        std::unique_ptr<AudioOutput> device;  // SdlOutput or PacedOutput, the audio thread at the policy's priority
        const double runFor = quick ? 1.0 : 3.0;
        if (useSdl) {
            if (!std::getenv("SDL_AUDIODRIVER")) setenv("SDL_AUDIODRIVER", "dummy", 1);
            device = std::make_unique<SdlOutput>(stream);
        } else {
            device = std::make_unique<PacedOutput>(stream);
        }
        device->start();
        std::mt19937 rng(9);
        const double w0 = wallSeconds();
        std::thread sim([&] {
            for (int step = 0;; ++step) {
                const double t = step / 240.0;
                if (t > runFor) break;
                std::this_thread::sleep_until(std::chrono::steady_clock::time_point(
                    std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                        std::chrono::duration<double>(w0 + t))));
                for (int k = 0; k < 2; ++k) {
                    VoiceEvent e = randomTone(rng, t);
                    e.damping = 200.0f;
                    stream.push(e);
                }
            }
        });
        sim.join();
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        const double wall = wallSeconds() - w0;
        device->stop();
        const StreamStats s = stream.stats();
        const LatencyHistogram& h = stream.latency();
        std::printf("-- %s: %s\n", name, device->description().c_str());
        if (const auto* paced = dynamic_cast<const PacedOutput*>(device.get()))
            std::printf("   xruns (dropouts) %llu, wake-up after its time p99 %.3f ms, max %.3f ms\n",
                        (unsigned long long)paced->stats().xruns, 1e3 * paced->stats().wakeP99Seconds,
                        1e3 * paced->stats().wakeMaxSeconds);
        std::printf("   events %llu, latency p50 %.2f ms, p99 %.2f ms, max %.2f ms (configured %.1f ms + one buffer %.1f ms)\n",
                    (unsigned long long)h.count(), 1e3 * h.quantile(0.5), 1e3 * h.quantile(0.99), 1e3 * h.max(),
                    1e3 * c.latency, 1e3 * c.bufferFrames / c.sampleRate);
        std::printf("   device pace %.2f x real time; callbacks %llu, mean %.1f us, max %.1f us; late callbacks %llu, overruns %llu, late %llu, reanchors %llu, clock corrections %llu\n",
                    double(s.frames) / c.sampleRate / wall, (unsigned long long)s.callbacks,
                    1e6 * s.callbackMeanSeconds, 1e6 * s.callbackMaxSeconds, (unsigned long long)s.underruns,
                    (unsigned long long)s.overruns, (unsigned long long)s.mixer.late, (unsigned long long)s.reanchors,
                    (unsigned long long)s.clockCorrections);
        const std::string tag = useSdl ? "sdl_dummy_" : "paced_device_";
        rows.push_back({tag + "latency_p50", c.voices, 1e3 * h.quantile(0.5), "ms"});
        rows.push_back({tag + "latency_p99", c.voices, 1e3 * h.quantile(0.99), "ms"});
        rows.push_back({tag + "latency_max", c.voices, 1e3 * h.max(), "ms"});
        rows.push_back({tag + "callback_mean", c.voices, 1e6 * s.callbackMeanSeconds, "us"});
        rows.push_back({tag + "callback_max", c.voices, 1e6 * s.callbackMaxSeconds, "us"});
        rows.push_back({tag + "late_callbacks", c.voices, double(s.underruns), "count"});
        rows.push_back({tag + "pace", c.voices, double(s.frames) / c.sampleRate / wall, "x real time"});
    };
    std::printf("\n== push -> first output sample latency (sim thread at 240 steps/s, 480 events/s)\n");
    latencyRun("device thread paced by the steady clock", false);
    try {
        latencyRun("SDL callback", true);
    } catch (const std::exception& e) {
        std::printf("-- SDL callback skipped: %s\n", e.what());
    }

    const std::filesystem::path p(csv);
    if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
    std::ofstream f(csv);
    f << "metric,voices,value,unit\n";
    for (const Row& r : rows) f << r.metric << ',' << r.voices << ',' << r.value << ',' << r.unit << '\n';
    std::printf("\nwrote %s\n", csv.c_str());
    return 0;
}
