#include "WindowUi.h"

#include <filesystem>

#include <imgui.h>

#include <minnaert/runtime/Scene.h>
#include <minnaert/runtime/SceneRunner.h>

#if MN_HAVE_SPH
#include <minnaert/sph/PressureSolver.h>
#endif

namespace mn::app {
using namespace mn::runtime;

void uiFromScene(UiState& ui, const Scene& s) {
#if MN_HAVE_SPH
    ui.solverNames = sph::pressureSolverNames();
    ui.solver = 0;
    for (std::size_t i = 0; i < ui.solverNames.size(); ++i)
        if (ui.solverNames[i] == s.modules.sph.solver.method) ui.solver = int(i);
    ui.viscosity = s.modules.sph.phases[sph::kLiquid].viscosity;
    ui.surfaceTension = s.modules.air.surfaceTension;
    ui.airEnabled = s.modules.air.enabled;
    ui.dropRadius = std::max(2.5f * s.modules.sph.spacing, 0.012f);
#endif
#if MN_HAVE_AUDIO
    ui.voices = s.modules.audio.voices;
#endif
#if MN_HAVE_BUBBLES
    ui.subgridBubbles = s.modules.bubbles.subgrid.enabled;
#endif
#if MN_HAVE_RENDER
    ui.view = int(s.modules.render.view);
    ui.coloring = int(s.modules.render.particleColor);
    ui.showBubbles = s.modules.render.drawBubbles;
#endif
    (void)s;
}

void sceneFromUi(const UiState& ui, Scene& s) {
#if MN_HAVE_SPH
    if (ui.solver >= 0 && ui.solver < int(ui.solverNames.size()))
        s.modules.sph.solver.method = ui.solverNames[std::size_t(ui.solver)];
    s.modules.sph.phases[sph::kLiquid].viscosity = ui.viscosity;
    s.modules.air.surfaceTension = ui.surfaceTension;
    s.modules.air.enabled = ui.airEnabled;
#endif
#if MN_HAVE_AUDIO
    s.modules.audio.voices = ui.voices;
#endif
#if MN_HAVE_BUBBLES
    s.modules.bubbles.subgrid.enabled = ui.subgridBubbles;
#endif
    (void)ui, (void)s;
}

namespace {
bool comboOf(const char* label, int* index, const std::vector<std::string>& items) {
    bool changed = false;
    const char* preview = *index >= 0 && *index < int(items.size()) ? items[std::size_t(*index)].c_str() : "";
    if (ImGui::BeginCombo(label, preview)) {
        for (int i = 0; i < int(items.size()); ++i) {
            const bool sel = i == *index;
            if (ImGui::Selectable(items[std::size_t(i)].c_str(), sel)) {
                *index = i;
                changed = true;
            }
            if (sel) ImGui::SetItemDefaultFocus();
        }
        ImGui::EndCombo();
    }
    return changed;
}
}  // namespace

void drawUi(UiState& ui, SceneRunner& runner) {
    ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(340, 0), ImGuiCond_FirstUseEver);
    ImGui::Begin("Minnaert");

    // Scene picker.
    std::vector<std::string> names;
    for (const std::string& p : ui.scenes) names.push_back(std::filesystem::path(p).stem().string());
    if (comboOf("scene", &ui.sceneIndex, names)) ui.sceneChosen = true;
    if (!runner.scene().run.description.empty()) ImGui::TextWrapped("%s", runner.scene().run.description.c_str());

    // Transport.
    if (ImGui::Button(ui.playing ? "Pause" : "Play")) ui.playing = !ui.playing;
    ImGui::SameLine();
    if (ImGui::Button("Step")) {
        ui.playing = false;
        ui.stepOnce = true;
    }
    ImGui::SameLine();
    if (ImGui::Button("Reset")) ui.resetRequested = true;
    ImGui::SameLine();
    ImGui::Text("t = %.3f s", runner.time());

    if (ImGui::CollapsingHeader("Parameters", ImGuiTreeNodeFlags_DefaultOpen)) {
        comboOf("solver", &ui.solver, ui.solverNames);
        if (ImGui::SliderFloat("viscosity [Pa s]", &ui.viscosity, 0.0f, 0.05f, "%.4f",
                               ImGuiSliderFlags_Logarithmic))
            runner.setLiquidViscosity(ui.viscosity);
        ImGui::SliderFloat("surface tension [N/m]", &ui.surfaceTension, 0.0f, 0.2f, "%.4f");
        ImGui::Checkbox("air phase", &ui.airEnabled);
        ImGui::SameLine();
        ImGui::Checkbox("sub-grid bubbles", &ui.subgridBubbles);
        ImGui::SliderInt("voices", &ui.voices, 1, 4096);
        if (ImGui::Button("Apply (restart)")) ui.applyRequested = true;
        ImGui::SameLine();
        if (ImGui::Checkbox("sound", &ui.soundOn)) runner.audio().setMuted(!ui.soundOn);
    }
    if (ImGui::CollapsingHeader("View", ImGuiTreeNodeFlags_DefaultOpen)) {
        ImGui::Combo("view", &ui.view, "surface\0particles\0both\0");
        ImGui::Combo("particles by", &ui.coloring, "phase\0bubble\0pressure\0speed\0");
        ImGui::Checkbox("bubbles", &ui.showBubbles);
        ImGui::SliderFloat("drop radius [m]", &ui.dropRadius, 0.004f, 0.05f, "%.3f");
        ImGui::TextDisabled("left drag: orbit, right drag: pan, wheel: zoom");
        ImGui::TextDisabled("click: drop a drop; arrows / WASD: move the container");
        ImGui::TextDisabled("space: play/pause, N: step, R: reset, V: view");
    }
    if (ImGui::CollapsingHeader("Figures", ImGuiTreeNodeFlags_DefaultOpen)) {
        ImGui::Text("%.1f frames/s, simulated/real %.2f", ui.fps, ui.simPerReal);
        ImGui::Text("particles %zu (air %zu), bubbles %zu", runner.particleCount(),
                    runner.airParticleCount(), runner.bubbleCount());
        ImGui::Text("bubble events %llu, active voices %zu",
                    static_cast<unsigned long long>(runner.totalEvents()), runner.audio().activeVoices());
        ImGui::Text("audio: %s", ui.audioDevice.c_str());
        const AudioPipeline::LiveFigures live = runner.audio().liveFigures();
        if (live.live)
            ImGui::Text("sound: underruns %llu, late callbacks %llu, late events %llu, latency p99 %.1f ms",
                        static_cast<unsigned long long>(live.underruns()),
                        static_cast<unsigned long long>(live.lateCallbacks),
                        static_cast<unsigned long long>(live.late), 1e3 * live.latencyP99);
        ImGui::Separator();
        ImGui::Text("frame %.2f ms: surface %.2f, spray %.2f (%zu particles), render %.2f, bubbles %.2f", ui.frameMs,
                    ui.surfaceMs, ui.sprayMs, ui.sprayParticles, ui.renderMs, ui.bubblesMs);
        if (ImGui::BeginTable("systems", 2, ImGuiTableFlags_SizingStretchProp)) {
            for (const StepTimings::Entry& e : runner.engine().timings().entries()) {
                ImGui::TableNextRow();
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(e.name.c_str());
                ImGui::TableNextColumn();
                ImGui::Text("%.3f ms", e.lastMs);
            }
            ImGui::EndTable();
        }
    }
    if (!ui.message.empty()) ImGui::TextColored(ImVec4(1, 0.5f, 0.4f, 1), "%s", ui.message.c_str());
    ImGui::End();
}

}  // namespace mn::app
