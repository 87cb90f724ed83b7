#include "face/default_head.h"

#include "face/painted_brows.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "face/head_sculpt.h"

namespace mien {
namespace {

using glm::vec3;
constexpr float kPi = std::numbers::pi_v<float>;

float smoothstep(float e0, float e1, float x) {
    const float t = std::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
    return t * t * (3.0f - 2.0f * t);
}

vec3 mix(vec3 a, vec3 b, float t) {
    return a + (b - a) * t;
}

// ---------------------------------------------------------------------------------------------
// The skin template: columns by azimuth around a vertical axis, rows by height (face and neck,
// horizontal rays) and by elevation (cranium, rays from one centre). Denser over the face.

constexpr float kAxisZ = -0.050f;   // the vertical axis the rays leave from
constexpr float kSphereY = 0.028f;  // above this height rows become elevations
// How finely the head is sampled. Only counts and spacings live here: the shape, the slit
// heights and the landmark rules are shared, so both details are the same head.
struct Density {
    // The template's columns: even, so the midline is a column. The warp concentrates them on
    // the face; the back of the head gets fewer.
    int columns = 0;
    float column_warp = 0.0f;
    // Every stride-th template column is kept (and the slits' corners and middles).
    int column_stride = 1;
    // Row spacing (metres) on the neck, from the neck to the mouth slit, from the mouth slit to
    // the eye slit and from the eye slit to the cranium; then the cranium's elevation rows.
    float neck_step = 0.0f, lower_face_step = 0.0f, mid_face_step = 0.0f, upper_face_step = 0.0f;
    int cranium_rows = 0;
    int ear_rings = 0, ear_segments = 0;
    int eye_segments = 0, eye_sclera_rings = 0;
    int teeth_per_tooth = 0, teeth_section = 0;
    int tongue_rings = 0, tongue_segments = 0;
    int cavity_rings = 0, cavity_segments = 0;
};

// The full head's columns are as close over the face as 160 columns under a weaker warp (0.56)
// were.
constexpr Density kFullDensity{
    .columns = 136,
    .column_warp = 0.63f,
    .column_stride = 1,
    .neck_step = 0.0120f,
    .lower_face_step = 0.0023f,
    .mid_face_step = 0.0022f,
    .upper_face_step = 0.0022f,
    .cranium_rows = 16,
    .ear_rings = 10,
    .ear_segments = 32,
    .eye_segments = 32,
    .eye_sclera_rings = 8,
    .teeth_per_tooth = 6,
    .teeth_section = 12,
    .tongue_rings = 20,
    .tongue_segments = 32,
    .cavity_rings = 18,
    .cavity_segments = 36,
};
// Half the columns of the same template (so every kept node, slit corner and lid centre is
// where the full head has it) but the face's rows unchanged: the nose tip, lips and chin
// landmarks are the most forward row nodes on the midline, and the lids and lips need their
// rows to bend when they close. Fewer rows only over the cranium, whose curve is gentle.
constexpr Density kLightDensity{
    .columns = 136,
    .column_warp = 0.63f,
    .column_stride = 2,
    .neck_step = 0.0120f,
    .lower_face_step = 0.0023f,
    .mid_face_step = 0.0022f,
    .upper_face_step = 0.0022f,
    .cranium_rows = 12,
    .ear_rings = 8,
    .ear_segments = 20,
    .eye_segments = 20,
    .eye_sclera_rings = 8,
    .teeth_per_tooth = 4,
    .teeth_section = 8,
    .tongue_rings = 12,
    .tongue_segments = 20,
    .cavity_rings = 12,
    .cavity_segments = 24,
};

const Density& density_of(HeadDetail detail) {
    return detail == HeadDetail::light ? kLightDensity : kFullDensity;
}

// Azimuth of column j (0 = straight back; columns/2 = the midline in front; increasing toward +X).
float column_azimuth(const Density& d, int j) {
    const float s = 2.0f * kPi * static_cast<float>(j) / d.columns - kPi;
    return s - d.column_warp * std::sin(s);
}

struct Row {
    bool spherical = false;
    float y = 0.0f;          // height of horizontal rows
    float elevation = 0.0f;  // radians, for spherical rows
};

// Heights are chosen so that the eye and mouth slits fall exactly on rows.
constexpr float kEyeSlitY = -0.0025f;
constexpr float kMouthSlitY = head::kMouthY;

std::vector<Row> make_rows(const Density& d) {
    std::vector<Row> rows;
    auto add_range = [&](float from, float to, float step) {
        const int n = std::max(1, static_cast<int>(std::lround((to - from) / step)));
        for (int i = 0; i < n; ++i)
            rows.push_back({false, from + (to - from) * i / n, 0.0f});
    };
    // The neck is coarse and the cranium coarser than the face: the rows under the chin are
    // respaced along the surface anyway (build_skin_surface), densest toward the chin.
    add_range(head::kNeckBottomY, -0.140f, d.neck_step);
    add_range(-0.140f, kMouthSlitY, d.lower_face_step);
    add_range(kMouthSlitY, kEyeSlitY, d.mid_face_step);
    add_range(kEyeSlitY, kSphereY, d.upper_face_step);
    const int n_sphere = d.cranium_rows;
    for (int i = 0; i < n_sphere; ++i) {
        const float e = (0.5f * kPi - 0.045f) * i / (n_sphere - 1);
        rows.push_back({true, kSphereY, e});
    }
    return rows;
}

int find_row(const std::vector<Row>& rows, float y) {
    for (std::size_t r = 0; r < rows.size(); ++r)
        if (!rows[r].spherical && std::fabs(rows[r].y - y) < 1e-6f)
            return static_cast<int>(r);
    return -1;
}

int nearest_column(const Density& d, float azimuth) {
    int best = 0;
    for (int j = 0; j < d.columns; ++j)
        if (std::fabs(column_azimuth(d, j) - azimuth) <
            std::fabs(column_azimuth(d, best) - azimuth))
            best = j;
    return best;
}

// The outermost crossing of the sculpt along a ray from `origin` (marching inward from outside).
vec3 project(const HeadSculpt& sculpt, vec3 origin, vec3 direction) {
    float t = 0.30f;
    float d = sculpt.distance(origin + t * direction);
    // Grazing rays (under the chin, past the ears) creep along the surface in small steps, so
    // the march needs many of them; stopping early would leave a vertex floating in the air.
    for (int i = 0; i < 20000 && d > 2e-6f && t > 0.0f; ++i) {
        t -= std::max(0.8f * d, 2e-5f);
        d = sculpt.distance(origin + t * direction);
    }
    // Refine between the last outside point and the first inside one.
    float hi = t + 4e-5f, lo = t;
    for (int i = 0; i < 30; ++i) {
        const float mid = 0.5f * (lo + hi);
        if (sculpt.distance(origin + mid * direction) > 0.0f)
            hi = mid;
        else
            lo = mid;
    }
    return origin + 0.5f * (lo + hi) * direction;
}

vec3 ray_origin(const Row& row) {
    return row.spherical ? vec3(0.0f, kSphereY, kAxisZ) : vec3(0.0f, row.y, kAxisZ);
}
vec3 ray_direction(const Row& row, float azimuth) {
    const float ce = std::cos(row.elevation), se = std::sin(row.elevation);
    return vec3(std::sin(azimuth) * ce, se, std::cos(azimuth) * ce);
}

// A slit in the template: columns [first, last] of one row, whose interior nodes exist twice
// (an upper and a lower copy) so that the two sides are separate edges.
struct Slit {
    int row = 0;
    int first = 0, last = 0;  // corner columns (shared by both sides)
    int middle = 0;           // the column of the lid centre or the stomion
    float azimuth_first = 0.0f, azimuth_last = 0.0f;
    // Parameter across the slit, 0 at `first`, 1 at `last`.
    float across(float azimuth) const {
        return (azimuth - azimuth_first) / (azimuth_last - azimuth_first);
    }
};

// How the template is bent in (azimuth, height) before projection: an eye slit opens into an
// almond, the mouth slit follows the lip line and parts by a hair so lips are separate surfaces.
struct SlitShape {
    Slit slit;
    float y_first = 0.0f, y_last = 0.0f;  // slit line heights at the corners
    float y_middle = 0.0f;                // slit line height at the middle (mouth)
    float open_up = 0.0f, open_down = 0.0f;
    float skew_up = 1.0f, skew_down = 1.0f;  // exponents that move each margin's peak
    float reach = 0.012f;                    // falloff of the bend above and below (metres)
    float fade = 0.35f;                      // falloff beyond the corners (in `across` units)
    bool mouth = false;

    // Height offset of a template node at (azimuth, y) on the given side (+1 upper, -1 lower).
    float offset(float azimuth, float y, int side) const {
        const float t = slit.across(azimuth);
        const float d = std::fabs(y - kRowY());
        const float fall = std::max(0.0f, 1.0f - d / reach);
        if (fall == 0.0f)
            return 0.0f;
        const float tc = std::clamp(t, 0.0f, 1.0f);
        const float outside = t < 0.0f ? -t : (t > 1.0f ? t - 1.0f : 0.0f);
        const float fade_out = 1.0f - smoothstep(0.0f, fade, outside);
        float line;
        if (mouth) {
            const float w = 2.0f * tc - 1.0f;
            line = y_middle + (0.5f * (y_first + y_last) - y_middle) * w * w;
        } else {
            line = y_first + (y_last - y_first) * tc;
        }
        float opening = 0.0f;
        if (t > 0.0f && t < 1.0f) {
            opening = side > 0 ? open_up * std::pow(std::sin(kPi * std::pow(t, skew_up)), 0.9f)
                               : -open_down * std::sin(kPi * std::pow(t, skew_down));
        }
        return fall * ((line - kRowY()) * fade_out + opening);
    }
    float row_y = 0.0f;
    float kRowY() const { return row_y; }
};

struct SkinTemplate {
    std::vector<Row> rows;
    std::vector<std::vector<std::uint32_t>> node;  // [row][column]
    // Per slit: upper and lower copies of the slit row's nodes (corners are the shared node).
    struct SlitIds {
        std::vector<std::uint32_t> upper, lower;  // indexed by column - first
    };
};

struct SkinBuild {
    MeshPart part;
    std::vector<float> azimuth;    // of each kept column
    int midline = 0;               // the kept column straight ahead
    std::vector<SlitShape> slits;  // left eye, right eye, mouth
    std::vector<SkinTemplate::SlitIds> slit_ids;
    std::vector<std::vector<std::uint32_t>> node;
    std::vector<Row> rows;
    std::uint32_t top = 0, bottom = 0;
};

std::uint32_t add_vertex(MeshPart& part, vec3 p) {
    part.positions.push_back(p);
    return static_cast<std::uint32_t>(part.positions.size() - 1);
}

void add_quad(MeshPart& part, std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
    // a-b along the columns, b-c along the rows; split along the shorter diagonal.
    const float ac = glm::length(part.positions[a] - part.positions[c]);
    const float bd = glm::length(part.positions[b] - part.positions[d]);
    if (ac <= bd) {
        part.indices.insert(part.indices.end(), {a, b, c, a, c, d});
    } else {
        part.indices.insert(part.indices.end(), {a, b, d, b, c, d});
    }
}

// Projects one template node, bent by whichever slit shape reaches it.
vec3 place_node(const HeadSculpt& sculpt, const std::vector<SlitShape>& shapes, const Row& row,
                float azimuth, int side) {
    Row bent = row;
    if (!row.spherical) {
        for (const SlitShape& s : shapes) {
            const float a = s.mouth ? azimuth : (s.slit.azimuth_first < 0 ? azimuth : azimuth);
            const int node_side = side != 0 ? side : (row.y >= s.row_y ? 1 : -1);
            bent.y += s.offset(a, row.y, node_side);
        }
    }
    return project(sculpt, ray_origin(bent), ray_direction(bent, azimuth));
}

SkinBuild build_skin_surface(const HeadSculpt& sculpt, const Density& d) {
    SkinBuild b;
    b.rows = make_rows(d);
    const int n_rows = static_cast<int>(b.rows.size());
    b.part.name = "skin";
    b.part.kind = PartKind::skin;

    // Slits. Corner azimuths come from where the corners should be, seen from the axis.
    auto azimuth_of = [](float x, float z) { return std::atan2(x, z - kAxisZ); };
    const int eye_row = find_row(b.rows, kEyeSlitY);
    const int mouth_row = find_row(b.rows, kMouthSlitY);
    for (int side : {+1, -1}) {  // subject's left eye (+X), then right
        SlitShape e;
        const int inner = nearest_column(d, side * azimuth_of(head::kEyeInnerX, 0.006f));
        const int outer = nearest_column(d, side * azimuth_of(head::kEyeOuterX, -0.004f));
        e.slit.row = eye_row;
        e.slit.first = std::min(inner, outer);
        e.slit.last = std::max(inner, outer);
        e.slit.azimuth_first = column_azimuth(d, e.slit.first);
        e.slit.azimuth_last = column_azimuth(d, e.slit.last);
        // `first` is the corner with the smaller azimuth: inner for the left eye, outer for the
        // right.
        const bool first_is_inner = side > 0;
        e.y_first = first_is_inner ? head::kEyeInnerY : head::kEyeOuterY;
        e.y_last = first_is_inner ? head::kEyeOuterY : head::kEyeInnerY;
        e.open_up = 0.0062f;
        e.open_down = 0.0034f;
        // Upper margin peaks medially, lower margin laterally.
        e.skew_up = first_is_inner ? 0.85f : 1.0f / 0.85f;
        e.skew_down = first_is_inner ? 1.15f : 1.0f / 1.15f;
        e.reach = 0.013f;
        e.row_y = kEyeSlitY;
        b.slits.push_back(e);
    }
    {
        SlitShape m;
        const float a = azimuth_of(head::kMouthCornerX, 0.017f);
        m.slit.row = mouth_row;
        m.slit.first = nearest_column(d, -a);
        m.slit.last = nearest_column(d, a);
        m.slit.azimuth_first = column_azimuth(d, m.slit.first);
        m.slit.azimuth_last = column_azimuth(d, m.slit.last);
        m.y_first = m.y_last = head::kMouthCornerY;
        m.y_middle = kMouthSlitY;
        m.open_up = 0.00015f;  // a hair's gap: the lips are two surfaces that the rig presses
        m.open_down = 0.00015f;
        m.reach = 0.011f;
        m.fade = 0.5f;
        m.mouth = true;
        m.row_y = kMouthSlitY;
        b.slits.push_back(m);
    }
    for (SlitShape& s : b.slits)
        s.slit.middle = s.slit.first + (s.slit.last - s.slit.first + 1) / 2;

    // Every detail keeps the slits' corners and middles, so the slits, the lid centres and the
    // stomion are the same template nodes (and the same landmarks) whatever the detail.
    std::vector<int> kept;
    for (int j = 0; j < d.columns; ++j) {
        bool keep = j % d.column_stride == 0;
        for (const SlitShape& s : b.slits)
            keep = keep || j == s.slit.first || j == s.slit.last || j == s.slit.middle;
        if (keep) {
            kept.push_back(j);
            b.azimuth.push_back(column_azimuth(d, j));
        }
    }
    auto kept_index = [&](int j) {
        return static_cast<int>(std::find(kept.begin(), kept.end(), j) - kept.begin());
    };
    for (SlitShape& s : b.slits) {
        s.slit.first = kept_index(s.slit.first);
        s.slit.last = kept_index(s.slit.last);
        s.slit.middle = kept_index(s.slit.middle);
    }
    b.midline = kept_index(d.columns / 2);
    const int n_columns = static_cast<int>(kept.size());

    b.node.assign(n_rows, std::vector<std::uint32_t>(n_columns));
    for (int r = 0; r < n_rows; ++r) {
        for (int j = 0; j < n_columns; ++j) {
            b.node[r][j] =
                add_vertex(b.part, place_node(sculpt, b.slits, b.rows[r], b.azimuth[j], 0));
        }
    }
    // Below the lips, horizontal rays meet the underside of the chin and jaw at a grazing angle:
    // rows there bunch on the chin's front and then jump to the neck, a staircase. Respacing each
    // column's rows evenly along the surface, and projecting them back onto it, removes it.
    {
        int first = 0;
        while (first < n_rows && !b.rows[first].spherical && b.rows[first].y < -0.092f)
            ++first;
        for (int j = 0; j < n_columns; ++j) {
            std::vector<vec3> run;
            for (int r = 0; r <= first; ++r)
                run.push_back(b.part.positions[b.node[r][j]]);
            std::vector<float> along(run.size(), 0.0f);
            for (std::size_t k = 1; k < run.size(); ++k)
                along[k] = along[k - 1] + glm::length(run[k] - run[k - 1]);
            std::size_t seg = 0;
            for (int r = 1; r < first; ++r) {
                // Rows crowd toward the chin (seven times as close as at the neck's base), where
                // the surface turns; the neck's column needs few.
                const float u = static_cast<float>(r) / static_cast<float>(first);
                const float target =
                    along.back() * (0.25f * u + 0.75f * (1.0f - (1.0f - u) * (1.0f - u)));
                while (seg + 2 < run.size() && along[seg + 1] < target)
                    ++seg;
                const float f =
                    (target - along[seg]) / std::max(1e-9f, along[seg + 1] - along[seg]);
                vec3 p = mix(run[seg], run[seg + 1], std::clamp(f, 0.0f, 1.0f));
                for (int k = 0; k < 6; ++k)
                    p -= sculpt.distance(p) * sculpt.normal(p);
                b.part.positions[b.node[r][j]] = p;
            }
        }
    }

    // Beside the nose the rays graze its side walls and jump from the nose to the cheek: respace
    // the columns of each row there evenly along the surface too, from the midline out to
    // before the eyes (and further below them, to take in the nose wings).
    for (int r = 0; r < n_rows; ++r) {
        const Row& row = b.rows[r];
        if (row.spherical || row.y < -0.056f || row.y > 0.014f)
            continue;
        const float reach = 0.27f;  // radians of azimuth: past the nose wings, short of the eyes
        const int mid = b.midline;
        for (int side : {+1, -1}) {
            int last = mid;
            while (std::fabs(b.azimuth[last + side]) < reach)
                last += side;
            const int n = std::abs(last - mid);
            if (n < 3)
                continue;
            std::vector<vec3> run;
            for (int k = 0; k <= n; ++k)
                run.push_back(b.part.positions[b.node[r][mid + side * k]]);
            std::vector<float> along(run.size(), 0.0f);
            for (std::size_t k = 1; k < run.size(); ++k)
                along[k] = along[k - 1] + glm::length(run[k] - run[k - 1]);
            std::size_t seg = 0;
            for (int k = 1; k < n; ++k) {
                // Keep the template's spacing where nothing jumps: blend by how uneven the run is.
                const float target = along.back() * static_cast<float>(k) / static_cast<float>(n);
                while (seg + 2 < run.size() && along[seg + 1] < target)
                    ++seg;
                const float f =
                    (target - along[seg]) / std::max(1e-9f, along[seg + 1] - along[seg]);
                vec3 p = mix(run[seg], run[seg + 1], std::clamp(f, 0.0f, 1.0f));
                for (int it = 0; it < 6; ++it)
                    p -= sculpt.distance(p) * sculpt.normal(p);
                b.part.positions[b.node[r][mid + side * k]] = p;
            }
        }
    }

    // The second copies along each slit: the grid node serves the upper side, a new one the lower.
    for (const SlitShape& s : b.slits) {
        SkinTemplate::SlitIds ids;
        for (int j = s.slit.first; j <= s.slit.last; ++j) {
            if (j == s.slit.first || j == s.slit.last) {
                ids.upper.push_back(b.node[s.slit.row][j]);
                ids.lower.push_back(b.node[s.slit.row][j]);
                continue;
            }
            const float az = b.azimuth[j];
            b.part.positions[b.node[s.slit.row][j]] =
                place_node(sculpt, b.slits, b.rows[s.slit.row], az, +1);
            ids.upper.push_back(b.node[s.slit.row][j]);
            ids.lower.push_back(
                add_vertex(b.part, place_node(sculpt, b.slits, b.rows[s.slit.row], az, -1)));
        }
        b.slit_ids.push_back(ids);
    }

    // Quads. Below a slit row the quads use the lower copies.
    auto lower_copy = [&](int r, int j) -> std::uint32_t {
        for (std::size_t s = 0; s < b.slits.size(); ++s) {
            const Slit& sl = b.slits[s].slit;
            if (sl.row == r && j > sl.first && j < sl.last)
                return b.slit_ids[s].lower[j - sl.first];
        }
        return b.node[r][j];
    };
    for (int r = 0; r + 1 < n_rows; ++r) {
        for (int j = 0; j < n_columns; ++j) {
            const int k = (j + 1) % n_columns;
            add_quad(b.part, b.node[r][j], b.node[r][k], lower_copy(r + 1, k),
                     lower_copy(r + 1, j));
        }
    }
    // Poles: the crown and the bottom of the neck.
    vec3 top(0.0f), bottom(0.0f);
    for (int j = 0; j < n_columns; ++j) {
        top += b.part.positions[b.node[n_rows - 1][j]];
        bottom += b.part.positions[b.node[0][j]];
    }
    top /= static_cast<float>(n_columns);
    bottom /= static_cast<float>(n_columns);
    b.top = add_vertex(b.part, project(sculpt, vec3(0.0f, kSphereY, kAxisZ), vec3(0, 1, 0)));
    b.bottom = add_vertex(b.part, bottom);
    for (int j = 0; j < n_columns; ++j) {
        const int k = (j + 1) % n_columns;
        b.part.indices.insert(b.part.indices.end(),
                              {b.node[n_rows - 1][j], b.node[n_rows - 1][k], b.top});
        b.part.indices.insert(b.part.indices.end(), {b.node[0][k], b.node[0][j], b.bottom});
    }
    return b;
}

// The lid margins: two loops behind each lid edge, curling toward the eyeball so the lid has a
// thickness and its underside rests on the eye. They keep their distance from the eye centre,
// which is what the lid AUs preserve when they rotate the lids.
void add_lid_margins(SkinBuild& b, int slit_index, vec3 eye_centre) {
    const Slit& s = b.slits[slit_index].slit;
    const auto& ids = b.slit_ids[slit_index];
    const int n = s.last - s.first + 1;
    const std::array<float, 2> radius{head::kEyeRadius + 0.0004f, head::kEyeRadius - 0.0012f};
    const std::array<float, 2> curl{0.10f, 0.22f};
    MeshPart& part = b.part;
    std::vector<std::array<std::uint32_t, 3>> upper(n), lower(n);
    for (int i = 0; i < n; ++i) {
        const vec3 pu = part.positions[ids.upper[i]];
        const vec3 pl = part.positions[ids.lower[i]];
        const vec3 middle = 0.5f * (pu + pl);
        upper[i][0] = ids.upper[i];
        lower[i][0] = ids.lower[i];
        for (int k = 0; k < 2; ++k) {
            auto inward = [&](vec3 p) {
                // Never outward: near the corners the skin itself lies inside the lid sphere.
                const float r =
                    std::min(radius[k], glm::length(p - eye_centre) - 0.0005f * (k + 1));
                return eye_centre + r * glm::normalize(mix(p, middle, curl[k]) - eye_centre);
            };
            if (i == 0 || i == n - 1) {
                upper[i][k + 1] = lower[i][k + 1] = add_vertex(part, inward(pu));
            } else {
                upper[i][k + 1] = add_vertex(part, inward(pu));
                lower[i][k + 1] = add_vertex(part, inward(pl));
            }
        }
    }
    // Orientation: a slit's columns increase toward +X; the upper lid folds downward.
    for (int i = 0; i + 1 < n; ++i) {
        for (int k = 0; k < 2; ++k) {
            add_quad(part, upper[i][k + 1], upper[i + 1][k + 1], upper[i + 1][k], upper[i][k]);
            add_quad(part, lower[i][k], lower[i + 1][k], lower[i + 1][k + 1], lower[i][k + 1]);
        }
    }
}

// The inner lips: three loops behind each lip edge running back into the mouth cavity; they touch
// at first (closed lips) and then part toward the teeth.
void add_inner_lips(SkinBuild& b, int slit_index) {
    const Slit& s = b.slits[slit_index].slit;
    const auto& ids = b.slit_ids[slit_index];
    const int n = s.last - s.first + 1;
    constexpr int kLoops = 3;
    const std::array<float, kLoops> back{0.0030f, 0.0065f, 0.0100f};
    const std::array<float, kLoops> apart{0.0002f, 0.0020f, 0.0045f};
    MeshPart& part = b.part;
    std::vector<std::array<std::uint32_t, kLoops + 1>> upper(n), lower(n);
    for (int i = 0; i < n; ++i) {
        const float t = static_cast<float>(i) / (n - 1);
        const float w = 1.0f - std::pow(2.0f * t - 1.0f, 2.0f);  // 0 at the corners
        upper[i][0] = ids.upper[i];
        lower[i][0] = ids.lower[i];
        const vec3 pu = part.positions[ids.upper[i]];
        const vec3 pl = part.positions[ids.lower[i]];
        for (int k = 0; k < kLoops; ++k) {
            const float depth = back[k] * (0.45f + 0.55f * w);
            // Toward the middle of the mouth as well as back, as the lips wrap around the teeth.
            const vec3 toward_mid(-0.12f * pu.x * (k + 1) / kLoops, 0.0f, 0.0f);
            if (i == 0 || i == n - 1) {
                upper[i][k + 1] = lower[i][k + 1] =
                    add_vertex(part, pu + toward_mid + vec3(0.0f, 0.0f, -depth));
            } else {
                upper[i][k + 1] =
                    add_vertex(part, pu + toward_mid + vec3(0.0f, apart[k] * w, -depth));
                lower[i][k + 1] =
                    add_vertex(part, pl + toward_mid + vec3(0.0f, -apart[k] * w, -depth));
            }
        }
    }
    for (int i = 0; i + 1 < n; ++i) {
        for (int k = 0; k < kLoops; ++k) {
            add_quad(part, upper[i][k + 1], upper[i + 1][k + 1], upper[i + 1][k], upper[i][k]);
            add_quad(part, lower[i][k], lower[i + 1][k], lower[i + 1][k + 1], lower[i][k + 1]);
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Ears: closed shells (a front with helix rim, antihelix and concha; a domed back) whose front
// edge sinks into the side of the head.

void add_ear(const HeadSculpt& sculpt, const Density& d, MeshPart& part, float side) {
    const float y_centre = -0.010f;
    const float z_front = -0.060f;
    const vec3 head_side = project(sculpt, vec3(0.0f, y_centre, z_front), vec3(side, 0.0f, 0.0f));
    const vec3 plane_back =
        glm::normalize(vec3(side * 0.42f, 0.0f, -0.91f));  // along the ear, backwards
    const vec3 outward = glm::normalize(vec3(side * 0.91f, 0.0f, 0.42f));
    const float tilt = 0.30f;  // the ear's long axis leans back
    vec3 up = glm::normalize(vec3(0.0f, std::cos(tilt), 0.0f) - std::sin(tilt) * plane_back);
    vec3 back = glm::normalize(glm::cross(up, outward));
    if (glm::dot(back, plane_back) < 0.0f)
        back = -back;
    const vec3 centre = head_side - 0.0035f * outward + 0.0150f * plane_back;

    const int rings = d.ear_rings, segments = d.ear_segments;
    auto outline = [](float t, float& a, float& b) {
        const float c = std::cos(t), s = std::sin(t);
        b = 0.031f * s;
        const float half_width = s < 0.0f ? 0.0115f + 0.0045f * (1.0f + s) : 0.0160f;
        a = half_width * c;
        if (c < 0.0f)
            a *= 0.75f;  // the attached front edge is flatter
    };
    auto height = [&](float s, float a, float b, bool front) {
        if (!front)
            return -0.0048f * std::sqrt(std::max(0.0f, 1.0f - s * s)) - 0.0010f;
        const float rim = 0.0032f * std::exp(-std::pow((s - 0.88f) / 0.08f, 2.0f));
        const float antihelix = 0.0016f * std::exp(-std::pow((s - 0.60f) / 0.10f, 2.0f));
        const float da = a + 0.002f, db = b + 0.004f;
        const float concha = -0.0030f * std::exp(-(da * da + db * db) / (0.0085f * 0.0085f));
        return 0.0008f + rim + antihelix + concha;
    };
    auto place = [&](float s, float t, bool front) {
        float a, b;
        outline(t, a, b);
        a *= s;
        b *= s;
        const float h = s >= 1.0f ? 0.0f : height(s, a, b, front);
        return centre + a * back + b * up + h * outward;
    };
    const std::uint32_t front_centre = add_vertex(part, place(0.0f, 0.0f, true));
    const std::uint32_t back_centre = add_vertex(part, place(0.0f, 0.0f, false));
    std::vector<std::uint32_t> front(rings * segments), rear(rings * segments);
    for (int i = 1; i <= rings; ++i) {
        const float s = static_cast<float>(i) / rings;
        for (int k = 0; k < segments; ++k) {
            const float t = 2.0f * kPi * k / segments;
            const std::size_t at = static_cast<std::size_t>((i - 1) * segments + k);
            front[at] = add_vertex(part, place(s, t, true));
            rear[at] = i == rings ? front[at] : add_vertex(part, place(s, t, false));
        }
    }
    // Triangles wound so the front faces `outward` and the back faces the head.
    const bool flip = glm::dot(glm::cross(back, up), outward) < 0.0f;
    auto tri = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c, bool facing_out) {
        if (facing_out != flip)
            part.indices.insert(part.indices.end(), {a, b, c});
        else
            part.indices.insert(part.indices.end(), {a, c, b});
    };
    for (int k = 0; k < segments; ++k) {
        const int k1 = (k + 1) % segments;
        tri(front_centre, front[k], front[k1], true);
        tri(back_centre, rear[k1], rear[k], true == false);
        for (int i = 0; i + 1 < rings; ++i) {
            const auto a = static_cast<std::size_t>(i * segments);
            const auto c = static_cast<std::size_t>((i + 1) * segments);
            tri(front[a + k], front[c + k], front[c + k1], true);
            tri(front[a + k], front[c + k1], front[a + k1], true);
            tri(rear[a + k], rear[c + k1], rear[c + k], false);
            tri(rear[a + k], rear[a + k1], rear[c + k1], false);
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Skin colour: base tone, redder lips, pink lid margins, darker nostrils. The brows are painted
// by the renderer (FaceModel::brows).

void colour_skin(MeshPart& skin, std::size_t face_vertices) {
    const vec3 base(0.78f, 0.56f, 0.45f);
    const vec3 lip(0.62f, 0.30f, 0.28f);
    const vec3 nostril(0.25f, 0.12f, 0.10f);
    skin.colours.assign(skin.positions.size(), base);
    for (std::size_t i = 0; i < skin.positions.size(); ++i) {
        const vec3 p = skin.positions[i];
        vec3 c = base;
        if (i < face_vertices) {
            // Lips: between the vermilion borders above and below the mouth line.
            const float ax = std::fabs(p.x) / 0.027f;
            if (ax < 1.0f && p.z > 0.0f) {
                const float bow =
                    0.0014f * std::exp(-std::pow((std::fabs(p.x) - 0.0045f) / 0.003f, 2.0f)) -
                    0.0010f * std::exp(-std::pow(p.x / 0.0025f, 2.0f));
                const float line = kMouthSlitY - 0.0015f * ax * ax;
                const float top = line + (0.0080f + bow) * std::sqrt(1.0f - ax * ax) + 0.0005f;
                const float bottom = line - 0.0095f * std::sqrt(1.0f - ax * ax) - 0.0005f;
                const float in = smoothstep(top + 0.0020f, top - 0.0012f, p.y) *
                                 smoothstep(bottom - 0.0020f, bottom + 0.0012f, p.y);
                c = mix(c, lip, in);
            }
            // Nostrils: the underside of the nose beside the columella.
            for (float side : {1.0f, -1.0f}) {
                const float dx = side * p.x - 0.0075f, dy = p.y + 0.0440f, dz = p.z - 0.026f;
                const float w =
                    std::exp(-(dx * dx / 1.6e-5f + dy * dy / 4e-6f + dz * dz / 1.6e-5f));
                c = mix(c, nostril, std::min(1.0f, 1.4f * w));
            }
            // Lid margins and the inner lips are moist and pinker.
            const float eye_dist = std::min(glm::length(p - vec3(head::kEyeX, 0, 0)),
                                            glm::length(p - vec3(-head::kEyeX, 0, 0)));
            if (eye_dist < head::kEyeRadius + 0.0008f)
                c = vec3(0.62f, 0.34f, 0.32f);
        }
        skin.colours[i] = c;
    }
}

// ---------------------------------------------------------------------------------------------
// Eyeballs: a sphere with its pole on +Z; duplicated rings make the iris and pupil edges crisp.

MeshPart make_eye(const Density& density, float side) {
    MeshPart eye;
    eye.name = side > 0 ? "eye_left" : "eye_right";
    eye.kind = side > 0 ? PartKind::eye_left : PartKind::eye_right;
    eye.material.roughness = 0.15f;
    eye.material.specular = 0.8f;
    const vec3 centre(side * head::kEyeX, 0.0f, 0.0f);
    const float pupil = 0.22f, iris = 0.50f;  // polar angles (radians) of the edges
    // Polar angles of the rings, with the two edges appearing twice.
    std::vector<float> rings;
    std::vector<int> colour_of;  // 0 pupil, 1 iris, 2 sclera
    rings.push_back(0.0f);
    colour_of.push_back(0);
    // Few rings and segments (under 1,000 triangles): the colours are flat within each band, and
    // the duplicated edge rings keep the iris and pupil crisp however coarse the bands are.
    for (int i = 1; i <= 2; ++i)
        rings.push_back(pupil * i / 2), colour_of.push_back(0);
    for (int i = 0; i <= 3; ++i)
        rings.push_back(pupil + (iris - pupil) * i / 3), colour_of.push_back(1);
    const int sclera_rings = density.eye_sclera_rings;
    for (int i = 0; i <= sclera_rings; ++i)
        rings.push_back(iris + (kPi - iris) * i / sclera_rings), colour_of.push_back(2);
    const vec3 sclera(0.86f, 0.83f, 0.80f), iris_colour(0.22f, 0.14f, 0.08f),
        pupil_colour(0.02f, 0.02f, 0.02f);
    const int segments = density.eye_segments;
    for (std::size_t r = 0; r < rings.size(); ++r) {
        const float a = rings[r];
        const int n = (r == 0 || r + 1 == rings.size()) ? 1 : segments;
        for (int k = 0; k < n; ++k) {
            const float phi = 2.0f * kPi * k / segments;
            vec3 d(std::sin(a) * std::cos(phi), std::sin(a) * std::sin(phi), std::cos(a));
            // The cornea bulges slightly in front of the iris.
            const float bulge = a < iris ? 0.0005f * (1.0f - a / iris) : 0.0f;
            eye.positions.push_back(centre + (head::kEyeRadius + bulge) * d);
            const float shade =
                colour_of[r] == 1 ? 0.8f + 0.4f * (a - pupil) / (iris - pupil) : 1.0f;
            eye.colours.push_back(colour_of[r] == 0   ? pupil_colour
                                  : colour_of[r] == 1 ? iris_colour * shade
                                                      : sclera);
        }
    }
    // Faces: ring r has start index s(r); the first and last rings are single poles.
    auto start = [&](std::size_t r) -> std::uint32_t {
        return r == 0 ? 0u : static_cast<std::uint32_t>(1 + (r - 1) * segments);
    };
    const std::uint32_t last = static_cast<std::uint32_t>(eye.positions.size() - 1);
    for (std::size_t r = 0; r + 1 < rings.size(); ++r) {
        for (int k = 0; k < segments; ++k) {
            const auto k0 = static_cast<std::uint32_t>(k),
                       k1 = static_cast<std::uint32_t>((k + 1) % segments);
            if (r == 0) {
                eye.indices.insert(eye.indices.end(), {0u, start(1) + k0, start(1) + k1});
            } else if (r + 2 == rings.size()) {
                eye.indices.insert(eye.indices.end(), {start(r) + k0, last, start(r) + k1});
            } else {
                const std::uint32_t a = start(r) + k0, b = start(r) + k1, c = start(r + 1) + k1,
                                    d = start(r + 1) + k0;
                eye.indices.insert(eye.indices.end(), {a, d, c, a, c, b});
            }
        }
    }
    return eye;
}

// ---------------------------------------------------------------------------------------------
// Teeth: a rounded band swept along a parabolic arch, notched between teeth, with a gum strip.

MeshPart make_teeth(const Density& density, bool upper) {
    MeshPart teeth;
    teeth.name = upper ? "teeth_upper" : "teeth_lower";
    teeth.kind = upper ? PartKind::teeth_upper : PartKind::teeth_lower;
    teeth.material.base_colour = vec3(0.85f, 0.82f, 0.72f);
    teeth.material.roughness = 0.3f;
    const float z_front = upper ? 0.0185f : 0.0125f;
    const float half_width = upper ? 0.0235f : 0.0210f;
    const float depth = 0.034f;
    const float y_gum = upper ? -0.0570f : -0.0820f;
    const float y_edge = upper ? -0.0735f : -0.0690f;
    const vec3 enamel(0.85f, 0.82f, 0.72f), gum(0.62f, 0.27f, 0.27f);
    // Tooth widths from the midline back (incisors to second molar), scaled to the arch.
    const std::array<float, 7> widths{8.5f, 6.5f, 7.5f, 7.0f, 6.5f, 10.0f, 9.0f};
    const float width_sum = 55.0f;
    const int per_tooth = density.teeth_per_tooth, section = density.teeth_section;
    // Arch samples from the right end (w=-1) to the left end (w=+1).
    std::vector<float> ws;
    std::vector<float> notch;
    for (int side = -1; side <= 1; side += 2) {
        for (int t = 0; t < 7; ++t) {
            const int tooth = side < 0 ? 6 - t : t;
            float before = 0.0f;
            for (int q = 0; q < tooth; ++q)
                before += widths[q];
            for (int s = 0; s < per_tooth; ++s) {
                const float f = side < 0 ? 1.0f - static_cast<float>(s) / per_tooth
                                         : static_cast<float>(s) / per_tooth;
                const float along = (before + f * widths[tooth]) / width_sum;
                ws.push_back(side * along);
                notch.push_back(s == 0 ? 1.0f : 0.0f);
            }
        }
    }
    ws.push_back(1.0f);
    notch.push_back(1.0f);
    std::sort(ws.begin(), ws.end());
    ws.erase(std::unique(ws.begin(), ws.end(),
                         [](float a, float b) { return std::fabs(a - b) < 1e-6f; }),
             ws.end());
    auto is_boundary = [&](float w) {
        float edge = 0.0f;
        for (int t = 0; t <= 7; ++t) {
            if (std::fabs(std::fabs(w) - edge / width_sum) < 1e-4f)
                return true;
            if (t < 7)
                edge += widths[t];
        }
        return false;
    };
    for (float w : ws) {
        // Arch centre line and its outward normal in the horizontal plane.
        const float x = half_width * w * (1.0f + 0.15f * (1.0f - w * w));
        const float z = z_front - depth * w * w;
        const float dx = half_width * (1.0f + 0.15f - 0.45f * w * w), dz = -2.0f * depth * w;
        const vec3 tangent = glm::normalize(vec3(dx, 0.0f, dz));
        const vec3 out =
            glm::normalize(vec3(tangent.z, 0.0f, -tangent.x)) *
            (glm::dot(vec3(tangent.z, 0, -tangent.x), vec3(x, 0, z - z_front + depth)) >= 0
                 ? 1.0f
                 : -1.0f);
        const float back = std::fabs(w);
        const float thickness = 0.0060f + 0.0040f * back;              // front-to-back
        const float crown = (y_edge - y_gum) * (1.0f - 0.25f * back);  // height
        const float squeeze = is_boundary(w) && std::fabs(w) < 0.999f ? 0.80f : 1.0f;
        const vec3 base = vec3(x, 0.0f, z) - 0.5f * thickness * out;
        for (int k = 0; k < section; ++k) {
            // Rounded rectangle around the cross-section, counter-clockwise in (out, up).
            const float a = 2.0f * kPi * k / section;
            const float cu = std::cos(a), su = std::sin(a);
            const float sx = std::copysign(std::pow(std::fabs(cu), 0.5f), cu);
            const float sy = std::copysign(std::pow(std::fabs(su), 0.5f), su);
            // Height from the gum line toward the biting edge (sy = 1 at the gum, -1 at the edge).
            const float y = y_gum + 0.5f * crown * (1.0f - sy);
            const float edge_taper = (y - y_gum) / (y_edge - y_gum);
            const float thick_here =
                thickness * squeeze * (1.0f - 0.35f * std::clamp(edge_taper, 0.0f, 1.0f));
            vec3 p = base + out * (0.5f * thickness + 0.5f * thick_here * sx);
            p.y = y_gum + (y - y_gum) * (squeeze < 1.0f ? 0.97f : 1.0f);
            teeth.positions.push_back(p);
            const float gum_w = smoothstep(0.30f, 0.12f, std::clamp(edge_taper, 0.0f, 1.0f));
            teeth.colours.push_back(mix(enamel * (squeeze < 1.0f ? 0.75f : 1.0f), gum, gum_w));
        }
    }
    const int n = static_cast<int>(ws.size());
    for (int i = 0; i + 1 < n; ++i) {
        for (int k = 0; k < section; ++k) {
            const auto a = static_cast<std::uint32_t>(i * section + k);
            const auto b = static_cast<std::uint32_t>(i * section + (k + 1) % section);
            const auto c = static_cast<std::uint32_t>((i + 1) * section + (k + 1) % section);
            const auto d = static_cast<std::uint32_t>((i + 1) * section + k);
            teeth.indices.insert(teeth.indices.end(), {a, b, c, a, c, d});
        }
    }
    // Cap the two ends with fans.
    for (int end : {0, n - 1}) {
        vec3 c(0.0f);
        for (int k = 0; k < section; ++k)
            c += teeth.positions[static_cast<std::size_t>(end * section + k)];
        teeth.positions.push_back(c / static_cast<float>(section));
        teeth.colours.push_back(enamel);
        const auto centre = static_cast<std::uint32_t>(teeth.positions.size() - 1);
        for (int k = 0; k < section; ++k) {
            const auto a = static_cast<std::uint32_t>(end * section + k);
            const auto b = static_cast<std::uint32_t>(end * section + (k + 1) % section);
            if (end == 0)
                teeth.indices.insert(teeth.indices.end(), {centre, b, a});
            else
                teeth.indices.insert(teeth.indices.end(), {centre, a, b});
        }
    }
    return teeth;
}

// A closed surface of latitude rings around `centre`; `shape` maps a unit direction to a point.
template <typename Shape>
void add_closed_surface(MeshPart& part, int rings, int segments, Shape shape, bool inward) {
    const auto first = static_cast<std::uint32_t>(part.positions.size());
    part.positions.push_back(shape(vec3(0, 1, 0)));
    for (int r = 1; r < rings; ++r) {
        const float theta = kPi * r / rings;
        for (int k = 0; k < segments; ++k) {
            const float phi = 2.0f * kPi * k / segments;
            part.positions.push_back(shape(vec3(std::sin(theta) * std::sin(phi), std::cos(theta),
                                                std::sin(theta) * std::cos(phi))));
        }
    }
    part.positions.push_back(shape(vec3(0, -1, 0)));
    const auto last = static_cast<std::uint32_t>(part.positions.size() - 1);
    auto at = [&](int r, int k) {
        return first + 1 + static_cast<std::uint32_t>((r - 1) * segments + (k % segments));
    };
    auto tri = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
        if (inward)
            part.indices.insert(part.indices.end(), {a, c, b});
        else
            part.indices.insert(part.indices.end(), {a, b, c});
    };
    for (int k = 0; k < segments; ++k) {
        tri(first, at(1, k), at(1, k + 1));
        tri(last, at(rings - 1, k + 1), at(rings - 1, k));
        for (int r = 1; r + 1 < rings; ++r) {
            tri(at(r, k), at(r + 1, k), at(r + 1, k + 1));
            tri(at(r, k), at(r + 1, k + 1), at(r, k + 1));
        }
    }
}

MeshPart make_tongue(const Density& density) {
    MeshPart tongue;
    tongue.name = "tongue";
    tongue.kind = PartKind::tongue;
    tongue.material.base_colour = vec3(0.74f, 0.34f, 0.35f);
    tongue.material.roughness = 0.35f;
    // Its back rises to the level of the lower teeth's edges, so an open mouth shows it.
    const vec3 c(0.0f, -0.0752f, -0.0075f), r(0.0195f, 0.0062f, 0.0255f);
    add_closed_surface(
        tongue, density.tongue_rings, density.tongue_segments,
        [&](vec3 d) {
            vec3 p = c + d * r;
            // A shallow median groove on top; the tip narrows.
            if (d.y > 0.0f)
                p.y -= 0.0014f * d.y * std::exp(-(d.x * d.x) / 0.04f);
            p.x *= 1.0f - 0.25f * std::max(0.0f, d.z);
            return p;
        },
        false);
    tongue.colours.assign(tongue.positions.size(), tongue.material.base_colour);
    return tongue;
}

MeshPart make_mouth_cavity(const Density& density) {
    MeshPart cavity;
    cavity.name = "mouth_cavity";
    cavity.kind = PartKind::mouth_cavity;
    // Mucosa, dark red-pink: the cavity is lit only through the open lips, so an albedo near
    // black read as a hole rather than a mouth.
    cavity.material.base_colour = vec3(0.42f, 0.12f, 0.13f);
    cavity.material.roughness = 0.9f;
    cavity.material.specular = 0.05f;
    // A box-like ellipsoid (|x/rx|^3 + (y/ry)^2 + (z/rz)^2 = 1) reaching the mouth corners; its
    // triangles face inward, since it is only ever seen from inside.
    const vec3 c(0.0f, -0.0690f, -0.0160f), r(0.0300f, 0.0230f, 0.0310f);
    add_closed_surface(
        cavity, density.cavity_rings, density.cavity_segments,
        [&](vec3 d) {
            auto f = [&](float s) {
                const vec3 q = s * d;
                return std::pow(std::fabs(q.x / r.x), 3.0f) + (q.y / r.y) * (q.y / r.y) +
                       (q.z / r.z) * (q.z / r.z);
            };
            float lo = 0.0f, hi = 0.1f;
            for (int i = 0; i < 40; ++i) {
                const float mid = 0.5f * (lo + hi);
                if (f(mid) < 1.0f)
                    lo = mid;
                else
                    hi = mid;
            }
            return c + lo * d;
        },
        true);
    cavity.colours.assign(cavity.positions.size(), cavity.material.base_colour);
    return cavity;
}

std::uint32_t nearest_vertex(const MeshPart& part, vec3 p, std::size_t limit) {
    std::uint32_t best = 0;
    float best_d = 1e30f;
    for (std::size_t i = 0; i < std::min(limit, part.positions.size()); ++i) {
        const float d = glm::length(part.positions[i] - p);
        if (d < best_d)
            best_d = d, best = static_cast<std::uint32_t>(i);
    }
    return best;
}

}  // namespace

DefaultHead build_default_head(HeadDetail detail) {
    const Density& d = density_of(detail);
    const HeadSculpt sculpt;
    SkinBuild skin = build_skin_surface(sculpt, d);
    const vec3 eye_left(head::kEyeX, 0.0f, 0.0f), eye_right(-head::kEyeX, 0.0f, 0.0f);
    add_lid_margins(skin, 0, eye_left);
    add_lid_margins(skin, 1, eye_right);
    const std::size_t inner_lips_first = skin.part.positions.size();
    add_inner_lips(skin, 2);
    const std::size_t face_vertices = skin.part.positions.size();
    add_ear(sculpt, d, skin.part, 1.0f);
    add_ear(sculpt, d, skin.part, -1.0f);
    colour_skin(skin.part, face_vertices);
    // The inner lips are wet mucosa, darker than the vermilion, fading into the mouth.
    for (std::size_t i = inner_lips_first; i < face_vertices; ++i) {
        const float depth = std::clamp((skin.part.positions[i].z - 0.012f) / 0.012f, 0.0f, 1.0f);
        skin.part.colours[i] = mix(vec3(0.34f, 0.10f, 0.10f), vec3(0.50f, 0.20f, 0.19f), depth);
    }

    DefaultHead head;
    head.model.name = "mien default head";
    head.model.parts.push_back(std::move(skin.part));
    head.model.parts.push_back(make_eye(d, 1.0f));
    head.model.parts.push_back(make_eye(d, -1.0f));
    head.model.parts.push_back(make_teeth(d, true));
    head.model.parts.push_back(make_teeth(d, false));
    head.model.parts.push_back(make_tongue(d));
    head.model.parts.push_back(make_mouth_cavity(d));
    for (MeshPart& p : head.model.parts) {
        compute_normals(p.positions, p.indices, p.normals);
        // Skin, eyes, teeth and tongue are shells looked at from outside; the cavity is seen
        // from within. (The skin is not closed, so winding alone cannot prove it: its inner
        // lip and lid loops meet the outer surface along shared rows.)
        p.seen_from_outside = p.kind != PartKind::mouth_cavity;
    }

    // Landmarks by construction: slit corners and margins are template nodes; the rest are the
    // surface points where the named rays meet the sculpt.
    const MeshPart& s = head.model.parts[0];
    FaceLandmarks& l = head.landmarks;
    const SlitShape& left_eye = skin.slits[0];
    const SlitShape& right_eye = skin.slits[1];
    const SlitShape& mouth = skin.slits[2];
    auto pos = [&](std::uint32_t i) { return s.positions[i]; };
    const auto& le = skin.slit_ids[0];
    const auto& re = skin.slit_ids[1];
    const auto& mo = skin.slit_ids[2];
    l[Landmark::eye_inner_left] = pos(le.upper.front());
    l[Landmark::eye_outer_left] = pos(le.upper.back());
    l[Landmark::eye_inner_right] = pos(re.upper.back());
    l[Landmark::eye_outer_right] = pos(re.upper.front());
    // Lid centres: the margin node in the middle column of each slit.
    const auto le_mid = static_cast<std::size_t>(left_eye.slit.middle - left_eye.slit.first);
    const auto re_mid = static_cast<std::size_t>(right_eye.slit.middle - right_eye.slit.first);
    l[Landmark::lid_upper_left] = pos(le.upper[le_mid]);
    l[Landmark::lid_lower_left] = pos(le.lower[le_mid]);
    l[Landmark::lid_upper_right] = pos(re.upper[re_mid]);
    l[Landmark::lid_lower_right] = pos(re.lower[re_mid]);
    l[Landmark::eye_centre_left] = eye_left;
    l[Landmark::eye_centre_right] = eye_right;
    l[Landmark::mouth_corner_left] = pos(mo.upper.back());
    l[Landmark::mouth_corner_right] = pos(mo.upper.front());
    const auto mo_mid = static_cast<std::size_t>(mouth.slit.middle - mouth.slit.first);
    l[Landmark::stomion] = 0.5f * (pos(mo.upper[mo_mid]) + pos(mo.lower[mo_mid]));
    const int mid = skin.midline;
    auto midline_max_z = [&](float y0, float y1) {
        vec3 best(0.0f, 0.0f, -1.0f);
        for (std::size_t r = 0; r < skin.rows.size(); ++r) {
            const vec3 p = pos(skin.node[r][mid]);
            if (p.y >= y0 && p.y <= y1 && p.z > best.z)
                best = p;
        }
        return best;
    };
    l[Landmark::nose_tip] = midline_max_z(-0.045f, -0.015f);
    l[Landmark::lip_upper] = midline_max_z(kMouthSlitY, -0.055f);
    l[Landmark::lip_lower] = midline_max_z(-0.085f, kMouthSlitY - 0.0005f);
    l[Landmark::chin] = midline_max_z(-0.110f, -0.090f);
    for (float side : {1.0f, -1.0f}) {
        const bool left = side > 0;
        l[left ? Landmark::nose_wing_left : Landmark::nose_wing_right] =
            project(sculpt, vec3(0.0f, -0.040f, 0.021f), vec3(side, 0.0f, 0.0f));
        auto brow = [&](float x, float y) {
            return project(sculpt, vec3(side * x, y, -0.02f), vec3(0, 0, 1));
        };
        l[left ? Landmark::brow_inner_left : Landmark::brow_inner_right] = brow(0.014f, 0.021f);
        l[left ? Landmark::brow_mid_left : Landmark::brow_mid_right] = brow(0.034f, 0.026f);
        l[left ? Landmark::brow_outer_left : Landmark::brow_outer_right] = brow(0.054f, 0.020f);
    }
    l[Landmark::jaw_pivot] = vec3(0.0f, -0.020f, -0.066f);
    l[Landmark::head_pivot] = vec3(0.0f, -0.050f, -0.062f);
    (void)nearest_vertex;
    head.model.brows = painted_brows(l, 2.0f * head::kEyeX);
    return head;
}

const DefaultHead& default_head(HeadDetail detail) {
    if (detail == HeadDetail::light) {
        static const DefaultHead light = build_default_head(HeadDetail::light);
        return light;
    }
    static const DefaultHead full = build_default_head(HeadDetail::full);
    return full;
}

}  // namespace mien
