#include "passes/check_schema.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <unordered_map>

#include "diagnostics/suggest.h"
#include "schema/schema.h"
#include "support/internal_error.h"

namespace chitin {
namespace {

using schema::BlockSpec;
using schema::PropertySpec;
using schema::PropertyType;
using schema::TypeKind;

std::string quoted(const std::string& s) { return "'" + s + "'"; }

/// "a string", "a length (m)", "a 3-tuple", "the name 'uniform'" for messages.
std::string describeValue(const Value& v) {
  switch (v.kind) {
    case Value::Kind::Number:
      if (v.bare) return "a number";
      return schema::dimensionPhrase(v.dimension);
    case Value::Kind::String: return "a string";
    case Value::Kind::Bool: return "a boolean";
    case Value::Kind::Symbol: return "the name '" + v.text() + "'";
    case Value::Kind::Reference:
      if (v.path().size() == 1) return "the name '" + v.path()[0] + "'";
      return "the reference '" + dottedPath(v.path()) + "'";
    case Value::Kind::Tuple: {
      bool named = !v.names().empty() && std::all_of(v.names().begin(), v.names().end(),
                                                   [](const std::string& n) { return !n.empty(); });
      return std::string(named ? "a named " : "a ") + std::to_string(v.elements.size()) + "-tuple";
    }
    case Value::Kind::List: return "a list of " + std::to_string(v.elements.size()) + " values";
  }
  return "a value";
}

SourceRange rangeOf(const Value& v, const ast::Statement& st) {
  if (v.range.valid()) return v.range;
  if (st.value.range.valid()) return st.value.range;
  return st.range;
}

std::string nameOf(const Value& v) {
  if (v.kind == Value::Kind::Symbol) return v.text();
  if (v.kind == Value::Kind::Reference && v.path().size() == 1) return v.path()[0];
  return "";
}

class Checker {
public:
  Checker(ast::File& file, Namespace& names, DiagnosticEngine& diags) : names_(names), diags_(diags) {
    collectTemplates(file.statements);
  }

  void run() {
    Object& root = names_.root();
    for (PropertySlot& slot : root.properties) {
      slot.valid = false;
      diags_.error(slot.stmt->name_range, "property '" + slot.name() + "' must be inside a block");
    }
    for (ast::Statement* e : root.entries) diags_.error(e->range, "an entry must be inside a PANEL");
    for (Object* child : root.children) checkObject(*child);
  }

private:
  void collectTemplates(const std::vector<ast::Statement>& body) {
    for (const ast::Statement& st : body) {
      if (st.kind == ast::Statement::Kind::Template) templates_.insert(st.name);
      if (st.kind == ast::Statement::Kind::Block || st.kind == ast::Statement::Kind::Template)
        collectTemplates(st.body);
    }
  }

  // Statements are checked in the order they are written (a block's own
  // properties and its nested blocks interleaved), so messages come out in
  // source order. Each object's diagnostics carry its instantiation notes.
  void checkObject(Object& o) {
    {
      InstantiationNotes notes(diags_, &o);
      const BlockSpec* spec = schema::findBlock(o.kind);
      if (spec == nullptr) {
        reportUnknownKind(o);
        return;  // its contents cannot be checked meaningfully
      }
      o.spec = spec;
      checkPlacement(o);
      checkRequired(o);
    }
    for (ast::Statement& st : o.decl->body) {
      if (st.kind == ast::Statement::Kind::Property) {
        PropertySlot* slot = o.property(st.name);
        if (slot == nullptr || slot->stmt != &st) continue;  // a duplicate, reported by bind_names
        InstantiationNotes notes(diags_, &o);
        setPrismatic(o);
        checkProperty(o, *slot);
      } else if (st.kind == ast::Statement::Kind::Block) {
        Object* child = o.child(st.name);
        if (child != nullptr && child->decl == &st) checkObject(*child);
      }
    }
    InstantiationNotes notes(diags_, &o);
    fillDefaults(o);
    checkEntries(o);
  }

  void setPrismatic(const Object& o) {
    prismatic_ = false;
    if (o.kind == "LINK")
      if (const PropertySlot* joint = o.property("joint"))
        prismatic_ = joint->stmt->evaluated && nameOf(*joint->stmt->evaluated) == "prismatic";
  }

  void reportUnknownKind(const Object& o) {
    const ast::Statement& d = *o.decl;
    Diagnostic& diag = diags_.error(d.keyword_range, "unknown block kind '" + o.kind + "'");
    if (templates_.count(o.kind)) {
      diag.note("'" + o.kind + "' is a template: instantiate it as `" + o.kind + " " + o.name + "(...);`");
    } else if (auto best = nearest(o.kind, schema::blockKinds())) {
      diag.note("did you mean '" + *best + "'?");
    } else {
      std::vector<std::string> kinds(templates_.begin(), templates_.end());
      if (auto t = nearest(o.kind, kinds)) diag.note("did you mean the template '" + *t + "'?");
    }
  }

  void checkPlacement(const Object& o) {
    const std::string parent_kind = o.parent->isRoot() ? "" : o.parent->kind;
    if (o.spec->allowedIn(parent_kind)) return;
    if (!o.parent->isRoot() && o.parent->spec == nullptr) return;  // parent already reported
    std::string where = parent_kind.empty() ? "not at the top level" : "not inside " + parent_kind;
    diags_.error(o.decl->keyword_range, o.kind + " " + schema::placementPhrase(*o.spec) + ", " + where);
  }

  void checkProperty(Object& o, PropertySlot& slot) {
    const BlockSpec& spec = *o.spec;
    ast::Statement& st = *slot.stmt;
    CHITIN_ASSERT(st.evaluated.has_value(), "property '" + slot.name() + "' reached check_schema unevaluated");
    Value& v = *st.evaluated;
    const PropertySpec* p = spec.property(slot.name());
    if (p == nullptr) {
      auto best = nearest(slot.name(), spec.propertyNames());
      if (spec.openness == schema::Openness::Open && !best) {
        slot.parameter = true;
        if (v.error) {
          slot.valid = false;
        } else if (!isNumeric(v) && v.kind != Value::Kind::String && nameOf(v).empty()) {
          // Strings name files (a controller's trajectory), bare names choose
          // (`pattern = trot;`); which parameters take which is the class's
          // business, checked by the model compiler.
          slot.valid = false;
          diags_.error(rangeOf(v, st), "parameter '" + slot.name() + "' of " + o.describe() +
                                           " must be a number, a name or a string (a file name), got " +
                                           describeValue(v));
        } else if (v.kind == Value::Kind::Reference) {
          toSymbol(v);
        }
        return;
      }
      slot.valid = false;
      Diagnostic& d = diags_.error(st.name_range, "unknown property '" + slot.name() + "' in " + o.kind + " '" +
                                                      o.name + "'");
      if (best) d.note("did you mean '" + *best + "'?");
      return;
    }
    slot.spec = p;
    if (v.error) {
      slot.valid = false;
      return;
    }
    slot.valid = checkValue(v, p->type, quoted(slot.name()), st);
  }

  static bool isNumeric(const Value& v) {
    if (v.kind == Value::Kind::Number) return true;
    if (v.kind == Value::Kind::Tuple || v.kind == Value::Kind::List) {
      return !v.elements.empty() &&
             std::all_of(v.elements.begin(), v.elements.end(), [](const Value& e) { return isNumeric(e); });
    }
    return false;
  }

  Dimension expected(const PropertyType& t) const {
    return (prismatic_ && t.prismatic_dim) ? *t.prismatic_dim : t.dim;
  }

  bool typeError(const Value& v, const PropertyType& t, const std::string& what, const ast::Statement& st) {
    diags_.error(rangeOf(v, st), what + " expects " + schema::typePhrase(t) + ", got " + describeValue(v));
    return false;
  }

  /// `what` names the value for messages; it is called only when there is one
  /// to report (so a clean file builds no message strings).
  template <typename What>
  bool checkNumber(Value& v, Dimension dim, bool any, const What& what, const ast::Statement& st) {
    if (v.kind != Value::Kind::Number) {
      diags_.error(rangeOf(v, st), what() + " expects " + (any ? std::string("a number") : schema::dimensionPhrase(dim)) +
                                       ", got " + describeValue(v));
      return false;
    }
    if (any) return true;
    if (v.bare) {
      v.dimension = dim;
      return true;
    }
    if (v.dimension != dim) {
      diags_.error(rangeOf(v, st), what() + " expects " + schema::dimensionPhrase(dim) + ", got " +
                                       schema::dimensionPhrase(v.dimension));
      return false;
    }
    return true;
  }

  bool checkValue(Value& v, const PropertyType& t, const std::string& what, const ast::Statement& st) {
    switch (t.kind) {
      case TypeKind::Number: return checkNumber(v, expected(t), t.any_dimension, [&] { return what; }, st);
      case TypeKind::Period: return checkPeriod(v, what, st);
      case TypeKind::Vec3:
      case TypeKind::Size3: {
        if (v.kind != Value::Kind::Tuple || v.elements.size() != 3) return typeError(v, t, what, st);
        bool ok = true;
        for (std::size_t i = 0; i < 3; ++i) {
          if (!v.names().empty() && i < v.names().size() && !v.names()[i].empty()) {
            static const char* axes[] = {"x", "y", "z"};
            if (v.names()[i] != axes[i]) {
              diags_.error(rangeOf(v.elements[i], st), "element " + std::to_string(i + 1) + " of " + what +
                                                           " is named '" + v.names()[i] + "', expected '" + axes[i] +
                                                           "'");
              ok = false;
              continue;
            }
          }
          auto element = [&] { return "element " + std::to_string(i + 1) + " of " + what; };
          if (!checkNumber(v.elements[i], expected(t), false, element, st)) {
            ok = false;
            continue;
          }
          if (t.kind == TypeKind::Size3 && !(v.elements[i].number > 0)) {
            diags_.error(rangeOf(v.elements[i], st), element() + " must be positive");
            ok = false;
          }
        }
        return ok;
      }
      case TypeKind::Rotation: return checkRotation(v, t, what, st);
      case TypeKind::String:
        return v.kind == Value::Kind::String ? true : typeError(v, t, what, st);
      case TypeKind::Bool: return v.kind == Value::Kind::Bool ? true : typeError(v, t, what, st);
      case TypeKind::Enum: return checkEnum(v, t, what, st);
      case TypeKind::Reference:
        return v.kind == Value::Kind::Reference ? true : typeError(v, t, what, st);
      case TypeKind::ReferenceList: {
        if (v.kind == Value::Kind::Reference) return true;
        if (v.kind == Value::Kind::List) {
          bool ok = true;
          for (const Value& e : v.elements) {
            if (e.kind != Value::Kind::Reference) {
              diags_.error(rangeOf(e, st), what + " expects references, got " + describeValue(e));
              ok = false;
            }
          }
          return ok;
        }
        return typeError(v, t, what, st);
      }
      case TypeKind::NamedTuple: return checkNamedTuple(v, t, what, st);
      case TypeKind::Range: return checkRange(v, t, what, st);
    }
    return true;
  }

  bool checkPeriod(Value& v, const std::string& what, const ast::Statement& st) {
    const Dimension time = Dimension::time1();
    const Dimension frequency = Dimension::none() / time;
    if (v.kind != Value::Kind::Number) {
      diags_.error(rangeOf(v, st), what + " expects a time (s) or a frequency (Hz), got " + describeValue(v));
      return false;
    }
    if (v.bare) {
      v.dimension = time;
    } else if (v.dimension == frequency) {
      if (!(v.number > 0)) {
        diags_.error(rangeOf(v, st), what + " must be a positive frequency");
        return false;
      }
      v.number = 1.0 / v.number;
      v.dimension = time;
    } else if (v.dimension != time) {
      diags_.error(rangeOf(v, st), what + " expects a time (s) or a frequency (Hz), got " +
                                       schema::dimensionPhrase(v.dimension));
      return false;
    }
    if (v.number < 0) {
      diags_.error(rangeOf(v, st), what + " must not be negative");
      return false;
    }
    return true;
  }

  bool checkRotation(Value& v, const PropertyType& t, const std::string& what, const ast::Statement& st) {
    if (v.kind == Value::Kind::Tuple && v.elements.size() == 3 && v.names().size() == 3 && v.names()[0] == "roll" &&
        v.names()[1] == "pitch" && v.names()[2] == "yaw") {
      bool ok = true;
      for (std::size_t i = 0; i < 3; ++i)
        ok = checkNumber(v.elements[i], Dimension::none(), false, [&] { return "the " + v.names()[i] + " of " + what; }, st) &&
             ok;
      return ok;
    }
    bool positional = std::all_of(v.names().begin(), v.names().end(), [](const std::string& n) { return n.empty(); });
    if (v.kind == Value::Kind::Tuple && v.elements.size() == 4 && positional) {
      bool ok = true;
      double norm = 0;
      for (std::size_t i = 0; i < 4; ++i) {
        ok = checkNumber(v.elements[i], Dimension::none(), false,
                         [&] { return "element " + std::to_string(i + 1) + " of the quaternion " + what; }, st) &&
             ok;
        norm += v.elements[i].number * v.elements[i].number;
      }
      if (ok && !(norm > 0)) {
        diags_.error(rangeOf(v, st), "the quaternion " + what + " must not be zero");
        return false;
      }
      return ok;
    }
    Diagnostic& d =
        diags_.error(rangeOf(v, st), what + " expects " + schema::typePhrase(t) + ", got " + describeValue(v));
    if (v.kind == Value::Kind::Tuple && v.elements.size() == 3)
      d.note("write rpy(roll, pitch, yaw) to give the three angles");
    return false;
  }

  bool checkEnum(Value& v, const PropertyType& t, const std::string& what, const ast::Statement& st) {
    std::string name = nameOf(v);
    if (name.empty()) {
      Diagnostic& d = diags_.error(rangeOf(v, st), what + " expects " + schema::typePhrase(t) + ", got " +
                                                       describeValue(v));
      if (v.kind == Value::Kind::String &&
          std::find(t.enum_values.begin(), t.enum_values.end(), v.text()) != t.enum_values.end())
        d.note("write it without quotes: " + v.text());
      return false;
    }
    if (std::find(t.enum_values.begin(), t.enum_values.end(), name) == t.enum_values.end()) {
      Diagnostic& d = diags_.error(rangeOf(v, st), "unknown value '" + name + "' for " + what);
      if (auto best = nearest(name, t.enum_values)) d.note("did you mean '" + *best + "'?");
      d.note("allowed values: " + quotedList(t.enum_values));
      return false;
    }
    toSymbol(v);
    return true;
  }

  /// A bare name kept as a name (an enumeration value, a class's choice).
  static void toSymbol(Value& v) {
    const std::string name = nameOf(v);
    SourceRange r = v.range;
    v = Value{};
    v.kind = Value::Kind::Symbol;
    v.mutableText() = name;
    v.range = r;
  }

  bool checkNamedTuple(Value& v, const PropertyType& t, const std::string& what, const ast::Statement& st) {
    const auto& fields = t.fields;
    if (v.kind != Value::Kind::Tuple) return typeError(v, t, what, st);
    // Fast path: every field present in order, positional ones first.
    const bool positional_only = v.names().empty();
    if (v.elements.size() == fields.size() && (positional_only || v.names().size() == fields.size())) {
      bool in_order = true, named = false;
      for (std::size_t i = 0; in_order && !positional_only && i < fields.size(); ++i) {
        if (v.names()[i].empty())
          in_order = !named;
        else
          in_order = (named = true) && v.names()[i] == fields[i].name;
      }
      if (in_order) {
        bool ok = true;
        std::vector<std::string>& names = v.mutableNames();
        names.resize(fields.size());
        for (std::size_t f = 0; f < fields.size(); ++f) {
          ok = checkNumber(v.elements[f], fields[f].dim, false,
                           [&] { return "field '" + fields[f].name + "' of " + what; }, st) &&
               ok;
          if (names[f].empty()) names[f] = fields[f].name;
        }
        return ok;
      }
    }
    std::vector<std::string> names = v.names();
    names.resize(v.elements.size());
    bool positional = std::all_of(names.begin(), names.end(), [](const std::string& n) { return n.empty(); });
    if (positional && v.elements.size() != fields.size()) return typeError(v, t, what, st);
    std::vector<std::string> field_names;
    for (const auto& f : fields) field_names.push_back(f.name);

    std::vector<int> slot(fields.size(), -1);
    std::size_t next = 0;
    bool seen_named = false;
    bool ok = true;
    for (std::size_t i = 0; i < v.elements.size(); ++i) {
      SourceRange at = rangeOf(v.elements[i], st);
      std::size_t index;
      if (names[i].empty()) {
        if (seen_named) {
          diags_.error(at, "positional value after named ones in " + what);
          ok = false;
          continue;
        }
        if (next >= fields.size()) {
          diags_.error(at, what + " has only " + std::to_string(fields.size()) + " fields");
          ok = false;
          continue;
        }
        index = next++;
      } else {
        seen_named = true;
        auto it = std::find(field_names.begin(), field_names.end(), names[i]);
        if (it == field_names.end()) {
          Diagnostic& d = diags_.error(at, "unknown field '" + names[i] + "' in " + what);
          if (auto best = nearest(names[i], field_names)) d.note("did you mean '" + *best + "'?");
          d.note("the fields are " + quotedList(field_names));
          ok = false;
          continue;
        }
        index = static_cast<std::size_t>(it - field_names.begin());
        if (slot[index] >= 0) {
          diags_.error(at, "field '" + names[i] + "' of " + what + " is given twice");
          ok = false;
          continue;
        }
      }
      slot[index] = static_cast<int>(i);
    }
    std::vector<std::string> missing;
    for (std::size_t f = 0; f < fields.size(); ++f)
      if (slot[f] < 0) missing.push_back(fields[f].name);
    if (ok && !missing.empty()) {
      diags_.error(rangeOf(v, st), what + " is missing " + (missing.size() == 1 ? "field " : "fields ") +
                                       quotedList(missing));
      return false;
    }
    if (!ok) return false;
    for (std::size_t f = 0; f < fields.size(); ++f) {
      Value& e = v.elements[static_cast<std::size_t>(slot[f])];
      ok = checkNumber(e, fields[f].dim, false, [&] { return "field '" + fields[f].name + "' of " + what; }, st) && ok;
    }
    if (!ok) return false;
    std::vector<Value> ordered;
    for (std::size_t f = 0; f < fields.size(); ++f) ordered.push_back(v.elements[static_cast<std::size_t>(slot[f])]);
    v.elements = std::move(ordered);
    v.mutableNames() = field_names;
    return true;
  }

  bool checkRange(Value& v, const PropertyType& t, const std::string& what, const ast::Statement& st) {
    if (v.kind != Value::Kind::Tuple || v.elements.size() != 2) return typeError(v, t, what, st);
    std::vector<std::string> names = v.names();
    names.resize(2);
    if (names[0] == "upper" && names[1] == "lower") {
      std::swap(v.elements[0], v.elements[1]);
      std::swap(names[0], names[1]);
    }
    if ((!names[0].empty() && names[0] != "lower") || (!names[1].empty() && names[1] != "upper")) {
      diags_.error(rangeOf(v, st), what + " expects (lower, upper)");
      return false;
    }
    bool ok = checkNumber(v.elements[0], expected(t), t.any_dimension, [&] { return "the lower bound of " + what; }, st);
    ok = checkNumber(v.elements[1], expected(t), t.any_dimension, [&] { return "the upper bound of " + what; }, st) &&
         ok;
    if (!ok) return false;
    if (t.any_dimension && !v.elements[0].bare && !v.elements[1].bare &&
        v.elements[0].dimension != v.elements[1].dimension) {
      diags_.error(rangeOf(v, st), "the bounds of " + what + " have different dimensions");
      return false;
    }
    if (v.elements[0].number > v.elements[1].number) {
      diags_.error(rangeOf(v, st), "the lower bound of " + what + " is above its upper bound");
      return false;
    }
    v.mutableNames() = {"lower", "upper"};
    return true;
  }

  void checkRequired(const Object& o) {
    for (const PropertySpec& p : o.spec->properties) {
      if (!p.required || o.property(p.name)) continue;
      diags_.error(o.decl->name_range,
                   o.kind + " '" + o.name + "' is missing required property '" + p.name + "'");
    }
    for (const auto& group : o.spec->one_of) {
      bool any = std::any_of(group.begin(), group.end(), [&](const std::string& n) { return o.property(n); });
      if (!any) diags_.error(o.decl->name_range, o.kind + " '" + o.name + "' needs one of " + quotedList(group));
    }
  }

  ast::Statement& synthesize(const Object& o, const std::string& name, Value v) {
    ast::Statement st;
    st.kind = ast::Statement::Kind::Property;
    st.name = name;
    st.range = o.decl->name_range;
    st.name_range = o.decl->name_range;
    v.range = o.decl->name_range;
    st.evaluated = std::move(v);
    return names_.own(std::move(st));
  }

  /// The statement of a filled-in default: one per schema property, shared by
  /// every object that takes it, without a source position.
  ast::Statement* sharedDefault(const PropertySpec& p) {
    auto it = shared_defaults_.find(&p);
    if (it != shared_defaults_.end()) return it->second;
    ast::Statement st;
    st.kind = ast::Statement::Kind::Property;
    st.name = p.name;
    st.evaluated = *p.default_value;
    ast::Statement* owned = &names_.own(std::move(st));
    shared_defaults_.emplace(&p, owned);
    return owned;
  }

  void fillDefaults(Object& o) {
    std::size_t missing = 0;
    for (const PropertySpec& p : o.spec->properties) missing += p.default_value && !o.property(p.name);
    o.properties.reserve(o.properties.size() + missing + (o.kind == "CHAIN" ? 1 : 0));
    for (const PropertySpec& p : o.spec->properties) {
      if (!p.default_value || o.property(p.name)) continue;
      PropertySlot& slot = names_.addProperty(o, sharedDefault(p));
      slot.defaulted = true;
      slot.spec = &p;
    }
    if (o.kind == "CHAIN" && !o.property("parent")) {
      const Object* robot = o.parent;
      while (robot != nullptr && !robot->isRoot() && robot->kind != "ROBOT") robot = robot->parent;
      const Object* body = nullptr;
      if (robot != nullptr && !robot->isRoot())
        for (const Object* c : robot->children)
          if (c->kind == "BODY") {
            body = c;
            break;
          }
      if (body == nullptr) {
        if (robot != nullptr && !robot->isRoot())
          diags_.error(o.decl->name_range, "CHAIN '" + o.name + "' has no parent: ROBOT '" + robot->name +
                                               "' declares no BODY")
              .note("declare a BODY in the robot, or give the chain `parent = ...;`");
        return;
      }
      Value ref;
      ref.kind = Value::Kind::Reference;
      ref.mutablePath() = {robot->name, body->name};
      PropertySlot& slot = names_.addProperty(o, &synthesize(o, "parent", ref));
      slot.defaulted = true;
      slot.spec = o.spec->property("parent");
    }
  }

  void checkEntries(const Object& o) {
    for (ast::Statement* e : o.entries) {
      if (!o.spec->entries) {
        diags_.error(e->range, "a bare entry is not allowed in " + o.kind + " (only in PANEL)");
        continue;
      }
      CHITIN_ASSERT(e->evaluated.has_value(), "entry reached check_schema unevaluated");
      const Value& v = *e->evaluated;
      if (v.error) continue;
      bool ok = v.kind == Value::Kind::Reference;
      if (v.kind == Value::Kind::List)
        ok = std::all_of(v.elements.begin(), v.elements.end(),
                         [](const Value& x) { return x.kind == Value::Kind::Reference; });
      if (!ok)
        diags_.error(rangeOf(v, *e), "a PANEL entry must be a reference to a feature or parameter, got " +
                                         describeValue(v));
    }
  }

  Namespace& names_;
  DiagnosticEngine& diags_;
  std::set<std::string> templates_;
  std::unordered_map<const PropertySpec*, ast::Statement*> shared_defaults_;
  bool prismatic_ = false;
};

}  // namespace

void checkSchema(ast::File& file, Namespace& names, DiagnosticEngine& diags) {
  Checker checker(file, names, diags);
  checker.run();
}

}  // namespace chitin
