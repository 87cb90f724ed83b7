#pragma once

#include "timing/timeline.h"

namespace mien {

// The course of one expression over time, the seed's onset / apex / offset:
//   rise   [start, apex_start]   weight eases 0 -> 1
//   apex   [apex_start, apex_end] weight 1
//   decay  [apex_end, end]       weight eases 1 -> 0
// Easing is the smoothstep cubic 3x^2 - 2x^3 (a cubic Hermite with zero end slopes), so both the
// weight and its slope are continuous everywhere, including the joins. Zero-length ramps would
// jump; the scheduler never makes ramps shorter than ScheduleOptions::minimum_ramp.
struct Envelope {
    Seconds start{0};
    Seconds apex_start{0};
    Seconds apex_end{0};
    Seconds end{0};

    // 0..1; 0 outside [start, end].
    double weight(Seconds t) const;
    // d weight / dt, per second.
    double slope(Seconds t) const;
    // start <= apex_start <= apex_end <= end.
    bool is_ordered() const;
    Envelope shifted(Seconds by) const;
};

// smoothstep on [0, 1]: 0 below, 1 above.
inline double ease(double x) {
    if (x <= 0.0)
        return 0.0;
    if (x >= 1.0)
        return 1.0;
    return x * x * (3.0 - 2.0 * x);
}

// Envelope::weight on plain seconds, for the sampling loops.
inline double envelope_weight(double t, double start, double apex_start, double apex_end,
                              double end) {
    if (t <= start || t >= end)
        return 0.0;
    if (t < apex_start)
        return ease((t - start) / (apex_start - start));
    if (t <= apex_end)
        return 1.0;
    return 1.0 - ease((t - apex_end) / (end - apex_end));
}

}  // namespace mien
