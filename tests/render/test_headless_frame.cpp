// Rendered frames (headless, SDL offscreen + Mesa): the liquid shows where it
// is and nowhere else, bubbles show through the surface but not where it
// totally internally reflects, and a small scene matches a reference image.
#include <cmath>
#include <cstdlib>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "RenderTestScene.h"

using namespace mn;
using namespace mn::render;
using test::makeUvSphere;
using test::sharedContext;

namespace {

constexpr int W = 128, H = 96;

Image renderFrame(const RenderConfig& config, const OrbitCamera& camera, const FrameInput& frame, int w = W,
                  int h = H) {
    HeadlessContext& ctx = sharedContext(w, h);
    Renderer renderer(config);
    renderer.render(ctx.target(), camera, frame);
    return ctx.capture();
}

RenderConfig smallConfig() {
    RenderConfig c;
    c.samples = 1;
    c.environment.size = 64;
    return c;
}

OrbitCamera testCamera() {
    return OrbitCamera({.target = {0, 0, 0}, .yaw = 0.5f, .pitch = 0.35f, .distance = 1.2f, .fovY = 0.7854f,
                        .nearPlane = 0.05f, .farPlane = 20.0f});
}

// Distance from `center` to the eye ray through the centre of pixel (x, y).
float rayDistance(const OrbitCamera& cam, int x, int y, int w, int h, Vec3f center) {
    const Eigen::Matrix4f inv = cam.viewProjection(float(w) / float(h)).inverse();
    const float nx = (x + 0.5f) / w * 2 - 1, ny = 1 - (y + 0.5f) / h * 2;
    Eigen::Vector4f a = inv * Eigen::Vector4f(nx, ny, -1, 1), b = inv * Eigen::Vector4f(nx, ny, 1, 1);
    const Eigen::Vector3f p = a.head<3>() / a.w(), q = b.head<3>() / b.w();
    const Eigen::Vector3f d = (q - p).normalized();
    const Eigen::Vector3f c(center.x, center.y, center.z);
    return ((c - p) - d * d.dot(c - p)).norm();
}

int pixelDifference(const Image& a, const Image& b, int x, int y) {
    int m = 0;
    for (int c = 0; c < 3; ++c) m = std::max(m, std::abs(int(a.pixel(x, y)[c]) - int(b.pixel(x, y)[c])));
    return m;
}

}  // namespace

TEST_CASE("headless frame: size, PNG round trip") {
    const Image img = renderFrame(smallConfig(), testCamera(), {});
    CHECK(img.width == W);
    CHECK(img.height == H);
    const std::string path = test::testOutputPath("roundtrip.png");
    writePng(path, img);
    const Image back = readPng(path);
    CHECK(compareImages(img, back, 0).maxChannelDifference == 0);
    CHECK_THROWS_AS(readPng(test::testOutputPath("missing.png")), RenderError);
}

TEST_CASE("headless frame: the sky is the environment seen along each pixel's ray") {
    // Look up at the sky and down at the ground: a patch of pixels in the
    // middle is, on average, the procedural environment along their rays
    // (averaged because the cube map is filtered and the ground has tiles).
    RenderConfig config = smallConfig();
    config.environment.size = 256;
    for (float pitch : {-1.2f, -0.3f, 0.4f, 1.2f}) {
        OrbitCamera cam({.yaw = 1.0f, .pitch = pitch, .distance = 1.0f});
        const Image img = renderFrame(config, cam, {});
        const Eigen::Matrix4f inv = cam.viewProjection(float(W) / float(H)).inverse();
        Vec3f rendered{}, expected{};
        int n = 0;
        for (int y = H / 2 - 6; y <= H / 2 + 6; ++y)
            for (int x = W / 2 - 6; x <= W / 2 + 6; ++x) {
                const float nx = (x + 0.5f) / W * 2 - 1, ny = 1 - (y + 0.5f) / H * 2;
                const Eigen::Vector4f f = inv * Eigen::Vector4f(nx, ny, 1, 1);
                const Vec3f far{f.x() / f.w(), f.y() / f.w(), f.z() / f.w()};
                expected += proceduralEnvironment(far - cam.eye(), config.environment.sunDirection);
                const std::uint8_t* p = img.pixel(x, y);
                rendered += Vec3f{float(p[0]), float(p[1]), float(p[2])} / 255.0f;
                ++n;
            }
        rendered = rendered / float(n);
        expected = expected / float(n);
        CAPTURE(pitch);
        CHECK(std::fabs(rendered.x - expected.x) < 0.03f);
        CHECK(std::fabs(rendered.y - expected.y) < 0.03f);
        CHECK(std::fabs(rendered.z - expected.z) < 0.03f);
    }
}

TEST_CASE("headless frame: liquid pixels differ from the background exactly where the liquid is") {
    const auto sphere = makeUvSphere({0, 0, 0}, 0.25f, 48, 96);
    FrameInput frame;
    frame.surface = makeMeshView(sphere);
    const OrbitCamera cam = testCamera();
    const Image background = renderFrame(smallConfig(), cam, {});
    const Image liquid = renderFrame(smallConfig(), cam, frame);
    int inside = 0, insideDiffer = 0, outside = 0, outsideDiffer = 0;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            const float d = rayDistance(cam, x, y, W, H, {0, 0, 0});
            const int diff = pixelDifference(background, liquid, x, y);
            if (d < 0.95f * 0.25f) {
                ++inside;
                insideDiffer += diff > 3;
            } else if (d > 1.03f * 0.25f) {
                ++outside;
                outsideDiffer += diff > 0;
            }
        }
    INFO("inside " << inside << " (" << insideDiffer << " differ), outside " << outside << " (" << outsideDiffer
                   << " differ)");
    REQUIRE(inside > 1000);
    CHECK(insideDiffer >= int(0.99 * inside));
    CHECK(outsideDiffer == 0);
    if (insideDiffer < int(0.99 * inside) || outsideDiffer) writePng(test::testOutputPath("liquid.png"), liquid);
}

TEST_CASE("headless frame: bubbles show through the surface, only inside the liquid's silhouette") {
    const auto sphere = makeUvSphere({0, 0, 0}, 0.25f, 48, 96);
    const OrbitCamera cam = testCamera();
    FrameInput frame;
    frame.surface = makeMeshView(sphere);
    const Image noBubble = renderFrame(smallConfig(), cam, frame);
    // One bubble well inside, one sticking out of the liquid to the side.
    const Vec3f centers[] = {{0, 0, 0}, {0.0f, 0.3f, 0.0f}};
    const float radii[] = {0.08f, 0.1f};
    frame.bubbles = {centers, radii};
    const Image withBubble = renderFrame(smallConfig(), cam, frame);
    int near = 0, nearDiffer = 0, far = 0, farDiffer = 0, outsideLiquidDiffer = 0;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            const int diff = pixelDifference(noBubble, withBubble, x, y);
            const float d0 = rayDistance(cam, x, y, W, H, centers[0]);
            const float d1 = rayDistance(cam, x, y, W, H, centers[1]);
            const float ds = rayDistance(cam, x, y, W, H, {0, 0, 0});
            if (d0 < 0.9f * radii[0]) {
                ++near;
                nearDiffer += diff > 3;
            } else if (d0 > 1.1f * radii[0] && d1 > 1.1f * radii[1]) {
                ++far;
                farDiffer += diff > 0;
            }
            if (ds > 1.03f * 0.25f) outsideLiquidDiffer += diff > 0;  // no surface: bubble not visible
        }
    INFO("near " << near << " (" << nearDiffer << " differ), far " << far << " (" << farDiffer << " differ)");
    REQUIRE(near > 50);
    CHECK(nearDiffer >= int(0.95 * near));
    CHECK(farDiffer == 0);
    CHECK(outsideLiquidDiffer == 0);
}

TEST_CASE("headless frame: no bubble where the surface totally internally reflects (thesis 3.3.3)") {
    // Eye under a flat liquid surface (y = 0, normal +y) looking up. A bubble
    // beyond the surface seen at 10 deg incidence shows; one seen at 75 deg
    // (past the critical angle asin(1/1.333) = 48.6 deg) must not.
    const std::vector<Vec3f> positions = {{-5, 0, -5}, {5, 0, -5}, {5, 0, 5}, {-5, 0, 5}};
    const std::vector<Vec3f> normals(4, Vec3f{0, 1, 0});
    const std::vector<std::uint32_t> indices = {0, 2, 1, 0, 3, 2};
    FrameInput frame;
    frame.surface = {positions, normals, indices};
    const Vec3f eye{0, -0.1f, 0};
    // Camera looking along +z, 45 deg up, 90 deg field of view.
    OrbitCamera cam({.target = eye + Vec3f{0, std::sin(0.785f), std::cos(0.785f)} * 0.5f,
                     .yaw = 3.14159265f, .pitch = -0.785f, .distance = 0.5f, .fovY = 1.6f,
                     .nearPlane = 0.01f, .farPlane = 20.0f});
    REQUIRE(length(cam.eye() - eye) < 1e-4f);
    auto beyondSurface = [&](float elevation) {
        const Vec3f dir{0, std::sin(elevation), std::cos(elevation)};
        return eye + dir * (0.1f / std::sin(elevation) + 0.1f);
    };
    const float deg = 3.14159265f / 180;
    const Vec3f shown = beyondSurface(80 * deg), reflected = beyondSurface(15 * deg);
    const Vec3f centers[] = {shown, reflected};
    const float radii[] = {0.02f, 0.03f};
    const Image without = renderFrame(smallConfig(), cam, frame);
    frame.bubbles = {centers, radii};
    const Image with = renderFrame(smallConfig(), cam, frame);
    Eigen::Vector3f a, b;
    REQUIRE(cam.project(shown, W, H, a));
    REQUIRE(cam.project(reflected, W, H, b));
    REQUIRE(a.x() >= 0);
    REQUIRE(a.y() >= 0);
    REQUIRE(b.y() < H);
    CHECK(pixelDifference(without, with, int(a.x()), int(a.y())) > 3);
    CHECK(pixelDifference(without, with, int(b.x()), int(b.y())) == 0);
}

TEST_CASE("headless frame: particle debug view draws coloured sprites, not the surface") {
    const auto sphere = makeUvSphere({0, 0, 0}, 0.25f, 24, 48);
    const Vec3f positions[] = {{-0.2f, 0, 0}, {0.2f, 0, 0}};
    const Vec3f colors[] = {{1, 0, 0}, {0, 1, 0}};
    FrameInput frame;
    frame.surface = makeMeshView(sphere);
    frame.particles = {positions, colors, 0.05f};
    RenderConfig config = smallConfig();
    config.view = ViewMode::Particles;
    const OrbitCamera cam({.target = {0, 0, 0}, .yaw = 0, .pitch = 0, .distance = 1.0f});
    const Image img = renderFrame(config, cam, frame);
    const Image sky = renderFrame(config, cam, {});
    Eigen::Vector3f p;
    REQUIRE(cam.project(positions[0], W, H, p));
    const std::uint8_t* red = img.pixel(int(p.x()), int(p.y()));
    CHECK(red[0] > 100);
    CHECK(red[1] < 40);
    REQUIRE(cam.project(positions[1], W, H, p));
    const std::uint8_t* green = img.pixel(int(p.x()), int(p.y()));
    CHECK(green[1] > 100);
    CHECK(green[0] < 40);
    // Between the particles (where the sphere would be) the sky shows.
    CHECK(pixelDifference(img, sky, W / 2, H / 2) == 0);
}

TEST_CASE("headless frame: spray changes pixels only inside its sprites, and not behind the liquid") {
    const auto sphere = makeUvSphere({0, 0, 0}, 0.25f, 48, 96);
    const OrbitCamera cam = testCamera();
    FrameInput frame;
    frame.surface = makeMeshView(sphere);
    const Image without = renderFrame(smallConfig(), cam, frame);
    // A ring of drops above and around the liquid, and one hidden behind it.
    std::vector<Vec3f> spray;
    for (int k = 0; k < 12; ++k) {
        const float a = 6.2831853f * float(k) / 12;
        spray.push_back({0.4f * std::cos(a), 0.3f + 0.1f * std::sin(3 * a), 0.4f * std::sin(a)});
    }
    const Vec3f eye = cam.eye();
    const Vec3f hidden = normalized(Vec3f{0, 0, 0} - eye) * 0.45f;  // behind the sphere's centre
    spray.push_back(hidden);
    const std::vector<float> opacity(spray.size(), 1.0f);
    frame.spray = {spray, opacity, 0.03f, 0.0f};
    const Image with = renderFrame(smallConfig(), cam, frame);
    // Each sprite: a disc of radius r * ppu / distance pixels about its projected centre.
    const Eigen::Matrix4f vp = cam.viewProjection(float(W) / float(H));
    const float ppu = 0.5f * float(H) * cam.projection(float(W) / float(H))(1, 1);
    struct Disc {
        float x, y, r;
    };
    std::vector<Disc> discs;
    for (std::size_t i = 0; i + 1 < spray.size(); ++i) {
        const Eigen::Vector4f c = vp * Eigen::Vector4f(spray[i].x, spray[i].y, spray[i].z, 1);
        discs.push_back({(c.x() / c.w() * 0.5f + 0.5f) * W, (0.5f - c.y() / c.w() * 0.5f) * H,
                         0.03f * ppu / length(spray[i] - eye)});
    }
    int centresDiffer = 0, outsideDiffer = 0;
    for (const Disc& d : discs) centresDiffer += pixelDifference(without, with, int(d.x), int(d.y)) > 10;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            bool inSprite = false;
            for (const Disc& d : discs)
                inSprite = inSprite || std::hypot(x + 0.5f - d.x, y + 0.5f - d.y) < d.r + 1.0f;
            if (!inSprite) outsideDiffer += pixelDifference(without, with, x, y) > 0;
        }
    INFO("sprite centres that changed: " << centresDiffer << " of " << discs.size()
                                          << ", changed pixels outside the sprites: " << outsideDiffer);
    CHECK(centresDiffer == int(discs.size()));
    CHECK(outsideDiffer == 0);  // includes the hidden drop's pixels
    if (outsideDiffer || centresDiffer != int(discs.size())) writePng(test::testOutputPath("spray.png"), with);
    // The spray is brighter than what it covers (white over sky and water).
    int brighter = 0;
    for (const Disc& d : discs) {
        int a = 0, b = 0;
        for (int c = 0; c < 3; ++c) a += without.pixel(int(d.x), int(d.y))[c], b += with.pixel(int(d.x), int(d.y))[c];
        brighter += b > a;
    }
    CHECK(brighter == int(discs.size()));
}

TEST_CASE("headless frame: bad input is an error, not a crash") {
    const std::vector<Vec3f> positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    const std::vector<Vec3f> normals = {{0, 0, 1}};
    const std::vector<std::uint32_t> indices = {0, 1, 2};
    FrameInput frame;
    frame.surface = {positions, normals, indices};
    CHECK_THROWS_AS(renderFrame(smallConfig(), testCamera(), frame), RenderError);
    FrameInput bubbles;
    const Vec3f c[] = {{0, 0, 0}};
    bubbles.bubbles.centers = c;
    CHECK_THROWS_AS(renderFrame(smallConfig(), testCamera(), bubbles), RenderError);
    FrameInput spray;
    const float opacity[] = {0.5f, 0.5f};
    spray.spray = {c, opacity};
    CHECK_THROWS_AS(renderFrame(smallConfig(), testCamera(), spray), RenderError);
    spray.spray = {c, {}, 0.0f};
    CHECK_THROWS_AS(renderFrame(smallConfig(), testCamera(), spray), RenderError);
}

TEST_CASE("headless frame: a small scene matches the reference image") {
    // Regenerate (after an intended change of the picture) with
    //   MN_UPDATE_RENDER_REFERENCE=1 ctest --test-dir <build> -R "small scene matches the reference image"
    // and look at tests/render/data/reference_frame.png before committing it.
    const std::string reference = std::string(MN_SOURCE_DIR) + "/tests/render/data/reference_frame.png";
    const auto sphere = makeUvSphere({0, 0.02f, 0}, 0.18f, 32, 64);
    const Vec3f centers[] = {{0.03f, 0.0f, 0.05f}, {-0.06f, 0.08f, 0.0f}};
    const float radii[] = {0.05f, 0.03f};
    FrameInput frame;
    frame.surface = makeMeshView(sphere);
    frame.bubbles = {centers, radii};
    frame.container.shape = ContainerShape::Box;
    frame.container.halfExtents = {0.3f, 0.2f, 0.3f};
    frame.container.transform(1, 3) = 0.04f;
    const Image img = renderFrame(smallConfig(), testCamera(), frame, 160, 120);
    if (const char* update = std::getenv("MN_UPDATE_RENDER_REFERENCE"); update && std::string(update) == "1") {
        writePng(reference, img);
        WARN_MESSAGE(false, "reference image rewritten: " << reference);
        return;
    }
    REQUIRE_MESSAGE(std::filesystem::exists(reference),
                    "missing " << reference << "; make it with MN_UPDATE_RENDER_REFERENCE=1");
    const Image ref = readPng(reference);
    const ImageDifference d = compareImages(img, ref, 10);
    INFO("max channel difference " << d.maxChannelDifference << ", mean " << d.meanAbsDifference << ", over "
                                   << 100 * d.fractionOverTolerance << " % of pixels");
    const bool ok = d.fractionOverTolerance <= 0.005 && d.meanAbsDifference < 1.5;
    if (!ok) writePng(test::testOutputPath("reference_actual.png"), img);
    CHECK(ok);
}

TEST_CASE("window context: the same renderer draws into a window's default framebuffer") {
    sharedContext(W, H);  // video subsystem up with the offscreen driver
    {
        WindowContext window("minnaert test", 96, 64, 1, false);
        RenderConfig config = smallConfig();
        Renderer renderer(config);
        const auto sphere = makeUvSphere({0, 0, 0}, 0.25f, 16, 32);
        FrameInput frame;
        frame.surface = makeMeshView(sphere);
        REQUIRE(window.target().framebuffer == 0);
        renderer.render(window.target(), testCamera(), frame);
        const Image img = window.capture();
        window.present();
        CHECK(img.width == window.target().width);
        // Sphere in the middle differs from the sky in a corner.
        const std::uint8_t* c = img.pixel(img.width / 2, img.height / 2);
        const std::uint8_t* k = img.pixel(1, 1);
        CHECK(std::abs(int(c[0]) - int(k[0])) + std::abs(int(c[1]) - int(k[1])) + std::abs(int(c[2]) - int(k[2])) > 10);
    }
    sharedContext(W, H).makeCurrent();
}

TEST_CASE("headless frame: a bubble with a non-positive radius is an error") {
    const Vec3f c[] = {{0, 0, 0}};
    const float r[] = {0.0f};
    FrameInput frame;
    frame.bubbles = {c, r};
    CHECK_THROWS_WITH_AS(renderFrame(smallConfig(), testCamera(), frame), doctest::Contains("radius"), RenderError);
}

TEST_CASE("PNG writer: a bottom-up framebuffer decodes top row first; bad buffers and paths are errors") {
    const int w = 8, h = 4;
    std::vector<std::uint8_t> rgba(std::size_t(w * h * 4), 0);
    for (int x = 0; x < w; ++x) {
        rgba[std::size_t(x * 4)] = 255;  // first row = bottom: red
        rgba[std::size_t(x * 4 + 3)] = 255;
    }
    const std::string path = test::testOutputPath("png/bottom_up.png");
    writePng(path, w, h, rgba, true);
    CHECK_FALSE(std::filesystem::exists(path + ".tmp"));
    const Image back = readPng(path);
    REQUIRE(back.width == w);
    REQUIRE(back.height == h);
    CHECK(back.pixel(0, h - 1)[0] == 255);  // the bottom row is red
    CHECK(back.pixel(0, 0)[0] == 0);        // the top row is not
    CHECK_THROWS_AS(writePng(test::testOutputPath("png/small.png"), 100, 100, rgba, false), RenderError);
    CHECK_FALSE(std::filesystem::exists(test::testOutputPath("png/small.png")));
    // A folder where the file should go: the error names the path, nothing is left behind.
    const std::string dir = test::testOutputPath("png/is_a_dir.png");
    std::filesystem::create_directories(dir + "/x");
    try {
        writePng(dir, w, h, rgba, false);
        FAIL("writing over a folder did not throw");
    } catch (const RenderError& e) {
        CHECK(std::string(e.what()).find(dir) != std::string::npos);
    }
    CHECK_FALSE(std::filesystem::exists(dir + ".tmp"));
}

TEST_CASE("PNG writer: an opaque frame is written as RGB, a translucent one as RGBA, both read back exactly") {
    const int w = 7, h = 5;
    std::vector<std::uint8_t> rgba(std::size_t(w * h * 4));
    for (std::size_t i = 0; i < rgba.size(); ++i) rgba[i] = std::uint8_t((i * 37 + 11) % 256);
    for (std::size_t p = 0; p < std::size_t(w * h); ++p) rgba[4 * p + 3] = 255;
    // The colour type is byte 25 of a PNG (in IHDR): 2 RGB, 6 RGBA.
    auto colourType = [](const std::string& path) {
        std::ifstream in(path, std::ios::binary);
        char head[26] = {};
        in.read(head, sizeof head);
        return int(static_cast<unsigned char>(head[25]));
    };
    auto same = [&](const Image& back) {
        REQUIRE(back.width == w);
        REQUIRE(back.height == h);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                for (int c = 0; c < 4; ++c)
                    if (back.pixel(x, y)[c] != rgba[std::size_t(4 * (y * w + x) + c)]) return false;
        return true;
    };
    const std::string opaque = test::testOutputPath("png/opaque.png");
    writePng(opaque, w, h, rgba, false);
    CHECK(colourType(opaque) == 2);
    CHECK(same(readPng(opaque)));
    rgba[4 * 3 + 3] = 150;  // one translucent pixel
    const std::string translucent = test::testOutputPath("png/translucent.png");
    writePng(translucent, w, h, rgba, false);
    CHECK(colourType(translucent) == 6);
    CHECK(same(readPng(translucent)));
}
