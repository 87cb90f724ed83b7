#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "blend/performance_sampler.h"
#include "face/default_head.h"
#include "face/face_rig.h"
#include "face/own_shapes.h"
#include "facs/au_frame.h"
#include "files/file_stamp.h"
#include "perform/perform.h"

namespace mien {

// What the player shows, without any window or UI: the script's performance (loaded on a worker
// thread so that the UI never waits for parsing and scheduling), the face and its rig, and the
// AuFrame -> Pose step. The UI reads it every frame and asks it to reload.
//
// The worker also watches the script on disk. It loads the file once at the start, and again
// only when the file really changed: every look_every it compares the file's stamp (FileStamp:
// inode, size, modification and change times) with the stamp taken just before the last read,
// and on a new stamp reads the file and loads it if its text differs from the last text read
// from it and from the text performed (a `touch`, or a save of what the editor already
// performs, costs no reload). The load is kept only if the stamp then held for `settle` from
// the first look (an in-place write is truncation, then writing); it runs while the change
// settles, so the wait costs nothing when the load takes longer. A read made within `settle` of
// the file's change time is compared by content again once `settle` has passed, for a write in
// the same clock tick leaves the stamp as it was.
class PlayerSession {
  public:
    // How often the worker looks at the file (a stat).
    static constexpr std::chrono::milliseconds look_every{10};

    struct Options {
        std::string script_path;
        PerformRequest performance;
        // Another head (`--face`): its model, and the rig carried to it (null: it has no
        // landmarks and is shown at rest). Null `face` means mien's default head.
        std::shared_ptr<const FaceModel> face = nullptr;
        std::shared_ptr<const FaceRig> face_rig = nullptr;
        // Its own shapes, driven through a mapping with the rig for the rest (null: none).
        std::shared_ptr<const OwnShapes> face_shapes = nullptr;
        // How long a changed stamp must hold for its load to count (`settle` above): long
        // enough for an editor to finish an in-place write, short enough not to be felt (a load
        // takes about as long, and runs meanwhile).
        std::chrono::milliseconds settle{50};
        // How long a script emptied on disk must stay empty before its empty performance
        // replaces the one playing: an in-place save truncates, then writes, and a writer
        // descheduled between the two for longer than `settle` would otherwise flash an empty
        // performance (seen once under load 15).
        std::chrono::milliseconds empty_hold{1000};
    };

    explicit PlayerSession(Options options);
    ~PlayerSession();
    PlayerSession(const PlayerSession&) = delete;
    PlayerSession& operator=(const PlayerSession&) = delete;

    // Queues a reload of the script from disk, or from `text` (an editor's buffer, read as if it
    // were the file). A newer request replaces one not yet started.
    void reload(std::optional<std::string> text = std::nullopt);
    // Looks at the file at once, as the worker does every look_every but without waiting for the
    // stamp to settle, and loads it if it changed (above). For tests: loading() is true until the
    // look is done, so wait_idle() then take_result() sees its outcome.
    void check_file();
    // Installs a finished load, if there is one; true when the performance changed. A load with
    // errors keeps the last good performance playing and only replaces the diagnostics.
    bool take_result();
    // Blocks until no load is pending (tests, --screenshot).
    void wait_idle();
    bool loading() const { return pending_.load(); }

    const std::string& script_path() const { return options_.script_path; }
    // What every load asks of the pipeline (the dictionary, the allowed paths, ...).
    const PerformRequest& request() const { return options_.performance; }
    // The text of the latest load attempt (the editor shows it).
    const std::string& script_text() const { return script_text_; }
    const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }
    // The performance playing (the last good one); null before the first good load.
    const PerformResult* performance() const { return current_.get(); }
    std::chrono::duration<double> duration() const;
    // Loads installed by take_result (with or without errors).
    int load_count() const { return load_count_; }
    // Loads the worker made (each one parses, checks, speaks and schedules the script), counted
    // when they finish; a load replaced before take_result took it, or dropped because the file
    // changed again while it settled, counts here and not above.
    int loads_made() const { return loads_made_.load(); }
    // How often the loads so far read the dictionary, the blend rules and the viseme table from
    // their files, as of the load take_result installed last: the worker keeps them between
    // loads while their files are unchanged (perform/perform_cache.h).
    const PerformCache::Reads& input_reads() const { return input_reads_; }

    // How the installed load went when a change on disk caused it (for `mien play --stats`): the
    // times, on the steady clock, the file was written (its change time, carried over from the
    // system clock), the worker saw the new stamp, reading began, the performance was ready, and
    // the stamp had held for Options::settle so that it was handed over. Null for the first load,
    // the editor's loads, explicit reloads and check_file().
    struct ReloadTiming {
        std::chrono::steady_clock::time_point written, seen, started, finished, settled;
    };
    const std::optional<ReloadTiming>& reload_timing() const { return reload_timing_; }
    // Changes whenever sample() may give other frames than before (a load, a mixer edit), so
    // views can cache what they sampled.
    int sampler_generation() const { return sampler_generation_; }

    AuFrame sample(std::chrono::duration<double> t) const;

    // The mixer steps whose order changes the face, each list in the order they apply, by index
    // into the rules file's statements: the channel overrides (performance()->rules.overrides(),
    // applied first) and the AU rules (rules(), applied after the channels are added). The
    // file's order is 0, 1, 2, ...
    struct MixerOrder {
        std::vector<std::size_t> overrides;
        std::vector<std::size_t> rules;
        friend bool operator==(const MixerOrder&, const MixerOrder&) = default;
    };
    // Plays on with the mixer steps in `order`, without reloading the script. For this session
    // only: the rules file is not written (mixer_rules_text() is what it would hold). A reload
    // keeps the order while the rules file's text is unchanged, and falls back to the file's
    // order when the file changed. False, changing nothing, when nothing is loaded or `order` is
    // not a permutation of the file's steps.
    bool set_mixer_order(const MixerOrder& order);
    void reset_mixer_order();
    // The order in force (the file's when not edited); valid until the next change or load.
    const MixerOrder& mixer_order() const { return mixer_order_; }
    bool mixer_order_edited() const { return mixer_edited_; }
    // The rules file's text with its statements in the order in force.
    std::string mixer_rules_text() const;

    // Saves `frame` as a new dictionary entry file `<dictionary>/<name>.exp` (atomically), into
    // the folder the playing performance's dictionary came from, and reloads so that it appears
    // at once. Returns the path written, or the reason nothing was written.
    struct SavedEntry {
        std::string path;
        std::string error;
    };
    SavedEntry save_entry_from_frame(const AuFrame& frame, const std::string& name,
                                     const std::string& meaning);
    // A frame's AUs in whole percent, each side apart where they differ (none at 0): what an
    // entry saved from it, or a FACS code keyed from it, holds.
    static std::vector<AuActivation> frame_activations(const AuFrame& frame);

    const FaceModel& model() const { return *model_; }
    // Deforms the face by `frame` into the session's pose and returns it.
    const Pose& pose_for(const AuFrame& frame);

    // The face to draw while it moves: mien's default head at HeadDetail::light (the player is
    // bound by llvmpipe's cost per triangle, and a moving face does not show the difference).
    // Null for another head (`--face`), which has no lighter version: draw model() then.
    const FaceModel* motion_model() const { return motion_model_.get(); }
    // Deforms motion_model() by `frame` (only when there is one).
    const Pose& motion_pose_for(const AuFrame& frame);

    // The rig the face deforms by (null: the face has none and stays at rest).
    const FaceRig* rig() const { return rig_.get(); }
    // The same, shared: for work that outlives the next set_rig_data() (a fit on a thread).
    std::shared_ptr<const FaceRig> shared_rig() const { return rig_; }
    // Binds the rig editor's rig to the head (and to its light version): the face deforms by
    // it from the next pose_for(). False, and nothing changes, when the face has no rig to
    // replace (an imported head without landmarks).
    bool set_rig_data(const RigData& data);
    // Changes with every set_rig_data(), so views can tell that the same frame looks otherwise.
    int rig_generation() const { return rig_generation_; }

  private:
    void worker_loop();
    // Worker side, called without the lock. One look at the file (look_every): a new stamp, or
    // a racy read's content check that is due, reads it.
    void look_at_file();
    // Reads the file (stamp first, so that a write after it changes the stamp again) and loads
    // it; with `only_if_changed`, only when the text differs from the last read and from what is
    // performed, and the load is handed over only once the stamp held for `settle` from `seen`
    // (when the change was first seen; its ReloadTiming, none for loads asked for). False when
    // nothing was handed over.
    bool load_from_disk(bool only_if_changed,
                        std::optional<std::chrono::steady_clock::time_point> seen);
    // Parses, checks, speaks and schedules `text` read as options_.script_path.
    struct Result;
    Result perform(std::string text);
    // Makes `result` the one take_result installs next.
    void hand_over(Result result);
    // Samples current_ with its rules in mixer_order_ (when edited) and its speech.
    void install_sampler();

    Options options_;
    std::shared_ptr<const FaceModel> model_;
    std::shared_ptr<const FaceRig> rig_;       // null: the face stays at rest
    std::shared_ptr<const OwnShapes> shapes_;  // null: the rig alone moves it
    Pose pose_;
    std::shared_ptr<const FaceModel> motion_model_;  // null: model() is drawn in motion too
    std::shared_ptr<const FaceRig> motion_rig_;
    Pose motion_pose_;
    int rig_generation_ = 0;

    std::shared_ptr<const PerformResult> current_;
    std::unique_ptr<PerformanceSampler> sampler_;
    MixerOrder mixer_order_;
    bool mixer_edited_ = false;
    // Set while the order is edited: current_'s rules reparsed from their file's text with the
    // statements moved, and that file text, to tell on a reload whether the order still fits.
    std::unique_ptr<BlendRules> edited_rules_;
    std::string edited_text_;
    std::string edited_from_;
    std::string script_text_;
    std::vector<Diagnostic> diagnostics_;
    std::optional<ReloadTiming> reload_timing_;
    int load_count_ = 0;
    int sampler_generation_ = 0;
    PerformCache::Reads input_reads_;

    // The worker's own state (touched on its thread only): what it last read from disk and
    // what it last performed.
    FileStamp read_stamp_;
    std::string read_text_;
    std::string performed_text_;
    // The last read came within `settle` of the file's change: look at its content again then.
    std::optional<std::chrono::steady_clock::time_point> recheck_at_;
    std::atomic<int> loads_made_{0};
    // The dictionary, rules and viseme table of the last loads, kept while unchanged.
    PerformCache inputs_;

    // Worker hand-over.
    struct Request {
        std::optional<std::string> text;
        bool only_if_changed = false;  // check_file()
    };
    struct Result {
        std::shared_ptr<PerformResult> file;
        std::string text;
        std::optional<ReloadTiming> timing;
        PerformCache::Reads input_reads;
    };
    std::mutex mutex_;
    std::condition_variable wake_;
    std::condition_variable idle_;
    std::optional<Request> request_;
    std::optional<Result> result_;
    std::atomic<bool> pending_{false};
    bool stopping_ = false;
    std::thread worker_;
};

}  // namespace mien
