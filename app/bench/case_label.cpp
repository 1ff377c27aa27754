// Case labels ("table 2 ridge sphere tess level 64 x10000") and --match's selection by their words.
#include <algorithm>
#include <sstream>

#include "app/bench/bench.h"

namespace relevo::bench {
namespace {

std::vector<std::string> words(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string w; in >> w;) out.push_back(w);
    return out;
}

}  // namespace

std::string caseLabel(const CaseResult& r) {
    std::ostringstream s;
    if (r.table == kAdaptiveTable) s << "table adaptive " << r.name << " " << r.surface << " " << r.variant << " " << r.mode << " x" << r.instances;
    else if (r.table == kNormalsTable) s << "table normals " << r.name << " " << r.surface << " " << r.variant << " " << r.normals << " x" << r.instances;
    else s << "table " << r.table << " " << r.name << " " << r.surface << " " << r.variant << " level " << r.tessLevel << " x" << r.instances;
    return s.str();
}

bool caseMatches(const std::string& label, const std::string& match) {
    const std::vector<std::string> have = words(label);
    for (const std::string& w : words(match))
        if (std::find(have.begin(), have.end(), w) == have.end()) return false;
    return true;
}

}  // namespace relevo::bench
