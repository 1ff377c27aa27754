// relevo eval PRESET --at x,y,z [--uv u,v] | --points FILE [--gradient]: displacement from the CPU reference
// evaluator; with --gradient also its partial derivatives (forward mode, Evaluator::evaluateJet).
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "app/cli/gpu_session.h"
#include "app/cli/preset_io.h"
#include "core/atomic_file.h"
#include "core/eval.h"
#include "core/limits.h"

namespace relevo::cli {
namespace {

void printValue(double v) { std::printf("%.17g\n", v); }

// One line: h dh/dx dh/dy dh/dz [dh/du dh/dv], the partials with the other inputs held fixed.
void printJet(const MaterialJet& jet) {
    std::printf("%.17g", jet.displacement);
    for (double d : jet.derivatives) std::printf(" %.17g", d);
    std::printf("\n");
}

// The displacement's partial derivatives by x, y, z, u and v on the GPU (its jets along
// partialTangents, two tangents a pass).
std::optional<std::vector<MaterialJet>> gpuPartials(MaterialRenderer& renderer, const std::vector<SurfacePoint>& points,
                                                    Diagnostics& diagnostics) {
    const std::vector<SurfaceTangent> partial = partialTangents(true);
    std::vector<MaterialJet> jets(points.size());
    for (std::size_t first = 0; first < partial.size(); first += 2) {
        const std::array<SurfaceTangent, 2> pair{partial[first], first + 1 < partial.size() ? partial[first + 1] : SurfaceTangent{}};
        auto pass = renderer.evaluateJets(points, pair, std::nullopt, diagnostics);
        if (!pass) return std::nullopt;
        for (std::size_t i = 0; i < points.size(); ++i) {
            jets[i].displacement = (*pass)[i].value[0];
            for (std::size_t k = 0; k < 2 && first + k < partial.size(); ++k) jets[i].derivatives.push_back((*pass)[i].derivatives[k][0]);
        }
    }
    return jets;
}

// A point to evaluate and whether its uv was given (then the uv partials are printed too).
struct EvalPoint {
    SurfacePoint point;
    bool hasUv = false;
};

// The normal an evaluation point gets: the one given, else the direction of the position (exact on
// the sphere, which is where most presets are authored), else +z.
std::array<double, 3> normalFor(const std::array<double, 3>& p, const std::optional<std::vector<double>>& given) {
    if (given) return {(*given)[0], (*given)[1], (*given)[2]};
    const double len = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    if (len == 0) return {0, 0, 1};
    return {p[0] / len, p[1] / len, p[2] / len};
}

// One line's numbers (text after '#' ignored), or nothing when a field is not a finite number.
std::optional<std::vector<double>> lineNumbers(std::string_view line) {
    if (auto hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    std::vector<double> v;
    const auto space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; };
    for (std::size_t i = 0; i < line.size();) {
        if (space(line[i])) {
            ++i;
            continue;
        }
        std::size_t j = i;
        while (j < line.size() && !space(line[j])) ++j;
        double x = 0;
        const char* first = line.data() + i;
        const char* last = line.data() + j;
        if (*first == '+') ++first;  // strtod's syntax, which from_chars lacks
        const auto [end, ec] = std::from_chars(first, last, x);
        if (ec != std::errc() || end != last || !std::isfinite(x)) return std::nullopt;
        v.push_back(x);
        i = j;
    }
    return v;
}

// The points file: at most limits::kPointsFileBytes, at most limits::kEvalPoints points (checked as
// they are read, so memory stays proportional to the limit, not to the file).
bool readPoints(const std::string& path, std::vector<EvalPoint>& points) {
    const Result<std::string> text = readFile(path, limits::kPointsFileBytes);
    if (!text) {
        std::cerr << locatedMessage(text.error()) << "\n";
        return false;
    }
    const std::string_view all(*text);
    int number = 0;
    for (std::size_t begin = 0; begin < all.size();) {
        const std::size_t newline = std::min(all.find('\n', begin), all.size());
        const std::string_view line = all.substr(begin, newline - begin);
        begin = newline + 1;
        ++number;
        const auto v = lineNumbers(line);
        if (v && v->empty()) continue;
        if (!v || (v->size() != 3 && v->size() != 5)) {
            std::cerr << path << ":" << number << ": error: expected 'x y z' or 'x y z u v' (finite numbers)\n";
            return false;
        }
        if (points.size() == limits::kEvalPoints) {
            std::cerr << path << ":" << number << ": error: more than " << limits::kEvalPoints << " points (the limit)\n";
            return false;
        }
        EvalPoint p;
        p.point.position = {(*v)[0], (*v)[1], (*v)[2]};
        p.hasUv = v->size() == 5;
        if (p.hasUv) p.point.uv = {(*v)[3], (*v)[4]};
        p.point.normal = normalFor(p.point.position, std::nullopt);
        points.push_back(p);
    }
    return true;
}

}  // namespace

int runEval(const std::vector<std::string>& argv) {
    Args args(argv, {"--at", "--uv", "--normal", "--points", kPathFlag}, {"--gpu", "--gradient"});
    const std::string path = args.positional(0, "PRESET");
    args.expectPositionals(1);
    const auto at = args.numbers("--at", 3);
    const auto uv = args.numbers("--uv", 2);
    const auto normal = args.numbers("--normal", 3);
    const auto pointsFile = args.value("--points");
    if (at.has_value() == pointsFile.has_value()) throw UsageError{"give exactly one of --at x,y,z and --points FILE"};
    const bool gradient = args.has("--gradient");

    auto preset = loadValidPreset(path);
    if (!preset) return kBadInput;

    std::vector<EvalPoint> points;
    if (at) {
        EvalPoint p;
        p.point.position = {(*at)[0], (*at)[1], (*at)[2]};
        p.hasUv = uv.has_value();
        if (uv) p.point.uv = {(*uv)[0], (*uv)[1]};
        p.point.normal = normalFor(p.point.position, normal);
        points.push_back(p);
    } else if (!readPoints(*pointsFile, points)) {
        return kBadInput;
    }
    if (args.has("--gpu")) {
        auto session = GpuSession::open(*preset, path, evaluationPathFrom(args));
        if (!session) return kBadInput;
        Diagnostics diagnostics;
        std::vector<SurfacePoint> surfacePoints;
        for (const EvalPoint& p : points) surfacePoints.push_back(p.point);
        if (gradient) {
            auto jets = gpuPartials(*session->renderer, surfacePoints, diagnostics);
            if (!jets) {
                printDiagnostics(diagnostics, path);
                return kBadInput;
            }
            for (std::size_t i = 0; i < points.size(); ++i) {
                if (!points[i].hasUv) (*jets)[i].derivatives.resize(3);
                printJet((*jets)[i]);
            }
            return kOk;
        }
        auto values = session->renderer->evaluate(surfacePoints, std::nullopt, diagnostics);
        if (!values) {
            printDiagnostics(diagnostics, path);
            return kBadInput;
        }
        for (const auto& v : *values) printValue(v[0]);
        return kOk;
    }
    auto evaluator = makeEvaluator(*preset, path);
    if (!evaluator) return kBadInput;
    for (const EvalPoint& p : points) {
        if (gradient)
            printJet(evaluator->evaluateJet(p.point, partialTangents(p.hasUv)));
        else
            printValue(evaluator->evaluate(p.point).displacement);
    }
    return kOk;
}

}  // namespace relevo::cli
