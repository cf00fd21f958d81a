#pragma once
// Headless run: simulate the scene for its duration and write every output
// into its folder (docs/SANDBOX.md): frames/*.png, sound.wav, trace.json,
// metrics.json, bubble_events.csv, particles/*.vtu + particles.pvd, run.mp4.
// A failed or interrupted run finalises what it wrote so far.
namespace mn::runtime {
struct Scene;
}  // namespace mn::runtime

namespace mn::app {

using runtime::Scene;

struct AppOptions;

// Returns the process exit code (ExitCode.h).
int runHeadless(const Scene& scene, const AppOptions& options);

}  // namespace mn::app
