#include "app/player_session.h"

#include "face/face_rig_deform.h"
#include "lexicon/entry_writer.h"
#include "perform/source_kinds.h"
#include "source/input_file.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace mien {
namespace {

bool is_permutation_of(const std::vector<std::size_t>& order, std::size_t size) {
    if (order.size() != size)
        return false;
    std::vector<bool> seen(size, false);
    for (std::size_t i : order) {
        if (i >= size || seen[i])
            return false;
        seen[i] = true;
    }
    return true;
}

bool fits(const PlayerSession::MixerOrder& order, const BlendRules& rules) {
    return is_permutation_of(order.overrides, rules.overrides().size()) &&
           is_permutation_of(order.rules, rules.rules().size());
}

PlayerSession::MixerOrder file_order(const BlendRules& rules) {
    PlayerSession::MixerOrder order;
    for (std::size_t i = 0; i < rules.overrides().size(); ++i)
        order.overrides.push_back(i);
    for (std::size_t i = 0; i < rules.rules().size(); ++i)
        order.rules.push_back(i);
    return order;
}

// The file's text with the k-th override (and AU rule) statement, in file position, replaced by
// the text of statement order[k]. Every statement is one line of its own, so the spans never
// overlap, and everything else (comments, tracks, the treatment order) stays where it was.
std::string reordered_text(const BlendRules& rules, const PlayerSession::MixerOrder& order) {
    const std::string_view text = rules.file()->text();
    std::vector<std::pair<Span, Span>> moves;  // slot, statement put there
    for (std::size_t k = 0; k < order.overrides.size(); ++k)
        moves.emplace_back(rules.overrides()[k].span, rules.overrides()[order.overrides[k]].span);
    for (std::size_t k = 0; k < order.rules.size(); ++k)
        moves.emplace_back(rules.rules()[k].span, rules.rules()[order.rules[k]].span);
    std::sort(moves.begin(), moves.end(),
              [](const auto& a, const auto& b) { return a.first.begin < b.first.begin; });
    std::string out;
    out.reserve(text.size());
    std::size_t at = 0;
    for (const auto& [slot, statement] : moves) {
        out.append(text.substr(at, slot.begin - at));
        out.append(text.substr(statement.begin, statement.size()));
        at = slot.end;
    }
    out.append(text.substr(at));
    return out;
}

}  // namespace

PlayerSession::PlayerSession(Options options) : options_(std::move(options)) {
    if (options_.face) {
        model_ = options_.face;
        rig_ = options_.face_rig;
        shapes_ = options_.face_shapes;
    } else {
        const DefaultHead& head = default_head();
        model_ = std::shared_ptr<const FaceModel>(&head.model, [](const FaceModel*) {});
        rig_ = std::make_shared<const FaceRig>(
            FaceRig::build(head.model, head.landmarks, default_rig_data().data));
        const DefaultHead& light = default_head(HeadDetail::light);
        motion_model_ = std::shared_ptr<const FaceModel>(&light.model, [](const FaceModel*) {});
        motion_rig_ = std::make_shared<const FaceRig>(
            FaceRig::build(light.model, light.landmarks, default_rig_data().data));
        motion_pose_ = make_pose(*motion_rig_);
    }
    pose_ = rig_ ? make_pose(*rig_) : rest_pose(*model_);
    // The first load is asked for before the worker starts, so that it is the worker's first
    // read of the file: its stamp and text are what every later look compares with.
    request_ = Request{};
    pending_ = true;
    worker_ = std::thread([this] { worker_loop(); });
}

PlayerSession::~PlayerSession() {
    {
        std::lock_guard lock(mutex_);
        stopping_ = true;
    }
    wake_.notify_all();
    worker_.join();
}

void PlayerSession::reload(std::optional<std::string> text) {
    {
        std::lock_guard lock(mutex_);
        request_ = Request{std::move(text)};
        pending_ = true;
    }
    wake_.notify_one();
}

void PlayerSession::check_file() {
    {
        std::lock_guard lock(mutex_);
        if (!request_)
            request_ = Request{std::nullopt, true};
        pending_ = true;
    }
    wake_.notify_one();
}

void PlayerSession::worker_loop() {
    std::unique_lock lock(mutex_);
    while (true) {
        wake_.wait_for(lock, look_every, [&] { return stopping_ || request_.has_value(); });
        if (stopping_)
            return;
        if (request_) {
            Request request = std::move(*request_);
            request_.reset();
            lock.unlock();
            if (request.text)
                hand_over(perform(std::move(*request.text)));
            else
                load_from_disk(request.only_if_changed, std::nullopt);
        } else {
            lock.unlock();
            look_at_file();
        }
        lock.lock();
        if (!request_ && pending_) {
            pending_ = false;
            idle_.notify_all();
        }
    }
}

void PlayerSession::look_at_file() {
    const auto now = std::chrono::steady_clock::now();
    const bool recheck = recheck_at_ && now >= *recheck_at_;
    if (file_stamp(options_.script_path) == read_stamp_ && !recheck)
        return;
    recheck_at_.reset();
    {
        std::lock_guard lock(mutex_);
        pending_ = true;  // loading() while the worker loads on its own
    }
    load_from_disk(true, now);
}

bool PlayerSession::load_from_disk(bool only_if_changed,
                                   std::optional<std::chrono::steady_clock::time_point> seen) {
    const auto started = std::chrono::steady_clock::now();
    const FileStamp stamp = file_stamp(options_.script_path);
    std::string text;
    bool readable = stamp.exists;
    if (readable) {
        // The one reader of inputs: a FIFO, a device or an oversized file is refused, not read.
        const std::string& path = options_.script_path;
        std::string reason;
        std::optional<std::string> read =
            read_input_file(path, source_kind_for(path).limit, reason);
        readable = read.has_value();
        if (read)
            text = std::move(*read);
    }
    if (only_if_changed) {
        // A file gone or unreadable keeps the last performance playing; it is loaded when it
        // comes back (another stamp).
        if (!readable) {
            read_stamp_ = stamp;
            return false;
        }
        // Written while it was read: the text may be half of it. The next look reads it again.
        if (file_stamp(options_.script_path) != stamp)
            return false;
    }
    read_stamp_ = stamp;
    if (!readable) {
        // Asked for, but not there or not readable: the loader says so, with the file's name.
        auto file = std::make_shared<PerformResult>(
            perform_file(options_.script_path, options_.performance, inputs_));
        ++loads_made_;
        std::lock_guard lock(mutex_);
        result_ = Result{std::move(file), {}, std::nullopt, inputs_.reads()};
        return true;
    }
    if (std::chrono::system_clock::now() - stamp.changed_at() < options_.settle)
        recheck_at_ = std::chrono::steady_clock::now() + options_.settle;
    else
        recheck_at_.reset();
    if (only_if_changed && text.empty() && !performed_text_.empty()) {
        const auto age = std::chrono::system_clock::now() - stamp.changed_at();
        if (age < options_.empty_hold) {
            recheck_at_ = std::chrono::steady_clock::now() +
                          std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                              options_.empty_hold - age);
            return false;
        }
    }
    const bool same = text == read_text_ || text == performed_text_;
    read_text_ = text;
    if (only_if_changed && same)
        return false;

    std::optional<ReloadTiming> timing;
    if (seen) {
        // The change time is on the system clock; carry it over to the steady one through now.
        const auto ago = std::chrono::system_clock::now() - stamp.changed_at();
        timing =
            ReloadTiming{std::chrono::steady_clock::now() -
                             std::chrono::duration_cast<std::chrono::steady_clock::duration>(ago),
                         *seen,
                         started,
                         {},
                         {}};
    }
    Result result = perform(std::move(text));
    if (only_if_changed) {
        // The load ran while the change settled; it counts only if the stamp held for `settle`
        // from the first look (an in-place write is truncation, then writing: the read may have
        // caught it half done). Else the next look loads the newer file.
        const auto finished = std::chrono::steady_clock::now();
        {
            std::unique_lock lock(mutex_);
            wake_.wait_until(lock, seen.value_or(started) + options_.settle,
                             [&] { return stopping_; });
            if (stopping_)
                return false;
        }
        if (file_stamp(options_.script_path) != stamp) {
            read_text_ = performed_text_;  // what is on disk now is not known yet
            return false;
        }
        if (timing) {
            timing->finished = finished;
            timing->settled = std::chrono::steady_clock::now();
        }
        result.timing = timing;
    }
    hand_over(std::move(result));
    return true;
}

PlayerSession::Result PlayerSession::perform(std::string text) {
    auto file = std::make_shared<PerformResult>(
        perform_source(make_source(options_.script_path, text), options_.performance, inputs_));
    ++loads_made_;
    return Result{std::move(file), std::move(text), std::nullopt, inputs_.reads()};
}

void PlayerSession::hand_over(Result result) {
    performed_text_ = result.text;
    std::lock_guard lock(mutex_);
    result_ = std::move(result);
}

bool PlayerSession::take_result() {
    std::optional<Result> result;
    {
        std::lock_guard lock(mutex_);
        result.swap(result_);
    }
    if (!result)
        return false;
    ++load_count_;
    script_text_ = std::move(result->text);
    diagnostics_ = result->file->diagnostics;
    reload_timing_ = result->timing;
    input_reads_ = result->input_reads;
    if (!result->file->ok())
        return false;
    current_ = std::move(result->file);
    install_sampler();
    return true;
}

void PlayerSession::wait_idle() {
    std::unique_lock lock(mutex_);
    idle_.wait(lock, [&] { return !pending_.load(); });
}

std::chrono::duration<double> PlayerSession::duration() const {
    return current_ ? current_->performance.duration() : std::chrono::duration<double>(0);
}

AuFrame PlayerSession::sample(std::chrono::duration<double> t) const {
    return sampler_ ? sampler_->sample(t) : AuFrame{};
}

void PlayerSession::install_sampler() {
    ++sampler_generation_;
    const BlendRules& file_rules = current_->rules;
    std::unique_ptr<BlendRules> edited;
    if (mixer_edited_ && file_rules.file() && file_rules.file()->text() == edited_from_ &&
        fits(mixer_order_, file_rules)) {
        edited_text_ = reordered_text(file_rules, mixer_order_);
        // The same statements, so the same rules but for their order: the diagnostics are the
        // file's, already reported.
        edited = std::make_unique<BlendRules>(
            parse_blend_rules(make_source(file_rules.file()->path(), edited_text_)).rules);
    } else {
        mixer_order_ = file_order(file_rules);
        mixer_edited_ = false;
        edited_text_.clear();
        edited_from_.clear();
    }
    // The sampler holds a reference to its rules: replace it before the rules it used go.
    auto sampler =
        std::make_unique<PerformanceSampler>(current_->performance, edited ? *edited : file_rules);
    if (current_->speech_source)
        sampler->add_source(Channel::speech, *current_->speech_source);
    sampler_ = std::move(sampler);
    edited_rules_ = std::move(edited);
}

bool PlayerSession::set_mixer_order(const MixerOrder& order) {
    if (!current_ || !fits(order, current_->rules))
        return false;
    if (order == file_order(current_->rules)) {
        reset_mixer_order();
        return true;
    }
    if (!current_->rules.file())
        return false;  // no statements, so no order other than the file's
    mixer_order_ = order;
    edited_from_ = std::string(current_->rules.file()->text());
    mixer_edited_ = true;
    install_sampler();
    return true;
}

void PlayerSession::reset_mixer_order() {
    if (!current_)
        return;
    mixer_edited_ = false;
    install_sampler();
}

std::string PlayerSession::mixer_rules_text() const {
    if (mixer_edited_)
        return edited_text_;
    if (current_ && current_->rules.file())
        return std::string(current_->rules.file()->text());
    return {};
}

std::vector<AuActivation> PlayerSession::frame_activations(const AuFrame& frame) {
    std::vector<AuActivation> activations;
    for (const ActionUnit& au : au_catalogue()) {
        const auto slot = static_cast<std::size_t>(au_slot(au.number));
        // Whole percent, as the seed's files hold them.
        const double left = std::round(frame.left[slot] * 100.0) / 100.0;
        const double right = std::round(frame.right[slot] * 100.0) / 100.0;
        auto add = [&](Side side, double value) {
            if (value > 0.0)
                activations.push_back({au.number, side, value, {}, true, 0, 0});
        };
        if (!au.can_be_unilateral || left == right) {
            add(Side::both, std::max(left, right));
        } else {
            add(Side::left, left);
            add(Side::right, right);
        }
    }
    return activations;
}

PlayerSession::SavedEntry PlayerSession::save_entry_from_frame(const AuFrame& frame,
                                                               const std::string& name,
                                                               const std::string& meaning) {
    LexiconEntry entry;
    entry.name = name;
    entry.meaning = meaning;
    entry.tags = {"custom"};
    entry.aus = frame_activations(frame);
    if (entry.aus.empty())
        return {{}, "the face is neutral: move some sliders first"};
    std::string directory =
        options_.performance.lexicon_directory.value_or(default_lexicon_directory());
    if (current_ && current_->lexicon && !current_->lexicon->lexicon.entries().empty() &&
        current_->lexicon->lexicon.entries().front().file) {
        directory = std::filesystem::path(current_->lexicon->lexicon.entries().front().file->path())
                        .parent_path()
                        .string();
    }
    const std::string path = (std::filesystem::path(directory) / (name + ".exp")).string();
    std::error_code unknown;
    if (std::filesystem::exists(path, unknown)) {
        return {{}, "an entry file '" + path + "' exists already; choose another name"};
    }
    if (unknown)
        return {{}, "cannot save '" + path + "': " + unknown.message()};
    if (current_ && current_->lexicon && current_->lexicon->lexicon.find(name)) {
        return {{}, "the dictionary has an entry named '" + name + "' already"};
    }
    if (const auto problem = save_entry(entry, path))
        return {{}, problem->message};
    reload(script_text_.empty() ? std::nullopt : std::optional<std::string>(script_text_));
    return {path, {}};
}

const Pose& PlayerSession::pose_for(const AuFrame& frame) {
    if (rig_ && shapes_)
        deform_with_own_shapes(*rig_, *shapes_, frame, pose_);
    else if (rig_)
        deform(*rig_, frame, pose_);
    return pose_;
}

const Pose& PlayerSession::motion_pose_for(const AuFrame& frame) {
    if (motion_rig_)
        deform(*motion_rig_, frame, motion_pose_);
    return motion_pose_;
}

bool PlayerSession::set_rig_data(const RigData& data) {
    if (!rig_)
        return false;
    rig_ = std::make_shared<const FaceRig>(FaceRig::build(*model_, rig_->landmarks, data));
    if (motion_rig_ && motion_model_) {
        motion_rig_ = std::make_shared<const FaceRig>(
            FaceRig::build(*motion_model_, motion_rig_->landmarks, data));
    }
    ++rig_generation_;
    return true;
}

}  // namespace mien
