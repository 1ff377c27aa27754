// The benchmark's outputs: the thesis's figures, CSV rows, the Markdown report and SVG bar charts.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include "app/bench/bench.h"

namespace relevo::bench {

namespace {

// Table 1 (GeForce GTX 560, 800×600): tessellation and POM fps for sphere, cylinder, torus.
struct Table1Row {
    const char* map;
    double tess[3];
    double pom[3];
};
constexpr Table1Row kTable1[] = {
    {"tiles", {2327.615, 2117.050, 1916.711}, {1756.981, 1472.409, 1180.841}},
    {"rocks", {2262.092, 2093.285, 1865.839}, {1348.397, 1139.604, 824.037}},
    {"saint", {2336.967, 2054.839, 1826.842}, {1138.093, 838.655, 785.028}},
    {"parametric", {2293.867, 2004.270, 1904.460}, {1046.563, 755.918, 719.364}},
    {"wall", {2219.343, 2042.461, 1854.488}, {961.075, 783.094, 824.610}},
    {"noise", {2148.558, 2025.543, 1880.545}, {894.761, 748.155, 785.809}},
};
// Table 2: fps per instance count, material and surface (sphere, cylinder, torus).
struct Table2Row {
    int instances;
    double lumpy[3], marble[3], ridge[3];
};
constexpr Table2Row kTable2[] = {
    {1, {2370.959, 1798.420, 1827.016}, {1185.179, 711.913, 757.204}, {495.697, 345.395, 317.355}},
    {10, {1977.952, 1506.645, 1494.529}, {882.853, 593.815, 614.571}, {273.843, 243.994, 216.904}},
    {100, {652.108, 511.597, 456.251}, {233.381, 204.167, 193.620}, {43.117, 48.974, 40.789}},
    {1000, {84.057, 66.791, 57.052}, {27.974, 26.947, 24.971}, {4.592, 5.462, 4.491}},
    {10000, {7.451, 7.170, 6.042}, {2.870, 2.813, 2.575}, {0.459, 0.552, 0.454}},
};
const char* const kSurfaceNames[] = {"sphere", "cylinder", "torus"};

int surfaceIndex(const std::string& s) {
    for (int i = 0; i < 3; ++i)
        if (s == kSurfaceNames[i]) return i;
    return -1;
}

std::string fmt(double v, int precision = 3) {
    if (!std::isfinite(v)) return "nan";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", precision, v);
    return buf;
}
// Significant digits, for fps that range from 0.4 to 100000.
std::string fps(double v) {
    if (!std::isfinite(v)) return "nan";
    char buf[64];
    std::snprintf(buf, sizeof buf, v >= 100 ? "%.1f" : v >= 1 ? "%.2f" : "%.3f", v);
    return buf;
}
std::string orDash(const std::optional<double>& v, bool asFps = true) { return v ? (asFps ? fps(*v) : fmt(*v, 2)) : "—"; }

std::string xmlEscape(const std::string& s) {
    std::string out;
    for (char c : s) {
        if (c == '<') out += "&lt;";
        else if (c == '>') out += "&gt;";
        else if (c == '&') out += "&amp;";
        else if (c == '"') out += "&quot;";
        else out += c;
    }
    return out;
}

const CaseResult* find(const std::vector<CaseResult>& results, int table, const std::string& name, const std::string& surface,
                       const std::string& variant, int instances) {
    for (const CaseResult& r : results)
        if (r.table == table && r.name == name && r.surface == surface && r.variant == variant && r.instances == instances) return &r;
    return nullptr;
}

// A grouped bar chart on a log10 axis (the thesis's figures span four decades once N grows).
struct Series {
    std::string name;
    std::string color;
    bool hollow = false;  // the thesis's figures: outlined bars
};
std::string barChart(const std::string& title, const std::string& yLabel, const std::vector<Series>& series,
                     const std::vector<std::pair<std::string, std::vector<std::optional<double>>>>& groups) {
    double lo = 1e300, hi = 0;
    for (const auto& g : groups)
        for (const auto& v : g.second)
            if (v && *v > 0) lo = std::min(lo, *v), hi = std::max(hi, *v);
    if (hi <= 0) lo = 1, hi = 10;
    const double d0 = std::floor(std::log10(lo)), d1 = std::max(std::ceil(std::log10(hi)), d0 + 1);
    const int barW = 12, gap = 14, left = 70, top = 50, plotH = 300;
    const int groupW = static_cast<int>(series.size()) * barW + gap;
    const int width = left + static_cast<int>(groups.size()) * groupW + 20, height = top + plotH + 110;
    auto y = [&](double v) { return top + plotH - (std::log10(v) - d0) / (d1 - d0) * plotH; };
    std::ostringstream s;
    s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height + 20 * series.size()
      << "\" font-family=\"sans-serif\" font-size=\"11\">\n";
    s << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    s << "<text x=\"" << left << "\" y=\"24\" font-size=\"15\">" << xmlEscape(title) << "</text>\n";
    s << "<text transform=\"translate(16," << top + plotH / 2 << ") rotate(-90)\" text-anchor=\"middle\">" << xmlEscape(yLabel)
      << "</text>\n";
    for (double d = d0; d <= d1; d += 1) {
        const double yy = y(std::pow(10.0, d));
        s << "<line x1=\"" << left << "\" x2=\"" << width - 20 << "\" y1=\"" << fmt(yy, 1) << "\" y2=\"" << fmt(yy, 1)
          << "\" stroke=\"#ddd\"/>\n<text x=\"" << left - 6 << "\" y=\"" << fmt(yy + 4, 1) << "\" text-anchor=\"end\">"
          << fps(std::pow(10.0, d)) << "</text>\n";
    }
    for (std::size_t g = 0; g < groups.size(); ++g) {
        const int gx = left + static_cast<int>(g) * groupW + gap / 2;
        for (std::size_t i = 0; i < series.size() && i < groups[g].second.size(); ++i) {
            const auto& v = groups[g].second[i];
            if (!v || *v <= 0) continue;
            const double yy = std::clamp(y(*v), double(top), double(top + plotH));
            s << "<rect x=\"" << gx + static_cast<int>(i) * barW << "\" y=\"" << fmt(yy, 1) << "\" width=\"" << barW - 2
              << "\" height=\"" << fmt(top + plotH - yy, 1) << "\" "
              << (series[i].hollow ? "fill=\"white\" stroke=\"" + series[i].color + "\"" : "fill=\"" + series[i].color + "\"")
              << "><title>" << xmlEscape(groups[g].first + " " + series[i].name + ": " + fps(*v)) << "</title></rect>\n";
        }
        const int cx = gx + static_cast<int>(series.size()) * barW / 2;
        s << "<text transform=\"translate(" << cx << "," << top + plotH + 10 << ") rotate(50)\">" << xmlEscape(groups[g].first)
          << "</text>\n";
    }
    s << "<line x1=\"" << left << "\" x2=\"" << left << "\" y1=\"" << top << "\" y2=\"" << top + plotH << "\" stroke=\"black\"/>\n";
    s << "<line x1=\"" << left << "\" x2=\"" << width - 20 << "\" y1=\"" << top + plotH << "\" y2=\"" << top + plotH
      << "\" stroke=\"black\"/>\n";
    for (std::size_t i = 0; i < series.size(); ++i) {
        const int ly = height + static_cast<int>(i) * 20 - 10;
        s << "<rect x=\"" << left << "\" y=\"" << ly - 10 << "\" width=\"12\" height=\"12\" "
          << (series[i].hollow ? "fill=\"white\" stroke=\"" + series[i].color + "\"" : "fill=\"" + series[i].color + "\"")
          << "/>\n<text x=\"" << left + 18 << "\" y=\"" << ly << "\">" << xmlEscape(series[i].name) << "</text>\n";
    }
    s << "</svg>\n";
    return s.str();
}

std::optional<double> mean(const std::vector<double>& v) {
    if (v.empty()) return std::nullopt;
    double sum = 0;
    for (double x : v) sum += x;
    return sum / double(v.size());
}

}  // namespace

std::optional<double> thesisFps(int table, const std::string& name, const std::string& surface, const std::string& variant,
                                int instances) {
    const int s = surfaceIndex(surface);
    if (s < 0) return std::nullopt;
    if (table == 1) {
        for (const Table1Row& row : kTable1)
            if (name == row.map) return variant == "pom" ? row.pom[s] : row.tess[s];
    } else if (table == 2 && variant == "tess") {
        for (const Table2Row& row : kTable2)
            if (row.instances == instances) {
                if (name == "lumpy") return row.lumpy[s];
                if (name == "marble") return row.marble[s];
                if (name == "ridge") return row.ridge[s];
            }
    }
    return std::nullopt;
}

std::string csvHeader() {
    return "table,name,map_size,surface,variant,tess_level,instances,instance_grid_k,instance_spacing,width,height,frames,"
           "gpu_ms_median,gpu_ms_p5,gpu_ms_p95,fps_median,fps_p5,fps_p95,wall_fps,triangles_per_frame,triangles_per_s,"
           "covered_pixels,fragment_invocations,fragments_per_covered_pixel,rejected_timer_samples,camera_distance,draws_per_frame,thesis_fps,"
           "mode,psnr_db,normal_error_median_deg,normals,normal_error_p95_deg,normal_error_max_deg\n";
}

std::string csvRow(const CaseResult& r, const BenchEnvironment& env) {
    std::ostringstream s;
    const auto perPixel = r.fragmentsPerCoveredPixel();
    s << r.table << ',' << r.name << ',' << r.mapSize << ',' << r.surface << ',' << r.variant << ',' << r.tessLevel << ','
      << r.instances << ',' << instanceGridSide(r.instances) << ',' << fmt(kInstanceSpacing, 1) << ',' << env.width << ','
      << env.height << ',' << r.frames << ',' << fmt(r.gpuMsMedian, 4) << ',' << fmt(r.gpuMsP5, 4) << ',' << fmt(r.gpuMsP95, 4)
      << ',' << fmt(r.fpsMedian(), 3) << ',' << fmt(r.fpsP5(), 3) << ',' << fmt(r.fpsP95(), 3) << ',' << fmt(r.wallFps, 3) << ','
      << r.trianglesPerFrame << ',' << fmt(r.trianglesPerSecond(), 0) << ',' << r.coveredPixels << ','
      << (r.fragmentInvocations ? std::to_string(*r.fragmentInvocations) : "") << ',' << (perPixel ? fmt(*perPixel, 3) : "")
      << ',' << r.rejectedSamples << ',' << fmt(r.cameraDistance, 3) << ',' << r.drawsPerFrame << ',' << (r.thesisFps ? fmt(*r.thesisFps, 3) : "")
      << ',' << r.mode << ',' << (r.psnrDb ? fmt(*r.psnrDb, 2) : "") << ',' << (r.normalErrorMedianDeg ? fmt(*r.normalErrorMedianDeg, 4) : "")
      << ',' << r.normals << ',' << (r.normalErrorP95Deg ? fmt(*r.normalErrorP95Deg, 4) : "") << ','
      << (r.normalErrorMaxDeg ? fmt(*r.normalErrorMaxDeg, 4) : "") << '\n';
    return s.str();
}

namespace {

// The normals table: each material and surface with the thesis's differences and analytic normals.
std::string normalsSection(const std::vector<CaseResult>& results) {
    std::ostringstream s;
    for (const CaseResult& d : results) {
        if (d.table != kNormalsTable || d.normals != "differences") continue;
        const CaseResult* a = nullptr;
        for (const CaseResult& r : results)
            if (r.table == kNormalsTable && r.normals == "analytic" && r.name == d.name && r.surface == d.surface) a = &r;
        if (!a) continue;
        if (s.tellp() == 0)
            s << "### Normals — the thesis's finite differences against analytic normals (level 64, one instance)\n\n"
                 "Error: angle to the CPU's exact normal (double precision) at the uv each pixel shaded, every 4th pixel.\n\n"
                 "| material | surface | differences fps | analytic fps | analytic ÷ differences frame time | differences error median / p95 / max ° | analytic error median / p95 / max ° |\n"
                 "|---|---|---|---|---|---|---|\n";
        auto errors = [](const CaseResult& r) {
            auto degrees = [](const std::optional<double>& v) { return v ? fmt(*v, 4) : std::string("—"); };
            return degrees(r.normalErrorMedianDeg) + " / " + degrees(r.normalErrorP95Deg) + " / " + degrees(r.normalErrorMaxDeg);
        };
        s << "| " << d.name << " | " << d.surface << " | " << fps(d.fpsMedian()) << " | " << fps(a->fpsMedian()) << " | "
          << (d.gpuMsMedian > 0 ? fmt(a->gpuMsMedian / d.gpuMsMedian, 3) : "—") << " | " << errors(d) << " | " << errors(*a) << " |\n";
    }
    if (s.tellp() != 0) s << "\n";
    return s.str();
}

}  // namespace

std::string markdownReport(const std::vector<CaseResult>& results, const BenchEnvironment& env) {
    std::ostringstream s;
    s << "## Results: " << env.renderer << "\n\n";
    s << "- GL_VENDOR: " << env.vendor << "\n- GL_RENDERER: " << env.renderer << "\n- GL_VERSION: " << env.version
      << "\n- EGL platform: " << env.platform << "\n- Date: " << env.date << "\n- Command: `" << env.commandLine << "`\n";
    s << "- " << env.width << "×" << env.height << ", up to " << env.warmupFrames << " warm-up frames, up to " << env.frames
      << " timed frames per case (fewer only where --case-seconds cut a slow case short; the CSV's frames column"
         " says how many); fps = 1000 / median GL_TIME_ELAPSED ms per frame (p5–p95 fps in the CSV); wall fps over the timed frames.\n";
    s << "- Pipeline statistics (fragment invocations): " << (env.statistics ? "available" : "not available") << "\n";
    s << "- Thesis: GeForce GTX 560, 800×600 (docs/THESIS.md, \"Results\"). Thesis fps are wall-clock frame rates of a windowed demo; ours are GPU times.\n\n";

    std::vector<std::string> maps, materials;
    std::vector<int> counts;
    for (const CaseResult& r : results) {
        auto& list = r.table == 1 ? maps : materials;
        if (std::find(list.begin(), list.end(), r.name) == list.end()) list.push_back(r.name);
        if (r.table == 2 && std::find(counts.begin(), counts.end(), r.instances) == counts.end()) counts.push_back(r.instances);
    }
    if (!maps.empty()) {
        s << "### Table 1 — baked maps: tessellation (level 64) vs POM (level 16, soft shadows off)\n\n";
        s << "| map (size) | surface | tess fps | thesis tess | POM fps | thesis POM | tess/POM | thesis tess/POM | tess ms p5–p95 | POM ms p5–p95 | tess tris/frame | POM tris/frame | tess frag/px | POM frag/px |\n";
        s << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
        std::vector<double> ratios;
        for (const std::string& m : maps)
            for (const char* surface : kSurfaceNames) {
                const CaseResult* t = find(results, 1, m, surface, "tess", 1);
                const CaseResult* p = find(results, 1, m, surface, "pom", 1);
                if (!t || !p) continue;
                const double ratio = p->fpsMedian() > 0 ? t->fpsMedian() / p->fpsMedian() : 0.0;
                ratios.push_back(ratio);
                std::optional<double> thesisRatio;
                if (t->thesisFps && p->thesisFps) thesisRatio = *t->thesisFps / *p->thesisFps;
                s << "| " << m << " " << t->mapSize << "² | " << surface << " | " << fps(t->fpsMedian()) << " | " << orDash(t->thesisFps)
                  << " | " << fps(p->fpsMedian()) << " | " << orDash(p->thesisFps) << " | " << fmt(ratio, 2) << " | "
                  << orDash(thesisRatio, false) << " | " << fmt(t->gpuMsP5, 3) << "–" << fmt(t->gpuMsP95, 3) << " | "
                  << fmt(p->gpuMsP5, 3) << "–" << fmt(p->gpuMsP95, 3) << " | " << t->trianglesPerFrame << " | "
                  << p->trianglesPerFrame << " | " << orDash(t->fragmentsPerCoveredPixel(), false) << " | "
                  << orDash(p->fragmentsPerCoveredPixel(), false) << " |\n";
            }
        if (auto m = mean(ratios)) s << "\nMean tess/POM: " << fmt(*m, 2) << " (thesis ≈ 2.2).\n";
        s << "\n";
    }
    if (!materials.empty()) {
        int maxDraws = 1;
        for (const CaseResult& r : results)
            if (r.table == 2) maxDraws = std::max(maxDraws, r.drawsPerFrame);
        s << "### Table 2 — procedural (level 64, finite-difference normals), N instances "
          << (maxDraws > 1 ? "split into draws (the CSV's draws_per_frame)" : "in one instanced draw") << "\n\n";
        s << "Instance layout: instance i of N at cell (i mod k, i div k) of a k×k grid, k = ⌈√N⌉, in the world xy-plane, centred on "
             "the origin, "
          << fmt(kInstanceSpacing, 1) << " units apart; the orbit camera (azimuth 30°, elevation 25°, fov 40°) frames the grid's bounding sphere.\n\n";
        s << "| N | surface |";
        for (const std::string& m : materials) s << " " << m << " fps | thesis " << m << " |";
        s << " tris/frame | ";
        for (const std::string& m : materials) s << m << " frag/px | ";
        s << "\n|---|---|";
        for (std::size_t i = 0; i < materials.size() * 3 + 1; ++i) s << "---|";
        s << "\n";
        for (int n : counts)
            for (const char* surface : kSurfaceNames) {
                bool any = false;
                std::ostringstream row;
                std::uint64_t tris = 0;
                row << "| " << n << " | " << surface << " |";
                for (const std::string& m : materials) {
                    const CaseResult* r = find(results, 2, m, surface, "tess", n);
                    any = any || r;
                    if (r) tris = r->trianglesPerFrame;
                    row << " " << (r ? fps(r->fpsMedian()) : "—") << " | " << orDash(r ? r->thesisFps : std::nullopt) << " |";
                }
                row << " " << tris << " | ";
                for (const std::string& m : materials) {
                    const CaseResult* r = find(results, 2, m, surface, "tess", n);
                    row << orDash(r ? r->fragmentsPerCoveredPixel() : std::nullopt, false) << " | ";
                }
                if (any) s << row.str() << "\n";
            }
        s << "\n";
    }
    s << normalsSection(results);
    return s.str();
}

// Figures 18 and 19 show the same four series per group.
const std::vector<Series> kTable1Series = {{"tessellation (ours)", "#1f77b4"},
                                              {"POM (ours)", "#d62728"},
                                              {"tessellation (thesis, GTX 560)", "#1f77b4", true},
                                              {"POM (thesis, GTX 560)", "#d62728", true}};

std::string svgFigure18(const std::vector<CaseResult>& results) {
    std::vector<std::pair<std::string, std::vector<std::optional<double>>>> groups;
    for (const Table1Row& row : kTable1)
        for (const char* surface : kSurfaceNames) {
            const CaseResult* t = find(results, 1, row.map, surface, "tess", 1);
            const CaseResult* p = find(results, 1, row.map, surface, "pom", 1);
            if (!t && !p) continue;
            groups.push_back({std::string(row.map) + " " + surface,
                              {t ? std::optional(t->fpsMedian()) : std::nullopt, p ? std::optional(p->fpsMedian()) : std::nullopt,
                               thesisFps(1, row.map, surface, "tess", 1), thesisFps(1, row.map, surface, "pom", 1)}});
        }
    if (groups.empty()) return {};
    return barChart("Figure 18: tessellation (level 64) vs POM (level 16) per map and surface", "frames per second (log)",
                    kTable1Series,
                    groups);
}

std::string svgFigure19(const std::vector<CaseResult>& results) {
    std::vector<std::pair<std::string, std::vector<std::optional<double>>>> groups;
    for (const Table1Row& row : kTable1) {
        std::vector<double> t, p, tt, tp;
        int size = 0;
        for (const char* surface : kSurfaceNames) {
            if (const CaseResult* r = find(results, 1, row.map, surface, "tess", 1)) t.push_back(r->fpsMedian()), size = r->mapSize;
            if (const CaseResult* r = find(results, 1, row.map, surface, "pom", 1)) p.push_back(r->fpsMedian());
            tt.push_back(*thesisFps(1, row.map, surface, "tess", 1));
            tp.push_back(*thesisFps(1, row.map, surface, "pom", 1));
        }
        if (t.empty() && p.empty()) continue;
        groups.push_back({std::string(row.map) + " " + std::to_string(size) + "²", {mean(t), mean(p), mean(tt), mean(tp)}});
    }
    if (groups.empty()) return {};
    return barChart("Figure 19: mean fps over the three surfaces per height-map resolution", "frames per second (log)",
                    kTable1Series,
                    groups);
}

std::string svgFigure20(const std::vector<CaseResult>& results) {
    std::vector<std::pair<std::string, std::vector<std::optional<double>>>> groups;
    const char* materials[] = {"lumpy", "marble", "ridge"};
    for (const Table2Row& row : kTable2) {
        std::vector<std::optional<double>> values;
        bool any = false;
        for (bool thesis : {false, true})
            for (const char* m : materials) {
                std::vector<double> v;
                for (const char* surface : kSurfaceNames) {
                    const CaseResult* r = find(results, 2, m, surface, "tess", row.instances);
                    if (thesis) v.push_back(*thesisFps(2, m, surface, "tess", row.instances));
                    else if (r) v.push_back(r->fpsMedian()), any = true;
                }
                values.push_back(mean(v));
            }
        if (any) groups.push_back({"N = " + std::to_string(row.instances), values});
    }
    if (groups.empty()) return {};
    return barChart("Figure 20: mean fps over the three surfaces per procedural effect and instance count", "frames per second (log)",
                    {{"lumpy (ours)", "#2ca02c"}, {"marble (ours)", "#9467bd"}, {"ridge (ours)", "#8c564b"},
                     {"lumpy (thesis)", "#2ca02c", true}, {"marble (thesis)", "#9467bd", true}, {"ridge (thesis)", "#8c564b", true}},
                    groups);
}

Result<std::vector<CaseResult>> parseResultsCsv(const std::string& text, std::array<int, 2>& size) {
    const auto broken = [](std::string why) { return Diagnostic::error(ErrorCode::Schema, std::move(why)); };
    size = {0, 0};
    std::istringstream in(text);
    std::string line;
    auto split = [](const std::string& l) {
        std::vector<std::string> cells;
        std::string c;
        std::istringstream s(l);
        while (std::getline(s, c, ',')) cells.push_back(c);
        if (!l.empty() && l.back() == ',') cells.emplace_back();
        return cells;
    };
    if (!std::getline(in, line)) {
        return broken("empty file");
    }
    const std::vector<std::string> header = split(line);
    std::map<std::string, std::size_t> column;
    for (std::size_t i = 0; i < header.size(); ++i) column[header[i]] = i;
    for (const std::string& name : split(csvHeader().substr(0, csvHeader().size() - 1)))
        // Older runs lack these: one draw, the thesis's mode, no fidelity measures.
        if (!column.count(name) && name != "draws_per_frame" && name != "mode" && name != "psnr_db" && name != "normal_error_median_deg" &&
            name != "normals" && name != "normal_error_p95_deg" && name != "normal_error_max_deg") {
            return broken("line 1: no column " + name + " (not a relevo bench results.csv)");
        }
    std::vector<CaseResult> results;
    for (int number = 2; std::getline(in, line); ++number) {
        if (line.empty()) continue;
        const std::vector<std::string> cells = split(line);
        std::string bad;
        auto cell = [&](const char* name) -> std::string {
            const auto it = column.find(name);
            if (it == column.end()) return std::string();
            const std::size_t i = it->second;
            return i < cells.size() ? cells[i] : std::string();
        };
        auto number64 = [&](const char* name, bool optional) -> std::optional<double> {
            const std::string t = cell(name);
            if (t.empty() && optional) return std::nullopt;
            char* end = nullptr;
            const double v = std::strtod(t.c_str(), &end);
            if (t.empty() || *end != '\0' || !std::isfinite(v) || v < 0) {
                if (bad.empty()) bad = name;
                return 0.0;
            }
            return v;
        };
        auto count = [&](const char* name) { return static_cast<int>(*number64(name, false)); };
        CaseResult r;
        r.table = count("table");
        r.name = cell("name");
        r.mapSize = count("map_size");
        r.surface = cell("surface");
        r.variant = cell("variant");
        r.tessLevel = count("tess_level");
        r.instances = count("instances");
        r.drawsPerFrame = column.count("draws_per_frame") ? count("draws_per_frame") : 1;
        r.frames = count("frames");
        r.rejectedSamples = count("rejected_timer_samples");
        r.gpuMsMedian = *number64("gpu_ms_median", false);
        r.gpuMsP5 = *number64("gpu_ms_p5", false);
        r.gpuMsP95 = *number64("gpu_ms_p95", false);
        r.wallFps = *number64("wall_fps", false);
        r.trianglesPerFrame = static_cast<std::uint64_t>(*number64("triangles_per_frame", false));
        if (auto f = number64("fragment_invocations", true)) r.fragmentInvocations = static_cast<std::uint64_t>(*f);
        r.coveredPixels = static_cast<std::uint64_t>(*number64("covered_pixels", false));
        r.cameraDistance = *number64("camera_distance", false);
        r.thesisFps = thesisFps(r.table, r.name, r.surface, r.variant, r.instances);
        if (column.count("mode") && !cell("mode").empty()) r.mode = cell("mode");  // older runs: the thesis's mode
        r.psnrDb = number64("psnr_db", true);
        r.normalErrorMedianDeg = number64("normal_error_median_deg", true);
        if (!cell("normals").empty()) r.normals = cell("normals");
        r.normalErrorP95Deg = number64("normal_error_p95_deg", true);
        r.normalErrorMaxDeg = number64("normal_error_max_deg", true);
        const std::array<int, 2> rowSize{count("width"), count("height")};
        if (results.empty()) size = rowSize;
        else if (rowSize != size && bad.empty()) bad = "width/height (all rows must share one frame size)";
        if (cells.size() != header.size()) bad = std::to_string(cells.size()) + " cells for " + std::to_string(header.size()) + " columns";
        if (!bad.empty() || r.name.empty() || r.surface.empty() || r.variant.empty()) {
            return broken("line " + std::to_string(number) + ": bad " + (bad.empty() ? std::string("name, surface or variant") : bad));
        }
        results.push_back(r);
    }
    return results;
}

std::vector<CaseResult> mergeResults(const std::vector<std::vector<CaseResult>>& runs) {
    std::vector<CaseResult> merged;
    for (const auto& run : runs)
        for (const CaseResult& r : run) {
            auto same = std::find_if(merged.begin(), merged.end(), [&](const CaseResult& m) {
                return m.table == r.table && m.name == r.name && m.mapSize == r.mapSize && m.surface == r.surface &&
                       m.variant == r.variant && m.instances == r.instances && m.mode == r.mode;
            });
            if (same != merged.end()) *same = r;
            else merged.push_back(r);
        }
    return merged;
}

}  // namespace relevo::bench
