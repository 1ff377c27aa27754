// File → Export GLSL and File → Export baked maps: the two dialogs and the exports they run (also
// run by scripts), writing what `relevo export` and `relevo bake` write.
#pragma once
#include <string>

#include "app/editor/document.h"
#include "app/editor/editor_log.h"

namespace relevo::editor {

// The shader set and uniforms.json of the document's graph into dir. Logged either way.
bool exportDocumentGlsl(const Document& doc, const std::string& dir, EditorLog& log, std::string& error);
// 16-bit height and normal maps (normalPath may be empty) of size² texels. Needs a current GL context.
bool exportDocumentMaps(const Document& doc, const std::string& heightPath, const std::string& normalPath, int size,
                        EditorLog& log, std::string& error);

class ExportDialogs {
public:
    // Shows a dialog from the next frame, its paths beside the document.
    void showGlsl(const std::string& documentPath);
    void showMaps(const std::string& documentPath);
    void draw(const Document& doc, EditorLog& log);

private:
    bool openGlsl_ = false, openMaps_ = false;
    char dir_[1024] = {}, height_[1024] = {}, normal_[1024] = {};
    int size_ = 1024;
};

}  // namespace relevo::editor
