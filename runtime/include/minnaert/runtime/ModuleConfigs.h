#pragma once
// The modules' scene sections, each read by its module's own reader
// (readXxxConfig(ConfigReader&)). A module that is not built leaves its
// section unread, so scene.finish() reports it as an unknown key with a note.
#include <string>

#include <nlohmann/json.hpp>
#include <vector>

#if MN_HAVE_SPH
#include <minnaert/sph/SceneConfig.h>
#include <minnaert/sph/twophase/AirConfig.h>
#endif
#if MN_HAVE_ACOUSTICS
#include <minnaert/acoustics/BubbleAcoustics.h>
#endif
#if MN_HAVE_BUBBLES
#include <minnaert/bubbles/BubblesConfig.h>
#endif
#if MN_HAVE_AUDIO
#include <minnaert/audio/AudioConfig.h>
#endif
#if MN_HAVE_SURFACE
#include <minnaert/surface/SurfaceSettings.h>
#endif
#if MN_HAVE_RENDER
#include <minnaert/render/RenderConfig.h>
#endif

namespace mn {
class ConfigReader;
}

namespace mn::runtime {

struct ModuleConfigs {
#if MN_HAVE_SPH
    sph::SceneConfig sph;
    sph::twophase::AirConfig air;
#endif
#if MN_HAVE_BUBBLES
    bubbles::BubblesConfig bubbles;  // also holds the "acoustics" section
#endif
#if MN_HAVE_ACOUSTICS
    acoustics::AcousticsConfig acoustics;
#endif
#if MN_HAVE_AUDIO
    audio::AudioConfig audio;
#endif
#if MN_HAVE_SURFACE
    surface::SurfaceConfig surface;
#endif
#if MN_HAVE_RENDER
    render::RenderConfig render;
#endif
};

// Calls every present module's reader on the scene root, in the order of
// docs/SCENES.md. Throws ConfigError from the readers.
ModuleConfigs readModuleConfigs(ConfigReader& scene);

// Top-level keys present in scene that belong to modules not built in.
std::vector<std::string> sectionsOfMissingModules(const nlohmann::json& scene);

// Names of the modules built into this binary ("sph", "render", ...).
std::vector<std::string> builtModules();

}  // namespace mn::runtime
