#pragma once
// The Dear ImGui panel of window mode: transport (play, pause, step, reset),
// scene picker, live parameters, views and the on-screen figures.
#include <string>
#include <vector>

namespace mn::runtime {
class SceneRunner;
struct Scene;
}  // namespace mn::runtime

namespace mn::app {

using runtime::Scene;
using runtime::SceneRunner;


struct UiState {
    bool playing = true;
    bool stepOnce = false;      // single step requested
    bool resetRequested = false;
    bool applyRequested = false;  // restart with the edited settings
    int sceneIndex = 0;
    bool sceneChosen = false;   // a scene was picked in the combo
    std::vector<std::string> scenes;  // paths
    std::string message;        // last error or note

    // Edited settings (applied on "Apply" unless live).
    int solver = 0;
    std::vector<std::string> solverNames;
    float viscosity = 1e-3f;    // live
    float surfaceTension = 0.0728f;
    bool airEnabled = false;
    bool subgridBubbles = true;
    int voices = 256;
    bool soundOn = true;

    // View.
    int view = 0;               // 0 surface, 1 particles, 2 both
    int coloring = 0;           // 0 phase, 1 bubble, 2 pressure, 3 speed
    bool showBubbles = true;
    float dropRadius = 0.015f;  // [m]

    // Figures (filled by the app every frame).
    double fps = 0, simPerReal = 0, frameMs = 0, surfaceMs = 0, renderMs = 0, bubblesMs = 0;
    double sprayMs = 0;              // diffuse particles: steps and gathering since the last frame
    std::size_t sprayParticles = 0;  // alive
    std::string audioDevice;
};

// Reads the editable settings from a scene.
void uiFromScene(UiState& ui, const Scene& scene);
// Writes the edited settings into a copy of the scene.
void sceneFromUi(const UiState& ui, Scene& scene);
// Draws the panel (between ImGui::NewFrame and ImGui::Render).
void drawUi(UiState& ui, SceneRunner& runner);

}  // namespace mn::app
