#include "perform/perform_result.h"

namespace mien {

PerformanceSampler PerformResult::sampler() const {
    PerformanceSampler sampler(performance, rules);
    if (speech_source)
        sampler.add_source(Channel::speech, *speech_source);
    return sampler;
}

}  // namespace mien
