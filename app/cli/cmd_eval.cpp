// relevo eval PRESET --at x,y,z [--uv u,v] | --points FILE: displacement from the CPU reference evaluator.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "app/cli/gpu_session.h"
#include "app/cli/preset_io.h"
#include "core/atomic_file.h"

namespace relevo::cli {
namespace {

void printValue(double v) { std::printf("%.17g\n", v); }

// The normal an evaluation point gets: the one given, else the direction of the position (exact on
// the sphere, which is where most presets are authored), else +z.
std::array<double, 3> normalFor(const std::array<double, 3>& p, const std::optional<std::vector<double>>& given) {
    if (given) return {(*given)[0], (*given)[1], (*given)[2]};
    const double len = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    if (len == 0) return {0, 0, 1};
    return {p[0] / len, p[1] / len, p[2] / len};
}

bool readPoints(const std::string& path, std::vector<SurfacePoint>& points) {
    std::string text, error;
    if (!readFile(path, text, error, 256u << 20)) {
        std::cerr << error << "\n";
        return false;
    }
    std::istringstream lines(text);
    std::string line;
    int number = 0;
    while (std::getline(lines, line)) {
        ++number;
        if (auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
        std::istringstream fields(line);
        std::vector<double> v;
        std::string field;
        bool ok = true;
        while (fields >> field) {
            char* end = nullptr;
            const double x = std::strtod(field.c_str(), &end);
            ok = ok && *end == '\0' && std::isfinite(x);
            v.push_back(x);
        }
        if (v.empty() && ok) continue;
        if (!ok || (v.size() != 3 && v.size() != 5)) {
            std::cerr << path << ":" << number << ": error: expected 'x y z' or 'x y z u v' (finite numbers)\n";
            return false;
        }
        SurfacePoint p;
        p.position = {v[0], v[1], v[2]};
        if (v.size() == 5) p.uv = {v[3], v[4]};
        p.normal = normalFor(p.position, std::nullopt);
        points.push_back(p);
    }
    return true;
}

}  // namespace

int runEval(const std::vector<std::string>& argv) {
    Args args(argv, {"--at", "--uv", "--normal", "--points"}, {"--gpu"});
    const std::string path = args.positional(0, "PRESET");
    args.expectPositionals(1);
    const auto at = args.numbers("--at", 3);
    const auto uv = args.numbers("--uv", 2);
    const auto normal = args.numbers("--normal", 3);
    const auto pointsFile = args.value("--points");
    if (at.has_value() == pointsFile.has_value()) throw UsageError{"give exactly one of --at x,y,z and --points FILE"};

    auto preset = loadValidPreset(path);
    if (!preset) return kBadInput;

    std::vector<SurfacePoint> points;
    if (at) {
        SurfacePoint p;
        p.position = {(*at)[0], (*at)[1], (*at)[2]};
        if (uv) p.uv = {(*uv)[0], (*uv)[1]};
        p.normal = normalFor(p.position, normal);
        points.push_back(p);
    } else if (!readPoints(*pointsFile, points)) {
        return kBadInput;
    }
    if (args.has("--gpu")) {
        auto session = GpuSession::open(*preset, path);
        if (!session) return kBadInput;
        Diagnostics diagnostics;
        auto values = session->renderer->evaluate(points, std::nullopt, diagnostics);
        if (!values) {
            printDiagnostics(diagnostics, path);
            return kBadInput;
        }
        for (const auto& v : *values) printValue(v[0]);
        return kOk;
    }
    auto evaluator = makeEvaluator(*preset, path);
    if (!evaluator) return kBadInput;
    for (const SurfacePoint& p : points) printValue(evaluator->evaluate(p).displacement);
    return kOk;
}

}  // namespace relevo::cli
