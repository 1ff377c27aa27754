// libFuzzer target: arbitrary bytes as a recovery file (core/autosave.h) through Autosave::readRecovery,
// which must refuse with a reason or return a preset that saves and loads again, never crash or hang.
// The first byte's parity picks the document the file must record: odd ('{') "/tmp/relevo-fuzz/doc.json",
// even (e.g. a leading space) unsaved work ("").
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "core/autosave.h"
#include "core/preset.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const std::string folder = [] {
        const auto dir = std::filesystem::temp_directory_path() / ("relevo-fuzz-recovery-" + std::to_string(::getpid()));
        std::filesystem::create_directories(dir);
        return dir.string();
    }();
    const std::string expected = size > 0 && data[0] % 2 ? "/tmp/relevo-fuzz/doc.json" : "";
    const std::string path = folder + "/input.autosave";
    FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) std::abort();
    if (size) std::fwrite(data, 1, size, f);
    std::fclose(f);
    const auto recovery = relevo::Autosave::readRecovery(path, expected);
    if (!recovery) {
        if (recovery.error().message.empty()) std::abort();  // a refusal must say why
    } else {
        if (recovery->documentPath != expected) std::abort();  // never another document's path
        const std::string saved = relevo::serializePreset(recovery->preset);
        if (!relevo::parsePreset(saved, "recovered.json").preset) std::abort();
    }
    std::filesystem::remove(path);
    return 0;
}
