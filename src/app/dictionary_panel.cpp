#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <unordered_map>

#include "app/panels.h"
#include "facs/facs_code.h"
#include "lexicon/entry_search.h"
#include "render/image.h"
#include "render/texture.h"

namespace mien {
namespace {

namespace fs = std::filesystem;

constexpr float kThumbnail = 64.0f;
constexpr float kTooltipPicture = 200.0f;
// Uploading a 200 px picture and its mipmaps costs llvmpipe well under a millisecond; a few per
// frame fill the shelf in a fraction of a second without a visible hitch.
constexpr int kUploadsPerFrame = 4;
// Pictures re-rendered by `mien lexicon render` while the player runs show up this soon.
constexpr double kRecheckSeconds = 2.0;

// As `mien lexicon render` writes them (src/cli/verb_lexicon.cpp): the entry's PICTURE relative to
// its file, else docs/images/lexicon/NAME.png beside the dictionary folder.
std::string picture_path(const LexiconEntry& entry) {
    if (!entry.file)
        return {};
    const fs::path folder = fs::path(entry.file->path()).parent_path();
    if (!entry.picture.empty())
        return (folder / entry.picture).lexically_normal().string();
    return (folder / ".." / "docs" / "images" / "lexicon" / (entry.name + ".png"))
        .lexically_normal()
        .string();
}

fs::file_time_type modification_time(const std::string& path) {
    std::error_code error;
    const auto time = fs::last_write_time(path, error);
    return error ? fs::file_time_type{} : time;
}

}  // namespace

// The dictionary's pictures as textures. Files are stat'ed and decoded on a worker thread (a PNG
// takes about a millisecond, seventy would be a visible freeze), and uploaded on the UI thread,
// which owns the GL context, a few per frame. A picture keeps showing while it is being checked
// again, so a reload does not flicker; only a changed file is decoded again.
class PictureShelf {
  public:
    struct Picture {
        enum class State { loading, shown, missing, unreadable };
        State state = State::loading;
        Texture texture;
        fs::file_time_type time{};  // of the file the texture came from
        std::string error;
    };

    PictureShelf() : worker_([this] { run(); }) {}
    ~PictureShelf() {
        {
            std::lock_guard lock(mutex_);
            stopping_ = true;
        }
        wake_.notify_all();
        worker_.join();
    }
    PictureShelf(const PictureShelf&) = delete;
    PictureShelf& operator=(const PictureShelf&) = delete;

    // Follows the lexicon: on a new one (a reload after the dictionary changed), maps its entries
    // to pictures, drops the pictures no entry uses any more and asks the worker to check the rest.
    void update(const std::shared_ptr<const LexiconLoad>& lexicon, double now) {
        if (lexicon != lexicon_) {
            lexicon_ = lexicon;
            const auto entries = lexicon->lexicon.entries();
            pictures_of_entries_.clear();
            details_.clear();
            std::unordered_map<std::string, Picture> kept;
            for (const LexiconEntry& entry : entries) {
                const std::string path = picture_path(entry);
                auto found = pictures_.find(path);
                if (found != pictures_.end())
                    kept.insert(pictures_.extract(found));
                pictures_of_entries_.push_back(&kept[path]);  // node-based: stays put
                std::string details = format_facs_code(entry.aus);
                for (const std::string& symbol : entry.symbols)
                    details += "  " + symbol;
                details_.push_back(std::move(details));
            }
            pictures_ = std::move(kept);
            recheck(now);
        } else if (now - last_check_ >= kRecheckSeconds && !busy()) {
            recheck(now);
        }
        install_some();
    }

    const Picture* picture(std::size_t entry) const {
        return entry < pictures_of_entries_.size() ? pictures_of_entries_[entry] : nullptr;
    }
    const char* details(std::size_t entry) const {
        return entry < details_.size() ? details_[entry].c_str() : "";
    }
    bool busy() const {
        std::lock_guard lock(mutex_);
        return !jobs_.empty() || !results_.empty() || working_;
    }

  private:
    struct Job {
        std::string path;
        fs::file_time_type known{};  // the time of the picture shown, or none
    };
    struct Result {
        std::string path;
        fs::file_time_type time{};
        bool unchanged = false;
        std::optional<Image> image;
        std::string error;
    };

    void recheck(double now) {
        last_check_ = now;
        {
            std::lock_guard lock(mutex_);
            jobs_.clear();  // superseded: these are the pictures wanted now
            for (const auto& [path, picture] : pictures_) {
                if (!path.empty())
                    jobs_.push_back({path, picture.state == Picture::State::shown
                                               ? picture.time
                                               : fs::file_time_type{}});
            }
        }
        wake_.notify_one();
        for (auto& [path, picture] : pictures_) {
            if (path.empty()) {
                picture.state = Picture::State::missing;
                picture.error = "the entry has no file to find its picture beside";
            }
        }
    }

    // Uploads count against the frame's budget; an unchanged or missing picture costs nothing.
    void install_some() {
        for (int uploads = 0; uploads < kUploadsPerFrame;) {
            std::optional<Result> result;
            {
                std::lock_guard lock(mutex_);
                if (results_.empty())
                    return;
                result = std::move(results_.front());
                results_.pop_front();
            }
            auto found = pictures_.find(result->path);
            if (found == pictures_.end() || result->unchanged)
                continue;  // an entry gone since, or nothing new
            Picture& picture = found->second;
            if (result->image) {
                picture.texture.upload(*result->image);
                ++uploads;
                picture.state = Picture::State::shown;
                picture.time = result->time;
                picture.error.clear();
            } else {
                picture.texture.release();
                picture.state = result->time == fs::file_time_type{} ? Picture::State::missing
                                                                     : Picture::State::unreadable;
                picture.time = {};
                picture.error = std::move(result->error);
            }
        }
    }

    void run() {
        std::unique_lock lock(mutex_);
        while (true) {
            wake_.wait(lock, [&] { return stopping_ || !jobs_.empty(); });
            if (stopping_)
                return;
            Job job = std::move(jobs_.front());
            jobs_.pop_front();
            working_ = true;
            lock.unlock();

            Result result;
            result.path = job.path;
            result.time = modification_time(job.path);
            if (result.time == fs::file_time_type{}) {
                result.error = "no picture yet: run 'mien lexicon render' to make it";
            } else if (result.time == job.known) {
                result.unchanged = true;
            } else {
                result.image = read_png(job.path, result.error);
            }

            lock.lock();
            working_ = false;
            results_.push_back(std::move(result));
        }
    }

    // Held, not only compared: a freed lexicon's address could come back with the next one.
    std::shared_ptr<const LexiconLoad> lexicon_;
    std::unordered_map<std::string, Picture> pictures_;  // by path
    std::vector<Picture*> pictures_of_entries_;          // by entry index
    std::vector<std::string> details_;                   // by entry index: AUs and symbols
    double last_check_ = 0.0;

    mutable std::mutex mutex_;
    std::condition_variable wake_;
    std::deque<Job> jobs_;
    std::deque<Result> results_;
    bool working_ = false;
    bool stopping_ = false;
    std::thread worker_;  // last: it starts once everything above exists
};

namespace {

// The picture, fitted into `box` at the cursor, or a placeholder while it loads or when there is
// none; an invisible button either way, so that it can be clicked like the name.
bool picture_button(const PictureShelf::Picture* picture, ImVec2 box) {
    const ImVec2 at = ImGui::GetCursorScreenPos();
    const bool clicked = ImGui::InvisibleButton("picture", box);
    // Scrolled out of view: nothing to draw (ImGui culls its own items, not draw-list calls;
    // each picture drawn is a draw call of its own).
    if (!ImGui::IsItemVisible())
        return clicked;
    ImDrawList& draw = *ImGui::GetWindowDrawList();
    const ImVec2 end(at.x + box.x, at.y + box.y);
    if (picture && picture->texture.valid()) {
        const float scale = std::min(box.x / static_cast<float>(picture->texture.width()),
                                     box.y / static_cast<float>(picture->texture.height()));
        const ImVec2 size(picture->texture.width() * scale, picture->texture.height() * scale);
        const ImVec2 corner(at.x + (box.x - size.x) / 2, at.y + (box.y - size.y) / 2);
        draw.AddImage(
            reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(picture->texture.id())),
            corner, ImVec2(corner.x + size.x, corner.y + size.y));
        if (ImGui::IsItemHovered()) {
            const float large = kTooltipPicture / std::max(box.x, box.y);
            ImGui::BeginTooltip();
            ImGui::Image(
                reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(picture->texture.id())),
                ImVec2(size.x * large, size.y * large));
            ImGui::EndTooltip();
        }
        return clicked;
    }
    draw.AddRectFilled(at, end, ImGui::GetColorU32(ImGuiCol_FrameBg));
    using State = PictureShelf::Picture::State;
    const bool loading = !picture || picture->state == State::loading;
    const char* label = loading ? "..." : picture->state == State::unreadable ? "bad file" : "none";
    const ImVec2 text = ImGui::CalcTextSize(label);
    draw.AddText(ImVec2(at.x + (box.x - text.x) / 2, at.y + (box.y - text.y) / 2),
                 ImGui::GetColorU32(ImGuiCol_TextDisabled), label);
    if (!loading && ImGui::IsItemHovered() && !picture->error.empty())
        ImGui::SetTooltip("%s", picture->error.c_str());
    return clicked;
}

}  // namespace

DictionaryPanel::DictionaryPanel() = default;
DictionaryPanel::~DictionaryPanel() = default;

bool DictionaryPanel::pictures_pending() const {
    return pictures && pictures->busy();
}

// Search by name, symbol, meaning or AU; click an entry (or its picture) to see it on the face,
// Insert to put its emblem at the editor's cursor.
void DictionaryPanel::draw(PlayerState& state) {
    const PerformResult* file = state.session.performance();
    ImGui::SetNextItemWidth(-1);
    ImGui::InputTextWithHint("##search", "search: name, :-), meaning, 12", &query);
    if (!file || !file->lexicon) {
        ImGui::TextDisabled("no dictionary loaded yet");
        return;
    }
    if (!pictures)
        pictures = std::make_unique<PictureShelf>();
    pictures->update(file->lexicon, ImGui::GetTime());

    ImGui::BeginChild("entries");
    const auto entries = file->lexicon->lexicon.entries();
    for (std::size_t i = 0; i < entries.size(); ++i) {
        const LexiconEntry& entry = entries[i];
        if (!query.empty() && !entry_matches(entry, query))
            continue;
        ImGui::PushID(entry.name.c_str());
        const bool shown =
            state.source == PlayerState::FaceSource::preview && state.preview_name == entry.name;
        bool clicked = picture_button(pictures->picture(i), ImVec2(kThumbnail, kThumbnail));
        ImGui::SameLine();
        ImGui::BeginGroup();
        clicked |=
            ImGui::Selectable(entry.name.c_str(), shown, ImGuiSelectableFlags_AllowItemOverlap);
        // Dragged onto the timeline, the entry is placed where it is dropped.
        if (ImGui::BeginDragDropSource()) {
            ImGui::SetDragDropPayload(kEntryPayload, entry.name.data(), entry.name.size());
            ImGui::Text("%s: drop it on the timeline", entry.name.c_str());
            ImGui::EndDragDropSource();
        }
        if (clicked) {
            state.preview = frame_from_activations(entry.aus);
            state.preview_name = entry.name;
            state.source = PlayerState::FaceSource::preview;
        }
        ImGui::SameLine(ImGui::GetWindowContentRegionMax().x - ImGui::CalcTextSize("Insert").x -
                        12.0f);
        if (ImGui::SmallButton("Insert"))
            state.insert_text = "{" + entry.name + "}";
        ImGui::TextDisabled("%s", pictures->details(i));
        ImGui::PushTextWrapPos(0.0f);
        ImGui::TextUnformatted(entry.meaning.c_str());
        ImGui::PopTextWrapPos();
        ImGui::EndGroup();
        ImGui::Separator();
        ImGui::PopID();
    }
    ImGui::EndChild();
}

}  // namespace mien
