// The node canvas: draws the graph (grid, frames, nodes, typed pins, links, error badges) and turns mouse and
// keyboard input into edit commands on the Document. It never writes to the graph itself.
#pragma once
#include <imgui.h>

#include <array>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "app/editor/document.h"
#include "app/editor/editor_log.h"
#include "core/node_groups.h"

namespace relevo::editor {

// A problem shown on a node: a validation error or warning, or a shader-compile error the preview
// mapped back to the node.
struct NodeBadge {
    enum class Kind { Error, Warning, Shader } kind;
    std::string message;
    // "error: …", "warning: …", "shader: …"
    std::string label() const;
};
using NodeBadges = std::map<NodeId, std::vector<NodeBadge>>;

class NodeCanvas {
public:
    NodeCanvas(Document& document, EditorLog& log);

    void resetView();  // from the document's editor state
    // Draws into the current ImGui window's content region and handles its input.
    void draw(const NodeBadges& badges);
    // A node's preview as the canvas draws it, inside the node below its rows (the node grows to
    // hold it); nullopt: the node shows none (previews off, or off for it).
    struct Thumbnail {
        unsigned texture = 0;  // GL name; 0 while the first image is on its way
        bool stale = false;    // out of date: being recomputed, or the graph is invalid
        std::string tooltip;   // what the image shows, e.g. its value range
    };
    std::function<std::optional<Thumbnail>(NodeId)> thumbnail;
    // The screen rectangles of a node and of its preview (for scripts checking the layout).
    std::optional<std::pair<ImVec2, ImVec2>> nodeScreenRect(NodeId node) const;
    std::optional<std::pair<ImVec2, ImVec2>> thumbnailScreenRect(NodeId node) const;

    // [SECTION] Actions, shared by the mouse/keyboard handlers, menus and scripts
    const std::set<NodeId>& selection() const { return selection_; }
    void setSelection(std::set<NodeId> nodes);
    void selectAll();
    void copy();
    void cut();
    void paste();  // at the mouse when it is over the canvas, else at the view's centre
    void duplicate();
    void deleteSelection();
    // M: mutes the selected nodes, or unmutes them when every one is muted (one undo step).
    void toggleMuteSelection();
    // H: collapses the selected nodes to their title bar, or expands them when every one is collapsed.
    void toggleCollapseSelection();
    // Ctrl+J: a frame around the selected nodes (Blender's join in frame), one undo step.
    void frameAroundSelection();
    // The frame whose title bar is under a screen point (the topmost), if any.
    std::optional<std::size_t> frameTitleAt(ImVec2 screen) const;
    // A point on frame `index`'s title bar, for scripts.
    std::optional<ImVec2> frameTitleScreen(std::size_t index) const;
    // Ctrl+Shift+click on a node: the preview shows that node's value (previewedGraph) until it is
    // Ctrl+Shift+clicked again (or another is).
    void togglePreviewedNode(NodeId node) { previewedNode_ = previewedNode_ == node ? std::nullopt : std::optional<NodeId>(node); }
    std::optional<NodeId> previewedNode() const { return previewedNode_; }
    bool collapsed(NodeId node) const;
    // Alt+click on a link: a reroute node centred at `at` (canvas units) that the link now runs
    // through, selected; one undo step. False (nothing changed) when the graph is full.
    bool insertReroute(const Link& link, CanvasPoint at);
    // The link drawn nearest a screen point, within a few pixels; a point on a link's curve (t in [0, 1]).
    std::optional<Link> linkAt(ImVec2 screen) const;
    std::optional<ImVec2> linkPointScreen(const Link& link, float t) const;
    // [SECTION] Node groups (canvas_groups.cpp). At the top level a group is one box with its pins;
    // opened (Tab, double-click), the canvas shows its nodes alone, with the links that cross its edge
    // drawn from a "Group input" and to a "Group output" side. A group's box is selected when all its
    // nodes are, so moving, deleting, muting or copying a box does so to its nodes.
    void groupSelection();    // Ctrl+G: the selected nodes become a group (one undo step)
    void ungroupSelection();  // Ctrl+Alt+G: the selected groups, or the opened one, are dissolved
    void openGroup(std::size_t index);
    void closeGroup();
    std::optional<std::size_t> openedGroup() const { return openGroup_; }
    // The one group whose nodes are all selected, at the top level.
    std::optional<std::size_t> selectedGroup() const;
    // Drawn at this level: not hidden in a group at the top level; inside a group, one of its nodes.
    bool shown(NodeId node) const;
    std::optional<std::pair<ImVec2, ImVec2>> groupScreenRect(std::size_t index) const;  // its box, at the top level
    std::optional<std::size_t> groupAt(ImVec2 screen) const;
    // The middle of the opened group's input side (input) or output side, for scripts.
    std::optional<ImVec2> groupSideScreen(bool input) const;

    void frameSelection();  // everything when nothing is selected
    void frameAll();
    // Every node's whole rectangle is inside the canvas's region.
    bool everyNodeVisible() const;
    // Lays the selected nodes (all when none is selected) out in columns from the output, each
    // stacked with the nodes' real heights: one undoable move (canvas_arrange.cpp).
    void arrange();
    void openAddMenu(std::optional<PinRef> pendingFrom = {}, bool pendingIsOutput = true);

    // [SECTION] Geometry, for scripts that drive the canvas with synthetic mouse input
    ImVec2 toScreen(CanvasPoint p) const;
    CanvasPoint toCanvas(ImVec2 s) const;
    std::optional<ImVec2> pinScreen(const PinRef& pin, bool input) const;
    std::optional<ImVec2> nodeTitleScreen(NodeId node) const;
    ImVec2 regionMin() const { return regionMin_; }
    ImVec2 regionMax() const { return regionMax_; }
    CanvasPoint nodePosition(NodeId id) const;
    bool addMenuOpen() const { return addMenuOpen_; }
    const std::string& lastRefusal() const { return refusal_; }
    std::array<double, 2> pan() const { return pan_; }
    double zoom() const { return zoom_; }

private:
    enum class Drag { None, Nodes, Link, Box, Pan, Minimap, Frame };
    // The minimap's place (screen) and mapping (canvas point → origin + scale); canvas_minimap.cpp.
    struct Minimap {
        ImVec2 min, max;
        CanvasPoint origin;
        double scale;
    };
public:
    std::optional<Minimap> minimap() const;  // nullopt when every node is in view

private:
    std::optional<NodeId> previewedNode_;
    void drawMinimap(ImDrawList* dl) const;
    bool handleMinimap();  // true when the mouse works the minimap this frame
    struct PinHit {
        PinRef pin;
        bool input = false;
    };

    // What this level draws, for framing, fitting, placing and selecting: each shown node's box and,
    // at the top level, each group's (group set, node 0).
    struct ShownBox {
        NodeId node = 0;
        std::optional<std::size_t> group;
        std::array<double, 4> rect{};  // x0, y0, x1, y1 in canvas units
    };
    std::vector<ShownBox> shownBoxes() const;
    // The rectangle around the shown boxes that stand for any of `nodes` (every box when it is empty),
    // and around an opened group's input and output sides when asked; x0 > x1 when there is none.
    std::array<double, 4> shownExtent(const std::set<NodeId>& nodes, bool withGroupSides) const;
    // The nodes a shown box stands for: the node, or all the group's nodes.
    std::set<NodeId> boxNodes(const ShownBox& box) const;
    // Groups as this level draws them, rebuilt when the document or the opened group changes.
    struct GroupView {
        unsigned revision = 0, epoch = ~0u;
        std::optional<std::size_t> open;
        std::map<NodeId, std::size_t> groupOf;
        struct Box {
            std::size_t group = 0;
            std::array<double, 4> rect{};
            std::vector<PinRef> inputs, outputs;
        };
        std::vector<Box> boxes;  // top level: every group's; opened: its input side, then its output side
        // Top level: where a hidden node's pin sits on its group's box. Opened: where a link that
        // crosses the group's edge meets its input or output side, by the member pin it ends at.
        std::map<std::pair<PinRef, bool>, CanvasPoint> pins;
    };
    const GroupView& groupView() const;
    // Where a link is drawn from and to at this level; nullopt when it is not drawn (inside a closed
    // group, or between two nodes outside the opened one).
    std::optional<std::pair<ImVec2, ImVec2>> linkEnds(const Link& link) const;
    // A link dragged from a pin of one of the opened group's nodes (not picked up off a linked input)
    // and dropped on its input side (an input pin) or output side (an output pin): the pin joins the
    // group's box (Blender's group interface). True when the drop was on a side.
    bool exposeOnGroupSide(ImVec2 mouse);
    void drawGroups(ImDrawList* dl);
    void groupMenu();
    void drawGrid(ImDrawList* dl) const;
    void drawFrames(ImDrawList* dl);
    void frameMenu();
    void drawLinks(ImDrawList* dl) const;
    void drawNode(ImDrawList* dl, const Node& node, const NodeBadges& badges);
    void drawThumbnail(ImDrawList* dl, const Node& node);
    void drawThumbnailAt(ImDrawList* dl, const Thumbnail& thumbnail, ImVec2 min, ImVec2 max);
    void drawInlineValue(const Node& node, const PinDef& pin, ImVec2 centreLeft, float x1, float fontScale);
    void drawAddMenu();
    void handleMouse();
    void handleKeys();
    std::optional<PinHit> pinAt(ImVec2 screen) const;
    std::optional<NodeId> nodeAt(ImVec2 screen) const;
    void finishLinkDrag(ImVec2 mouse);
    void refuse(const std::string& why);
    bool run(std::unique_ptr<EditCommand> command);
    void addFromMenu(const std::string& type);
    // From a pin, the link a new node of type would make (its first pin that takes it); nullopt when none.
    std::optional<Link> pendingLink(const std::string& type) const;
    // Where a new node of type goes for the canvas point at: fully inside the view, not over another node.
    CanvasPoint freePlace(const std::string& type, CanvasPoint at) const;
    // Canvas units below a node's rows that its thumbnail takes (0 when it shows none).
    double thumbnailSpace(NodeId node) const;
    // The node's whole height in canvas units: its rows and its thumbnail.
    double boxHeight(const Node& node, const NodeDef& def) const;
    void frame(const std::set<NodeId>& nodes);
    void updateAutoLayout();
    PinType shownType(const Node& node, const PinDef& pin) const;

    Document& doc_;
    EditorLog& log_;
    std::set<NodeId> selection_;
    std::array<double, 2> pan_{0, 0};  // canvas point at the region's top-left
    double zoom_ = 1.0;
    ImVec2 regionMin_{0, 0}, regionMax_{0, 0};
    bool hovered_ = false;
    bool inlineHovered_ = false;  // an inline value widget has the mouse (this frame)
    bool firstFrame_ = true;

    Drag drag_ = Drag::None;
    ImVec2 dragStart_{0, 0};
    std::map<NodeId, CanvasPoint> dragNodesStart_;
    std::size_t dragFrame_ = 0;                  // Drag::Frame: which frame; its rect at the drag's start
    std::array<double, 4> dragFrameStart_{};
    std::size_t menuFrame_ = 0;                  // the frame the frame menu edits
    char frameTitle_[65] = {};
    bool dragMoved_ = false;
    PinHit linkFrom_;                  // the fixed end of a link being dragged
    std::optional<PinRef> detaching_;  // the input whose link was picked up
    std::optional<std::string> linkProblem_;

    std::string refusal_;
    double refusalUntil_ = 0;

    bool addMenuOpen_ = false;
    bool addMenuRequested_ = false;
    CanvasPoint addAt_{0, 0};
    std::optional<PinHit> addPending_;
    char addFilter_[64] = {};
    int addHighlight_ = 0;

    std::optional<std::size_t> openGroup_;
    std::array<double, 2> outerPan_{0, 0};  // the top level's view while a group is open
    double outerZoom_ = 1.0;
    mutable GroupView groupView_;
    unsigned groupViewEpoch_ = 0;  // bumped by resetView: a new document starts at revision 1 again
    std::size_t menuGroup_ = 0;    // the group the group menu edits
    char groupName_[65] = {};

    unsigned layoutRevision_ = 0;
    std::map<NodeId, CanvasPoint> autoPositions_;  // for nodes the preset gives no position
};

// The colour of a pin type, shared by pins, links and the inspector.
ImU32 pinColor(PinType type);

}  // namespace relevo::editor
