#include "minnaert/runtime/RunConfig.h"

#include <minnaert/engine/Config.h>

namespace mn::runtime {

RunConfig readRunConfig(ConfigReader& scene, const std::string& fileStem) {
    RunConfig c;
    c.name = scene.string("name", fileStem);
    if (c.name.empty()) scene.fail("name", "must not be empty");
    for (char ch : c.name) {
        const bool ok = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') ||
                        (ch >= '0' && ch <= '9') || ch == '_' || ch == '-' || ch == '.';
        if (!ok)
            scene.fail("name", "'" + c.name +
                                   "' may hold only letters, digits, '_', '-' and '.' (it names "
                                   "the output folder)");
    }
    // One plain path component: "." and ".." would put the outputs (and the clean-up of
    // an earlier run's files) in out/ itself or in the current folder.
    if (c.name == "." || c.name == "..")
        scene.fail("name", "'" + c.name + "' is not a name (it names the output folder out/<name>/)");
    c.description = scene.string("description", "");
    c.duration = scene.number("duration", c.duration, {.min = 0, .max = 1e5, .exclusiveMin = true});
    c.threads = scene.integer("threads", c.threads, {.min = 0, .max = 1024});
    c.frameRate = scene.number("frameRate", c.frameRate, {.min = 1, .max = 1000});

    ConfigReader out = scene.object("output");
    OutputConfig& o = c.output;
    o.dir = out.string("dir", o.dir);
    o.framesEvery = out.number("framesEvery", c.frameDt(), {.min = 0, .max = 1e5});
    o.snapshotsEvery = out.number("snapshotsEvery", o.snapshotsEvery, {.min = 0, .max = 1e5});
    o.wav = out.boolean("wav", o.wav);
    o.trace = out.boolean("trace", o.trace);
    o.metrics = out.boolean("metrics", o.metrics);
    o.bubbleEvents = out.boolean("bubbleEvents", o.bubbleEvents);
    o.mp4 = out.choice("mp4", o.mp4, {"auto", "off"});
    out.finish();
    return c;
}

}  // namespace mn::runtime
