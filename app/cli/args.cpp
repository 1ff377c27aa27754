// Argument parsing with usage errors that name the offending flag.
#include "app/cli/args.h"

#include <charconv>
#include <cmath>
#include <cstdlib>

namespace relevo::cli {

Args::Args(const std::vector<std::string>& argv, const std::set<std::string>& valueFlags,
           const std::set<std::string>& switches) {
    for (std::size_t i = 0; i < argv.size(); ++i) {
        const std::string& a = argv[i];
        if (a.size() < 2 || a[0] != '-' || a == "-") {
            positionals_.push_back(a);
            continue;
        }
        std::string flag = a, value;
        bool inlineValue = false;
        if (auto eq = a.find('='); eq != std::string::npos) {
            flag = a.substr(0, eq);
            value = a.substr(eq + 1);
            inlineValue = true;
        }
        if (switches.count(flag)) {
            if (inlineValue) throw UsageError{flag + " takes no value"};
            switches_.insert(flag);
        } else if (valueFlags.count(flag)) {
            if (!inlineValue) {
                if (i + 1 >= argv.size()) throw UsageError{flag + " needs a value"};
                value = argv[++i];
            }
            values_[flag] = value;
        } else {
            throw UsageError{"unknown option " + flag};
        }
    }
}

std::string Args::positional(std::size_t i, const char* what) const {
    if (i >= positionals_.size()) throw UsageError{std::string("missing ") + what};
    return positionals_[i];
}

void Args::expectPositionals(std::size_t count) const {
    if (positionals_.size() > count) throw UsageError{"unexpected argument '" + positionals_[count] + "'"};
}

bool Args::has(const std::string& flag) const { return switches_.count(flag) || values_.count(flag); }

std::optional<std::string> Args::value(const std::string& flag) const {
    auto it = values_.find(flag);
    if (it == values_.end()) return std::nullopt;
    return it->second;
}

std::optional<int> Args::integer(const std::string& flag, int min, int max) const {
    auto text = value(flag);
    if (!text) return std::nullopt;
    int v = 0;
    auto [end, ec] = std::from_chars(text->data(), text->data() + text->size(), v);
    if (ec != std::errc() || end != text->data() + text->size() || v < min || v > max)
        throw UsageError{flag + " expects an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "], got '" + *text + "'"};
    return v;
}

std::optional<double> Args::number(const std::string& flag) const {
    auto list = numbers(flag, 1);
    if (!list) return std::nullopt;
    return (*list)[0];
}

std::optional<std::vector<double>> Args::numbers(const std::string& flag, std::size_t count) const {
    auto text = value(flag);
    if (!text) return std::nullopt;
    std::vector<double> out;
    if (!parseNumberList(*text, count, out))
        throw UsageError{flag + " expects " + std::to_string(count) + " comma-separated number" + (count > 1 ? "s" : "") +
                         ", got '" + *text + "'"};
    return out;
}

std::optional<std::array<int, 2>> Args::size(const std::string& flag, int min, int max) const {
    auto text = value(flag);
    if (!text) return std::nullopt;
    const auto x = text->find('x');
    int w = 0, h = 0;
    bool ok = x != std::string::npos;
    if (ok) {
        auto r1 = std::from_chars(text->data(), text->data() + x, w);
        auto r2 = std::from_chars(text->data() + x + 1, text->data() + text->size(), h);
        ok = r1.ec == std::errc() && r1.ptr == text->data() + x && r2.ec == std::errc() &&
             r2.ptr == text->data() + text->size() && w >= min && w <= max && h >= min && h <= max;
    }
    if (!ok)
        throw UsageError{flag + " expects WxH with each side in [" + std::to_string(min) + ", " + std::to_string(max) + "], got '" + *text + "'"};
    return std::array<int, 2>{w, h};
}

std::string Args::choice(const std::string& flag, const std::vector<std::string>& choices, const std::string& fallback) const {
    auto text = value(flag);
    if (!text) return fallback;
    for (const auto& c : choices)
        if (c == *text) return c;
    std::string list;
    for (const auto& c : choices) list += (list.empty() ? "" : "|") + c;
    throw UsageError{flag + " expects " + list + ", got '" + *text + "'"};
}

bool parseNumberList(const std::string& text, std::size_t count, std::vector<double>& out) {
    out.clear();
    std::size_t start = 0;
    while (start <= text.size()) {
        std::size_t end = text.find(',', start);
        if (end == std::string::npos) end = text.size();
        const std::string item = text.substr(start, end - start);
        char* stop = nullptr;
        const double v = std::strtod(item.c_str(), &stop);
        if (item.empty() || *stop != '\0' || !std::isfinite(v)) return false;
        out.push_back(v);
        start = end + 1;
        if (end == text.size()) break;
    }
    return out.size() == count;
}

}  // namespace relevo::cli
