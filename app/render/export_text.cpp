// Exported GLSL text: Relevo's shader comments cite its own source files and documents, which an
// export must not (they mean nothing beside it), so the exported stages carry only code and a header
// of their own; the #line markers, which map a driver's errors back to Relevo's files and nodes,
// stay only on request.
#include <string_view>

#include "app/render/export_parts.h"

namespace relevo::export_detail {
namespace {

bool isBlankText(std::string_view s) { return s.find_first_not_of(" \t\r") == std::string_view::npos; }

std::string_view trimmedEnd(std::string_view s) {
    const std::size_t end = s.find_last_not_of(" \t\r");
    return end == std::string_view::npos ? std::string_view() : s.substr(0, end + 1);
}

// The line's code without its comments (GLSL has no string literals, so // and /* always start
// one); inBlock carries an open /* … */ across lines.
std::string codeOf(std::string_view line, bool& inBlock) {
    std::string code;
    for (std::size_t i = 0; i < line.size();) {
        if (inBlock) {
            const std::size_t close = line.find("*/", i);
            if (close == std::string_view::npos) return code;
            inBlock = false;
            i = close + 2;
            code += ' ';
            continue;
        }
        if (line.compare(i, 2, "//") == 0) break;
        if (line.compare(i, 2, "/*") == 0) {
            inBlock = true;
            i += 2;
            continue;
        }
        code += line[i++];
    }
    return std::string(trimmedEnd(code));
}

}  // namespace

std::string exportedStageText(const std::string& assembled, const std::string& header, bool lineDirectives) {
    std::string out;
    out.reserve(assembled.size());
    bool inBlock = false, first = true;
    std::string_view rest(assembled);
    while (!rest.empty()) {
        const std::size_t newline = rest.find('\n');
        const std::string_view line = rest.substr(0, newline);
        rest = newline == std::string_view::npos ? std::string_view() : rest.substr(newline + 1);
        const std::string_view lead = line.substr(std::min(line.size(), line.find_first_not_of(" \t")));
        if (!inBlock && lead.rfind("#line", 0) == 0) {
            if (lineDirectives) out.append(line).append("\n");
            continue;
        }
        const std::string code = codeOf(line, inBlock);
        // A line that held only a comment goes, unless #line markers count lines.
        if (!code.empty() || (isBlankText(line) && !first) || lineDirectives) out.append(code).append("\n");
        if (first) {
            out += header;  // after #version, which must stay first
            first = false;
        }
    }
    return out;
}

std::vector<ExportedStage> stagesOf(const StageSources& s) {
    std::vector<ExportedStage> stages;
    const ExportedStage all[] = {{"GL_VERTEX_SHADER", ".vert", &s.vertex},
                                 {"GL_TESS_CONTROL_SHADER", ".tesc", &s.tessControl},
                                 {"GL_TESS_EVALUATION_SHADER", ".tese", &s.tessEvaluation},
                                 {"GL_FRAGMENT_SHADER", ".frag", &s.fragment},
                                 {"GL_COMPUTE_SHADER", ".comp", &s.compute}};
    for (const ExportedStage& stage : all)
        if (!stage.text->empty()) stages.push_back(stage);
    return stages;
}

}  // namespace relevo::export_detail
