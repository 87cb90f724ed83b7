#include "schedule/envelope.h"

namespace mien {
namespace {

double ease_slope(double x) {
    return (x <= 0.0 || x >= 1.0) ? 0.0 : 6.0 * x * (1.0 - x);
}

}  // namespace

double Envelope::weight(Seconds t) const {
    return envelope_weight(t.count(), start.count(), apex_start.count(), apex_end.count(),
                           end.count());
}

double Envelope::slope(Seconds t) const {
    if (t <= start || t >= end)
        return 0.0;
    if (t < apex_start) {
        const double length = (apex_start - start).count();
        return ease_slope((t - start).count() / length) / length;
    }
    if (t <= apex_end)
        return 0.0;
    const double length = (end - apex_end).count();
    return -ease_slope((t - apex_end).count() / length) / length;
}

bool Envelope::is_ordered() const {
    return start <= apex_start && apex_start <= apex_end && apex_end <= end;
}

Envelope Envelope::shifted(Seconds by) const {
    return {start + by, apex_start + by, apex_end + by, end + by};
}

}  // namespace mien
