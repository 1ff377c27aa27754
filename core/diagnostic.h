// Diagnostics: errors and warnings with a location (file, JSON pointer, node id, line) — errors are
// values at every boundary, never exceptions that escape or aborts.
#pragma once
#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

namespace relevo {

enum class Severity { Warning, Error };

// What kind of problem a diagnostic is: what code (callers, tests, the editor) tells problems apart
// by. The message says the rest for people and is never matched. Warnings have codes too.
enum class ErrorCode {
    // Files
    FileMissing,      // a file to read does not exist
    FileIo,           // a file or folder could not be opened, read, written, renamed or created
    FileTooLarge,     // a file is larger than the limit for what it holds
    NotRegularFile,   // a path to read is a folder, FIFO, device, symbolic link or another user's file
    WriteRefused,     // a write target is kept: a link, FIFO, device, folder or read-only file, a folder that is not an earlier export
    // Preset text and other files' contents
    Syntax,           // not UTF-8, not JSON, or bytes after the JSON document
    Schema,           // JSON (or a recovery or cache file) that is not what it should hold: a wrong type, missing or unknown key, duplicate key or node id, another format or version
    Limit,            // a count or size over its limit: nodes, links, JSON depth, a string's length, the interpreter's registers or instructions
    // Nodes and parameters
    UnknownNodeType,  // a node type the library does not have
    UnknownParam,     // a parameter (or setting) its node type (or the settings table) does not have
    ParamRange,       // a parameter or setting value outside what its definition allows: range, choices, finiteness, control characters
    ParamRule,        // a rule between parameters of one node (remap's inMin ≠ inMax) or between settings (pomMinSamples ≤ pomMaxSamples)
    // The graph
    Link,             // a link from or to a node or pin that does not exist, or a second link into one input
    MissingInput,     // a required input with no link
    TypeMismatch,     // a link between pin types that do not convert
    Cycle,            // a node depends on itself
    Output,           // no material output node, or more than one
    GraphCost,        // the graph is too costly to draw (nodes or noise evaluations per sample)
    Precision,        // (warning) the GPU's float32 will not follow the CPU's double: lost resolution, a division by zero, an overflow
    Edit,             // an edit that does not apply to the graph as it is: a node or link it names is not there, nothing to delete or paste, already linked
    // Drawing
    Image,            // an image file that cannot be used: missing, refused format, corrupt, over a limit or budget, refused by the GPU
    Mesh,             // a mesh file (OBJ, glTF) that cannot be used: malformed, non-finite values, indices out of range, no uvs, an unsupported primitive or extension
    Shader,           // GLSL that did not compile or link (the driver's log, mapped to nodes and files through #line)
    Gpu,              // the GPU or its context refused: no context, a render target, too many textures or uniforms for its limits
    NonFinite,        // a bake gave NaN or infinite heights (an error when none is finite, a warning when repaired)
    Internal,         // what should not happen: a missing built-in shader, an unexpanded template, a command that cannot run
    // (Internal stays last: tests go through every code up to it.)
};

// "TypeMismatch": the enumerator's name, for test output and logs.
std::string_view errorCodeName(ErrorCode code);
std::ostream& operator<<(std::ostream& out, ErrorCode code);

// Whether validate() reports this code: a problem of the graph itself (the preset loader reports
// some of them too), not one of drawing it (Image, Shader, Gpu, NonFinite) or of files.
bool isGraphProblem(ErrorCode code);

struct Diagnostic {
    Severity severity = Severity::Error;
    ErrorCode code = ErrorCode::Internal;
    std::string message;
    std::string file;     // empty when not from a file
    std::string pointer;  // JSON pointer into the preset, e.g. /nodes/3/params/octaves
    int nodeId = -1;      // the node it concerns, or -1
    int line = 0;         // 1-based line in file or generated source, or 0
    int column = 0;

    // How diagnostics are made: a severity, a code and the message, then where, e.g.
    //   Diagnostic::error(ErrorCode::Cycle, "cycle through nodes 2 → 2").at("/nodes/1", 2)
    static Diagnostic error(ErrorCode code, std::string message);
    static Diagnostic warning(ErrorCode code, std::string message);
    Diagnostic at(std::string jsonPointer, int node = -1) &&;  // pointer and node (-1: none)
    Diagnostic onNode(int node) &&;
    Diagnostic inFile(std::string fileName) &&;
    Diagnostic atLine(int lineNumber, int columnNumber = 0) &&;
};

using Diagnostics = std::vector<Diagnostic>;

// "file:/pointer: error: message (node 3)" — the one format every command prints. The file name,
// pointer and message are passed through escapeControlCharacters, so text that came from a file (an
// unknown key, a node type, a file name) cannot add lines or terminal escape sequences to the output.
std::string formatDiagnostic(const Diagnostic& d);

// "file:line:column:/pointer: message": formatDiagnostic without the severity and the node, for a
// diagnostic quoted in a longer message or a log line ("cannot use image …: " + locatedMessage(d)).
std::string locatedMessage(const Diagnostic& d);

// For the editor, which names nodes as the canvas does: a node's diagnostic as "<nodeLabel>[ <rest of
// the pointer>]: error: message" ("/nodes/8/params/octaves" of node 9 → "Fbm #9 params/octaves: …"),
// without the array index a user never sees; any other diagnostic as formatDiagnostic gives it.
std::string formatNodeDiagnostic(const Diagnostic& d, const std::string& nodeLabel);

// Text made safe to print on one line of a terminal: C0 controls and DEL become \n, \r, \t or \xNN
// (ESC is \x1b), C1 controls (U+0080–U+009F, e.g. the 8-bit CSI U+009B) become \uNNNN, and bytes that
// are not UTF-8 become \xNN. Everything else, other UTF-8 included, is kept; a backslash is kept as it
// is, so the result is for reading, not for parsing back.
std::string escapeControlCharacters(std::string_view text);

bool hasErrors(const Diagnostics& diagnostics);

// A number as messages write it: integers plainly (1000000), others with %g (0.04, 1e+07).
std::string formatNumber(double x);

}  // namespace relevo
