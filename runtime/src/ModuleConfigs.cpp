#include "minnaert/runtime/ModuleConfigs.h"

#include <minnaert/engine/Config.h>
#if MN_HAVE_SPH
#include <minnaert/sph/twophase/TwoPhase.h>
#endif

namespace mn::runtime {

ModuleConfigs readModuleConfigs(ConfigReader& scene) {
    ModuleConfigs m;
#if MN_HAVE_SPH
    m.sph = sph::readSphConfig(scene);
    m.air = sph::twophase::readAirConfig(scene);
    try {  // solver and air together (dfsph + air is rejected): also for --check
        sph::SceneConfig probe = m.sph;
        sph::twophase::configurePhases(m.air, probe);
    } catch (const ConfigError& e) {
        throw ConfigError(scene.source() + ": " + e.what());
    }
#endif
#if MN_HAVE_BUBBLES
    m.bubbles = bubbles::readBubblesConfig(scene);
    m.acoustics = m.bubbles.acoustics;
#elif MN_HAVE_ACOUSTICS
    m.acoustics = acoustics::readAcousticsConfig(scene);
#endif
#if MN_HAVE_AUDIO
    m.audio = audio::readAudioConfig(scene);
#endif
#if MN_HAVE_SURFACE
    m.surface = surface::readSurfaceConfig(scene);
#endif
#if MN_HAVE_RENDER
    m.render = render::readRenderConfig(scene);
#endif
    (void)scene;
    return m;
}

std::vector<std::string> sectionsOfMissingModules(const nlohmann::json& scene) {
    struct Owner {
        const char* key;
        bool built;
    };
#ifndef MN_HAVE_SPH
    constexpr bool sph = false;
#else
    constexpr bool sph = true;
#endif
#ifndef MN_HAVE_BUBBLES
    constexpr bool bubbles = false;
#else
    constexpr bool bubbles = true;
#endif
#ifndef MN_HAVE_ACOUSTICS
    constexpr bool acoustics = false;
#else
    constexpr bool acoustics = true;
#endif
#ifndef MN_HAVE_AUDIO
    constexpr bool audio = false;
#else
    constexpr bool audio = true;
#endif
#ifndef MN_HAVE_SURFACE
    constexpr bool surface = false;
#else
    constexpr bool surface = true;
#endif
#ifndef MN_HAVE_RENDER
    constexpr bool render = false;
#else
    constexpr bool render = true;
#endif
    const Owner owners[] = {{"spacing", sph},     {"gravity", sph},     {"kernel", sph},
                            {"solver", sph},      {"timeStep", sph},    {"container", sph},
                            {"fluid", sph},       {"drops", sph},       {"liquid", sph},
                            {"air", sph},         {"bubbles", bubbles}, {"acoustics", acoustics},
                            {"audio", audio},     {"surface", surface}, {"render", render}};
    std::vector<std::string> keys;
    for (const Owner& o : owners)
        if (!o.built && scene.contains(o.key)) keys.push_back(o.key);
    return keys;
}

std::vector<std::string> builtModules() {
    std::vector<std::string> names;
#if MN_HAVE_SPH
    names.push_back("sph");
#endif
#if MN_HAVE_BUBBLES
    names.push_back("bubbles");
#endif
#if MN_HAVE_ACOUSTICS
    names.push_back("acoustics");
#endif
#if MN_HAVE_AUDIO
    names.push_back("audio");
#endif
#if MN_HAVE_SURFACE
    names.push_back("surface");
#endif
#if MN_HAVE_RENDER
    names.push_back("render");
#endif
    return names;
}

}  // namespace mn::runtime
