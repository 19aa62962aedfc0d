#include "cli/describe.h"

#include <cctype>
#include <map>
#include <vector>
#include <ostream>

#include "schema/schema.h"
#include "support/json.h"

namespace chitin::cli {
namespace {

std::string plural(std::size_t n, const std::string& kind) {
  std::string word = kind;
  for (char& c : word) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (word == "body")
    word = n == 1 ? "body" : "bodies";
  else if (n != 1)
    word += "s";
  return std::to_string(n) + " " + word;
}

void count(const Object& o, std::map<std::string, std::size_t>& counts) {
  for (const Object* c : o.children) {
    ++counts[c->kind];
    count(*c, counts);
  }
}

/// "1 body, 6 chains, 18 links" in the schema's order of kinds.
std::string countsText(const std::map<std::string, std::size_t>& counts) {
  std::string out;
  auto add = [&](const std::string& kind, std::size_t n) {
    if (!out.empty()) out += ", ";
    out += plural(n, kind);
  };
  for (const schema::BlockSpec& b : schema::blocks()) {
    auto it = counts.find(b.kind);
    if (it != counts.end()) add(b.kind, it->second);
  }
  for (const auto& [kind, n] : counts)
    if (!schema::findBlock(kind)) add(kind, n);
  return out.empty() ? "nothing" : out;
}

std::string targetsText(const Namespace& names, const ast::Statement* st) {
  std::string out;
  for (const ResolvedReference* r : names.resolutionsOf(st)) {
    for (const ResolvedTarget& t : r->targets) {
      out += out.empty() ? " -> " : ", ";
      out += t.path();
      switch (t.tail) {
        case ResolvedTarget::Tail::Object: out += " (" + t.object->kind + ")"; break;
        case ResolvedTarget::Tail::Property: out += " (parameter of " + t.object->kind + ")"; break;
        case ResolvedTarget::Tail::StateFeature: out += " (state feature of " + t.object->kind + ")"; break;
      }
    }
  }
  return out;
}

void printObject(std::ostream& out, const Namespace& names, const Object& o, int depth) {
  std::string indent(static_cast<std::size_t>(depth) * 2, ' ');
  out << indent << o.kind << ' ' << o.name;
  if (o.decl && !o.decl->instantiatedFrom().empty()) out << "  [template " << o.decl->instantiatedFrom().back() << "]";
  out << '\n';
  for (const PropertySlot& p : o.properties) {
    out << indent << "  " << p.name() << " = " << (p.stmt->evaluated ? p.value().str() : "?");
    if (p.defaulted) out << "  (default)";
    if (p.parameter) out << "  (parameter)";
    out << targetsText(names, p.stmt) << '\n';
  }
  for (const ast::Statement* e : o.entries)
    out << indent << "  " << (e->evaluated ? e->evaluated->str() : "?") << ";" << targetsText(names, e) << '\n';
  for (const Object* c : o.children) printObject(out, names, *c, depth + 1);
}

std::string json(const std::string& s) { return jsonString(s); }

std::string jsonLocation(const SourceManager& sources, const SourceRange& r) {
  if (!r.valid() || r.file >= sources.size()) return "null";
  return "{\"file\": " + json(sources.file(r.file).path) + ", \"line\": " + std::to_string(r.line) +
         ", \"col\": " + std::to_string(r.col) + "}";
}

void printObjectJson(std::ostream& out, const Namespace& names, const SourceManager& sources, const Object& o,
                     int depth) {
  std::string in(static_cast<std::size_t>(depth) * 2, ' ');
  out << in << "{\"kind\": " << json(o.kind) << ", \"name\": " << json(o.name) << ", \"path\": " << json(o.path)
      << ", \"at\": " << jsonLocation(sources, o.decl ? o.decl->name_range : SourceRange{});
  if (o.decl && !o.decl->instantiatedFrom().empty())
    out << ", \"template\": " << json(o.decl->instantiatedFrom().back());
  out << ",\n" << in << " \"properties\": [";
  for (std::size_t i = 0; i < o.properties.size(); ++i) {
    const PropertySlot& p = o.properties[i];
    out << (i ? ",\n" : "\n") << in << "   {\"name\": " << json(p.name())
        << ", \"value\": " << json(p.stmt->evaluated ? p.value().str() : "")
        << ", \"default\": " << (p.defaulted ? "true" : "false")
        << ", \"parameter\": " << (p.parameter ? "true" : "false");
    auto resolved = names.resolutionsOf(p.stmt);
    if (!resolved.empty()) {
      out << ", \"targets\": [";
      bool first = true;
      for (const ResolvedReference* r : resolved)
        for (const ResolvedTarget& t : r->targets) {
          const char* tail = t.tail == ResolvedTarget::Tail::Object     ? "object"
                             : t.tail == ResolvedTarget::Tail::Property ? "parameter"
                                                                        : "state";
          out << (first ? "" : ", ") << "{\"path\": " << json(t.path()) << ", \"kind\": " << json(t.object->kind)
              << ", \"tail\": \"" << tail << "\"}";
          first = false;
        }
      out << "]";
    }
    out << "}";
  }
  out << (o.properties.empty() ? "" : "\n" + in + " ") << "],\n" << in << " \"entries\": [";
  for (std::size_t i = 0; i < o.entries.size(); ++i) {
    const ast::Statement* e = o.entries[i];
    out << (i ? ", " : "") << "{\"value\": " << json(e->evaluated ? e->evaluated->str() : "") << ", \"targets\": [";
    bool first = true;
    for (const ResolvedReference* r : names.resolutionsOf(e))
      for (const ResolvedTarget& t : r->targets) {
        out << (first ? "" : ", ") << json(t.path());
        first = false;
      }
    out << "]}";
  }
  out << "],\n" << in << " \"children\": [";
  for (std::size_t i = 0; i < o.children.size(); ++i) {
    out << (i ? ",\n" : "\n");
    printObjectJson(out, names, sources, *o.children[i], depth + 2);
  }
  out << (o.children.empty() ? "" : "\n" + in + " ") << "]}";
}

}  // namespace

void printSummary(std::ostream& out, const std::string& file, const CheckedDescription& d) {
  std::map<std::string, std::size_t> total;
  count(d.names.root(), total);
  out << file << ": " << countsText(total) << '\n';
  // Objects with contents get a line each; leaves (materials, say) one line per kind.
  std::map<std::string, std::vector<std::string>> leaves;
  std::vector<std::string> leaf_order;
  for (const Object* top : d.names.root().children) {
    if (top->children.empty()) {
      if (leaves[top->kind].empty()) leaf_order.push_back(top->kind);
      leaves[top->kind].push_back(top->name);
      continue;
    }
    std::map<std::string, std::size_t> inside;
    count(*top, inside);
    out << "  " << top->kind << ' ' << top->name << ": " << countsText(inside) << '\n';
  }
  for (const std::string& kind : leaf_order) {
    const auto& names = leaves[kind];
    out << "  " << plural(names.size(), kind) << ":";
    for (std::size_t i = 0; i < names.size(); ++i) out << (i ? ", " : " ") << names[i];
    out << '\n';
  }
}

void printResolved(std::ostream& out, const CheckedDescription& d) {
  for (const Object* top : d.names.root().children) printObject(out, d.names, *top, 0);
}

void printResolvedJson(std::ostream& out, const CheckedDescription& d, const SourceManager& sources) {
  out << "{\"objects\": [";
  const auto& top = d.names.root().children;
  for (std::size_t i = 0; i < top.size(); ++i) {
    out << (i ? ",\n" : "\n");
    printObjectJson(out, d.names, sources, *top[i], 1);
  }
  out << "\n]}\n";
}

}  // namespace chitin::cli
