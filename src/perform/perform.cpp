// The pipeline, pass by pass (perform.h lists them). Each pass takes the value the last one
// made and returns the next; the source's own passes are in script_source.cpp and
// animation_source.cpp.
#include "perform/perform.h"

#include "perform/source_kinds.h"
#include "perform/staged.h"

namespace mien {
namespace {

Staged read_rules(const PerformRequest& request, PerformCache& inputs) {
    Staged staged;
    const std::string path = request.rules_path.value_or(default_blend_rules_path());
    if (const std::string problem = not_readable(path, false); !problem.empty()) {
        staged.result.readable = false;
        staged.result.diagnostics.push_back(unreadable("the blend rules", path, problem));
        return staged;
    }
    const std::shared_ptr<const BlendRulesLoad> rules = inputs.rules(path);
    staged.add(rules->diagnostics);
    staged.result.rules = rules->rules;
    return staged;
}

Staged check_length(Staged staged) {
    if (staged.draft) {
        if (auto too_long = performance_length_error(*staged.draft))
            staged.result.diagnostics.push_back(std::move(*too_long));
    }
    return staged;
}

Staged add_idle(Staged staged, const PerformRequest& request) {
    IdleOptions idle;
    idle.enabled = request.idle.value_or(staged.idle);
    idle.seed = request.seed;
    idle.blink_suppressors = staged.result.rules.blink_suppressors();
    add_idle_life(*staged.draft, idle);
    return staged;
}

PerformResult build(Staged staged) {
    PerformanceBuild built = Performance::build(std::move(*staged.draft));
    staged.add(built.diagnostics);
    if (built.performance)
        staged.result.performance = std::move(*built.performance);
    return std::move(staged.result);
}

}  // namespace

PerformResult perform_file(const std::string& path, const PerformRequest& request) {
    PerformCache inputs;
    return perform_file(path, request, inputs);
}

PerformResult perform_source(const SourceFilePtr& file, const PerformRequest& request) {
    PerformCache inputs;
    return perform_source(file, request, inputs);
}

PerformResult perform_file(const std::string& path, const PerformRequest& request,
                           PerformCache& inputs) {
    std::string reason;
    const SourceFilePtr file = read_source_file(path, source_kind_for(path).limit, reason);
    if (!file) {
        PerformResult result;
        result.readable = false;
        result.diagnostics.push_back(unreadable("the file", path, reason));
        return result;
    }
    return perform_source(file, request, inputs);
}

PerformResult perform_source(const SourceFilePtr& file, const PerformRequest& request,
                             PerformCache& inputs) {
    Staged staged = read_rules(request, inputs);
    if (!staged.result.readable)
        return std::move(staged.result);
    staged = source_kind_for(file->path()).draft(std::move(staged), file, request, inputs);
    staged = check_length(std::move(staged));
    if (!staged.draft || staged.has_errors())
        return std::move(staged.result);
    return build(add_idle(std::move(staged), request));
}

}  // namespace mien
