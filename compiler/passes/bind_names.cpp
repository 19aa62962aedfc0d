#include "passes/bind_names.h"

#include "support/internal_error.h"

namespace chitin {

// ---- Object ------------------------------------------------------------------

namespace {

// Children and properties get an index from this many on (bind_names.h).
constexpr std::size_t kIndexFrom = 16;

// Keeps `index` up to date after an item was appended to a list that now has
// `count` items (`nameOf(i)`: the name of item i): made once the list is long
// enough, added to after that. The first of two equal names wins.
template <typename Index, typename NameOf>
void indexAppended(std::unique_ptr<Index>& index, std::size_t count, NameOf nameOf) {
  if (count < kIndexFrom) return;
  if (count == kIndexFrom) {
    index = std::make_unique<Index>();
    for (std::size_t i = 0; i < count; ++i) index->emplace(nameOf(i), i);
  } else {
    index->emplace(nameOf(count - 1), count - 1);
  }
}

}  // namespace

Object* Object::child(std::string_view name) const {
  if (child_index_ == nullptr) {
    for (Object* c : children)
      if (c->name == name) return c;
    return nullptr;
  }
  auto it = child_index_->find(name);
  return it == child_index_->end() ? nullptr : children[it->second];
}

PropertySlot* Object::property(std::string_view name) {
  return const_cast<PropertySlot*>(static_cast<const Object*>(this)->property(name));
}

const PropertySlot* Object::property(std::string_view name) const {
  if (property_index_ == nullptr) {
    for (const PropertySlot& p : properties)
      if (p.name() == name) return &p;
    return nullptr;
  }
  auto it = property_index_->find(name);
  return it == property_index_->end() ? nullptr : &properties[it->second];
}

std::string Object::describe() const {
  if (isRoot()) return "the top level";
  return kind + " '" + path + "'";
}

std::string ResolvedTarget::path() const {
  std::string out = object ? object->path : "";
  if (!feature.empty()) out += (out.empty() ? "" : ".") + feature;
  if (!component.empty()) out += "." + component;
  return out;
}

std::string dottedPath(const std::vector<std::string>& path) {
  std::string out;
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (i > 0) out += '.';
    out += path[i];
  }
  return out;
}

// ---- Namespace ---------------------------------------------------------------

Namespace::Namespace() {
  storage_.emplace_back();
  root_ = &storage_.back();
}

Object& Namespace::addObject(Object& parent, std::string kind, std::string name, ast::Statement* decl) {
  storage_.emplace_back();
  Object& o = storage_.back();
  o.kind = std::move(kind);
  o.name = std::move(name);
  o.path = parent.isRoot() ? o.name : parent.path + "." + o.name;
  o.decl = decl;
  o.parent = &parent;
  parent.children.push_back(&o);
  indexAppended(parent.child_index_, parent.children.size(),
                [&](std::size_t i) { return std::string_view(parent.children[i]->name); });
  objects_.push_back(&o);
  return o;
}

PropertySlot& Namespace::addProperty(Object& object, ast::Statement* stmt) {
  PropertySlot slot;
  slot.stmt = stmt;
  object.properties.push_back(std::move(slot));
  indexAppended(object.property_index_, object.properties.size(),
                [&](std::size_t i) { return std::string_view(object.properties[i].name()); });
  return object.properties.back();
}

ast::Statement& Namespace::own(ast::Statement st) {
  owned_.push_back(std::move(st));
  return owned_.back();
}

const Object* Namespace::find(std::string_view dotted) const {
  const Object* at = root_;
  std::size_t start = 0;
  while (at != nullptr && start <= dotted.size()) {
    std::size_t dot = dotted.find('.', start);
    std::string_view segment = dotted.substr(start, dot == std::string_view::npos ? dotted.npos : dot - start);
    at = at->child(segment);
    if (dot == std::string_view::npos) return at;
    start = dot + 1;
  }
  return nullptr;
}

void Namespace::addResolution(ResolvedReference r) {
  by_statement_[r.stmt].push_back(resolutions_.size());
  resolutions_.push_back(std::move(r));
}

std::vector<const ResolvedReference*> Namespace::resolutionsOf(const ast::Statement* stmt) const {
  std::vector<const ResolvedReference*> out;
  auto it = by_statement_.find(stmt);
  if (it != by_statement_.end())
    for (std::size_t i : it->second) out.push_back(&resolutions_[i]);
  return out;
}

// ---- instantiation notes -----------------------------------------------------

InstantiationNotes::InstantiationNotes(DiagnosticEngine& diags, const Object* object) : diags_(diags) {
  // Sites, outermost first. A nested instance normally records the whole chain;
  // an enclosing instance's sites are prepended when they are not already there.
  std::vector<SourceRange> sites;
  std::vector<std::string> templates;
  for (const Object* o = object; o != nullptr && o->decl != nullptr; o = o->parent) {
    const ast::Statement& d = *o->decl;
    if (d.instantiatedAt().empty()) continue;
    bool prefix = d.instantiatedAt().size() <= sites.size();
    for (std::size_t i = 0; prefix && i < d.instantiatedAt().size(); ++i) {
      const SourceRange& a = d.instantiatedAt()[i];
      const SourceRange& b = sites[i];
      prefix = a.file == b.file && a.line == b.line && a.col == b.col;
    }
    if (prefix) continue;
    std::vector<std::string> from = d.instantiatedFrom();
    from.resize(d.instantiatedAt().size());
    sites.insert(sites.begin(), d.instantiatedAt().begin(), d.instantiatedAt().end());
    templates.insert(templates.begin(), from.begin(), from.end());
  }
  for (std::size_t i = 0; i < sites.size(); ++i) {
    diags_.pushContext({sites[i], "in instantiation of template '" + templates[i] + "' here"});
    ++pushed_;
  }
}

InstantiationNotes::~InstantiationNotes() {
  for (std::size_t i = 0; i < pushed_; ++i) diags_.popContext();
}

// ---- the pass ----------------------------------------------------------------

namespace {

class Binder {
public:
  Binder(Namespace& names, DiagnosticEngine& diags) : names_(names), diags_(diags) {}

  void bindBody(std::vector<ast::Statement>& body, Object& scope) {
    std::size_t properties = 0;
    for (const ast::Statement& st : body) properties += st.kind == ast::Statement::Kind::Property;
    scope.properties.reserve(scope.properties.size() + properties);
    for (ast::Statement& st : body) {
      switch (st.kind) {
        case ast::Statement::Kind::Block: bindBlock(st, scope); break;
        case ast::Statement::Kind::Property: bindProperty(st, scope); break;
        case ast::Statement::Kind::Entry: scope.entries.push_back(&st); break;
        // Templates and consts have done their work; includes and instantiations
        // are gone unless an earlier pass failed (the pipeline then stops before us).
        default: break;
      }
    }
  }

private:
  // Children and properties are separate namespaces (`BODY base` beside
  // `base = fixed;`): a path names the child (resolve_references).
  void bindBlock(ast::Statement& st, Object& scope) {
    CHITIN_ASSERT(!st.name.empty(), "block without a name reached bind_names");
    if (const Object* prev = scope.child(st.name)) {
      InstantiationNotes notes(diags_, &scope);
      diags_.error(st.name_range, "redefinition of '" + st.name + "' in " + scope.describe())
          .note("previous definition is here", prev->decl->name_range);
      return;  // its contents would only repeat the error
    }
    Object& o = names_.addObject(scope, st.keyword, st.name, &st);
    // Room for check_schema's defaults too (and a CHAIN's parent), so that
    // filling them in does not move the slots again.
    if (const schema::BlockSpec* spec = schema::findBlock(o.kind)) {
      std::size_t slots = o.kind == "CHAIN" ? 1 : 0;
      for (const ast::Statement& b : st.body) slots += b.kind == ast::Statement::Kind::Property;
      for (const schema::PropertySpec& p : spec->properties) slots += p.default_value.has_value();
      o.properties.reserve(slots);
    }
    bindBody(st.body, o);
  }

  void bindProperty(ast::Statement& st, Object& scope) {
    if (PropertySlot* p = scope.property(st.name)) {
      InstantiationNotes notes(diags_, &scope);
      diags_.error(st.name_range, "duplicate property '" + st.name + "' in " + scope.describe())
          .note("previous definition is here", p->stmt->name_range);
      return;
    }
    names_.addProperty(scope, &st);
  }

  Namespace& names_;
  DiagnosticEngine& diags_;
};

}  // namespace

void bindNames(ast::File& file, Namespace& names, DiagnosticEngine& diags) {
  Binder binder(names, diags);
  binder.bindBody(file.statements, names.root());
}

}  // namespace chitin
