#include "passes/expand_includes.h"

#include <filesystem>
#include <set>
#include <system_error>

#include "diagnostics/suggest.h"
#include "parse/parse.h"

namespace chitin {
namespace {

namespace fs = std::filesystem;

std::string canonicalPath(const fs::path& p) {
  std::error_code ec;
  fs::path c = fs::weakly_canonical(p, ec);
  if (ec) c = fs::absolute(p, ec).lexically_normal();
  return c.string();
}

std::string displayName(const std::string& path) {
  std::string name = fs::path(path).filename().string();
  return name.empty() ? path : name;
}

bool isRegularFile(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

class Expander {
public:
  Expander(SourceManager& sources, DiagnosticEngine& diags, const std::vector<std::string>& paths,
           const std::map<std::string, std::string>* files)
      : sources_(sources), diags_(diags), paths_(paths), files_(files) {}

  void run(ast::File& root) {
    if (root.file != kNoFile && root.file < sources_.size()) {
      const std::string& path = sources_.file(root.file).path;
      if (inMemory(path) || isRegularFile(path)) stack_.push_back(canonicalPath(path));
    }
    expandBody(root.statements);
  }

private:
  bool inMemory(const fs::path& p) const { return files_ != nullptr && files_->count(p.string()) != 0; }

  void expandBody(std::vector<ast::Statement>& body) {
    bool any = false;
    for (const ast::Statement& st : body) any = any || st.kind == ast::Statement::Kind::Include;
    if (!any) {
      for (ast::Statement& st : body) expandChildren(st);
      return;
    }
    std::vector<ast::Statement> out;
    out.reserve(body.size());
    for (ast::Statement& st : body) {
      if (st.kind == ast::Statement::Kind::Include) {
        std::vector<ast::Statement> included = include(st);
        for (ast::Statement& s : included) out.push_back(std::move(s));
      } else {
        expandChildren(st);
        out.push_back(std::move(st));
      }
    }
    body = std::move(out);
  }

  void expandChildren(ast::Statement& st) {
    if (st.kind == ast::Statement::Kind::Block || st.kind == ast::Statement::Kind::Template) {
      expandBody(st.body);
    }
  }

  /// Folders to search for an include written in file `from`, in order.
  std::vector<fs::path> searchFolders(FileId from) const {
    std::vector<fs::path> folders;
    if (from != kNoFile && from < sources_.size()) {
      fs::path parent = fs::path(sources_.file(from).path).parent_path();
      folders.push_back(parent.empty() ? fs::path(".") : parent);
    }
    for (const std::string& p : paths_) folders.emplace_back(p);
    return folders;
  }

  /// The first path the include names that exists but is no regular file (a
  /// folder, a device such as /dev/zero), else empty.
  static fs::path nonRegularMatch(const fs::path& wanted, const std::vector<fs::path>& folders) {
    std::vector<fs::path> candidates;
    if (wanted.is_absolute()) candidates.push_back(wanted);
    for (const fs::path& folder : folders) candidates.push_back(folder / wanted);
    for (const fs::path& c : candidates) {
      std::error_code ec;
      if (!wanted.empty() && fs::exists(c, ec) && !fs::is_regular_file(c, ec)) return c;
    }
    return {};
  }

  void reportNotFound(const ast::Statement& st, SourceRange at, const std::vector<fs::path>& folders) {
    if (fs::path other = nonRegularMatch(fs::path(st.name), folders); !other.empty()) {
      std::error_code ec;
      const std::string what = fs::is_directory(other, ec) ? "a folder" : "not a regular file";
      const std::string where = other.string() == st.name ? "" : " ('" + other.string() + "')";
      diags_.error(at, "include file '" + st.name + "' is " + what + where + "; an include must name a description file");
      return;
    }
    Diagnostic& d = diags_.error(at, "cannot find include file '" + st.name + "'");
    fs::path wanted(st.name);
    std::vector<std::string> candidates;
    for (const fs::path& folder : folders) {
      d.note("looked in '" + folder.string() + "'");
      fs::path dir = folder / wanted.parent_path();
      std::error_code ec;
      fs::directory_iterator it(dir, ec), end;
      for (std::size_t n = 0; !ec && it != end && n < 1000; it.increment(ec), ++n) {
        if (it->path().extension() == ".chitin") candidates.push_back(it->path().filename().string());
      }
    }
    if (wanted.is_absolute()) return;
    if (auto s = nearest(wanted.filename().string(), candidates)) {
      d.note("did you mean '" + (wanted.parent_path() / *s).string() + "'?");
    }
  }

  std::vector<ast::Statement> include(const ast::Statement& st) {
    SourceRange at = st.name_range.valid() ? st.name_range : st.range;
    fs::path wanted(st.name);
    std::vector<fs::path> folders;
    fs::path found;
    if (wanted.is_absolute()) {
      if (inMemory(wanted) || isRegularFile(wanted)) found = wanted;
    } else {
      folders = searchFolders(st.range.file);
      for (const fs::path& folder : folders) {  // memory first, in search order
        if (inMemory(folder / wanted)) {
          found = folder / wanted;
          break;
        }
      }
      for (const fs::path& folder : folders) {
        if (!found.empty()) break;
        fs::path candidate = folder / wanted;
        if (isRegularFile(candidate)) {
          found = candidate;
          break;
        }
      }
    }
    if (found.empty()) {
      reportNotFound(st, at, folders);
      return {};
    }

    std::string canonical = canonicalPath(found);
    if (done_.count(canonical) != 0) return {};  // include-once
    for (std::size_t i = 0; i < stack_.size(); ++i) {
      if (stack_[i] != canonical) continue;
      std::string chain;
      for (std::size_t j = i; j < stack_.size(); ++j) chain += displayName(stack_[j]) + " -> ";
      chain += displayName(canonical);
      diags_.error(at, "include cycle: " + chain);
      return {};
    }
    if (stack_.size() > static_cast<std::size_t>(kMaxIncludeDepth)) {
      diags_.error(at, "includes nested deeper than " + std::to_string(kMaxIncludeDepth) + " files");
      return {};
    }

    std::string error;
    FileId id = kNoFile;
    if (inMemory(found)) {
      id = sources_.add(found.string(), files_->at(found.string()));
    } else {
      id = sources_.load(found.string(), &error);
    }
    if (id == kNoFile) {
      diags_.error(at, "cannot read include file '" + found.string() + "': " + error);
      done_.insert(canonical);
      return {};
    }

    std::vector<ast::Statement> statements;
    diags_.pushContext({st.range, "in file included from here"});
    if (std::optional<ast::File> parsed = parseFile(id, sources_, diags_)) {
      stack_.push_back(canonical);
      expandBody(parsed->statements);
      stack_.pop_back();
      statements = std::move(parsed->statements);
    }
    diags_.popContext();
    done_.insert(canonical);  // also after syntax errors: report them once
    return statements;
  }

  SourceManager& sources_;
  DiagnosticEngine& diags_;
  const std::vector<std::string>& paths_;
  const std::map<std::string, std::string>* files_;  // in-memory files, may be null
  std::set<std::string> done_;        // canonical paths fully included
  std::vector<std::string> stack_;    // canonical paths being included, root first
};

}  // namespace

void expandIncludes(ast::File& root, SourceManager& sources, DiagnosticEngine& diags,
                    const std::vector<std::string>& include_paths,
                    const std::map<std::string, std::string>* files) {
  Expander(sources, diags, include_paths, files).run(root);
}

}  // namespace chitin
