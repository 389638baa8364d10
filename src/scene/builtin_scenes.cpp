#include "builtin_scenes.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>

#include "builtin_meshes.h"
#include "errors.h"
#include "scene_builder.h"

namespace illum {
namespace {

Model single(MeshPart part, std::string name) {
    Model model;
    model.name = std::move(name);
    model.parts.push_back(std::move(part));
    return model;
}

glm::mat4 place(glm::vec3 at, float scale) {
    return glm::scale(glm::translate(glm::mat4(1.0f), at), glm::vec3(scale));
}

Material material(glm::vec3 colour, float ks, float ns) {
    Material m;
    m.ka = colour * 0.3f;
    m.kd = colour;
    m.ks = glm::vec3(ks);
    m.ns = ns;
    return m;
}

Scene defaultScene() {
    SceneBuilder builder;
    builder.addModel(single(makeSphere(8, 6), "coarse sphere (8x6)"), place({-1.3f, 1.0f, 0.0f}, 1.0f),
                     material({0.8f, 0.25f, 0.2f}, 0.6f, 40.0f));
    builder.addModel(single(makeSphere(64, 32), "fine sphere (64x32)"), place({1.3f, 1.0f, 0.0f}, 1.0f),
                     material({0.2f, 0.45f, 0.85f}, 0.6f, 40.0f));
    // Two triangles, corners at +-4: the spot's highlight lands far from any
    // vertex. Polished (k_r): Whitted shows the spheres in it, the local methods ignore it.
    Material floor = material({0.7f, 0.7f, 0.65f}, 0.8f, 24.0f);
    floor.reflect = glm::vec3(0.3f);
    builder.addModel(single(makePlane(1), "floor"), place({0.0f, 0.0f, 0.0f}, 4.0f), floor);
    Scene scene;
    builder.finish(scene);
    scene.camera.eye = {0.0f, 3.2f, 7.5f};
    scene.camera.target = {0.0f, 0.6f, 0.0f};
    scene.camera.fovYDeg = 40.0f;
    scene.ambient = glm::vec3(0.08f);

    Light spot;
    spot.type = LightType::Spot;
    spot.position = {0.0f, 4.0f, 2.2f};
    spot.direction = glm::normalize(glm::vec3(0.0f, -1.0f, 0.05f));
    spot.cutoffDeg = 25.0f;
    spot.exponent = 10.0f;
    spot.intensity = {1.0f, 0.95f, 0.85f};
    spot.attenuation = {1.0f, 0.0f, 0.02f};
    scene.lights.push_back(spot);

    Light key;
    key.type = LightType::Point;
    key.position = {3.0f, 4.0f, 4.0f};
    key.intensity = {0.7f, 0.7f, 0.7f};
    key.attenuation = {1.0f, 0.0f, 0.01f};
    scene.lights.push_back(key);

    Light fill;
    fill.type = LightType::Directional;
    fill.direction = glm::normalize(glm::vec3(1.0f, -0.6f, -0.5f));
    fill.intensity = {0.25f, 0.25f, 0.3f};
    scene.lights.push_back(fill);
    return scene;
}

Scene shapesScene() {
    SceneBuilder builder;
    builder.addModel(single(makeCube(), "cube"), place({-2.2f, 0.7f, 0.0f}, 0.7f), material({0.85f, 0.6f, 0.2f}, 0.5f, 16.0f));
    builder.addModel(single(makeTorus(48, 24), "torus"), place({0.0f, 0.5f, 0.0f}, 0.9f),
                     material({0.3f, 0.75f, 0.35f}, 0.7f, 64.0f));
    builder.addModel(single(makeSphere(24, 12), "sphere"), place({2.2f, 0.8f, 0.0f}, 0.8f),
                     material({0.6f, 0.3f, 0.8f}, 0.9f, 96.0f));
    builder.addModel(single(makePlane(16), "floor"), place({0.0f, 0.0f, 0.0f}, 5.0f), material({0.6f, 0.6f, 0.6f}, 0.3f, 8.0f));
    Scene scene;
    builder.finish(scene);
    scene.camera.eye = {0.0f, 3.5f, 7.0f};
    scene.camera.target = {0.0f, 0.4f, 0.0f};

    Light point;
    point.position = {-1.0f, 2.5f, 2.0f};
    point.intensity = {1.0f, 0.9f, 0.8f};
    point.attenuation = {1.0f, 0.1f, 0.05f};
    point.range = 8.0f;
    Light spot;
    spot.type = LightType::Spot;
    spot.position = {2.2f, 4.0f, 1.0f};
    spot.direction = glm::normalize(glm::vec3(0.0f, -1.0f, -0.25f));
    spot.cutoffDeg = 20.0f;
    spot.exponent = 4.0f;
    spot.intensity = {0.6f, 0.7f, 1.0f};
    Light sun;
    sun.type = LightType::Directional;
    sun.direction = glm::normalize(glm::vec3(-0.5f, -1.0f, -0.3f));
    sun.intensity = glm::vec3(0.35f);
    scene.lights = {point, spot, sun};
    return scene;
}

// For Whitted: a polished floor before a mirror wall, a glass sphere, a gold
// one and a few plain shapes seen in them, under three shadowing point lights.
Scene galleryScene() {
    SceneBuilder builder;
    Material floor = material({0.55f, 0.55f, 0.6f}, 0.3f, 16.0f);
    floor.reflect = glm::vec3(0.25f);
    builder.addModel(single(makePlane(8), "floor"), place({0.0f, 0.0f, 0.0f}, 5.0f), floor);
    Material mirror = material(glm::vec3(0.04f), 0.5f, 128.0f);
    mirror.reflect = glm::vec3(0.85f, 0.88f, 0.9f);
    glm::mat4 wall = glm::rotate(glm::translate(glm::mat4(1.0f), {0.0f, 1.4f, -2.5f}), glm::radians(90.0f), {1, 0, 0});
    builder.addModel(single(makePlane(1), "mirror"), glm::scale(wall, {4.0f, 1.0f, 1.4f}), mirror);
    Material glass = material(glm::vec3(0.0f), 0.9f, 256.0f);
    glass.transmit = glm::vec3(0.9f);
    glass.reflect = glm::vec3(0.08f);
    glass.ior = 1.5f;
    builder.addModel(single(makeSphere(64, 32), "glass sphere"), place({0.9f, 0.75f, 0.9f}, 0.75f), glass);
    Material gold = material({0.1f, 0.07f, 0.02f}, 0.8f, 96.0f);
    gold.reflect = {0.9f, 0.7f, 0.3f};
    builder.addModel(single(makeSphere(64, 32), "gold sphere"), place({-1.3f, 0.75f, 0.0f}, 0.75f), gold);
    builder.addModel(single(makeCube(), "red cube"), place({0.5f, 0.45f, -1.0f}, 0.45f), material({0.85f, 0.15f, 0.1f}, 0.4f, 24.0f));
    builder.addModel(single(makeTorus(48, 24), "green torus"), place({2.4f, 0.35f, -0.4f}, 0.6f),
                     material({0.2f, 0.7f, 0.3f}, 0.6f, 48.0f));
    builder.addModel(single(makeSphere(32, 16), "blue sphere"), place({-0.2f, 0.35f, 1.9f}, 0.35f),
                     material({0.2f, 0.35f, 0.85f}, 0.7f, 64.0f));
    Scene scene;
    builder.finish(scene);
    scene.camera.eye = {0.6f, 2.4f, 6.5f};
    scene.camera.target = {0.0f, 0.7f, -0.3f};
    scene.camera.fovYDeg = 40.0f;
    scene.ambient = glm::vec3(0.06f);
    scene.background = {0.08f, 0.1f, 0.16f};
    const glm::vec3 positions[] = {{-2.5f, 4.0f, 3.0f}, {3.0f, 3.5f, 2.0f}, {0.5f, 4.5f, -1.5f}};
    const glm::vec3 intensities[] = {{0.9f, 0.85f, 0.8f}, {0.5f, 0.55f, 0.7f}, {0.5f, 0.45f, 0.4f}};
    for (int i = 0; i < 3; ++i) {
        Light l;
        l.position = positions[i];
        l.intensity = intensities[i];
        l.attenuation = {1.0f, 0.0f, 0.01f};
        l.shadows = true;
        scene.lights.push_back(l);
    }
    return scene;
}

// A floor and a blocks x blocks grid of boxes (of seeded heights) each
// carrying a sphere of `detail` segments: many lights spread fairly over a
// large, varied surface. Triangles: 2 + blocks^2 (12 + detail^2).
Scene cityScene(int blocks, int detail) {
    SceneBuilder builder;
    const float spacing = 2.0f, half = blocks * spacing * 0.5f;
    Model box = single(makeCube(), "box"), ball = single(makeSphere(detail, std::max(detail / 2, 2)), "ball");
    uint64_t state = 0x1234567;
    auto random = [&]() {  // a small LCG: the same city everywhere
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        return float(state >> 40) / float(1ull << 24);
    };
    for (int i = 0; i < blocks; ++i)
        for (int j = 0; j < blocks; ++j) {
            float x = -half + spacing * (i + 0.5f), z = -half + spacing * (j + 0.5f);
            float height = 0.3f + 1.7f * random();
            glm::vec3 colour(0.4f + 0.5f * random(), 0.4f + 0.5f * random(), 0.4f + 0.5f * random());
            glm::mat4 boxAt = glm::scale(glm::translate(glm::mat4(1.0f), {x, height * 0.5f, z}),
                                         glm::vec3(0.6f, height * 0.5f, 0.6f));
            builder.addModel(box, boxAt, material(colour, 0.4f, 24.0f));
            builder.addModel(ball, place({x, height + 0.4f, z}, 0.4f), material(glm::vec3(colour.z, colour.y, colour.x), 0.8f, 64.0f));
        }
    builder.addModel(single(makePlane(1), "floor"), place({0.0f, 0.0f, 0.0f}, half + spacing), material({0.55f, 0.55f, 0.55f}, 0.3f, 8.0f));
    Scene scene;
    builder.finish(scene);
    scene.camera.eye = {0.0f, half * 1.3f, half * 1.1f};
    scene.camera.target = {0.0f, 0.0f, -half * 0.15f};
    scene.camera.fovYDeg = 50.0f;
    scene.camera.nearPlane = 0.1f;
    scene.camera.farPlane = half * 6.0f;
    scene.ambient = glm::vec3(0.05f);
    Light sun;
    sun.type = LightType::Directional;
    sun.direction = glm::normalize(glm::vec3(-0.4f, -1.0f, -0.3f));
    sun.intensity = glm::vec3(0.3f);
    scene.lights.push_back(sun);
    return scene;
}

}  // namespace

Scene builtinScene(const std::string& name) {
    BuiltinSpec spec(name);
    if (spec.name == "default" || spec.name == "shapes" || spec.name == "gallery") {
        spec.finish();
        return spec.name == "default" ? defaultScene() : spec.name == "shapes" ? shapesScene() : galleryScene();
    }
    if (spec.name != "city")
        throw Error(name + ": unknown built-in scene (builtin:default, builtin:shapes, builtin:gallery, builtin:city)");
    int blocks = spec.take("blocks", 12, 1, 256), detail = spec.take("detail", 16, 3, 256);
    spec.limitTriangles(uint64_t(blocks) * blocks * (12 + 2ull * detail * std::max(detail / 2, 2)) + 2);
    spec.finish();
    return cityScene(blocks, detail);
}

}  // namespace illum
