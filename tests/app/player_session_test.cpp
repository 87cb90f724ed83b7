#include "app/player_session.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "cli/verb.h"
#include "face/default_head.h"
#include "face/face_rig_deform.h"
#include "face/rig_document.h"
#include "support/file_text.h"
#include "support/scratch_folder.h"

namespace mien {
namespace {

namespace fs = std::filesystem;

void write(const fs::path& path, const std::string& text) {
    std::ofstream(path) << text;
}

// Loads synchronously: the session loads on its worker; tests wait for it.
void settle(PlayerSession& session) {
    session.wait_idle();
    session.take_result();
}

TEST(PlayerSession, LoadsAScriptAndSamplesItsFace) {
    const test::ScratchFolder dir("session_load");
    write(dir.path() / "a.mien", "@idle off\n{happy} Hello there, my friend.\n");
    PlayerSession session({(dir.path() / "a.mien").string(), {}});
    settle(session);
    ASSERT_NE(session.performance(), nullptr) << format_diagnostics(session.diagnostics());
    EXPECT_GT(session.duration().count(), 1.0);
    // Somewhere in the middle the smile shows.
    float best = 0.0f;
    for (double t = 0.0; t < session.duration().count(); t += 0.05) {
        best = std::max(best, session.sample(std::chrono::duration<double>(t)).get(12, Side::both));
    }
    EXPECT_GT(best, 0.5f);
    EXPECT_TRUE(session.sample(session.duration()).is_neutral(1e-3f));
    // The face deforms: the lip corners move when AU12 is on.
    AuFrame smile;
    smile.set(12, Side::both, 1.0f);
    const auto rest = session.pose_for(AuFrame{}).positions[0];
    const auto moved = session.pose_for(smile).positions[0];
    ASSERT_EQ(rest.size(), moved.size());
    EXPECT_NE(rest, moved);
}

// While it moves, mien's head is drawn from its light version: the same face with fewer
// triangles, deformed by its own rig.
TEST(PlayerSession, AMovingDefaultHeadHasALightVersionThatPerforms) {
    const test::ScratchFolder dir("session_light");
    write(dir.path() / "a.mien", "@idle off\nHello.\n");
    PlayerSession session({(dir.path() / "a.mien").string(), {}});
    const FaceModel* light = session.motion_model();
    ASSERT_NE(light, nullptr);
    auto triangles = [](const FaceModel& model) {
        std::size_t n = 0;
        for (const MeshPart& part : model.parts)
            n += part.indices.size() / 3;
        return n;
    };
    EXPECT_LT(triangles(*light), triangles(session.model()) * 2 / 3);
    ASSERT_EQ(light->parts.size(), session.model().parts.size());
    AuFrame open;
    open.set(26, Side::both, 1.0f);
    open.set(43, Side::both, 1.0f);
    const Pose& moved = session.motion_pose_for(open);
    ASSERT_EQ(moved.positions.size(), light->parts.size());
    ASSERT_EQ(moved.positions[0].size(), light->parts[0].positions.size());
    EXPECT_NE(moved.positions[0], light->parts[0].positions) << "the jaw and lids should move";

    // Another head has no light version.
    auto other = std::make_shared<const FaceModel>(session.model());
    PlayerSession with_face({(dir.path() / "a.mien").string(), {}, other, nullptr});
    EXPECT_EQ(with_face.motion_model(), nullptr);
}

TEST(PlayerSession, FollowsEditsOnDiskAndInTheEditor) {
    const test::ScratchFolder dir("session_reload");
    const fs::path script = dir.path() / "b.mien";
    write(script, "@idle off\nHello.\n");
    PlayerSession session({script.string(), {}});
    settle(session);
    ASSERT_NE(session.performance(), nullptr);
    const double short_length = session.duration().count();

    // On disk: another text, which check_file() sees at once (the worker, a moment later).
    write(script, "@idle off\nHello, it is so very good to see you again after all this time.\n");
    session.check_file();
    settle(session);
    EXPECT_GT(session.duration().count(), short_length + 1.0);
    EXPECT_NE(session.script_text().find("after all this time"), std::string::npos);

    // In the editor: the buffer is performed without being saved.
    session.reload(std::string("@idle off\nHi.\n"));
    settle(session);
    EXPECT_LT(session.duration().count(), short_length + 0.5);
    EXPECT_NE(file_text(script).find("after all this time"), std::string::npos);
}

// Takes results as the player's frames do until the worker has loaded something, for at most
// `within`; true when it did.
bool reloads_within(PlayerSession& session, std::chrono::milliseconds within) {
    const auto until = std::chrono::steady_clock::now() + within;
    while (std::chrono::steady_clock::now() < until) {
        if (session.take_result())
            return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return false;
}

// Longer than the worker takes to see a change, let it settle and look at a racy read's content
// again, many times over.
constexpr std::chrono::milliseconds kQuietSpell{600};

void replace_atomically(const fs::path& path, const std::string& text) {
    const fs::path temporary = path.string() + ".new";
    write(temporary, text);
    fs::rename(temporary, path);
}

// The player's first frames look at the file before the first load is taken (issue 19): the
// script must still be loaded, and spoken, once.
TEST(PlayerSession, LoadsTheScriptOnceAtTheStart) {
    const test::ScratchFolder dir("session_once");
    const fs::path script = dir.path() / "once.mien";
    write(script, "@idle off\nHello there, my friend.\n");
    PlayerSession session({script.string(), {}});
    const auto until = std::chrono::steady_clock::now() + kQuietSpell;
    while (std::chrono::steady_clock::now() < until) {
        session.check_file();
        session.take_result();
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    settle(session);
    ASSERT_NE(session.performance(), nullptr) << format_diagnostics(session.diagnostics());
    EXPECT_EQ(session.loads_made(), 1);
    EXPECT_EQ(session.load_count(), 1);
    EXPECT_FALSE(session.reload_timing()) << "the first load is no reload";
}

// A new stamp alone is no change: touching the file, or saving the same text again (as the
// player's Save does after the editor's buffer was performed), costs no reload.
TEST(PlayerSession, ATouchOrTheSameTextSavedAgainIsNoChange) {
    const test::ScratchFolder dir("session_touch");
    const fs::path script = dir.path() / "touch.mien";
    const std::string text = "@idle off\nHello there, my friend.\n";
    write(script, text);
    PlayerSession session({script.string(), {}});
    settle(session);
    ASSERT_NE(session.performance(), nullptr) << format_diagnostics(session.diagnostics());

    fs::last_write_time(script, fs::last_write_time(script) + std::chrono::seconds(3));
    EXPECT_FALSE(reloads_within(session, kQuietSpell)) << "a touch reloaded the script";
    replace_atomically(script, text);
    EXPECT_FALSE(reloads_within(session, kQuietSpell)) << "the same text reloaded the script";
    session.check_file();
    settle(session);
    EXPECT_EQ(session.loads_made(), 1);

    // The editor's buffer is performed, then saved: the file now holds what plays.
    const std::string edited = "@idle off\nHi there.\n";
    session.reload(edited);
    settle(session);
    replace_atomically(script, edited);
    EXPECT_FALSE(reloads_within(session, kQuietSpell)) << "saving what plays reloaded it";
    EXPECT_EQ(session.loads_made(), 2);
}

// An editor's atomic save keeps the modification time it is given (`cp -p`, a sync tool, a
// save within the same second on a coarse file system): the new inode tells. The worker sees it
// by itself, and says how the reload went.
TEST(PlayerSession, SeesAnAtomicReplaceThatKeepsTheModificationTime) {
    const test::ScratchFolder dir("session_replace");
    const fs::path script = dir.path() / "replace.mien";
    write(script, "@idle off\nHello there, my friend.\n");
    const auto modified = fs::last_write_time(script);
    PlayerSession session({script.string(), {}});
    settle(session);
    ASSERT_NE(session.performance(), nullptr) << format_diagnostics(session.diagnostics());
    const double length = session.duration().count();

    const fs::path temporary = dir.path() / "replace.mien.new";
    write(temporary, "@idle off\nHello there, my friend. It is so good to see you again.\n");
    fs::last_write_time(temporary, modified);
    fs::rename(temporary, script);
    ASSERT_EQ(fs::last_write_time(script), modified);
    ASSERT_TRUE(reloads_within(session, std::chrono::seconds(10)));
    EXPECT_NE(session.script_text().find("so good to see you"), std::string::npos);
    EXPECT_GT(session.duration().count(), length + 1.0);
    EXPECT_EQ(session.loads_made(), 2);

    ASSERT_TRUE(session.reload_timing());
    const PlayerSession::ReloadTiming& timing = *session.reload_timing();
    EXPECT_LE(timing.seen, timing.started);
    EXPECT_LE(timing.started, timing.finished);
    EXPECT_LE(timing.finished, timing.settled);
    EXPECT_GE(timing.settled - timing.seen, PlayerSession::Options{}.settle) << "it did not settle";
    // The change time comes from the kernel's coarse clock, up to a tick behind.
    EXPECT_LE(timing.written, timing.seen + std::chrono::milliseconds(20));
}

// A rewrite in place to a text of the same length, its modification time set back: the change
// time (or, within a clock tick of the first read, the content) tells.
TEST(PlayerSession, SeesAnInPlaceRewriteOfTheSameSizeAndModificationTime) {
    const test::ScratchFolder dir("session_rewrite");
    const fs::path script = dir.path() / "rewrite.mien";
    write(script, "@idle off\n{smile} Hello there.\n");
    const auto modified = fs::last_write_time(script);
    PlayerSession session({script.string(), {}});
    settle(session);
    ASSERT_NE(session.performance(), nullptr) << format_diagnostics(session.diagnostics());

    write(script, "@idle off\n{frown} Hello there.\n");
    fs::last_write_time(script, modified);
    ASSERT_TRUE(reloads_within(session, std::chrono::seconds(10)));
    EXPECT_NE(session.script_text().find("frown"), std::string::npos);
    EXPECT_EQ(session.loads_made(), 2);
}

// An editor's save caught half done: the worker loads the first half (itself a valid script),
// but the stamp does not hold for the settle time, so that load is dropped and the whole file is
// what plays. (A long settle time here, so that a loaded machine cannot stretch the writes'
// interval past it.)
TEST(PlayerSession, AFileWrittenAgainWithinTheSettleTimeIsNotShownHalfDone) {
    const test::ScratchFolder dir("session_half");
    const fs::path script = dir.path() / "half.mien";
    write(script, "@idle off\nHello.\n");
    PlayerSession::Options options{script.string(), {}};
    options.settle = std::chrono::seconds(2);
    PlayerSession session(options);
    settle(session);
    ASSERT_NE(session.performance(), nullptr) << format_diagnostics(session.diagnostics());
    EXPECT_FALSE(reloads_within(session, std::chrono::milliseconds(2500)));  // the racy check

    const auto first = std::chrono::steady_clock::now();
    write(script, "@idle off\nHello there, my\n");
    // Many looks at the first half: the worker reads and loads it.
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    write(script, "@idle off\nHello there, my friend. How are you today?\n");
    // Every stamp before the last one lasted less than this.
    ASSERT_LT(std::chrono::steady_clock::now() - first, options.settle)
        << "the machine stretched the writes' interval past the settle time";
    ASSERT_TRUE(reloads_within(session, std::chrono::seconds(20)));
    EXPECT_NE(session.script_text().find("How are you today?"), std::string::npos)
        << "the half-written file was shown: " << session.script_text();
    EXPECT_GE(session.loads_made(), 2);
    EXPECT_FALSE(reloads_within(session, std::chrono::milliseconds(2500)));
}

TEST(PlayerSession, AScriptEmptiedOnDiskIsPerformedOnlyOnceItStaysEmpty) {
    const test::ScratchFolder dir("session_empty");
    const fs::path script = dir.path() / "empty.mien";
    write(script, "@idle off\nHello there.\n");
    PlayerSession::Options options{script.string(), {}};
    options.settle = std::chrono::milliseconds(20);
    options.empty_hold = std::chrono::milliseconds(1500);
    PlayerSession session(options);
    settle(session);
    ASSERT_NE(session.performance(), nullptr) << format_diagnostics(session.diagnostics());

    // An in-place save whose writer stalls between the truncation and the write for much
    // longer than the settle time: the empty file is not shown, the written one is.
    std::ofstream(script, std::ios::trunc).close();
    EXPECT_FALSE(reloads_within(session, std::chrono::milliseconds(700)))
        << "the truncated file was performed: '" << session.script_text() << "'";
    write(script, "@idle off\nHello there, my friend.\n");
    ASSERT_TRUE(reloads_within(session, std::chrono::seconds(20)));
    EXPECT_NE(session.script_text().find("my friend"), std::string::npos);

    // Emptied for good: performed once the hold has passed.
    std::ofstream(script, std::ios::trunc).close();
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (!session.script_text().empty() && std::chrono::steady_clock::now() < until) {
        session.take_result();
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    EXPECT_EQ(session.script_text(), "") << "the emptied script was never performed";
}

TEST(PlayerSession, AnErrorKeepsTheLastGoodPerformance) {
    const test::ScratchFolder dir("session_error");
    const fs::path script = dir.path() / "c.mien";
    write(script, "@idle off\n{smile} Hello.\n");
    PlayerSession session({script.string(), {}});
    settle(session);
    ASSERT_NE(session.performance(), nullptr);
    const double length = session.duration().count();
    session.reload(std::string("@idle off\n{smiel} Hello.\n"));
    settle(session);
    ASSERT_FALSE(session.diagnostics().empty());
    EXPECT_EQ(session.diagnostics()[0].start(), (LineColumn{2, 2}));
    EXPECT_NE(session.performance(), nullptr);
    EXPECT_DOUBLE_EQ(session.duration().count(), length);
}

TEST(PlayerSession, SavedEntryPassesLexiconCheckAndAppearsAtOnce) {
    const test::ScratchFolder dir("session_save");
    const fs::path lexicon = dir.path() / "lexicon";
    fs::create_directories(lexicon);
    for (const char* name : {"smile.exp", "blink.exp"}) {
        fs::copy_file(fs::path(MIEN_SOURCE_DIR) / "lexicon" / name, lexicon / name);
    }
    const fs::path script = dir.path() / "d.mien";
    write(script, "@idle off\nHello.\n");
    PerformRequest options;
    options.lexicon_directory = lexicon.string();
    PlayerSession session({script.string(), options});
    settle(session);
    ASSERT_NE(session.performance(), nullptr) << format_diagnostics(session.diagnostics());

    AuFrame frame;
    frame.set(1, Side::both, 0.6f);
    frame.set(12, Side::left, 0.4f);
    frame.set(26, Side::both, 0.25f);
    const auto saved = session.save_entry_from_frame(frame, "my_wonder", "astonished delight");
    ASSERT_TRUE(saved.error.empty()) << saved.error;
    EXPECT_EQ(saved.path, (lexicon / "my_wonder.exp").string());
    settle(session);
    const LexiconEntry* entry = session.performance()->lexicon->lexicon.find("my_wonder");
    ASSERT_NE(entry, nullptr);
    EXPECT_EQ(format_facs_code(entry->aus), "1@60+L12@40+26@25");

    std::ostringstream out, err;
    const std::vector<std::string> args{"lexicon", "check", lexicon.string()};
    EXPECT_EQ(cli::run_mien(args, out, err, false), cli::kExitOk) << out.str() << err.str();

    // The same name again is refused, and nothing is overwritten.
    EXPECT_FALSE(session.save_entry_from_frame(frame, "my_wonder", "").error.empty());
    EXPECT_FALSE(session.save_entry_from_frame(AuFrame{}, "empty", "").error.empty());
}

// The player performs its script again on every edit: the dictionary, the rules and the viseme
// table are read once while unchanged, and again when they change.
TEST(PlayerSession, AReloadReadsTheDictionaryAgainOnlyWhenItChanged) {
    const test::ScratchFolder dir("session_inputs");
    const fs::path lexicon = dir.path() / "lexicon";
    fs::create_directories(lexicon);
    fs::copy_file(fs::path(MIEN_SOURCE_DIR) / "lexicon" / "smile.exp", lexicon / "smile.exp");
    const fs::path script = dir.path() / "f.mien";
    write(script, "@idle off\n{smile} Hello.\n");
    std::this_thread::sleep_for(PerformCache::kSettle + std::chrono::milliseconds(20));
    PerformRequest options;
    options.lexicon_directory = lexicon.string();
    PlayerSession session({script.string(), options});
    settle(session);
    ASSERT_NE(session.performance(), nullptr) << format_diagnostics(session.diagnostics());
    EXPECT_EQ(session.input_reads().dictionaries, 1);
    const auto first = session.performance()->lexicon;

    session.reload("@idle off\n{smile} Hello, and hello again.\n");
    settle(session);
    EXPECT_EQ(session.load_count(), 2);
    EXPECT_EQ(session.input_reads().dictionaries, 1);
    EXPECT_EQ(session.input_reads().rules, 1);
    EXPECT_EQ(session.performance()->lexicon, first);

    write(lexicon / "grin.exp",
          "FEM Expression File\nNAME grin\nDURATION 2000\nONSET 20\nOFFSET 80\nAU12 70\n");
    session.reload("@idle off\n{grin} Hello.\n");
    settle(session);
    ASSERT_NE(session.performance(), nullptr);
    EXPECT_TRUE(session.diagnostics().empty()) << format_diagnostics(session.diagnostics());
    EXPECT_EQ(session.input_reads().dictionaries, 2);
    EXPECT_NE(session.performance()->lexicon->lexicon.find("grin"), nullptr);
}

// Two overrides that contradict each other: whichever applies first silences the other channel's
// gaze, so the order decides whether the face looks where the script says or where idle drift
// wanders.
constexpr const char* kConflictingRules =
    "# who owns the gaze\n"
    "override expression block idle 61 62 63 64 when 61 62 63 64\n"
    "override idle block expression 61 62 63 64 when 61 62 63 64\n"
    "cap 61 62 63 64 at 80%\n";

float gaze_difference(const AuFrame& a, const AuFrame& b) {
    float most = 0.0f;
    for (int au : {61, 62, 63, 64}) {
        most = std::max(most, std::abs(a.get(au, Side::left) - b.get(au, Side::left)));
        most = std::max(most, std::abs(a.get(au, Side::right) - b.get(au, Side::right)));
    }
    return most;
}

TEST(PlayerSession, MixerOrderChangesTheFaceLiveWhereChannelsConflict) {
    const test::ScratchFolder dir("session_mixer");
    const fs::path rules = dir.path() / "gaze.rules";
    write(rules, kConflictingRules);
    const fs::path script = dir.path() / "e.mien";
    const std::string text =
        "@idle on\n{look_left} Hello there, it is good to see you again after so long.\n";
    write(script, text);
    PerformRequest options;
    options.rules_path = rules.string();
    options.speech = false;
    PlayerSession session({script.string(), options});
    settle(session);
    ASSERT_NE(session.performance(), nullptr) << format_diagnostics(session.diagnostics());
    ASSERT_EQ(session.performance()->rules.overrides().size(), 2u);
    EXPECT_FALSE(session.mixer_order_edited());
    EXPECT_EQ(session.mixer_order(), (PlayerSession::MixerOrder{{0, 1}, {0}}));

    std::vector<AuFrame> before;
    for (std::size_t i = 0; 0.05 * i < session.duration().count(); ++i)
        before.push_back(session.sample(Seconds(0.05 * i)));

    const int loads = session.load_count();
    ASSERT_TRUE(session.set_mixer_order({{1, 0}, {0}}));
    EXPECT_TRUE(session.mixer_order_edited());
    EXPECT_EQ(session.load_count(), loads);  // the script was not reloaded
    EXPECT_FALSE(session.loading());
    float most = 0.0f;
    for (std::size_t i = 0; i < before.size(); ++i)
        most = std::max(most, gaze_difference(before[i], session.sample(Seconds(0.05 * i))));
    EXPECT_GT(most, 0.05f) << "idle drift should take the gaze over from the script";

    // The statements swap places in the text, and nothing else moves; the file is not written.
    const std::string edited = session.mixer_rules_text();
    EXPECT_LT(edited.find("override idle"), edited.find("override expression"));
    EXPECT_EQ(edited.size(), std::string(kConflictingRules).size());
    EXPECT_EQ(edited.substr(0, edited.find('\n')), "# who owns the gaze");
    EXPECT_EQ(file_text(rules), kConflictingRules);

    // Not a permutation: refused, and the order stays.
    EXPECT_FALSE(session.set_mixer_order({{1, 1}, {0}}));
    EXPECT_FALSE(session.set_mixer_order({{0, 1}, {}}));
    EXPECT_EQ(session.mixer_order(), (PlayerSession::MixerOrder{{1, 0}, {0}}));

    // A reload of the script keeps the edited order while the rules file is the same.
    session.reload(text);
    settle(session);
    EXPECT_TRUE(session.mixer_order_edited());
    const AuFrame edited_frame = session.sample(Seconds(1.0));

    // Reset: the file's order, and the same face as before the edit.
    session.reset_mixer_order();
    EXPECT_FALSE(session.mixer_order_edited());
    EXPECT_EQ(session.mixer_order(), (PlayerSession::MixerOrder{{0, 1}, {0}}));
    EXPECT_EQ(session.mixer_rules_text(), kConflictingRules);
    for (std::size_t i = 0; i < before.size(); ++i)
        EXPECT_EQ(gaze_difference(before[i], session.sample(Seconds(0.05 * i))), 0.0f);

    // An edit of the rules file on disk wins over the session's order.
    ASSERT_TRUE(session.set_mixer_order({{1, 0}, {0}}));
    EXPECT_EQ(gaze_difference(session.sample(Seconds(1.0)), edited_frame), 0.0f);
    write(rules, std::string(kConflictingRules) + "# edited\n");
    session.reload(text);
    settle(session);
    EXPECT_FALSE(session.mixer_order_edited());
    EXPECT_EQ(session.mixer_order(), (PlayerSession::MixerOrder{{0, 1}, {0}}));
}

// The rig editor's face is the saved file's face: a rig edited in a RigDocument, bound to the
// session (set_rig_data), deforms the head exactly as the rig read back from the saved file.
TEST(PlayerSession, TheEditorsRigIsTheSavedFilesRig) {
    const test::ScratchFolder dir("session_rig");
    const fs::path rig_path = dir.path() / "rig.txt";
    write(rig_path, std::string(default_rig_text()));
    RigDocument document(rig_path.string(), std::string(default_rig_text()));
    std::size_t term = 0;
    while (document.data().terms[term].au != 12)
        ++term;
    ASSERT_TRUE(document.move_centre(term, glm::vec3(0.55f, -1.05f, 0.2f)));
    ASSERT_TRUE(document.scale_radii(term, glm::vec3(1.3f, 1.0f, 1.0f)));
    ASSERT_EQ(document.save(), std::nullopt);

    const fs::path script = dir.path() / "s.mien";
    write(script, "@idle off\nHello.\n");
    PlayerSession session({script.string(), {}});
    settle(session);
    AuFrame frame;
    frame.set(12, Side::both, 1.0f);
    const std::vector<glm::vec3> before = session.pose_for(frame).positions[0];
    const int generation = session.rig_generation();
    ASSERT_TRUE(session.set_rig_data(document.data()));
    EXPECT_NE(session.rig_generation(), generation);
    const Pose edited = session.pose_for(frame);

    const RigDataResult saved = load_rig_data(rig_path.string());
    ASSERT_TRUE(saved.ok()) << format_diagnostics(saved.diagnostics);
    const FaceRig from_file = FaceRig::build(session.model(), session.rig()->landmarks, saved.data);
    Pose expected = make_pose(from_file);
    deform(from_file, frame, expected);
    ASSERT_EQ(edited.positions.size(), expected.positions.size());
    for (std::size_t p = 0; p < edited.positions.size(); ++p)
        EXPECT_EQ(edited.positions[p], expected.positions[p]) << "part " << p;
    EXPECT_NE(before, edited.positions[0]) << "the edit did not change the face";
    // The light head, drawn while the face moves, follows the edit too.
    ASSERT_NE(session.motion_model(), nullptr);
    const Pose& light = session.motion_pose_for(frame);
    const FaceRig light_from_file = FaceRig::build(
        *session.motion_model(), default_head(HeadDetail::light).landmarks, saved.data);
    Pose light_expected = make_pose(light_from_file);
    deform(light_from_file, frame, light_expected);
    EXPECT_EQ(light.positions[0], light_expected.positions[0]);
}

}  // namespace
}  // namespace mien
