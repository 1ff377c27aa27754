// The small windows of the editor: Edit → History and Help → Shortcuts.
#pragma once

#include "app/editor/document.h"

namespace relevo::editor {

// The undo history; a click jumps there. open is cleared when the window is closed.
void drawHistoryWindow(Document& doc, bool& open);
// Every shortcut of the editor and what it does.
void drawShortcutsWindow(bool& open);

}  // namespace relevo::editor
