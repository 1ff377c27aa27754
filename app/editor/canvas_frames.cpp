// The canvas's frames (Blender's): titled, coloured boxes drawn behind the nodes at the top level;
// Ctrl+J makes one around the selection, its title drags it with the nodes inside, right-click on the
// title renames, recolours or deletes it.
#include <algorithm>
#include <cstdio>

#include "app/editor/canvas_layout.h"
#include "app/editor/node_canvas.h"

namespace relevo::editor {
using namespace canvas;

void NodeCanvas::frameAroundSelection() {
    if (selection_.empty()) return;
    if (openGroup_) return refuse("frames are drawn at the top level: close the group first (Tab)");
    const auto [x0, y0, x1, y1] = shownExtent(selection_, false);
    if (x0 > x1) return;
    std::vector<CanvasFrame> frames = doc_.preset().editor.frames;
    CanvasFrame frame;
    frame.rect = {x0 - kFramePad, y0 - kFramePad - kTitleHeight, x1 + kFramePad, y1 + kFramePad};
    frames.push_back(frame);
    run(makeSetFrames(std::move(frames), "Add frame"));
}

std::optional<std::size_t> NodeCanvas::frameTitleAt(ImVec2 screen) const {
    const auto& frames = doc_.preset().editor.frames;
    const CanvasPoint c = toCanvas(screen);
    for (std::size_t i = frames.size(); i-- > 0;) {
        const auto& r = frames[i].rect;
        if (c[0] >= r[0] && c[0] <= r[2] && c[1] >= r[1] && c[1] <= r[1] + kTitleHeight) return i;
    }
    return std::nullopt;
}

std::optional<ImVec2> NodeCanvas::frameTitleScreen(std::size_t index) const {
    const auto& frames = doc_.preset().editor.frames;
    if (index >= frames.size()) return std::nullopt;
    const auto& r = frames[index].rect;
    return toScreen({r[0] + 12, r[1] + kTitleHeight * 0.5});
}

// Behind the nodes: each frame a tinted box with its title, in the order they were made.
void NodeCanvas::drawFrames(ImDrawList* dl) {
    ImFont* font = ImGui::GetFont();
    const float textSize = std::clamp(ImGui::GetFontSize() * f(zoom_), 9.0f, ImGui::GetFontSize() * 2.5f);
    for (const CanvasFrame& frame : doc_.preset().editor.frames) {
        const ImVec2 a = toScreen({frame.rect[0], frame.rect[1]}), b = toScreen({frame.rect[2], frame.rect[3]});
        const int r = int(std::clamp(frame.color[0], 0.0, 1.0) * 255), g = int(std::clamp(frame.color[1], 0.0, 1.0) * 255),
                  bl = int(std::clamp(frame.color[2], 0.0, 1.0) * 255);
        dl->AddRectFilled(a, b, IM_COL32(r, g, bl, 55), f(6 * zoom_));
        dl->AddRectFilled(a, {b.x, a.y + f(kTitleHeight * zoom_)}, IM_COL32(r, g, bl, 130), f(6 * zoom_), ImDrawFlags_RoundCornersTop);
        dl->PushClipRect(a, {b.x, a.y + f(kTitleHeight * zoom_)}, true);
        dl->AddText(font, textSize, {a.x + f(8 * zoom_), a.y + (f(kTitleHeight * zoom_) - textSize) * 0.5f}, IM_COL32(235, 235, 240, 255),
                    frame.title.c_str());
        dl->PopClipRect();
    }
}

// Right-click on a frame's title: rename, recolour, delete (each one undo step).
void NodeCanvas::frameMenu() {
    if (!ImGui::BeginPopup("##framemenu")) return;
    std::vector<CanvasFrame> frames = doc_.preset().editor.frames;
    if (menuFrame_ >= frames.size()) {
        ImGui::CloseCurrentPopup();
        ImGui::EndPopup();
        return;
    }
    if (ImGui::InputText("title", frameTitle_, sizeof frameTitle_, ImGuiInputTextFlags_EnterReturnsTrue)) {
        frames[menuFrame_].title = frameTitle_;
        run(makeSetFrames(frames, "Rename frame"));
    }
    float colour[3] = {f(frames[menuFrame_].color[0]), f(frames[menuFrame_].color[1]), f(frames[menuFrame_].color[2])};
    if (ImGui::ColorEdit3("colour", colour)) {
        frames[menuFrame_].color = {colour[0], colour[1], colour[2]};
        run(makeSetFrames(frames, "Recolour frame"));
    }
    if (ImGui::MenuItem("Delete frame")) {
        frames.erase(frames.begin() + static_cast<std::ptrdiff_t>(menuFrame_));
        run(makeSetFrames(std::move(frames), "Delete frame"));
    }
    ImGui::EndPopup();
}

}  // namespace relevo::editor
