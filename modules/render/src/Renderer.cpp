#include "minnaert/render/Renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

#include <epoxy/gl.h>

#include "ContainerMesh.h"
#include "minnaert/render/CubeMap.h"
#include "minnaert/render/RenderError.h"
#include "minnaert/render/ShaderProgram.h"

namespace mn::render {

namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// A vertex array with up to two float3 attribute buffers and an index buffer.
struct MeshBuffers {
    GLuint vao = 0, vbo[2] = {0, 0}, ebo = 0;
    void create(bool indexed) {
        glGenVertexArrays(1, &vao);
        glGenBuffers(2, vbo);
        if (indexed) glGenBuffers(1, &ebo);
        glBindVertexArray(vao);
        for (GLuint a = 0; a < 2; ++a) {
            glBindBuffer(GL_ARRAY_BUFFER, vbo[a]);
            glEnableVertexAttribArray(a);
            glVertexAttribPointer(a, 3, GL_FLOAT, GL_FALSE, sizeof(Vec3f), nullptr);
        }
        if (indexed) glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo);
        glBindVertexArray(0);
    }
    void destroy() {
        glDeleteVertexArrays(1, &vao);
        glDeleteBuffers(2, vbo);
        if (ebo) glDeleteBuffers(1, &ebo);
        vao = ebo = vbo[0] = vbo[1] = 0;
    }
};

template <class T>
void upload(GLenum target, GLuint buffer, std::span<const T> data, GLenum usage = GL_STREAM_DRAW) {
    glBindBuffer(target, buffer);
    // Orphan then fill: the driver need not wait for last frame's draw.
    glBufferData(target, GLsizeiptr(data.size_bytes()), nullptr, usage);
    if (!data.empty()) glBufferSubData(target, 0, GLsizeiptr(data.size_bytes()), data.data());
}

void setMatrix(const ShaderProgram& p, const char* name, const Eigen::Matrix4f& m) {
    glUniformMatrix4fv(p.uniform(name), 1, GL_FALSE, m.data());
}
void setVec3(const ShaderProgram& p, const char* name, Vec3f v) { glUniform3f(p.uniform(name), v.x, v.y, v.z); }

}  // namespace

struct Renderer::Gpu {
    ShaderLibrary library;
    ShaderProgram sky, surface, bubble, particles, container, spray;
    GLuint emptyVao = 0;
    GLuint environment = 0;
    MeshBuffers surfaceMesh, particleBuffers, sprayBuffers, containerFaces, containerFloor, containerLines;
    // Bubbles: per-instance (centre, radius), ray-cast impostor quads.
    GLuint bubbleVao = 0, instanceVbo = 0;
    std::vector<float> instanceScratch;
    std::vector<Vec3f> sprayScratch;
    // Bubble pass target.
    GLuint bubbleFbo = 0, bubbleColor = 0, bubbleDepth = 0;
    int bubbleWidth = 0, bubbleHeight = 0;
    // Back-face depth of the liquid (thickness along the view ray).
    GLuint backFbo = 0, backDepth = 0;
    int backWidth = 0, backHeight = 0;
    ShaderProgram depthOnly;
    // Container geometry cache.
    ContainerView cachedContainer;
    bool containerValid = false;
    GLsizei containerFaceCount = 0, containerFloorCount = 0, containerLineCount = 0;
    Vec3f containerMin{}, containerMax{};

    void compile() {
        ShaderProgram s(library, "sky.vert", "sky.frag");
        ShaderProgram f(library, "surface.vert", "surface.frag");
        ShaderProgram b(library, "bubble.vert", "bubble.frag");
        ShaderProgram p(library, "particles.vert", "particles.frag");
        ShaderProgram c(library, "container.vert", "container.frag");
        ShaderProgram d(library, "surface.vert", "depth.frag");
        ShaderProgram y(library, "spray.vert", "spray.frag");
        spray = std::move(y);
        depthOnly = std::move(d);
        sky = std::move(s);
        surface = std::move(f);
        bubble = std::move(b);
        particles = std::move(p);
        container = std::move(c);
    }

    void ensureBubbleTarget(int w, int h) {
        if (bubbleFbo && w == bubbleWidth && h == bubbleHeight) return;
        if (!bubbleFbo) {
            glGenFramebuffers(1, &bubbleFbo);
            glGenTextures(1, &bubbleColor);
            glGenTextures(1, &bubbleDepth);
        }
        bubbleWidth = w;
        bubbleHeight = h;
        glBindTexture(GL_TEXTURE_2D, bubbleColor);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
        for (GLuint t : {bubbleColor, bubbleDepth}) {
            glBindTexture(GL_TEXTURE_2D, t);
            if (t == bubbleDepth)
                glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, w, h, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT,
                             nullptr);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        }
        glBindFramebuffer(GL_FRAMEBUFFER, bubbleFbo);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, bubbleColor, 0);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, bubbleDepth, 0);
        if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
            throw RenderError("Renderer: bubble framebuffer incomplete");
        glBindTexture(GL_TEXTURE_2D, 0);
    }

    void ensureBackTarget(int w, int h) {
        if (backFbo && w == backWidth && h == backHeight) return;
        if (!backFbo) {
            glGenFramebuffers(1, &backFbo);
            glGenTextures(1, &backDepth);
        }
        backWidth = w;
        backHeight = h;
        glBindTexture(GL_TEXTURE_2D, backDepth);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, w, h, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, nullptr);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        glBindFramebuffer(GL_FRAMEBUFFER, backFbo);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, backDepth, 0);
        glDrawBuffer(GL_NONE);
        glReadBuffer(GL_NONE);
        if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
            throw RenderError("Renderer: thickness framebuffer incomplete");
        glBindTexture(GL_TEXTURE_2D, 0);
    }

    void updateContainer(const ContainerView& c) {
        const bool same = containerValid && c.shape == cachedContainer.shape &&
                          c.halfExtents == cachedContainer.halfExtents && c.radius == cachedContainer.radius &&
                          c.height == cachedContainer.height && c.open == cachedContainer.open;
        cachedContainer = c;
        if (same) return;
        containerValid = true;
        const detail::ContainerMesh m = detail::makeContainerMesh(c);
        // Split the floor (normal -y) from the walls.
        std::vector<Vec3f> wp, wn, fp, fn;
        for (std::size_t i = 0; i < m.positions.size(); i += 3) {
            const bool floor = m.normals[i].y < -0.5f;
            for (std::size_t k = 0; k < 3; ++k) {
                (floor ? fp : wp).push_back(m.positions[i + k]);
                (floor ? fn : wn).push_back(m.normals[i + k]);
            }
        }
        upload<Vec3f>(GL_ARRAY_BUFFER, containerFaces.vbo[0], wp, GL_STATIC_DRAW);
        upload<Vec3f>(GL_ARRAY_BUFFER, containerFaces.vbo[1], wn, GL_STATIC_DRAW);
        upload<Vec3f>(GL_ARRAY_BUFFER, containerFloor.vbo[0], fp, GL_STATIC_DRAW);
        upload<Vec3f>(GL_ARRAY_BUFFER, containerFloor.vbo[1], fn, GL_STATIC_DRAW);
        const std::vector<Vec3f> ln(m.linePositions.size(), Vec3f{0, 1, 0});
        upload<Vec3f>(GL_ARRAY_BUFFER, containerLines.vbo[0], m.linePositions, GL_STATIC_DRAW);
        upload<Vec3f>(GL_ARRAY_BUFFER, containerLines.vbo[1], ln, GL_STATIC_DRAW);
        containerFaceCount = GLsizei(wp.size());
        containerFloorCount = GLsizei(fp.size());
        containerLineCount = GLsizei(m.linePositions.size());
    }
};

Renderer::Renderer(const RenderConfig& config) : config_(config), gpu_(std::make_unique<Gpu>()) {
    if (epoxy_gl_version() < 33)
        throw RenderError("Renderer: no current OpenGL 3.3+ context (create a HeadlessContext or WindowContext first)");
    Gpu& g = *gpu_;
    g.library = ShaderLibrary(config.shaderDir);
    g.compile();
    glGenVertexArrays(1, &g.emptyVao);

    // Environment cube map (thesis 3.3: reflection and refraction lookups).
    const CubeMapFaces faces = config.environment.procedural
                                   ? makeProceduralCubeMap(config.environment.size, config.environment.sunDirection)
                                   : loadCubeMap(config.environment.files);
    glGenTextures(1, &g.environment);
    glBindTexture(GL_TEXTURE_CUBE_MAP, g.environment);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (int f = 0; f < 6; ++f)
        glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, GL_RGBA8, faces.size, faces.size, 0, GL_RGBA,
                     GL_UNSIGNED_BYTE, faces.rgba[f].data());
    glGenerateMipmap(GL_TEXTURE_CUBE_MAP);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    for (GLenum w : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
        glTexParameteri(GL_TEXTURE_CUBE_MAP, w, GL_CLAMP_TO_EDGE);
    glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    glBindTexture(GL_TEXTURE_CUBE_MAP, 0);

    g.surfaceMesh.create(true);
    g.particleBuffers.create(false);
    g.sprayBuffers.create(false);
    g.containerFaces.create(false);
    g.containerFloor.create(false);
    g.containerLines.create(false);

    glGenVertexArrays(1, &g.bubbleVao);
    glGenBuffers(1, &g.instanceVbo);
    glBindVertexArray(g.bubbleVao);
    glBindBuffer(GL_ARRAY_BUFFER, g.instanceVbo);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, 4 * sizeof(float), nullptr);
    glVertexAttribDivisor(1, 1);
    glBindVertexArray(0);
    if (const GLenum e = glGetError(); e != GL_NO_ERROR)
        throw RenderError("Renderer: OpenGL error 0x" + std::to_string(e) + " while creating resources");
}

Renderer::~Renderer() {
    Gpu& g = *gpu_;
    g.surfaceMesh.destroy();
    g.particleBuffers.destroy();
    g.sprayBuffers.destroy();
    g.containerFaces.destroy();
    g.containerFloor.destroy();
    g.containerLines.destroy();
    glDeleteVertexArrays(1, &g.bubbleVao);
    glDeleteVertexArrays(1, &g.emptyVao);
    glDeleteBuffers(1, &g.instanceVbo);
    const GLuint textures[] = {g.environment, g.bubbleColor, g.bubbleDepth, g.backDepth};
    glDeleteTextures(4, textures);
    if (g.bubbleFbo) glDeleteFramebuffers(1, &g.bubbleFbo);
    if (g.backFbo) glDeleteFramebuffers(1, &g.backFbo);
}

void Renderer::reloadShaders() { gpu_->compile(); }

void Renderer::render(const RenderTarget& target, const OrbitCamera& camera, const FrameInput& frame) {
    Gpu& g = *gpu_;
    if (target.width <= 0 || target.height <= 0) return;  // minimised window
    const MeshView& mesh = frame.surface;
    if (mesh.positions.size() != mesh.normals.size() || mesh.indices.size() % 3 != 0)
        throw RenderError("Renderer::render: surface needs one normal per position and 3 indices per triangle");
    if (frame.bubbles.centers.size() != frame.bubbles.radii.size())
        throw RenderError("Renderer::render: bubbles need one radius per centre");
    if (!frame.particles.colors.empty() && frame.particles.colors.size() != frame.particles.positions.size())
        throw RenderError("Renderer::render: particles need one colour per position (or none)");
    if (!frame.spray.opacity.empty() && frame.spray.opacity.size() != frame.spray.positions.size())
        throw RenderError("Renderer::render: spray needs one opacity per position (or none)");
    if (!frame.spray.positions.empty() &&
        (!(frame.spray.radius > 0) || !std::isfinite(frame.spray.radius) || !std::isfinite(frame.spray.depthBias)))
        throw RenderError("Renderer::render: spray radius must be positive and finite");

    const bool drawSurface = config_.view != ViewMode::Particles && !mesh.empty();
    const bool drawParticles = config_.view != ViewMode::Surface && !frame.particles.positions.empty();
    const bool hasBubbles = config_.drawBubbles && !frame.bubbles.centers.empty();
    const bool drawContainer = config_.drawContainer && frame.container.shape != ContainerShape::None;
    const bool drawSpray = !frame.spray.positions.empty();

    const float aspect = float(target.width) / float(target.height);
    const Eigen::Matrix4f view = camera.view();
    const Eigen::Matrix4f projection = camera.projection(aspect);
    const Eigen::Matrix4f viewProjection = projection * view;
    const Eigen::Matrix4f inverseViewProjection = viewProjection.inverse();
    const Vec3f eye = camera.eye();
    const Vec3f sun = normalized(config_.environment.sunDirection);
    const float ior = config_.water.refractiveIndex;

    // --- upload ---
    const auto t0 = Clock::now();
    if (drawSurface) {
        upload(GL_ARRAY_BUFFER, g.surfaceMesh.vbo[0], mesh.positions);
        upload(GL_ARRAY_BUFFER, g.surfaceMesh.vbo[1], mesh.normals);
        glBindVertexArray(g.surfaceMesh.vao);
        upload(GL_ELEMENT_ARRAY_BUFFER, g.surfaceMesh.ebo, mesh.indices);
        glBindVertexArray(0);
    }
    if (drawParticles) {
        upload(GL_ARRAY_BUFFER, g.particleBuffers.vbo[0], frame.particles.positions);
        if (frame.particles.colors.empty()) {
            const std::vector<Vec3f> c(frame.particles.positions.size(), Vec3f{0.2f, 0.5f, 0.95f});
            upload<Vec3f>(GL_ARRAY_BUFFER, g.particleBuffers.vbo[1], c);
        } else {
            upload(GL_ARRAY_BUFFER, g.particleBuffers.vbo[1], frame.particles.colors);
        }
    }
    if (hasBubbles) {
        g.instanceScratch.resize(frame.bubbles.centers.size() * 4);
        for (std::size_t i = 0; i < frame.bubbles.centers.size(); ++i) {
            const Vec3f c = frame.bubbles.centers[i];
            if (!(frame.bubbles.radii[i] > 0) || !std::isfinite(frame.bubbles.radii[i]))
                throw RenderError("Renderer::render: bubble " + std::to_string(i) + " has radius " +
                                  std::to_string(frame.bubbles.radii[i]) + " (must be positive)");
            g.instanceScratch[i * 4 + 0] = c.x;
            g.instanceScratch[i * 4 + 1] = c.y;
            g.instanceScratch[i * 4 + 2] = c.z;
            g.instanceScratch[i * 4 + 3] = frame.bubbles.radii[i];
        }
        upload<float>(GL_ARRAY_BUFFER, g.instanceVbo, g.instanceScratch);
    }
    if (drawSpray) {
        upload(GL_ARRAY_BUFFER, g.sprayBuffers.vbo[0], frame.spray.positions);
        g.sprayScratch.resize(frame.spray.positions.size());
        for (std::size_t i = 0; i < g.sprayScratch.size(); ++i)
            g.sprayScratch[i] = {frame.spray.opacity.empty() ? 0.6f : std::clamp(frame.spray.opacity[i], 0.0f, 1.0f), 0, 0};
        upload<Vec3f>(GL_ARRAY_BUFFER, g.sprayBuffers.vbo[1], g.sprayScratch);
    }
    if (drawContainer) g.updateContainer(frame.container);
    stats_.uploadMs = msSince(t0);

    // --- draw ---
    const auto t1 = Clock::now();
    glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer);
    glViewport(0, 0, target.width, target.height);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    glDepthMask(GL_TRUE);
    glClearDepth(1.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_CUBE_MAP, g.environment);

    // 1. Sky.
    glDisable(GL_DEPTH_TEST);
    glDepthMask(GL_FALSE);
    g.sky.use();
    setMatrix(g.sky, "uInverseViewProjection", inverseViewProjection);
    setVec3(g.sky, "uEye", eye);
    glUniform1i(g.sky.uniform("uEnvironment"), 0);
    glBindVertexArray(g.emptyVao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);

    // Container frame in world space (floor rectangle for the refraction lookup).
    const Eigen::Matrix4f& model = frame.container.transform;
    float floorY = 0, tileSize = 0.05f;
    Eigen::Vector4f floorRect(0, 0, 0, 0);
    if (drawContainer) {
        const ContainerView& c = frame.container;
        const Vec3f h = c.shape == ContainerShape::Box ? c.halfExtents
                                                       : Vec3f{c.radius, 0.5f * c.height, c.radius};
        const Eigen::Vector4f lo = model * Eigen::Vector4f(-h.x, -h.y, -h.z, 1);
        const Eigen::Vector4f hi = model * Eigen::Vector4f(h.x, -h.y, h.z, 1);
        floorY = lo.y();
        floorRect << std::min(lo.x(), hi.x()), std::min(lo.z(), hi.z()), std::max(lo.x(), hi.x()),
            std::max(lo.z(), hi.z());
        tileSize = std::max(1e-3f, 2.0f * std::max(h.x, h.z) / 10.0f);

        // 2. Opaque tiled floor.
        g.container.use();
        setMatrix(g.container, "uModel", model);
        setMatrix(g.container, "uViewProjection", viewProjection);
        setVec3(g.container, "uEye", eye);
        setVec3(g.container, "uSunDirection", sun);
        glUniform1i(g.container.uniform("uEnvironment"), 0);
        glUniform1f(g.container.uniform("uTileSize"), tileSize);
        glUniform1i(g.container.uniform("uMode"), 2);
        glBindVertexArray(g.containerFloor.vao);
        glDrawArrays(GL_TRIANGLES, 0, g.containerFloorCount);
    }

    // 3. Debug particles.
    if (drawParticles) {
        glEnable(GL_PROGRAM_POINT_SIZE);
        g.particles.use();
        setMatrix(g.particles, "uView", view);
        setMatrix(g.particles, "uProjection", projection);
        glUniform1f(g.particles.uniform("uRadius"), frame.particles.radius);
        glUniform1f(g.particles.uniform("uPixelsPerUnit"), 0.5f * float(target.height) * projection(1, 1));
        glBindVertexArray(g.particleBuffers.vao);
        glDrawArrays(GL_POINTS, 0, GLsizei(frame.particles.positions.size()));
        glDisable(GL_PROGRAM_POINT_SIZE);
    }

    // 4. Bubble pass: offscreen when a surface hides them, straight into the
    // picture otherwise (particle views).
    auto drawBubbles = [&] {
        g.bubble.use();
        setMatrix(g.bubble, "uViewProjection", viewProjection);
        setVec3(g.bubble, "uEye", eye);
        setVec3(g.bubble, "uSunDirection", sun);
        glUniform1i(g.bubble.uniform("uEnvironment"), 0);
        glUniform1f(g.bubble.uniform("uRefractiveIndex"), ior);
        glBindVertexArray(g.bubbleVao);
        glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, GLsizei(frame.bubbles.centers.size()));
    };
    if (hasBubbles && drawSurface) {
        g.ensureBubbleTarget(target.width, target.height);
        glBindFramebuffer(GL_FRAMEBUFFER, g.bubbleFbo);
        glClearColor(0, 0, 0, 0);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        drawBubbles();
        glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer);
    } else if (hasBubbles) {
        drawBubbles();
    }

    // 5. Liquid surface. First the depth of its far side (back faces), giving
    // the thickness of liquid along each pixel's ray for the absorption.
    if (drawSurface) {
        g.ensureBackTarget(target.width, target.height);
        glBindFramebuffer(GL_FRAMEBUFFER, g.backFbo);
        glClear(GL_DEPTH_BUFFER_BIT);
        glDepthFunc(GL_GREATER);  // farthest surface
        glClearDepth(0.0);
        glClear(GL_DEPTH_BUFFER_BIT);
        g.depthOnly.use();
        setMatrix(g.depthOnly, "uViewProjection", viewProjection);
        glBindVertexArray(g.surfaceMesh.vao);
        glDrawElements(GL_TRIANGLES, GLsizei(mesh.indices.size()), GL_UNSIGNED_INT, nullptr);
        glDepthFunc(GL_LESS);
        glClearDepth(1.0);
        glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer);
    }
    if (drawSurface) {
        const bool blend = config_.view == ViewMode::Both;
        if (blend) {
            glEnable(GL_BLEND);
            glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        }
        const Vec3f one{1, 1, 1};
        const Vec3f absorption = (one - config_.water.color) * config_.water.absorption;
        g.surface.use();
        setMatrix(g.surface, "uViewProjection", viewProjection);
        setVec3(g.surface, "uEye", eye);
        setVec3(g.surface, "uSunDirection", sun);
        setVec3(g.surface, "uAbsorption", absorption);
        setVec3(g.surface, "uDeepColor", config_.water.deepColor);
        glUniform1i(g.surface.uniform("uEnvironment"), 0);
        glUniform1i(g.surface.uniform("uBubbleColor"), 1);
        glUniform1i(g.surface.uniform("uBubbleDepth"), 2);
        glUniform1i(g.surface.uniform("uBackDepth"), 3);
        glUniform1i(g.surface.uniform("uUseBubbles"), hasBubbles ? 1 : 0);
        glUniform2f(g.surface.uniform("uViewportSize"), float(target.width), float(target.height));
        glUniform2f(g.surface.uniform("uNearFar"), camera.config().nearPlane, camera.config().farPlane);
        glUniform1f(g.surface.uniform("uRefractiveIndex"), ior);
        glUniform1i(g.surface.uniform("uHasFloor"), drawContainer ? 1 : 0);
        glUniform1f(g.surface.uniform("uFloorY"), floorY);
        glUniform4f(g.surface.uniform("uFloorRect"), floorRect.x(), floorRect.y(), floorRect.z(), floorRect.w());
        glUniform1f(g.surface.uniform("uTileSize"), tileSize);
        glUniform1f(g.surface.uniform("uMaxPath"), drawContainer ? 2.0f * std::max(floorRect.z() - floorRect.x(),
                                                                                     floorRect.w() - floorRect.y())
                                                                 : 1.0f);
        glUniform1f(g.surface.uniform("uOpacity"), blend ? 0.55f : 1.0f);
        if (hasBubbles) {
            glActiveTexture(GL_TEXTURE1);
            glBindTexture(GL_TEXTURE_2D, g.bubbleColor);
            glActiveTexture(GL_TEXTURE2);
            glBindTexture(GL_TEXTURE_2D, g.bubbleDepth);
            glActiveTexture(GL_TEXTURE0);
        }
        glActiveTexture(GL_TEXTURE3);
        glBindTexture(GL_TEXTURE_2D, g.backDepth);
        glActiveTexture(GL_TEXTURE0);
        glBindVertexArray(g.surfaceMesh.vao);
        glDrawElements(GL_TRIANGLES, GLsizei(mesh.indices.size()), GL_UNSIGNED_INT, nullptr);
        glDisable(GL_BLEND);
    }

    // 6. Spray and foam: translucent white sprites over what is drawn, behind nearer
    // surfaces (depth test, no depth write). One colour for all, so the blend's result
    // does not depend on the order.
    if (drawSpray) {
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        glDepthMask(GL_FALSE);
        glEnable(GL_PROGRAM_POINT_SIZE);
        g.spray.use();
        setMatrix(g.spray, "uView", view);
        setMatrix(g.spray, "uProjection", projection);
        glUniform1f(g.spray.uniform("uRadius"), frame.spray.radius);
        glUniform1f(g.spray.uniform("uPixelsPerUnit"), 0.5f * float(target.height) * projection(1, 1));
        glUniform1f(g.spray.uniform("uDepthBias"), frame.spray.depthBias);
        glUniform1f(g.spray.uniform("uNear"), camera.config().nearPlane);
        glBindVertexArray(g.sprayBuffers.vao);
        glDrawArrays(GL_POINTS, 0, GLsizei(frame.spray.positions.size()));
        glDisable(GL_PROGRAM_POINT_SIZE);
        glDepthMask(GL_TRUE);
        glDisable(GL_BLEND);
    }

    // 7. Glass walls (back faces, then front faces) and edges, transparent.
    if (drawContainer) {
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        glDepthMask(GL_FALSE);
        g.container.use();
        glUniform1i(g.container.uniform("uMode"), 0);
        glBindVertexArray(g.containerFaces.vao);
        glEnable(GL_CULL_FACE);
        for (GLenum cull : {GL_FRONT, GL_BACK}) {
            glCullFace(cull);
            glDrawArrays(GL_TRIANGLES, 0, g.containerFaceCount);
        }
        glDisable(GL_CULL_FACE);
        glUniform1i(g.container.uniform("uMode"), 1);
        glBindVertexArray(g.containerLines.vao);
        glDrawArrays(GL_LINES, 0, g.containerLineCount);
        glDepthMask(GL_TRUE);
        glDisable(GL_BLEND);
    }

    glBindVertexArray(0);
    glUseProgram(0);
    stats_.submitMs = msSince(t1);
    stats_.triangles = drawSurface ? mesh.indices.size() / 3 : 0;
    stats_.bubbles = hasBubbles ? frame.bubbles.centers.size() : 0;
    stats_.particles = drawParticles ? frame.particles.positions.size() : 0;
    stats_.spray = drawSpray ? frame.spray.positions.size() : 0;
    if (const GLenum e = glGetError(); e != GL_NO_ERROR)
        throw RenderError("Renderer::render: OpenGL error 0x" + std::to_string(e));
}

}  // namespace mn::render
