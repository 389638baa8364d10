// The explanation of one pixel as text and as JSON: the same content, in
// the order of shared/docs/illumination.md (surface, lights, the method's
// own step, the total).
#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "explain.h"
#include "image_output.h"

namespace illum {
namespace {

using reference::Evaluation;
using reference::LightTerm;
using reference::PixelExplanation;
using reference::TracedRay;
using reference::Unreached;

// Text shows at most this many lights per evaluation, the largest first; JSON shows them all.
constexpr size_t kTextLights = 12;

std::string printf(const char* format, ...) __attribute__((format(printf, 1, 2)));
std::string printf(const char* format, ...) {
    char buffer[512];
    va_list args;
    va_start(args, format);
    std::vsnprintf(buffer, sizeof(buffer), format, args);
    va_end(args);
    return buffer;
}

std::string num(double v) { return printf("%.6g", v == 0.0 ? 0.0 : v); }  // no "-0"
std::string vec(const glm::dvec3& v) { return "(" + num(v.x) + ", " + num(v.y) + ", " + num(v.z) + ")"; }
std::string vec(const glm::dvec4& v) {
    return "(" + num(v.x) + ", " + num(v.y) + ", " + num(v.z) + ", " + num(v.w) + ")";
}
nlohmann::json arr(const glm::dvec3& v) { return {v.x, v.y, v.z}; }
nlohmann::json arr(const glm::dvec4& v) { return {v.x, v.y, v.z, v.w}; }

const char* atName(Evaluation::At at) {
    switch (at) {
        case Evaluation::At::Pixel: return "pixel";
        case Evaluation::At::Vertex: return "vertex";
        case Evaluation::At::Centroid: return "centroid";
    }
    return "";
}

// Why a light adds nothing: its JSON key and its words, in the order they are listed.
struct Reason {
    Unreached why;
    const char* key;
    const char* text;
};
constexpr Reason kReasons[] = {{Unreached::Behind, "behind", "behind the surface (N.L <= 0)"},
                               {Unreached::OutOfRange, "out_of_range", "out of range"},
                               {Unreached::OutsideCone, "outside_cone", "outside the cone"},
                               {Unreached::InShadow, "in_shadow", "in shadow"}};

const char* materialKindName(MaterialKind kind) {
    switch (kind) {
        case MaterialKind::Coefficients: return "coefficients";
        case MaterialKind::MetallicRoughness: return "glTF metallic-roughness";
        case MaterialKind::Unlit: return "glTF unlit";
    }
    return "";
}

bool blinn(const ExplainedPixel& p) { return p.settings.specular == Specular::Blinn; }

// One light's part: k_d I_l (N.L), k_s I_l base, and f_rad f_ang times their sum.
struct LightPart {
    size_t index;
    const LightTerm* term;
    glm::dvec3 diffuse, specular, contribution;
};

// `c`: the coefficients of the evaluation's surface.
std::vector<LightPart> contributing(const Scene& scene, const PhongCoefficients& c, const Evaluation& e) {
    std::vector<LightPart> parts;
    for (size_t i = 0; i < e.terms.size(); ++i) {
        const LightTerm& t = e.terms[i];
        if (t.unreached != Unreached::No) continue;
        glm::dvec3 I(scene.lights[i].intensity);
        LightPart part{i, &t, c.kd * I * t.nDotL, c.ks * I * t.specularBase, glm::dvec3(0.0)};
        part.contribution = t.fRad * t.fAng * (part.diffuse + part.specular);
        parts.push_back(part);
    }
    std::stable_sort(parts.begin(), parts.end(), [](const LightPart& a, const LightPart& b) {
        return luminance(a.contribution) > luminance(b.contribution);
    });
    return parts;
}

size_t countUnreached(const Evaluation& e, Unreached why) {
    return size_t(std::count_if(e.terms.begin(), e.terms.end(), [&](const LightTerm& t) { return t.unreached == why; }));
}

// The 8-bit value a .png gets: exposed and mapped as `tone` says, sRGB-encoded.
glm::ivec3 srgb8(const glm::dvec3& linear, const Tone& tone) {
    glm::dvec3 shown = toneMapped(linear, tone);
    return {encodeChannel(float(shown.x), Encoding::Srgb), encodeChannel(float(shown.y), Encoding::Srgb),
            encodeChannel(float(shown.z), Encoding::Srgb)};
}

// " (exposure +1 EV, neutral tone map)", or "" for the plain clip.
std::string toneNote(const Tone& tone) {
    if (tone.identity()) return "";
    std::string note = tone.exposure != 0.0 ? printf("exposure %+g EV, ", tone.exposure) : std::string();
    return " (" + note + nameOf(kToneMapNames, tone.map) + " tone map)";
}

std::string objectName(const Scene& scene, uint32_t triangle) {
    int object = scene.objectOf(triangle);
    return object < 0 ? "-" : scene.objects[size_t(object)].name + " (object " + std::to_string(object) + ")";
}

void textLights(std::string& out, const Scene& scene, const ExplainedPixel& p, const PhongCoefficients& c,
                const Evaluation& e, const std::string& indent) {
    std::vector<LightPart> parts = contributing(scene, c, e);
    out += indent + printf("%zu of %zu light%s reach%s it", parts.size(), e.terms.size(), e.terms.size() == 1 ? "" : "s",
                           e.terms.size() == 1 ? "es" : "");
    std::string why;
    for (const Reason& r : kReasons)
        if (size_t n = countUnreached(e, r.why)) why += (why.empty() ? "" : ", ") + std::to_string(n) + " " + r.text;
    out += why.empty() ? "\n" : "; not: " + why + "\n";
    for (size_t k = 0; k < parts.size() && k < kTextLights; ++k) {
        const LightPart& part = parts[k];
        const LightTerm& t = *part.term;
        const Light& light = scene.lights[part.index];
        std::string in = indent + "  ";
        out += indent + printf("light %zu (%s), I_l %s: adds %s\n", part.index, nameOf(kLightTypeNames, light.type),
                               vec(glm::dvec3(light.intensity)).c_str(), vec(part.contribution).c_str());
        out += in + "L " + vec(t.L) + (t.d < 0.0 ? "  (directional: minus its direction)" : "  d " + num(t.d)) + "\n";
        if (light.type == LightType::Directional) {
            out += in + "f_rad 1 (directional)\n";
        } else {
            glm::dvec3 a(light.attenuation);
            out += in + "f_rad = 1 / (" + num(a[0]) + " + " + num(a[1]) + " d + " + num(a[2]) + " d^2) = " +
                   num(t.attenuationFactor);
            if (light.range > 0.0f)
                out += ", x window (1 - (d/" + num(light.range) + ")^4)^2 = " + num(t.rangeWindow) + ": " + num(t.fRad);
            out += "\n";
        }
        if (light.type == LightType::Spot)
            out += in + "f_ang = cos(alpha)^" + num(light.exponent) + " = " + num(t.cosAlpha) + "^" + num(light.exponent) +
                   " = " + num(t.fAng) + "  (inside the " + num(light.cutoffDeg) + " deg cone)\n";
        else
            out += in + "f_ang 1 (not a spot)\n";
        out += in + "N.L " + num(t.nDotL) + "\n";
        if (blinn(p))
            out += in + "H " + vec(t.reflected) + "  N.H " + num(t.specularDot) + "  max(0, N.H)^ns = " +
                   num(t.specularBase) + "\n";
        else
            out += in + "R " + vec(t.reflected) + "  V.R " + num(t.specularDot) + "  (V.R)^ns = " +
                   num(t.specularBase) + (t.specularDot > 0.0 ? "" : " (V.R <= 0)") + "\n";
        out += in + "I_diff = k_d I_l (N.L) = " + vec(part.diffuse) + "\n";
        out += in + "I_spec = k_s I_l " + (blinn(p) ? "(N.H)^ns" : "(V.R)^ns") + " = " + vec(part.specular) + "\n";
        out += in + "f_rad f_ang (I_diff + I_spec) = " + vec(part.contribution) + "\n";
    }
    if (parts.size() > kTextLights) {
        glm::dvec3 rest(0.0);
        for (size_t k = kTextLights; k < parts.size(); ++k) rest += parts[k].contribution;
        out += indent + printf("... and %zu more lights, adding %s (--json lists every light)\n",
                               parts.size() - kTextLights, vec(rest).c_str());
    }
    if (!scene.environment) return;
    const bool phongTerm = !blinn(p);
    const double ns = c.ns, exponent = specularLobeExponent(ns, phongTerm), energy = specularEnergy(ns, phongTerm);
    out += indent + "environment " + scene.environment->name + " (lights every point; casts no shadows)\n";
    out += indent + "  E(N) " + vec(e.ambientLight) + "  (its irradiance about N: I_a's place)\n";
    out += indent + "  R " + vec(e.R) + "  (V mirrored about N); the lobe (R.w)^" + num(exponent) + " at level " +
           num(lobeLevel(exponent)) + "\n";
    out += indent + "  specular sum = " + num(energy) + " (the lobe's energy) x L_ns(R) " +
           vec(energy > 0.0 ? e.environmentSpecular / energy : glm::dvec3(0.0)) + " = " + vec(e.environmentSpecular) +
           "\n";
    out += indent + "  I_spec = k_s x that = " + vec(c.ks * e.environmentSpecular) + "\n";
}

// The environment's specular sum as the method combines it at the pixel (Gouraud: interpolated).
glm::dvec3 environmentSpecularAtPixel(const PixelExplanation& px) {
    glm::dvec3 sum(0.0);
    for (const Evaluation& e : px.evaluations) sum += e.weight * e.environmentSpecular;
    return sum;
}

std::string coefficientsText(const reference::PixelMaterial& m, bool rays) {
    const PhongCoefficients& c = m.c;
    std::string out = "k_a " + vec(c.ka) + ", k_d " + vec(c.kd) + ", k_s " + vec(c.ks) + ", n_s " + num(c.ns) +
                      ", I_e " + vec(m.emission);
    if (rays) out += ", k_r " + vec(c.kr) + ", k_t " + vec(c.kt) + ", ior " + num(c.ior);
    return out;
}

// What flat's or Gouraud's point took from the roughness texture, if it
// read one (reference::pointMaterial); `footprint` names the area it
// filtered over.
std::string pointMaterialText(const Evaluation& e, const char* footprint, const std::string& indent) {
    if (!e.texel) return "";
    return indent + printf("n_s %s from texture %d's roughness, which reads ", num(e.material.c.ns).c_str(), e.texel->texture) +
           vec(e.texel->value) + " here over " + footprint + "; k_s = F0 x (n_s + 2) / 8 = F0 x " + num(e.specularScale) +
           " = " + vec(e.material.c.ks) + "\n";
}

// The secondary rays' shares, all together: what Whitted adds to Phong.
glm::dvec3 raysShare(const PixelExplanation& px) {
    glm::dvec3 sum(0.0);
    for (size_t r = 1; r < px.rays.size(); ++r) sum += px.rays[r].share;
    return sum;
}

// Whitted's ray tree, one ray after the other as they were traced (depth first).
void textRays(std::string& out, const Scene& scene, const ExplainedPixel& p) {
    const PixelExplanation& px = p.model;
    if (px.rays.empty()) return;
    out += printf("ray tree: %zu rays; each ray's share is its weight (the k_r and k_t above it) times what it "
                  "brings\n", px.rays.size());
    for (size_t r = 0; r < px.rays.size(); ++r) {
        const TracedRay& ray = px.rays[r];
        out += printf("  ray %zu   %s, depth %u", r, reference::rayKindName(ray.kind), ray.depth);
        if (ray.parent >= 0) out += printf(", cast at ray %d's hit", ray.parent);
        out += "\n    origin " + vec(ray.origin) + ", direction " + vec(ray.direction) + "\n";
        out += "    weight " + vec(ray.weight) + "\n";
        if (!ray.hit) {
            out += std::string("    miss: ") + (scene.environment ? "the environment L(d) " : "background ") +
                   vec(reference::environmentOrBackground(scene, ray.direction)) + "; share " + vec(ray.share) + "\n";
            continue;
        }
        out += printf("    hits %s, triangle %u, barycentrics ", objectName(scene, ray.triangle).c_str(), ray.triangle) +
               vec(ray.barycentrics) + "\n";
        if (r == 0) {
            out += "    local: the model at the pixel, above: " + vec(ray.local.intensity) + "; share " + vec(ray.share) +
                   "\n";
            continue;
        }
        out += printf("    material %u: ", ray.material) + coefficientsText(ray.coefficients, true) + "\n";
        out += "    P " + vec(ray.local.P) + ", N " + vec(ray.local.N) + " (interpolated, not flipped), V " +
               vec(ray.local.V) + " (back along the ray)\n";
        textLights(out, scene, p, ray.coefficients.c, ray.local, "    ");
        out += "    local I = I_e + k_a I_a + k_d diffuse + k_s specular = " + vec(ray.local.intensity) + "; share " +
               vec(ray.share) + "\n";
    }
}

// One evaluation of the model, every light listed; `c` its surface's coefficients.
nlohmann::json evaluationJson(const Scene& scene, const ExplainedPixel& p, const PhongCoefficients& c,
                              const Evaluation& e) {
    nlohmann::json lights = nlohmann::json::array();
    for (const LightPart& part : contributing(scene, c, e)) {
        const LightTerm& t = *part.term;
        lights.push_back({{"index", part.index},
                          {"type", nameOf(kLightTypeNames, scene.lights[part.index].type)},
                          {"L", arr(t.L)},
                          {"d", t.d < 0.0 ? nlohmann::json(nullptr) : nlohmann::json(t.d)},
                          {"attenuation_factor", t.attenuationFactor},
                          {"range_window", t.rangeWindow},
                          {"f_rad", t.fRad},
                          {"cos_alpha", t.cosAlpha},
                          {"f_ang", t.fAng},
                          {"n_dot_l", t.nDotL},
                          {blinn(p) ? "H" : "R", arr(t.reflected)},
                          {blinn(p) ? "n_dot_h" : "v_dot_r", t.specularDot},
                          {"specular_base", t.specularBase},
                          {"I_diff", arr(part.diffuse)},
                          {"I_spec", arr(part.specular)},
                          {"contribution", arr(part.contribution)}});
    }
    nlohmann::json unreached = nlohmann::json::object();
    for (const Reason& r : kReasons) {
        nlohmann::json indices = nlohmann::json::array();
        for (size_t i = 0; i < e.terms.size(); ++i)
            if (e.terms[i].unreached == r.why) indices.push_back(i);
        unreached[r.key] = indices;
    }
    nlohmann::json evaluation = {{"at", atName(e.at)},       {"P", arr(e.P)},
                                 {"N", arr(e.N)},            {"V", arr(e.V)},
                                 {"lights", lights},         {"unreached", unreached},
                                 {"diffuse_sum", arr(e.sums.diffuse)}, {"specular_sum", arr(e.sums.specular)},
                                 {"intensity", arr(e.intensity)}};
    if (e.at == Evaluation::At::Vertex) {
        evaluation["vertex"] = e.vertex;
        evaluation["weight"] = e.weight;
    }
    if (e.at != Evaluation::At::Pixel) {
        // What the point took from the textures (pointMaterial): n_s, and the part of k_s that follows it.
        evaluation["ns"] = c.ns;
        evaluation["ks"] = arr(c.ks);
        evaluation["specular_scale"] = e.specularScale;
        if (e.texel) evaluation["texel"] = {{"slot", e.texel->slot}, {"texture", e.texel->texture}, {"value", arr(e.texel->value)}};
    }
    if (scene.environment)
        evaluation["environment"] = {{"E", arr(e.ambientLight)},
                                     {"R", arr(e.R)},
                                     {"specular_sum", arr(e.environmentSpecular)}};
    return evaluation;
}

nlohmann::json materialJson(const Scene& scene, uint32_t index, const reference::PixelMaterial& m, bool rays) {
    const PhongCoefficients& c = m.c;
    nlohmann::json out = {{"index", index},
                          {"kind", materialKindName(scene.materials[index].kind)},
                          {"ka", arr(c.ka)},
                          {"kd", arr(c.kd)},
                          {"ks", arr(c.ks)},
                          {"ns", c.ns},
                          {"emission", arr(m.emission)}};
    if (rays) {
        out["kr"] = arr(c.kr);
        out["kt"] = arr(c.kt);
        out["ior"] = c.ior;
    }
    return out;
}

nlohmann::json raysJson(const Scene& scene, const ExplainedPixel& p) {
    nlohmann::json rays = nlohmann::json::array();
    for (size_t r = 0; r < p.model.rays.size(); ++r) {
        const TracedRay& ray = p.model.rays[r];
        nlohmann::json entry = {{"index", r},
                                {"kind", reference::rayKindName(ray.kind)},
                                {"depth", ray.depth},
                                {"parent", ray.parent < 0 ? nlohmann::json(nullptr) : nlohmann::json(ray.parent)},
                                {"origin", arr(ray.origin)},
                                {"direction", arr(ray.direction)},
                                {"weight", arr(ray.weight)},
                                {"hit", ray.hit},
                                {"share", arr(ray.share)}};
        if (ray.hit) {
            int object = scene.objectOf(ray.triangle);
            entry["object"] = {{"index", object}, {"name", object < 0 ? "" : scene.objects[size_t(object)].name}};
            entry["triangle"] = ray.triangle;
            entry["barycentrics"] = arr(ray.barycentrics);
            entry["material"] = materialJson(scene, ray.material, ray.coefficients, true);
            entry["local"] = evaluationJson(scene, p, ray.coefficients.c, ray.local);
        } else {
            entry["background"] = arr(reference::environmentOrBackground(scene, ray.direction));
        }
        rays.push_back(entry);
    }
    return rays;
}

}  // namespace

int strongestLight(const Scene& scene, const PixelExplanation& px) {
    std::vector<double> added(scene.lights.size(), 0.0);
    for (const Evaluation& e : px.evaluations)
        for (const LightPart& part : contributing(scene, e.material.c, e)) added[part.index] += e.weight * luminance(part.contribution);
    auto most = std::max_element(added.begin(), added.end());
    return most == added.end() || !(*most > 0.0) ? -1 : int(most - added.begin());
}

double luminance(const glm::dvec3& rgb) { return 0.2126 * rgb.r + 0.7152 * rgb.g + 0.0722 * rgb.b; }

std::string explanationText(const Scene& scene, const ExplainedPixel& p) {
    const PixelExplanation& px = p.model;
    const RenderSettings& s = p.settings;
    std::string out = printf("pixel (%u, %u) of %ux%u, %s shading, %s specular, %zu light%s\n", p.x, p.y, s.width,
                             s.height, shadingName(s.shading), specularName(s.specular), scene.lights.size(),
                             scene.lights.size() == 1 ? "" : "s");
    const glm::dvec3& I = p.model.value;  // the model's sum I (View::Shaded)
    auto totals = [&](std::string& text) {
        glm::ivec3 eight = srgb8(I, p.tone);
        text += "  I         " + vec(I) + " linear; sRGB 8-bit " + printf("(%d, %d, %d)", eight.x, eight.y, eight.z) +
                toneNote(p.tone) + "\n";
        if (!p.gpu) return;
        glm::dvec3 difference = *p.gpu - I;
        double worst = std::max({std::abs(difference.x), std::abs(difference.y), std::abs(difference.z)});
        text += "  GPU       " + vec(*p.gpu) + " (read back from the render); difference " + vec(difference) +
                ", at most " + num(worst) + "\n";
    };
    if (px.background) {
        out += std::string("background: no triangle covers the pixel's centre, so it shows ") +
               (scene.environment && scene.environmentBackground ? "the environment " + scene.environment->name +
                                                                       " behind the scene"
                                                                 : std::string("the scene's background colour")) +
               "\n";
        totals(out);
        return out;
    }
    if (px.stroke) {
        out += *px.stroke == StrokeKind::Points
                   ? printf("point: vertex %u, unlit: its material's base colour times COLOR_0, plus its emission\n",
                            px.vertices[0])
                   : printf("line: vertices %u to %u, %s of the way along, unlit: their colours (their material's base "
                            "colour times COLOR_0, plus its emission) mixed there\n",
                            px.vertices[0], px.vertices[1], num(px.barycentrics.x).c_str());
        totals(out);
        return out;
    }
    const Material& m = scene.materials[px.material];
    const PhongCoefficients& c = px.coefficients.c;
    out += "surface\n";
    out += "  object    " + objectName(scene, px.triangle) + "\n";
    out += printf("  triangle  %u, vertices %u %u %u, barycentrics ", px.triangle, px.vertices[0], px.vertices[1],
                  px.vertices[2]) + vec(px.barycentrics) + "\n";
    if (px.flipped) out += "            double-sided, seen from behind: every normal flipped toward the viewer\n";
    out += printf("  material  %u (%s): ", px.material, materialKindName(m.kind)) +
           coefficientsText(px.coefficients, s.shading == Shading::Whitted) + "\n";
    if (std::any_of(px.evaluations.begin(), px.evaluations.end(), [](const Evaluation& e) { return e.texel.has_value(); }))
        out += "            k_s is F0 alone, n_s the factor's: each point below takes its n_s from the roughness "
               "texture, and k_s = F0 (n_s + 2) / 8\n";
    for (const reference::TextureValue& t : px.textures)
        out += printf("  texture   %s: texture %d reads ", t.slot, t.texture) + vec(t.value) + "\n";
    out += "  P         " + vec(px.P) + "\n";
    for (int k = 0; k < 3; ++k)
        out += printf("  N%d        ", k + 1) + vec(px.vertexNormals[k]) + printf("  (vertex %u)\n", px.vertices[k]);
    if (s.shading == Shading::Flat) out += "  face N    " + vec(px.faceNormal) + "  (flat's normal)\n";
    else out += "  N         " + vec(px.N) + "  (interpolated, renormalised" +
               (perPixel(s.shading) && m.normalTexture.index >= 0 ? ", normal-mapped)\n" : ")\n");
    out += "  V         " + vec(px.V) + "\n";

    switch (s.shading) {
        case Shading::Phong:
            out += "Phong shading: the model evaluated at the pixel\n";
            textLights(out, scene, p, px.coefficients.c, px.evaluations[0], "  ");
            break;
        case Shading::Whitted:
            out += "Whitted ray tracing: the model evaluated at the pixel, as Phong does";
            out += px.rays.empty() ? " (the debug views show its terms alone)\n"
                                   : printf(", then at each hit of the rays it casts, to depth %u\n", s.depth);
            textLights(out, scene, p, px.coefficients.c, px.evaluations[0], "  ");
            textRays(out, scene, p);
            break;
        case Shading::Flat: {
            const Evaluation& e = px.evaluations[0];
            out += "flat shading: the model evaluated once, at the face's centroid " + vec(e.P) +
                   " with the face normal; the whole face gets " + vec(e.intensity) + "\n";
            out += "  V         " + vec(e.V) + "  (from the centroid)\n";
            out += pointMaterialText(e, "the face", "  ");
            textLights(out, scene, p, e.material.c, e, "  ");
            break;
        }
        case Shading::Gouraud: {
            out += "Gouraud shading: the model evaluated at each vertex, the intensities interpolated\n";
            for (size_t k = 0; k < px.evaluations.size(); ++k) {
                const Evaluation& e = px.evaluations[k];
                out += printf("  V%zu: vertex %u at ", k + 1, e.vertex) + vec(e.P) + ", N " + vec(e.N) + ", V " +
                       vec(e.V) + "\n";
                out += pointMaterialText(e, "its fan", "    ");
                textLights(out, scene, p, e.material.c, e, "    ");
                out += printf("    I%zu = ", k + 1) + vec(e.intensity) + "\n";
            }
            const glm::dvec3& b = px.barycentrics;
            out += "  I = " + num(b.x) + " I1 + " + num(b.y) + " I2 + " + num(b.z) + " I3 = " +
                   vec(b.x * px.evaluations[0].intensity + b.y * px.evaluations[1].intensity +
                       b.z * px.evaluations[2].intensity) +
                   "  (the barycentrics; for a triangle the same as the notes' scanline interpolation)\n";
            break;
        }
    }
    out += "total\n";
    out += std::string("  ambient   ") + (scene.environment ? "k_a E(N)" : "k_a I_a") + " = " + vec(px.ambient) + "\n";
    out += "  emission  I_e = " + vec(px.coefficients.emission) + "\n";
    out += "  diffuse   k_d sum = " + vec(c.kd * px.sums.diffuse) + "\n";
    out += "  specular  k_s sum = " + vec(c.ks * px.sums.specular) + "\n";
    if (!px.rays.empty()) out += "  rays      the reflected and refracted rays' shares = " + vec(raysShare(px)) + "\n";
    if (scene.environment) {
        const glm::dvec3 share = px.ambient + c.ks * environmentSpecularAtPixel(px);
        const double total = px.value.x + px.value.y + px.value.z;
        out += "  of which the environment's: k_a E(N) + k_s x its specular sum = " + vec(share) +
               (total > 0.0 ? printf(", %.1f%% of I", 100.0 * (share.x + share.y + share.z) / total) : std::string()) +
               "\n";
    }
    totals(out);
    return out;
}

nlohmann::json explanationJson(const Scene& scene, const ExplainedPixel& p) {
    const PixelExplanation& px = p.model;
    const RenderSettings& s = p.settings;
    nlohmann::json doc = {{"pixel", {p.x, p.y}},
                          {"size", {s.width, s.height}},
                          {"shading", shadingName(s.shading)},
                          {"specular", specularName(s.specular)},
                          {"lights", scene.lights.size()},
                          {"background", px.background}};
    const glm::dvec3& I = p.model.value;  // the model's sum I (View::Shaded)
    glm::ivec3 eight = srgb8(I, p.tone);
    nlohmann::json totalJson = {{"linear", arr(I)},
                                {"srgb8", {eight.x, eight.y, eight.z}},
                                {"tonemap", nameOf(kToneMapNames, p.tone.map)},
                                {"exposure", p.tone.exposure}};
    if (p.gpu) {
        totalJson["gpu"] = arr(*p.gpu);
        totalJson["difference"] = arr(*p.gpu - I);
    }
    if (px.background) {
        doc["why"] = "no triangle covers the pixel's centre";
        doc["total"] = totalJson;
        return doc;
    }
    if (px.stroke) {
        const bool line = *px.stroke == StrokeKind::Lines;
        doc["stroke"] = {{"kind", line ? "line" : "point"},
                         {"vertices", line ? nlohmann::json{px.vertices[0], px.vertices[1]} : nlohmann::json{px.vertices[0]}},
                         {"along", line ? px.barycentrics.x : 0.0},
                         {"material", px.material}};
        doc["total"] = totalJson;
        return doc;
    }
    const PhongCoefficients& c = px.coefficients.c;
    int object = scene.objectOf(px.triangle);
    nlohmann::json textures = nlohmann::json::array();
    for (const reference::TextureValue& t : px.textures)
        textures.push_back({{"slot", t.slot}, {"texture", t.texture}, {"value", arr(t.value)}});
    doc["surface"] = {
        {"object", {{"index", object}, {"name", object < 0 ? "" : scene.objects[size_t(object)].name}}},
        {"triangle", px.triangle},
        {"vertices", {px.vertices[0], px.vertices[1], px.vertices[2]}},
        {"barycentrics", arr(px.barycentrics)},
        {"flipped", px.flipped},
        {"material", materialJson(scene, px.material, px.coefficients, s.shading == Shading::Whitted)},
        {"textures", textures},
        {"P", arr(px.P)},
        {"vertex_normals", {arr(px.vertexNormals[0]), arr(px.vertexNormals[1]), arr(px.vertexNormals[2])}},
        {"N", arr(px.N)},
        {"face_normal", arr(px.faceNormal)},
        {"V", arr(px.V)}};
    nlohmann::json evaluations = nlohmann::json::array();
    for (const Evaluation& e : px.evaluations) evaluations.push_back(evaluationJson(scene, p, e.material.c, e));
    doc["evaluations"] = evaluations;
    if (s.shading == Shading::Whitted) {
        doc["depth"] = s.depth;
        doc["rays"] = raysJson(scene, p);
        totalJson["rays"] = arr(raysShare(px));
    }
    totalJson["ambient"] = arr(px.ambient);
    if (scene.environment) {
        const glm::dvec3 specular = environmentSpecularAtPixel(px);
        totalJson["environment"] = {{"name", scene.environment->name},
                                    {"ambient", arr(px.ambient)},
                                    {"specular", arr(c.ks * specular)},
                                    {"share", arr(px.ambient + c.ks * specular)}};
    }
    totalJson["emission"] = arr(px.coefficients.emission);
    totalJson["diffuse"] = arr(c.kd * px.sums.diffuse);
    totalJson["specular"] = arr(c.ks * px.sums.specular);
    doc["total"] = totalJson;
    return doc;
}

}  // namespace illum
