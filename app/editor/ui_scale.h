// The editor's UI scale (View → UI scale): text and widgets larger or smaller than the monitor's
// scale gives, kept for the next session in relevoConfigDir()/editor-settings.json.
#pragma once
#include <string>

#include "core/result.h"

namespace relevo::editor {

inline constexpr float kUiScales[] = {0.75f, 1.0f, 1.25f, 1.5f, 2.0f};

// The saved scale, or 1 when there is none or the file is not this user's small regular file with
// {"ui_scale": one of kUiScales}; a file that was refused gives its reason in ignored.
float loadUiScale(std::string& ignored);
// Saves it (atomically).
Status saveUiScale(float scale);
// Applies scale × the monitor's content scale to Dear ImGui's style and fonts (from the dark style,
// so scales never compound).
void applyUiScale(float scale, float monitorScale);

}  // namespace relevo::editor
