// Pass 2: replaces every `include "f.chitin";` (at any nesting level, template
// bodies included) by the statements of f, parsed.
//
// Lookup: the folder of the including file, then each of `include_paths` in
// order (the caller passes the -I folders, then the stdlib folder). An absolute
// name is used as it is. Files are identified by canonical path:
//   - a file already fully included is skipped silently (include-once);
//   - a file still being included is a cycle: "include cycle: a.chitin -> b.chitin -> a.chitin";
//   - includes nest at most kMaxIncludeDepth files deep;
//   - a name that is found but is no regular file (a folder, /dev/null) is an
//     error of its own, never read.
// `files` (resolved path -> text, may be null) are files held in memory: an
// include whose candidate path (folder / name, as above) is a key there is
// taken from memory, before any folder is searched on disk.
// While an included file is parsed and expanded, diagnostics carry a note
// "in file included from here" for each include on the way to it.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "ast/ast.h"
#include "diagnostics/diagnostics.h"
#include "diagnostics/source_manager.h"

namespace chitin {

inline constexpr int kMaxIncludeDepth = 64;

void expandIncludes(ast::File& root, SourceManager& sources, DiagnosticEngine& diags,
                    const std::vector<std::string>& include_paths,
                    const std::map<std::string, std::string>* files = nullptr);

}  // namespace chitin
