#include "render/shaders.h"

namespace mien::shaders {

const char* const kMeshVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec3 a_colour;
layout(location = 3) in vec3 a_rest;
uniform mat4 u_view_projection;
out vec3 v_position;
out vec3 v_normal;
out vec3 v_colour;
out vec3 v_rest;
void main() {
    v_position = a_position;
    v_normal = a_normal;
    v_colour = a_colour;
    v_rest = a_rest;
    gl_Position = u_view_projection * vec4(a_position, 1.0);
}
)";

// Lighting is done in linear RGB, then exposed, tone-mapped (a filmic curve, so highlights roll
// off instead of clipping) and encoded to sRGB here, because the framebuffer is plain RGBA8.
//
// Compiled with LIT_PER_VERTEX defined, the same text is a vertex shader that lights each vertex
// (for a face in motion on a software rasteriser, where per-pixel lighting is most of a frame);
// kMeshLitFragment then only passes the colour on.
const char* const kMeshFragment = R"(#version 330 core
#ifdef LIT_PER_VERTEX
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec3 a_colour;
layout(location = 3) in vec3 a_rest;
uniform mat4 u_view_projection;
out vec4 v_lit;
#define v_position a_position
#define v_normal a_normal
#define v_colour a_colour
#define v_rest a_rest
#define out_colour v_lit
#else
in vec3 v_position;
in vec3 v_normal;
in vec3 v_colour;
in vec3 v_rest;
out vec4 out_colour;
#endif

uniform vec3 u_eye;
uniform vec3 u_light_direction[3];  // key, fill, rim: unit, towards the light
uniform vec3 u_light_radiance[3];
uniform vec3 u_sky;
uniform vec3 u_ground;
uniform float u_exposure;

uniform int u_shading;
uniform float u_roughness;
uniform float u_f0;

// The mouth interior darkens with depth behind its front (the face looks down +Z): light from
// the fill, rim and sky cannot get far into a mouth.
uniform float u_interior_front;  // metres
uniform float u_interior_depth;  // metres

// The brows mien paints on the skin (face/painted_brows.h), four vec4 each: inner end and its
// half-width; middle and the tail's half-width; tail and opacity; colour. Painted where
// u_paint_brows is 1 (the skin part), from the rest position, so they move with the skin.
uniform vec4 u_brow[8];
uniform int u_paint_brows;

uniform sampler2DShadow u_shadow_map;
uniform mat4 u_light_view_projection;
uniform float u_shadow_texel;     // one shadow-map texel, in metres
uniform float u_shadow_softness;  // penumbra radius, in metres (a soft box, not a bare bulb)
uniform float u_shadow_depth;     // metres covered by the shadow map's depth range
#if SHADOW_TAPS != 4
uniform sampler2D u_shadow_depths;  // the same map, its depths read without comparison
#endif

const float PI = 3.14159265;
// The share of the key light that reaches skin in its full shadow, scattered under the surface
// from the lit skin beside it (linear RGB: red travels furthest in skin, blue least).
const vec3 kShadowedSkin = vec3(0.20, 0.07, 0.035);

// Each group of four has one tap in every quadrant, so the first 4 cover the disc evenly.
const vec2 kPoisson[16] = vec2[](
    vec2(-0.942, -0.399), vec2(0.946, -0.769), vec2(-0.242, 0.997), vec2(0.975, 0.756),
    vec2(0.443, -0.976), vec2(-0.916, 0.458), vec2(0.792, 0.191), vec2(-0.815, -0.879),
    vec2(-0.383, 0.277), vec2(-0.094, -0.929), vec2(0.345, 0.294), vec2(0.538, -0.474),
    vec2(-0.265, -0.419), vec2(-0.814, 0.914), vec2(0.200, 0.786), vec2(0.144, -0.141));

float key_visibility(vec3 geometric_normal, vec3 l) {
    float n_dot_l = clamp(dot(geometric_normal, l), 0.0, 1.0);
    // Normal offset: look the point up a little off the surface, more so where the light
    // grazes it, so that surfaces do not shadow themselves.
    vec3 p = v_position + geometric_normal * u_shadow_texel * (1.0 + 2.0 * (1.0 - n_dot_l));
    vec4 clip = u_light_view_projection * vec4(p, 1.0);
    vec3 s = clip.xyz / clip.w * 0.5 + 0.5;
    if (s.z >= 1.0) return 1.0;
    // The wide filter looks at the map beside the point, where a sloped surface lies nearer or
    // further from the light. Each tap is compared with the depth of the point's own tangent
    // plane under that tap (a receiver-plane bias), which is deeper on the side that rises
    // towards the light and shallower on the side that falls away. One bias for every tap, as
    // large as the steepest side needs, let a receiver a few millimetres under a caster escape
    // its shadow: the nose's shadow then began a hand's breadth below the nose, a dark band on
    // the upper lip (a "moustache") instead of a shadow that starts at the nostril.
    // The light's view is orthographic: rows 0 and 1 of its matrix are its right and up axes
    // over the map's half-width, so the plane's depth changes per unit of the map by
    // half_width² · 2 / depth · (n·right, n·up) / n·l.
    float half_width = 0.5 * u_shadow_texel * float(textureSize(u_shadow_map, 0).x);
    vec3 right = vec3(u_light_view_projection[0][0], u_light_view_projection[1][0],
                      u_light_view_projection[2][0]);
    vec3 up = vec3(u_light_view_projection[0][1], u_light_view_projection[1][1],
                   u_light_view_projection[2][1]);
    vec2 plane = vec2(dot(geometric_normal, right), dot(geometric_normal, up)) *
                 (2.0 * half_width * half_width / u_shadow_depth) / max(n_dot_l, 0.25);
    // What the plane cannot see: the surface's curvature under the filter and the map's steps.
    float bias = (0.0004 + 0.15 * u_shadow_softness) / u_shadow_depth;
    float radius = u_shadow_softness / (2.0 * half_width);
#if SHADOW_TAPS == 4
    // Four fixed taps on a coarse map, each filtered 2x2 by the sampler: smooth penumbrae
    // without the grain of turned taps, cheap enough for a face in motion.
    float sum4 = 0.0;
    for (int i = 0; i < 4; ++i) {
        vec2 o = kPoisson[i] * radius * 0.7;
        sum4 += texture(u_shadow_map, vec3(s.xy + o, s.z + dot(plane, o) - bias));
    }
    return sum4 / 4.0;
#else
    // The taps turn from pixel to pixel (a fixed hash, so pictures repeat exactly); the
    // supersampling averages the grain away.
    uvec2 q = uvec2(gl_FragCoord.xy);
    uint h = q.x * 1973u + q.y * 9277u;
    h = (h ^ (h >> 13u)) * 0x5bd1e995u;
    h ^= h >> 15u;
    float angle = float(h & 1023u) * (6.2831853 / 1024.0);
    mat2 turn = mat2(cos(angle), sin(angle), -sin(angle), cos(angle));
    // A soft box's penumbra widens with the distance from the caster to the point: the nostril's
    // shadow on the lip stays crisp, the jaw's on the neck is soft. So first the casters over a
    // wide disc, and how far above the point they lie on average (in metres); then the filter as
    // wide as a light of that spread makes it. With one width for every shadow the jaw's shadow
    // was a hard line across the neck.
    // The search's taps do not turn from pixel to pixel: neighbours then agree on how wide their
    // penumbra is (turned, the estimate was speckled behind the ear).
    // The first tap is the point's own: a thin caster (the ear) can slip between the others.
    float gap = 0.0, casters = 0.0;
    for (int i = 0; i < 9; ++i) {
        vec2 o = i == 0 ? vec2(0.0) : kPoisson[i * 2 - 1] * radius * 6.0;
        float reference = s.z + dot(plane, o) - bias;
        float caster = texture(u_shadow_depths, s.xy + o).r;
        if (caster < reference) {
            gap += reference - caster;
            casters += 1.0;
        }
    }
    float spread = casters > 0.0
                       ? clamp(gap / casters * u_shadow_depth * 0.2 / u_shadow_softness, 1.0, 4.0)
                       : 1.0;
    radius *= spread;
    float sum = 0.0;
    // The tap count is compiled in: llvmpipe runs both sides of a branch, even on a uniform, so
    // a loop bounded by a uniform costs as much as its longest run.
    for (int i = 0; i < SHADOW_TAPS; ++i) {
        vec2 o = turn * kPoisson[i] * radius;
        sum += texture(u_shadow_map, vec3(s.xy + o, s.z + dot(plane, o) - bias));
    }
    return sum / float(SHADOW_TAPS);
#endif
}

// How much of brow b covers the rest point r, 0..1: a stroke along the curve through its three
// points (a quadratic through the middle one, followed as 8 chords), thinning from the inner end
// to the tail. Hair, not paint: its edges fade over half its width, its head begins softly and
// its tail thins out. (Strands drawn as crossing waves along it looked knitted, a rope, not
// hair.) Keep in step with brow_cover in src/face/painted_brows.cpp.
float brow_cover(int b, vec3 r) {
    vec3 a = u_brow[b * 4].xyz, m = u_brow[b * 4 + 1].xyz, z = u_brow[b * 4 + 2].xyz;
    vec3 c = 2.0 * m - 0.5 * (a + z);
    float nearest = 1e9;
    float nearest_along = 0.0;
    vec3 from = a;
    for (int i = 1; i <= 8; ++i) {
        float u = float(i) / 8.0;
        vec3 to = (1.0 - u) * (1.0 - u) * a + 2.0 * (1.0 - u) * u * c + u * u * z;
        vec3 e = to - from;
        float t = clamp(dot(r - from, e) / max(dot(e, e), 1e-12), 0.0, 1.0);
        float along = (float(i - 1) + t) / 8.0;
        float half_width = mix(u_brow[b * 4].w, u_brow[b * 4 + 1].w, along);
        float d = length(r - (from + t * e)) / max(half_width, 1e-9);
        if (d < nearest) {
            nearest = d;
            nearest_along = along;
        }
        from = to;
    }
    float across = smoothstep(1.4, 0.55, nearest);
    float ends = smoothstep(-0.05, 0.08, nearest_along) *
                 (1.0 - 0.35 * smoothstep(0.75, 1.0, nearest_along));
    return u_brow[b * 4 + 2].w * across * ends;
}

#if WRINKLES > 0
// The wrinkles the AUs make this frame (face/face_model.h WrinkleShape), four vec4 each: centre
// and depth (model units); across / half-width and creases across; along / half-length and pits
// along (0 for lines); out / reach and the depth in mm on a 63 mm face. Only the ones with depth
// are sent, and their count is compiled in (WRINKLES): llvmpipe would run a loop bounded by a
// uniform to its longest length on every pixel.
uniform vec4 u_wrinkle[WRINKLES * 4];  // only the skin is drawn with these programs

// The wrinkles' relief at a point of the skin at rest: xyz the gradient of the depth into the
// skin (model units per model unit), w how dark the crease floors make it (0..1).
vec4 wrinkle_relief(vec3 rest) {
    vec3 gradient = vec3(0.0);
    float floor_mm = 0.0;
    for (int i = 0; i < WRINKLES; ++i) {
        vec4 a = u_wrinkle[i * 4];
        vec4 b = u_wrinkle[i * 4 + 1];
        vec4 c = u_wrinkle[i * 4 + 2];
        vec4 d = u_wrinkle[i * 4 + 3];
        vec3 r = rest - a.xyz;
        vec3 q = vec3(dot(r, b.xyz), dot(r, c.xyz), dot(r, d.xyz));
        // A smooth bump that is 1 at the centre and 0 from |q| = 1 on, and its slope.
        float e = max(1.0 - dot(q, q), 0.0);
        float envelope = e * e;
        // Creases: (0.5 + 0.5 cos)^2, floors narrower than the lands between them; a floor at
        // q.x = 0.
        float tu = 6.2831853 * b.w * q.x;
        float su = 0.5 + 0.5 * cos(tu);
        float pu = su * su;
        float dpu = -su * sin(tu) * 6.2831853 * b.w;
        float tv = 6.2831853 * c.w * q.y;
        float sv = 0.5 + 0.5 * cos(tv);
        float pv = sv * sv;
        float dpv = -sv * sin(tv) * 6.2831853 * c.w;
        float profile = pu * pv;
        vec3 slope_q = vec3(dpu * pv, pu * dpv, 0.0) * envelope - (4.0 * e * profile) * q;
        gradient += a.w * (slope_q.x * b.xyz + slope_q.y * c.xyz + slope_q.z * d.xyz);
        floor_mm += d.w * envelope * profile;
    }
    // A crease's floor sees less of the room, so it is a little darker: about a tenth per
    // millimetre, never more than a fifth. Most of what shows must be the light on its slopes: at
    // a third per millimetre (up to 0.6) folds and furrows were dark lines drawn on the skin,
    // paint rather than relief.
    float dark = clamp(max(floor_mm, 0.0) * 0.10, 0.0, 0.2);
    return vec4(gradient, dark);
}
#endif

float ggx(float n_dot_h, float alpha) {
    float a2 = alpha * alpha;
    float d = n_dot_h * n_dot_h * (a2 - 1.0) + 1.0;
    return a2 / (PI * d * d);
}

// Smith-Schlick visibility, with the 1 / (4 n.l n.v) of the microfacet model folded in.
float visibility(float n_dot_v, float n_dot_l, float alpha) {
    float k = alpha * 0.5;
    return 0.25 / ((n_dot_v * (1.0 - k) + k) * (n_dot_l * (1.0 - k) + k));
}

float fresnel(float cosine, float f0) {
    // The fifth power by multiplication: the same number, without pow's log and exp.
    float m = 1.0 - clamp(cosine, 0.0, 1.0);
    float m2 = m * m;
    return f0 + (1.0 - f0) * (m2 * m2 * m);
}

vec3 tone_map(vec3 c) {
    // Narkowicz's fit of the ACES filmic curve.
    c = c * 0.8;
    return clamp((c * (2.51 * c + 0.03)) / (c * (2.43 * c + 0.59) + 0.14), 0.0, 1.0);
}

vec3 to_srgb(vec3 c) {
#if SHADOW_TAPS == 4
    // In motion: a fit of the sRGB curve without pow (within about 1 level of 255 above 2 %).
    vec3 s1 = sqrt(c), s2 = sqrt(s1), s3 = sqrt(s2);
    return clamp(0.585122381 * s1 + 0.783140355 * s2 - 0.368262736 * s3, 0.0, 1.0);
#else
    return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(0.0031308, c));
#endif
}

void main() {
#ifdef LIT_PER_VERTEX
    gl_Position = u_view_projection * vec4(a_position, 1.0);
#endif
    vec3 v = normalize(u_eye - v_position);
    vec3 n = normalize(v_normal);
#ifndef LIT_PER_VERTEX
    // Two-sided: imported models are not always closed or consistently wound. (Lit per vertex
    // are only parts drawn from the front.)
    if (!gl_FrontFacing) n = -n;
#endif
    vec3 geometric_normal = n;
    vec3 albedo = v_colour;
    float hair = 0.0;  // how much of the point brows cover: hair is matte
    if (u_paint_brows == 1) {
        for (int b = 0; b < 2; ++b) {
            float cover = brow_cover(b, v_rest);
            albedo = mix(albedo, u_brow[b * 4 + 3].rgb, cover);
            hair = max(hair, cover);
        }
    }
#if WRINKLES > 0
    // The skin's normal tilts with the creases' slopes (the surface sunk by their depth along
    // it), and their floors are darker. The shadow keeps the smooth surface's normal.
    vec4 relief = wrinkle_relief(v_rest);
    vec3 tangential = relief.xyz - n * dot(relief.xyz, n);
    // Slopes saturate (at most 45 degrees of tilt): skin folds round over, and a crease's
    // steepest wall turned fully away from the light is a black line with a hard edge.
    n = normalize(n + tangential / sqrt(1.0 + dot(tangential, tangential)));
    albedo *= 1.0 - relief.w;
#endif
    float n_dot_v = max(dot(n, v), 1e-4);

    // Per kind: how far light wraps past the terminator (a cheap stand-in for light scattered
    // under the surface), the colour of that scattered light, and how much of the room's light
    // reaches the point.
    float wrap = 0.0;
    vec3 scatter = vec3(1.0);
    float reach = 1.0;
    float depth = clamp((u_interior_front - v_position.z) / u_interior_depth, 0.0, 1.0);
    if (u_shading == 1) {         // skin
        wrap = 0.45;
        scatter = vec3(1.0, 0.32, 0.22);
    } else if (u_shading == 2) {  // eye
        wrap = 0.15;
        scatter = vec3(1.0, 0.8, 0.75);
    } else if (u_shading == 3) {  // teeth: a little translucent, shaded by the lips and cheeks
        wrap = 0.25;
        scatter = vec3(1.0, 0.85, 0.7);
        reach = mix(1.0, 0.12, depth);
    } else if (u_shading == 4) {  // tongue and gums: wet tissue
        wrap = 0.4;
        scatter = vec3(1.0, 0.3, 0.25);
        reach = mix(0.75, 0.08, depth);
    } else if (u_shading == 5) {  // mouth cavity: nearly no light gets in
        reach = mix(0.3, 0.03, depth);
    }

    float alpha = max(u_roughness * u_roughness, 0.002);
    vec3 colour = vec3(0.0);
    for (int i = 0; i < 3; ++i) {
        vec3 l = u_light_direction[i];
        float n_dot_l = dot(n, l);
        float lambert = max(n_dot_l, 0.0);
        float wrapped = max((n_dot_l + wrap) / (1.0 + wrap), 0.0);
        vec3 diffuse = vec3(lambert) + scatter * max(wrapped - lambert, 0.0);

        vec3 specular = vec3(0.0);
#if SHADOW_TAPS == 4
        // In motion only the key light's highlight is drawn; fill and rim are soft lights.
        if (n_dot_l > 0.0 && i == 0) {
#else
        if (n_dot_l > 0.0) {
#endif
            vec3 h = normalize(l + v);
            float n_dot_h = max(dot(n, h), 0.0);
            float f = fresnel(dot(v, h), u_f0);
            specular = vec3(ggx(n_dot_h, alpha) * visibility(n_dot_v, n_dot_l, alpha) * f *
                            n_dot_l) * (1.0 - 0.85 * hair);
        }

        vec3 light_visibility = vec3(1.0);
        if (i == 0) {
            float s = key_visibility(geometric_normal, l);
            // In skin, red light travels furthest: penumbrae warm up.
#if SHADOW_TAPS == 4
            light_visibility = u_shading == 1 || u_shading == 4 ? vec3(sqrt(s), s, s * s * 0.15 + s * 0.85) : vec3(s);
#else
            light_visibility = u_shading == 1 || u_shading == 4
                                   ? vec3(pow(s, 0.55), s, pow(s, 1.15))
                                   : vec3(s);
#endif
            // Nor is a shadow on skin ever only the fill's and the room's cool light: the lit skin
            // around it sends light in under the surface, red most of all, so the floor of the
            // shadow keeps a warm share of the key. Without it a nose's shadow on the upper lip
            // was a grey-green patch that read as a moustache.
            if (u_shading == 1 || u_shading == 4)
                light_visibility = mix(kShadowedSkin, vec3(1.0), light_visibility);
            light_visibility *= mix(1.0, reach, 0.6);
        } else {
            light_visibility = vec3(reach);
        }
        colour += u_light_radiance[i] * light_visibility *
                  (albedo * diffuse / PI * (1.0 - u_f0) + specular);
    }

    // The room: sky from above, floor from below, and its reflection in wet surfaces.
    vec3 ambient = mix(u_ground, u_sky, n.y * 0.5 + 0.5);
    colour += albedo * ambient * reach;
    if (u_shading == 2 || u_shading == 3 || u_shading == 4) {
        vec3 r = reflect(-v, n);
        vec3 room = mix(u_ground, u_sky * 2.5, smoothstep(-0.2, 0.6, r.y));
        colour += room * fresnel(n_dot_v, u_f0) * reach * (u_shading == 2 ? 1.0 : 0.5);
    }

    colour *= u_exposure;
    if (any(isnan(colour)) || any(isinf(colour))) {
        out_colour = vec4(1.0, 0.0, 1.0, 1.0);  // a loud magenta, for tests to find
        return;
    }
    out_colour = vec4(to_srgb(tone_map(colour)), 1.0);
}
)";

const char* const kMeshLitFragment = R"(#version 330 core
in vec4 v_lit;
out vec4 out_colour;
void main() { out_colour = v_lit; }
)";

const char* const kDepthVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
uniform mat4 u_light_view_projection;
void main() { gl_Position = u_light_view_projection * vec4(a_position, 1.0); }
)";

const char* const kDepthFragment = R"(#version 330 core
void main() {}
)";

// One triangle that covers the viewport, made from gl_VertexID (no vertex buffer).
const char* const kBackgroundVertex = R"(#version 330 core
void main() {
    vec2 p = vec2(float((gl_VertexID & 1) * 4 - 1), float((gl_VertexID & 2) * 2 - 1));
    gl_Position = vec4(p, 0.999, 1.0);
}
)";

const char* const kBackgroundFragment = R"(#version 330 core
uniform vec4 u_viewport;  // x, y, width, height in pixels
uniform vec3 u_top;       // sRGB
uniform vec3 u_bottom;
out vec4 out_colour;
void main() {
    vec2 uv = (gl_FragCoord.xy - u_viewport.xy) / u_viewport.zw;
    vec3 c = mix(u_bottom, u_top, smoothstep(0.0, 1.0, uv.y));
    // A soft pool of light behind the head and darker corners, as in a portrait studio.
    vec2 d = (uv - vec2(0.5, 0.58)) * vec2(u_viewport.z / u_viewport.w, 1.0);
    c *= mix(1.12, 0.82, smoothstep(0.05, 0.85, length(d)));
    out_colour = vec4(clamp(c, 0.0, 1.0), 1.0);
}
)";

}  // namespace mien::shaders
