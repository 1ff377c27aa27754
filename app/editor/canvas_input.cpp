// The node canvas's mouse and keyboard handlers: gestures become edit commands (link, move, select,
// box select, pan, zoom, delete, copy/paste, reroute, frames) or refusals shown at the mouse, and
// Ctrl+Shift+click picks the node the preview shows.
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cstdio>

#include "app/editor/canvas_layout.h"
#include "app/editor/node_canvas.h"

namespace relevo::editor {
using namespace canvas;

void NodeCanvas::handleMouse() {
    if (inlineHovered_) hovered_ = false;  // the gesture is the inline value widget's
    ImGuiIO& io = ImGui::GetIO();
    const ImVec2 mouse = io.MousePos;
    const bool space = ImGui::IsKeyDown(GLFW_KEY_SPACE) && !io.WantTextInput;

    // Zoom about the cursor.
    if (hovered_ && io.MouseWheel != 0.0f && drag_ == Drag::None) {
        const CanvasPoint c = toCanvas(mouse);
        zoom_ = std::clamp(zoom_ * std::pow(1.15, double(io.MouseWheel)), kMinZoom, kMaxZoom);
        pan_ = {c[0] - double(mouse.x - regionMin_.x) / zoom_, c[1] - double(mouse.y - regionMin_.y) / zoom_};
    }
    // Pan: middle drag, or space + left drag.
    if (hovered_ && drag_ == Drag::None && (ImGui::IsMouseClicked(ImGuiMouseButton_Middle) || (space && ImGui::IsMouseClicked(0)))) {
        drag_ = Drag::Pan;
        dragStart_ = mouse;
    }
    if (drag_ == Drag::Pan) {
        pan_[0] -= double(io.MouseDelta.x) / zoom_;
        pan_[1] -= double(io.MouseDelta.y) / zoom_;
        if (!ImGui::IsMouseDown(ImGuiMouseButton_Middle) && !ImGui::IsMouseDown(0)) drag_ = Drag::None;
        return;
    }

    const bool onBox = nodeAt(mouse) || groupAt(mouse);
    if (hovered_ && ImGui::IsMouseClicked(ImGuiMouseButton_Right) && drag_ == Drag::None && !onBox) {
        if (auto frame = openGroup_ ? std::nullopt : frameTitleAt(mouse)) {
            menuFrame_ = *frame;
            std::snprintf(frameTitle_, sizeof frameTitle_, "%s", doc_.preset().editor.frames[*frame].title.c_str());
            ImGui::OpenPopup("##framemenu");
            return;
        }
    }
    if (hovered_ && ImGui::IsMouseClicked(ImGuiMouseButton_Right) && drag_ == Drag::None && groupAt(mouse)) {
        menuGroup_ = *groupAt(mouse);
        std::snprintf(groupName_, sizeof groupName_, "%s", doc_.preset().editor.groups[menuGroup_].name.c_str());
        ImGui::OpenPopup("##groupmenu");
        return;
    }
    if (hovered_ && ImGui::IsMouseClicked(ImGuiMouseButton_Right) && drag_ == Drag::None) {
        if (auto n = nodeAt(mouse); n && !selection_.count(*n)) selection_ = {*n};
        if (!nodeAt(mouse)) openAddMenu();
        else ImGui::OpenPopup("##nodemenu");
    }
    if (ImGui::BeginPopup("##nodemenu")) {
        if (ImGui::MenuItem("Duplicate", "Ctrl+D")) duplicate();
        if (ImGui::MenuItem("Copy", "Ctrl+C")) copy();
        if (ImGui::MenuItem("Cut", "Ctrl+X")) cut();
        if (ImGui::MenuItem("Delete", "Del / X")) deleteSelection();
        if (ImGui::MenuItem("Frame", "F")) frameSelection();
        if (!openGroup_ && ImGui::MenuItem("Group", "Ctrl+G")) groupSelection();
        ImGui::EndPopup();
    }

    if (hovered_ && ImGui::IsMouseClicked(0) && drag_ == Drag::None) {
        dragStart_ = mouse;
        dragMoved_ = false;
        if (auto pin = pinAt(mouse)) {
            drag_ = Drag::Link;
            detaching_.reset();
            linkFrom_ = *pin;
            if (pin->input) {
                // Pressing on a linked input picks its link up, to re-plug or detach it.
                for (const Link& l : doc_.graph().links)
                    if (l.to == pin->pin) {
                        detaching_ = l.to;
                        linkFrom_ = {l.from, false};
                    }
            }
        } else if (auto link = io.KeyAlt && !onBox ? linkAt(mouse) : std::nullopt) {
            insertReroute(*link, toCanvas(mouse));  // Alt+click on a link: bend it through a reroute
        } else if (auto group = groupAt(mouse)) {
            // A group's box (drawn over the nodes, so hit first) stands for its nodes: they are selected, moved, opened together.
            const std::set<NodeId>& members = doc_.preset().editor.groups[*group].nodes;
            const bool all = std::all_of(members.begin(), members.end(), [&](NodeId id) { return selection_.count(id) > 0; });
            if (ImGui::IsMouseDoubleClicked(0)) {
                openGroup(*group);
                return;
            }
            if (io.KeyCtrl || io.KeyShift) {
                for (NodeId id : members)
                    if (all) selection_.erase(id);
                    else selection_.insert(id);
            } else if (!all) {
                selection_ = members;
            }
            drag_ = Drag::Nodes;
            dragNodesStart_.clear();
            for (NodeId id : selection_) dragNodesStart_[id] = nodePosition(id);
        } else if (auto node = nodeAt(mouse)) {
            if (io.KeyCtrl && io.KeyShift) {
                togglePreviewedNode(*node);  // Blender's Ctrl+Shift+click: preview this node in 3D
            } else if (io.KeyCtrl || io.KeyShift) {
                if (!selection_.erase(*node)) selection_.insert(*node);
            } else if (!selection_.count(*node)) {
                selection_ = {*node};
            }
            drag_ = Drag::Nodes;
            dragNodesStart_.clear();
            for (NodeId id : selection_) dragNodesStart_[id] = nodePosition(id);
        } else if (auto frame = openGroup_ ? std::nullopt : frameTitleAt(mouse)) {
            // A frame's title: drag the frame with the nodes inside it.
            drag_ = Drag::Frame;
            dragFrame_ = *frame;
            dragFrameStart_ = doc_.preset().editor.frames[*frame].rect;
            dragNodesStart_.clear();
            const auto& r = dragFrameStart_;
            for (const ShownBox& box : shownBoxes())  // a group's box inside the frame brings its nodes
                if (box.rect[0] >= r[0] && box.rect[1] >= r[1] && box.rect[2] <= r[2] && box.rect[3] <= r[3])
                    for (NodeId id : boxNodes(box)) dragNodesStart_[id] = nodePosition(id);
        } else {
            drag_ = Drag::Box;
            if (!io.KeyCtrl && !io.KeyShift) selection_.clear();
        }
    }
    if (drag_ == Drag::Frame) {
        const ImVec2 d = sub(mouse, dragStart_);
        if (length(d) >= 2.0f) {
            const double dx = double(d.x) / zoom_, dy = double(d.y) / zoom_;
            std::map<NodeId, CanvasPoint> to;
            for (const auto& [id, p] : dragNodesStart_) to[id] = {p[0] + dx, p[1] + dy};
            const auto& s = dragFrameStart_;
            run(makeMoveFrame(dragFrame_, {s[0] + dx, s[1] + dy, s[2] + dx, s[3] + dy}, std::move(to)));
        }
        if (!ImGui::IsMouseDown(0)) {
            doc_.closeMerge();
            drag_ = Drag::None;
        }
        return;
    }

    if (drag_ == Drag::Nodes) {
        const ImVec2 d = sub(mouse, dragStart_);
        if (length(d) > 0.0f && !dragNodesStart_.empty()) {
            std::map<NodeId, CanvasPoint> to;
            for (const auto& [id, p] : dragNodesStart_) to[id] = {p[0] + double(d.x) / zoom_, p[1] + double(d.y) / zoom_};
            if (dragMoved_ || length(d) >= 2.0f) {
                dragMoved_ = true;
                run(makeMoveNodes(std::move(to)));  // merged into one step while the drag lasts
            }
        }
        if (!ImGui::IsMouseDown(0)) {
            doc_.closeMerge();
            drag_ = Drag::None;
        }
    } else if (drag_ == Drag::Link) {
        linkProblem_.reset();
        if (auto target = pinAt(mouse); target && !(target->pin == linkFrom_.pin && target->input == linkFrom_.input)) {
            if (target->input == linkFrom_.input) linkProblem_ = std::string(target->input ? "both pins are inputs" : "both pins are outputs");
            else {
                const PinRef from = linkFrom_.input ? target->pin : linkFrom_.pin;
                const PinRef to = linkFrom_.input ? linkFrom_.pin : target->pin;
                if (!(detaching_ && *detaching_ == to)) {
                    const Status legal = linkRefusal(doc_.graph(), from, to);
                    linkProblem_ = legal ? std::nullopt : std::optional<std::string>(legal.error().message);
                }
            }
        }
        if (!ImGui::IsMouseDown(0)) {
            drag_ = Drag::None;
            finishLinkDrag(mouse);
        }
    } else if (drag_ == Drag::Box) {
        if (!ImGui::IsMouseDown(0)) {
            drag_ = Drag::None;
            const CanvasPoint a = toCanvas(dragStart_), b = toCanvas(mouse);
            const double x0 = std::min(a[0], b[0]), x1 = std::max(a[0], b[0]);
            const double y0 = std::min(a[1], b[1]), y1 = std::max(a[1], b[1]);
            for (const ShownBox& box : shownBoxes())
                if (box.rect[0] <= x1 && box.rect[2] >= x0 && box.rect[1] <= y1 && box.rect[3] >= y0)
                    for (NodeId id : boxNodes(box)) selection_.insert(id);
        }
    }
}

void NodeCanvas::finishLinkDrag(ImVec2 mouse) {
    const auto target = pinAt(mouse);
    if (!target && exposeOnGroupSide(mouse)) {
        detaching_.reset();
        return;
    }
    if (!target) {
        if (detaching_) {
            run(makeDisconnect(*detaching_));  // dragged off an input: detach
        } else if (!nodeAt(mouse) && !groupAt(mouse)) {
            addAt_ = toCanvas(mouse);
            addPending_ = linkFrom_;
            addMenuRequested_ = true;  // dropped on empty canvas: add a node and connect it
        }
        detaching_.reset();
        return;
    }
    if (target->pin == linkFrom_.pin || (detaching_ && target->input && target->pin == *detaching_)) {
        detaching_.reset();
        return;
    }
    if (target->input == linkFrom_.input) {
        refuse(target->input ? "cannot link two inputs" : "cannot link two outputs");
        detaching_.reset();
        return;
    }
    const Link link = linkFrom_.input ? Link{target->pin, linkFrom_.pin} : Link{linkFrom_.pin, target->pin};
    if (detaching_) {
        std::vector<std::unique_ptr<EditCommand>> steps;
        steps.push_back(makeDisconnect(*detaching_));
        steps.push_back(makeConnect(link));
        run(makeGroup(std::move(steps), "Relink " + std::to_string(link.to.node) + "." + link.to.pin));
    } else {
        run(makeConnect(link));
    }
    detaching_.reset();
}

void NodeCanvas::handleKeys() {
    ImGuiIO& io = ImGui::GetIO();
    if (io.WantTextInput || addMenuOpen_) return;
    if (!hovered_ && !ImGui::IsWindowFocused()) return;
    const bool ctrl = io.KeyCtrl, shift = io.KeyShift;
    // Tab opens the selected group or closes the opened one (Blender's); else it adds a node, as Shift+A.
    if (keyPressed(GLFW_KEY_TAB) && openGroup_) closeGroup();
    else if (keyPressed(GLFW_KEY_TAB) && selectedGroup()) openGroup(*selectedGroup());
    else if (keyPressed(GLFW_KEY_TAB) || (shift && keyPressed(GLFW_KEY_A))) openAddMenu();
    else if (ctrl && keyPressed(GLFW_KEY_A)) selectAll();
    if (ctrl && keyPressed(GLFW_KEY_G)) {
        if (io.KeyAlt) ungroupSelection();
        else groupSelection();
    }
    if ((ctrl || shift) && keyPressed(GLFW_KEY_D)) duplicate();
    if (ctrl && keyPressed(GLFW_KEY_C)) copy();
    if (ctrl && keyPressed(GLFW_KEY_X)) cut();
    else if (!ctrl && keyPressed(GLFW_KEY_X)) deleteSelection();
    if (ctrl && keyPressed(GLFW_KEY_V)) paste();
    if (keyPressed(GLFW_KEY_DELETE) || keyPressed(GLFW_KEY_BACKSPACE)) deleteSelection();
    if (!ctrl && keyPressed(GLFW_KEY_F)) frameSelection();
    if (ctrl && keyPressed(GLFW_KEY_J)) frameAroundSelection();
    if (keyPressed(GLFW_KEY_HOME)) frameAll();
    if (keyPressed(GLFW_KEY_ESCAPE)) {
        if (drag_ == Drag::Link || drag_ == Drag::Box) drag_ = Drag::None;
        else selection_.clear();
    }
}

void NodeCanvas::refuse(const std::string& why) {
    refusal_ = why;
    refusalUntil_ = now() + 2.5;
    log_.error(why);
}

bool NodeCanvas::run(std::unique_ptr<EditCommand> command) {
    if (openGroup_) command = makeIntoNodeGroup(std::move(command), *openGroup_);  // what is made inside stays inside
    if (Status done = doc_.execute(std::move(command)); !done) {
        refuse(done.error().message);
        return false;
    }
    refusal_.clear();
    return true;
}


}  // namespace relevo::editor
