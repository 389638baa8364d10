// The illumination model of shared/docs/illumination.md, once, in GLSL.
// src/model/reference_model.cpp is the same model in C++ (double precision); the
// tests compare the two.
//
// addLightOfType() adds one light's share of the two sums the model
// multiplies by k_d and k_s:
//   diffuse  = sum_l f_rad f_ang I_l (N.L)
//   specular = sum_l f_rad f_ang I_l (V.R)^n_s   or   (N.H)^n_s
// so that a texture can scale k_d per pixel after Gouraud interpolation
// (reference_model.cpp's lightSums() is the same loop body). The loops over
// the lights are in light_loops.glsl; viewedColour() puts the model's sum
// together. Needs the specialization constants SPECULAR, SHADOWS and VIEW
// declared, and material.glsl and shadows.glsl included, before inclusion.
#ifndef ILLUM_ILLUMINATION_GLSL
#define ILLUM_ILLUMINATION_GLSL

// pow() is undefined for x <= 0 in GLSL; the model wants 0^n = 0 (n > 0), x^0 = 1.
float powNonNegative(float x, float n) {
    if (n == 0.0) return 1.0;
    return x > 0.0 ? pow(x, n) : 0.0;
}

float radialAttenuation(Light light, float d) {
    vec4 a = light.attenuationRange;
    float f = 1.0 / (a.x + a.y * d + a.z * d * d);
    if (a.w > 0.0) {
        float ratio = d / a.w;
        float window = clamp(1.0 - ratio * ratio * ratio * ratio, 0.0, 1.0);
        f *= window * window;
    }
    return f;
}

struct LightSums {
    vec3 diffuse;
    vec3 specular;
};

// `type` is ILLUM_LIGHT_POINT, _SPOT or _DIRECTIONAL where the caller knows
// it (a loop over lights of one type: the renderer sorts them so), and the
// other branches fold away. lavapipe runs both sides of every branch, so a
// point light then skips the spot cone's pow() (docs/benchmarks.md says how
// much). ILLUM_LIGHT_ANY reads the type from the light.
#define ILLUM_LIGHT_ANY (-1)

// Whether some light of the frame is of `type` (LIGHT_TYPES, a constant).
bool hasLightsOfType(int type) { return (LIGHT_TYPES & (1 << type)) != 0; }

// The frame's one light type, or ILLUM_LIGHT_ANY where it has several (or none).
int onlyLightType() {
    if (LIGHT_TYPES == (1 << ILLUM_LIGHT_POINT)) return ILLUM_LIGHT_POINT;
    if (LIGHT_TYPES == (1 << ILLUM_LIGHT_SPOT)) return ILLUM_LIGHT_SPOT;
    if (LIGHT_TYPES == (1 << ILLUM_LIGHT_DIRECTIONAL)) return ILLUM_LIGHT_DIRECTIONAL;
    return ILLUM_LIGHT_ANY;
}

void addLightOfType(int knownType, Light light, vec3 P, vec3 N, vec3 V, float ns, inout LightSums sums) {
    int code = int(light.positionType.w);
    if (knownType == ILLUM_LIGHT_ANY) knownType = onlyLightType();
    int type = knownType == ILLUM_LIGHT_ANY ? (code & ILLUM_LIGHT_TYPE_MASK) : knownType;
    vec3 L;
    float attenuation = 1.0;
    float d = -1.0;  // no end: a directional light
    if (type == ILLUM_LIGHT_DIRECTIONAL) {
        L = -light.directionCosCutoff.xyz;
    } else {
        vec3 toLight = light.positionType.xyz - P;
        d = length(toLight);
        L = toLight / d;
        attenuation = radialAttenuation(light, d);
        if (type == ILLUM_LIGHT_SPOT) {
            float cosAlpha = dot(-L, light.directionCosCutoff.xyz);
            attenuation *= cosAlpha < light.directionCosCutoff.w
                               ? 0.0
                               : powNonNegative(cosAlpha, light.intensityExponent.w);
        }
    }
    float NdotL = dot(N, L);
    if (NdotL <= 0.0) return;  // no diffuse and no specular from behind
    // The visibility S: a shadow ray, only where the light contributes (in
    // front, within range, inside the cone).
    if (SHADOWS && (code & ILLUM_LIGHT_CASTS_SHADOWS) != 0 && attenuation > 0.0 && !lightVisible(P, N, L, d)) return;
    float specular;
    if (SPECULAR == ILLUM_SPECULAR_PHONG) {
        vec3 R = 2.0 * NdotL * N - L;
        specular = powNonNegative(dot(V, R), ns);
        if (dot(V, R) <= 0.0) specular = 0.0;
    } else {
        vec3 H = normalize(L + V);
        specular = powNonNegative(max(0.0, dot(N, H)), ns);
    }
    vec3 I = attenuation * light.intensityExponent.rgb;
    sums.diffuse += I * NdotL;
    sums.specular += I * specular;
}

// The sum of the model, unclamped (clamping happens only at 8-bit output),
// or the one part of it that the debug view (VIEW) shows. `ambientLight`:
// the scene's I_a, or the environment's E(N) (environment.glsl).
vec3 viewedColour(Coefficients c, LightSums sums, vec3 ambientLight) {
    vec3 ambient = c.ka * ambientLight;
    vec3 diffuse = c.kd * sums.diffuse;
    vec3 specular = c.ks * sums.specular;
    return VIEW == ILLUM_VIEW_AMBIENT    ? ambient
           : VIEW == ILLUM_VIEW_DIFFUSE  ? diffuse
           : VIEW == ILLUM_VIEW_SPECULAR ? specular
                                         : c.emission + ambient + diffuse + specular;
}

// What the view shows of a specular sum: k_s times it, or nothing in the
// ambient and diffuse views (viewedColour).
vec3 shownSpecular(Coefficients c) {
    return VIEW == ILLUM_VIEW_AMBIENT || VIEW == ILLUM_VIEW_DIFFUSE ? vec3(0.0) : c.ks;
}

#endif
