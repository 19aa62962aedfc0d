// Pass 5: builds the namespace tree of named objects from the (expanded,
// evaluated, instantiated) AST. Every Block statement becomes an Object; its
// Property statements become its properties and its Entry statements its
// entries. Template and Const statements are skipped.
//
// Errors: two objects with the same name in one scope, and a property given
// twice in one block; each with a note "previous definition is here". A block
// and a property may share a name (`BODY base` beside `base = fixed;`):
// children and properties are separate namespaces, and a path names the child.
//
// The Namespace points into the AST (Object::decl, PropertySlot::stmt): the AST
// must outlive it and must not be restructured after binding. Properties that
// check_schema fills in from defaults are statements owned by the Namespace
// (shared between objects: do not key per-object data on them).
#pragma once

#include <deque>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "ast/ast.h"
#include "diagnostics/diagnostics.h"
#include "schema/schema.h"

namespace chitin {

struct PropertySlot {
  ast::Statement* stmt = nullptr;  // the Property statement (AST, or Namespace-owned default)
  bool defaulted = false;          // filled in by check_schema from the schema's default
  bool parameter = false;          // an open block's extra parameter (kp = 2.0)
  bool valid = true;               // false when check_schema rejected it: later passes skip it
  const schema::PropertySpec* spec = nullptr;  // set by check_schema (nullptr for parameters)

  /// The property's name: its statement's (slots are made per statement, and
  /// a copy of the name in each would be one more string per property).
  const std::string& name() const { return stmt->name; }
  const Value& value() const { return *stmt->evaluated; }
};

struct Object {
  std::string kind;  // "ROBOT", "LINK"; "" for the root
  std::string name;
  std::string path;  // dotted path from the top level: "simplebot.leftfront.femur"
  ast::Statement* decl = nullptr;  // the Block statement; nullptr for the root
  Object* parent = nullptr;
  std::vector<Object*> children;     // in declaration order
  std::vector<PropertySlot> properties;  // in declaration order, then defaults
  std::vector<ast::Statement*> entries;  // bare entries (PANEL)
  const schema::BlockSpec* spec = nullptr;  // set by check_schema when the kind is known

  bool isRoot() const { return parent == nullptr; }
  Object* child(std::string_view name) const;
  PropertySlot* property(std::string_view name);
  const PropertySlot* property(std::string_view name) const;
  /// Name and "KIND 'path'" for messages ("the top level" for the root).
  std::string describe() const;

private:
  friend class Namespace;
  // Children and properties are found by a linear search while there are
  // few; an index is built once there are many (the top level of a large
  // file, a block of thousands of properties: binding them one by one would
  // take quadratic time), out of line since few objects have one. The
  // indexes hold positions in `children` and `properties`.
  using NameIndex = std::unordered_map<std::string_view, std::size_t>;
  std::unique_ptr<NameIndex> child_index_;
  std::unique_ptr<NameIndex> property_index_;
};

/// What one written reference resolved to. With wildcards, one path may give
/// several targets.
struct ResolvedTarget {
  enum class Tail { Object, Property, StateFeature };
  const Object* object = nullptr;  // the object reached (owner of the feature, if any)
  Tail tail = Tail::Object;
  std::string feature;  // property or state feature name ("" for Tail::Object)
  const schema::FeatureSpec* state = nullptr;  // Tail::StateFeature
  std::string component;  // a vector state feature's component ("x", "norm"), or "" for the whole value

  /// "simplebot.base.Body_Position"
  std::string path() const;
};

struct ResolvedReference {
  const Object* owner = nullptr;          // the block the reference is written in
  const ast::Statement* stmt = nullptr;   // its Property or Entry statement
  std::string property;                   // property name ("" for an entry)
  std::size_t element = 0;                // index within a list value (0 otherwise)
  std::vector<std::string> written;       // the path as written
  SourceRange range;
  std::vector<ResolvedTarget> targets;
};

class Namespace {
public:
  Namespace();
  Namespace(const Namespace&) = delete;
  Namespace& operator=(const Namespace&) = delete;

  Object& root() { return *root_; }
  const Object& root() const { return *root_; }

  /// Adds a child object (no duplicate check: bind_names does that).
  Object& addObject(Object& parent, std::string kind, std::string name, ast::Statement* decl);
  /// Adds a property slot to `object` for `stmt`, named by it (no duplicate check).
  PropertySlot& addProperty(Object& object, ast::Statement* stmt);
  /// Keeps a synthesized statement (a filled-in default) alive as long as the namespace.
  ast::Statement& own(ast::Statement st);

  /// Every object except the root, in pre-order (parents before children, declaration order).
  const std::vector<Object*>& objects() const { return objects_; }
  /// The object at a dotted path from the top level ("robot1.leg1"), or nullptr.
  const Object* find(std::string_view dotted) const;

  void addResolution(ResolvedReference r);
  const std::vector<ResolvedReference>& resolutions() const { return resolutions_; }
  /// Resolutions of the references written in `stmt` (one per list element).
  std::vector<const ResolvedReference*> resolutionsOf(const ast::Statement* stmt) const;

private:
  std::deque<Object> storage_;
  Object* root_;
  std::vector<Object*> objects_;
  std::deque<ast::Statement> owned_;
  std::vector<ResolvedReference> resolutions_;
  std::unordered_map<const ast::Statement*, std::vector<std::size_t>> by_statement_;
};

void bindNames(ast::File& file, Namespace& names, DiagnosticEngine& diags);

/// Adds the "in instantiation of template 'X' here" notes of `object` (the whole
/// chain of instantiation sites that made it or an enclosing block) to every
/// diagnostic reported while it lives.
class InstantiationNotes {
public:
  InstantiationNotes(DiagnosticEngine& diags, const Object* object);
  ~InstantiationNotes();
  InstantiationNotes(const InstantiationNotes&) = delete;
  InstantiationNotes& operator=(const InstantiationNotes&) = delete;

private:
  DiagnosticEngine& diags_;
  std::size_t pushed_ = 0;
};

/// Dotted rendering of a path ("a.b.c").
std::string dottedPath(const std::vector<std::string>& path);

}  // namespace chitin
