// The diagnostics log's event messages (saves, refused links, script steps), newest last.
#pragma once
#include <string>
#include <vector>

namespace relevo::editor {

struct LogEntry {
    bool error = false;
    std::string text;
};

class EditorLog {
public:
    void info(std::string text) { add(false, std::move(text)); }
    void error(std::string text) { add(true, std::move(text)); }
    const std::vector<LogEntry>& entries() const { return entries_; }
    void clear() { entries_.clear(); }

private:
    void add(bool error, std::string text) {
        if (entries_.size() >= 500) entries_.erase(entries_.begin());
        entries_.push_back({error, std::move(text)});
    }
    std::vector<LogEntry> entries_;
};

}  // namespace relevo::editor
