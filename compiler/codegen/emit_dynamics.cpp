// emitDynamics: the right-hand side of one Model as flat scalar C++.
//
// The generated code follows runtime/src/forward_dynamics.cpp step by step
// (forward_kinematics.cpp, contact_forces.cpp via the runtime, the passive
// forces, aba.cpp) and writes the same Data fields, with the tree unrolled
// into one small function per body and pass (one function with a loop per
// run of alike consecutive bodies) and every value that is fixed at
// generation time folded in.
#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "chitin/generated/abi.h"
#include "codegen/codegen.h"
#include "codegen/scalar_writer.h"
#include "support/internal_error.h"

namespace chitin::codegen {
namespace {

using S = Scalar;
using Vec3S = std::array<S, 3>;
using Vec6S = std::array<S, 6>;
using Mat3S = std::array<std::array<S, 3>, 3>;  // [row][col]
using Mat6S = std::array<std::array<S, 6>, 6>;  // [row][col]

S zero() { return S::constant(0); }
Vec6S zeros6() { return {zero(), zero(), zero(), zero(), zero(), zero()}; }

std::string idx(const char* array, int index) { return std::string(array) + "[" + std::to_string(index) + "]"; }

// Rotation entries this close to 0 are rounding noise of cos(90 deg) and the
// like (|R| <= 1): folding them as exact zeros drops whole products, and moves
// results by at most ~1e-16 relative.
constexpr double kRotationNoise = 0;

const char* jointName(JointType j) {
  switch (j) {
    case JointType::Free: return "free";
    case JointType::Fixed: return "fixed";
    case JointType::Revolute: return "revolute";
    case JointType::Prismatic: return "prismatic";
  }
  return "?";
}

// ---------------------------------------------------------------- runs of alike bodies
//
// Each pass writes every body's code as if the body had a function of its
// own (BodyCode). Consecutive bodies whose code is the same statement for
// statement, up to
//   - the names of its locals (b<body>_...), renamed consistently,
//   - integers (Data, q and v indices) that step by the same amount from one
//     body to the next, and
//   - floating-point literals (the folded constants),
// form a run, written as one loop. Its iteration k executes the statements of
// the run's k-th body with the integers computed from k and the literals read
// from a table (or left as they are when every body has the same one). So
// the loop performs the same floating-point operations in the same order as
// the unrolled code, on the same values, and stays bit for bit. Whatever
// differs otherwise (a term folded away in one body only, a sign, a tunable
// value, another joint type) makes the code differ and ends the run.

struct Token {
  enum Kind { Word, Local, Int, Real, Other };
  Kind kind = Other;
  std::size_t line = 0, begin = 0, end = 0;  // lines[line].substr(begin, end - begin)
  long long value = 0;  // Int: its value; Local: its number in order of appearance
};

struct ParsedCode {
  std::vector<std::string> lines;
  std::vector<Token> tokens;  // of the statements; comments and #line directives are skipped

  std::string_view text(const Token& t) const {
    return std::string_view(lines[t.line]).substr(t.begin, t.end - t.begin);
  }
};

struct BodyCode {
  int body = 0;
  std::string text;
  std::size_t statements = 0;  // lines that are not blank, comments or directives
  bool is_parsed = false;      // parsed only when a neighbour has as many statements
  ParsedCode parsed;
};

std::size_t countStatements(const std::string& text) {
  std::size_t n = 0;
  for (std::size_t start = 0; start < text.size();) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::size_t first = text.find_first_not_of(' ', start);
    if (first < end && text[first] != '#' && text.compare(first, 2, "//") != 0) ++n;
    start = end + 1;
  }
  return n;
}

struct BodyRun {
  std::size_t begin, end;  // BodyCode indices [begin, end)
  std::vector<long long> stride;  // per token: how much an Int grows from one body to the next
};

// Runs shorter than this stay unrolled.
constexpr std::size_t kMinRun = 3;

bool isLocalName(std::string_view word) {
  if (word.size() < 3 || word[0] != 'b' || !std::isdigit(static_cast<unsigned char>(word[1]))) return false;
  std::size_t k = 1;
  while (k < word.size() && std::isdigit(static_cast<unsigned char>(word[k]))) ++k;
  return k < word.size() && word[k] == '_';
}

ParsedCode parseCode(const std::string& text) {
  ParsedCode out;
  for (std::size_t start = 0; start < text.size();) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    out.lines.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  std::map<std::string_view, int> locals;  // numbered in order of appearance (views into out.lines)
  auto digit = [](char ch) { return std::isdigit(static_cast<unsigned char>(ch)) != 0; };
  auto wordChar = [](char ch) { return std::isalnum(static_cast<unsigned char>(ch)) != 0 || ch == '_'; };
  for (std::size_t li = 0; li < out.lines.size(); ++li) {
    const std::string& s = out.lines[li];
    const std::size_t first = s.find_first_not_of(' ');
    if (first == std::string::npos || s[first] == '#' || s.compare(first, 2, "//") == 0) continue;
    for (std::size_t k = first; k < s.size();) {
      const char ch = s[k];
      if (ch == ' ') {
        ++k;
        continue;
      }
      if (s.compare(k, 2, "//") == 0) break;  // a trailing comment
      Token t;
      t.line = li;
      t.begin = k;
      if (std::isalpha(static_cast<unsigned char>(ch)) || ch == '_') {
        while (k < s.size() && wordChar(s[k])) ++k;
        const std::string_view word = std::string_view(s).substr(t.begin, k - t.begin);
        if (isLocalName(word)) {
          t.kind = Token::Local;
          t.value = locals.emplace(word, static_cast<int>(locals.size())).first->second;
        } else {
          t.kind = Token::Word;
        }
      } else if (digit(ch) || (ch == '.' && k + 1 < s.size() && digit(s[k + 1]))) {
        bool real = false;
        while (k < s.size() && digit(s[k])) ++k;
        if (k < s.size() && s[k] == '.') {
          real = true;
          for (++k; k < s.size() && digit(s[k]);) ++k;
        }
        if (k < s.size() && (s[k] == 'e' || s[k] == 'E')) {
          std::size_t e = k + 1;
          if (e < s.size() && (s[e] == '+' || s[e] == '-')) ++e;
          if (e < s.size() && digit(s[e])) {
            real = true;
            for (k = e; k < s.size() && digit(s[k]);) ++k;
          }
        }
        // Anything glued to a number (a suffix) is not written by the emitter: keep it apart.
        if (k < s.size() && wordChar(s[k])) {
          while (k < s.size() && wordChar(s[k])) ++k;
          t.kind = Token::Word;
        } else {
          t.kind = real ? Token::Real : Token::Int;
          if (!real) t.value = std::stoll(s.substr(t.begin, k - t.begin));
        }
      } else if (ch == '"') {
        for (++k; k < s.size() && s[k] != '"'; ++k)
          if (s[k] == '\\') ++k;
        k = std::min(k + 1, s.size());
      } else {
        ++k;
      }
      t.end = k;
      out.tokens.push_back(std::move(t));
    }
  }
  return out;
}

// The same statements but for integers and floating-point literals.
bool sameShape(const ParsedCode& a, const ParsedCode& b) {
  if (a.tokens.size() != b.tokens.size()) return false;
  for (std::size_t t = 0; t < a.tokens.size(); ++t) {
    const Token &x = a.tokens[t], &y = b.tokens[t];
    if (x.kind != y.kind) return false;
    if (x.kind == Token::Local ? x.value != y.value
                               : x.kind != Token::Int && x.kind != Token::Real && a.text(x) != b.text(y))
      return false;
  }
  return true;
}

const ParsedCode& parsedOf(BodyCode& code) {
  if (!code.is_parsed) {
    code.parsed = parseCode(code.text);
    code.is_parsed = true;
  }
  return code.parsed;
}

bool alike(BodyCode& a, BodyCode& b) { return a.statements == b.statements && sameShape(parsedOf(a), parsedOf(b)); }

// Every BodyCode of a run of two or more is parsed on return.
std::vector<BodyRun> findRuns(std::vector<BodyCode>& code) {
  std::vector<BodyRun> runs;
  for (std::size_t k = 0; k < code.size();) {
    BodyRun run{k, k + 1, {}};
    if (k + 1 < code.size() && alike(code[k], code[k + 1])) {
      const ParsedCode& first = code[k].parsed;
      const std::size_t n = first.tokens.size();
      run.stride.assign(n, 0);
      for (std::size_t t = 0; t < n; ++t)
        if (first.tokens[t].kind == Token::Int) run.stride[t] = code[k + 1].parsed.tokens[t].value - first.tokens[t].value;
      auto follows = [&](const ParsedCode& prev, BodyCode& candidate) {
        if (!alike(code[k], candidate)) return false;
        const ParsedCode& next = candidate.parsed;
        for (std::size_t t = 0; t < n; ++t)
          if (first.tokens[t].kind == Token::Int && next.tokens[t].value - prev.tokens[t].value != run.stride[t])
            return false;
        return true;
      };
      for (run.end = k + 2; run.end < code.size() && follows(code[run.end - 1].parsed, code[run.end]);) ++run.end;
    }
    if (run.end - run.begin < kMinRun) run = BodyRun{k, k + 1, {}};
    runs.push_back(run);
    k = run.end;
  }
  return runs;
}

// The name a local of the run's first body has in the loop: cur_<what> for
// the body itself, prev_<what> for the one before it (a chain's parent), and
// so on.
std::string loopLocal(const std::string& name, int body) {
  std::size_t k = 1;
  while (std::isdigit(static_cast<unsigned char>(name[k]))) ++k;
  const int offset = std::stoi(name.substr(1, k - 1)) - body;
  const std::string what = name.substr(k + 1);
  if (offset == 0) return "cur_" + what;
  if (offset == -1) return "prev_" + what;
  return std::string("rel") + (offset < 0 ? "m" : "p") + std::to_string(std::abs(offset)) + "_" + what;
}

class DynamicsEmitter {
public:
  DynamicsEmitter(const Model& model, const CodegenOptions& options) : m_(model), o_(options) {
    CHITIN_ASSERT(o_.body_tunable.empty() || static_cast<int>(o_.body_tunable.size()) == m_.nbody,
                  "codegen: body_tunable must have nbody entries");
    CHITIN_ASSERT(o_.dof_tunable.empty() || static_cast<int>(o_.dof_tunable.size()) == m_.nv,
                  "codegen: dof_tunable must have nv entries");
    CHITIN_ASSERT(o_.body_origin.empty() || static_cast<int>(o_.body_origin.size()) == m_.nbody,
                  "codegen: body_origin must have nbody entries");
    for (int i = 0; i < m_.nbody; ++i) {
      const int parent = m_.body_parent[i];
      const JointType j = m_.body_joint[i];
      CHITIN_ASSERT(parent < i, "codegen: bodies must be ordered parent before child");
      CHITIN_ASSERT((parent < 0) == (j == JointType::Free || j == JointType::Fixed),
                    "codegen: free and fixed joints are robot bases, revolute and prismatic ones links");
      if (j == JointType::Revolute) CHITIN_ASSERT(m_.dof_axis[m_.body_v_address[i]] == 2, "codegen: revolute axis is z");
      if (j == JointType::Prismatic)
        CHITIN_ASSERT(m_.dof_axis[m_.body_v_address[i]] == 5, "codegen: prismatic axis is z");
    }
    const int n = m_.nbody;
    pose_r_.resize(n);
    pose_p_.resize(n);
    world_r_.resize(n);
    world_p_.resize(n);
    vel_.resize(n);
    bias_acc_.resize(n);
    ext_.resize(n);
    ia_.resize(n);
    pa_.resize(n);
    u_vec_.resize(n);
    d_.resize(n);
    u_.resize(n);
    acc_.resize(n);
    tau_.resize(m_.nv);
  }

  GeneratedCode run() {
    GeneratedCode out;
    out.file_name = o_.file_name;
    header();
    worldValues();
    // One function per body and pass (noinline): clang's scheduler and
    // register allocator stay fast on small functions, and what one pass
    // hands to the next goes through Data anyway (see keep()). A run of
    // alike bodies (see BodyCode above: the same statements but for indices and
    // constants) becomes one function with a loop over them instead.
    std::vector<std::string> calls;
    auto open = [&](const std::string& name, const std::string& comment) {
      w_.raw("");
      w_.raw("// " + comment);
      w_.raw("static __attribute__((noinline)) void " + name +
             "(const ChitinModelView& m, const ChitinDataView& d, const double* q, const double* v) {");
      w_.line("(void)m, (void)q, (void)v;");
      calls.push_back(name + "(m, d, q, v);");
    };
    auto function = [&](const std::string& name, const std::string& comment, auto&& body) {
      open(name, comment);
      body();
      forgetLocals();
      w_.raw("}");
    };
    // Each body's code for one pass is written as for a function of its own,
    // then cut out; alike consecutive ones are put back as one loop.
    auto pass = [&](const std::vector<int>& bodies, const std::string& what, const std::string& comment, auto&& emit) {
      std::vector<BodyCode> code;
      for (int i : bodies) {
        const std::size_t mark = w_.mark();
        emit(i);
        forgetLocals();
        code.push_back(bodyCode(i, w_.takeFrom(mark)));
      }
      for (const BodyRun& run : findRuns(code)) {
        if (run.end - run.begin == 1) {
          const BodyCode& one = code[run.begin];
          open(b(one.body, what), label(one.body) + ": " + comment);
          w_.append(one.text);
          w_.raw("}");
          continue;
        }
        const std::string name = "b" + std::to_string(code[run.begin].body) + "_to_" +
                                 std::to_string(code[run.end - 1].body) + "_" + what;
        open(name, runLabel(code, run) + ", one loop: " + comment);
        w_.append(loopCode(code, run, "k" + name));
        w_.raw("}");
      }
    };
    std::vector<int> bodies, links, bases;
    for (int i = 0; i < m_.nbody; ++i) (m_.body_parent[i] < 0 ? bases : links).push_back(i), bodies.push_back(i);
    std::vector<int> links_backward(links.rbegin(), links.rend());
    pass(bodies, "kinematics", "pose, velocity, passive joint forces", [&](int i) { kinematics(i); });
    const std::size_t contact_call = calls.size();
    if (m_.ncontact == 0)
      function("external_forces", "applied wrenches in body coordinates", [&] { externalForces(); });
    else
      externalForces();  // only points the forces at Data: the runtime's contact call writes them
    pass(bodies, "articulated_init", "spatial inertia and bias force", [&](int i) { articulatedInit(i); });
    pass(links_backward, "hand_on", "articulated inertia and bias handed to its parent",
         [&](int i) { articulatedHandOn(i); });
    pass(bases, "store_articulated", "articulated inertia of the base", [&](int i) { storeArticulated(i); });
    pass(bodies, "accelerations", "spatial acceleration, qacc", [&](int i) { accelerations(i); });

    w_.raw("");
    w_.raw("extern \"C\" void chitin_generated_dynamics(const void* model, void* data, const double* q,");
    w_.raw("                                          const double* v, int anchors) {");
    w_.line("ChitinDataView d;");
    w_.line("chitin_rt_data_view(data, &d);");
    w_.line("ChitinModelView m{};");
    if (needsModelView())
      w_.line("chitin_rt_model_view(model, &m);  // tunable values");
    else
      w_.line("(void)model;  // every value is folded");
    if (m_.ncontact == 0) w_.line("(void)anchors;  // no contact spheres");
    for (std::size_t k = 0; k < calls.size(); ++k) {
      if (k == contact_call && m_.ncontact > 0) {
        // Terrain queries and friction anchors stay in the runtime; it reads the
        // poses and velocities stored above and writes body_external_force.
        w_.line("chitin_rt_contact_forces(model, data, anchors);");
      }
      w_.line(calls[k]);
    }
    w_.raw("}");
    w_.raw("");
    checkFunction();
    out.text = w_.text();
    return out;
  }

private:
  const Model& m_;
  const CodegenOptions& o_;
  ScalarWriter w_;

  // Per body, as the generated code knows them.
  std::vector<Mat3S> pose_r_, world_r_;
  std::vector<Vec3S> pose_p_, world_p_;
  std::vector<Vec6S> vel_, bias_acc_, ext_, pa_, u_vec_, acc_;
  std::vector<Mat6S> ia_;
  std::vector<S> d_, u_;
  std::vector<S> tau_;  // total_force per dof
  Vec3S gravity_;
  S limit_stiffness_, limit_damping_, friction_velocity_;

  // Stores `value` in Data and, unless it is a known number, refers to it
  // there once the current function ends: values used by a later body or
  // pass are reloaded from Data instead of staying live (thousands of live
  // locals made clang spill and slowed its scheduler and register
  // allocator). `now`: refer to Data at once (the local's source is about to
  // be overwritten).
  void keep(const char* array, int index, S& value, bool now = false) {
    const std::string location = idx(array, index);
    if (!value.known && value.name == location) return;  // already there
    w_.store(location, value);
    if (value.known) return;
    if (now)
      value = S::variable(location);
    else
      pending_.push_back({&value, location});
  }
  // End of a generated function: its locals go out of scope.
  void forgetLocals() {
    for (auto& [value, location] : pending_) *value = S::variable(location);
    pending_.clear();
  }
  std::vector<std::pair<S*, std::string>> pending_;

  bool bodyTunable(int i) const { return !o_.body_tunable.empty() && o_.body_tunable[i]; }
  bool dofTunable(int k) const { return !o_.dof_tunable.empty() && o_.dof_tunable[k]; }
  bool needsModelView() const {
    if (o_.world_tunable) return true;
    for (int i = 0; i < m_.nbody; ++i)
      if (bodyTunable(i)) return true;
    for (int k = 0; k < m_.nv; ++k)
      if (dofTunable(k)) return true;
    return false;
  }
  std::string b(int i, const std::string& what) const { return "b" + std::to_string(i) + "_" + what; }
  std::string label(int i) const { return "body " + std::to_string(i) + " '" + m_.body_name[i] + "'"; }

  // ---------------------------------------------------------------- loops over runs

  static BodyCode bodyCode(int body, std::string text) {
    BodyCode code;
    code.body = body;
    code.text = std::move(text);
    code.statements = countStatements(code.text);
    return code;
  }

  std::string runLabel(const std::vector<BodyCode>& code, const BodyRun& run) const {
    const int first = code[run.begin].body, last = code[run.end - 1].body;
    return "bodies " + std::to_string(first) + " to " + std::to_string(last) + " ('" + m_.body_name[first] + "' to '" +
           m_.body_name[last] + "')";
  }

  // Body i's name and, when known, where it was declared.
  std::string bodyWithOrigin(int i) const {
    std::string s = "'" + m_.body_name[i] + "'";
    if (!o_.body_origin.empty() && !o_.body_origin[i].file.empty() && o_.body_origin[i].line > 0)
      s += " (" + o_.body_origin[i].file + ":" + std::to_string(o_.body_origin[i].line) + ")";
    return s;
  }

  // One loop over the run: its iteration k is the run's k-th body's code
  // with the integers that step computed from k and the literals that
  // differ read from the table `table` (see BodyCode above).
  std::string loopCode(const std::vector<BodyCode>& code, const BodyRun& run, const std::string& table) const {
    const ParsedCode& first = code[run.begin].parsed;
    const int body0 = code[run.begin].body;
    const std::size_t n = run.end - run.begin, nt = first.tokens.size();
    std::vector<int> column(nt, -1);
    int columns = 0;
    bool uses_k = false;
    for (std::size_t t = 0; t < nt; ++t) {
      const Token& tok = first.tokens[t];
      CHITIN_ASSERT(tok.kind != Token::Word || (first.text(tok) != "k" && first.text(tok) != "c"),
                    "codegen: a loop's counter or table row would hide a name of the code");
      if (tok.kind == Token::Int && run.stride[t] != 0) uses_k = true;
      if (tok.kind != Token::Real) continue;
      for (std::size_t j = run.begin + 1; j < run.end; ++j)
        if (code[j].parsed.text(code[j].parsed.tokens[t]) != first.text(tok)) {
          column[t] = columns++;
          break;
        }
    }
    uses_k = uses_k || columns > 0;

    std::string out;
    // Which bodies, in the order of the iterations.
    const int step = code[run.begin + 1].body - body0;
    bool progression = true;
    for (std::size_t j = run.begin + 1; j < run.end; ++j)
      progression = progression && code[j].body - code[j - 1].body == step;
    std::string which;
    if (progression && (step == 1 || step == -1))
      which = "body " + std::to_string(body0) + (step > 0 ? " + k" : " - k");
    else
      which = "the k-th body below";
    out += "  // " + std::to_string(n) + " alike bodies in one loop, iteration k for " + which + ":\n";
    std::string list = "  //  ";
    for (std::size_t j = run.begin; j < run.end; ++j) {
      const std::string item = " " + std::to_string(code[j].body) + " " + bodyWithOrigin(code[j].body) +
                               (j + 1 < run.end ? "," : ".");
      if (list.size() + item.size() > 110) {
        out += list + "\n";
        list = "  //  ";
      }
      list += item;
    }
    out += list + "\n";
    out += "  // The statements are body " + std::to_string(body0) + "'s (locals cur_ are the body's, prev_ the one before" +
           std::string(columns ? "); the constants that differ between the bodies are read from " + table + "[k]."
                               : "); every folded constant is the same for all of them.") +
           "\n";
    if (columns) {
      out += "  static const double " + table + "[" + std::to_string(n) + "][" + std::to_string(columns) + "] = {\n";
      for (std::size_t j = run.begin; j < run.end; ++j) {
        std::string row = "    {";
        int written = 0;
        for (std::size_t t = 0; t < nt; ++t) {
          if (column[t] < 0) continue;
          if (written) row += (written % 6 == 0) ? ",\n     " : ", ";
          row += code[j].parsed.text(code[j].parsed.tokens[t]);
          ++written;
        }
        out += row + (j + 1 < run.end ? "},\n" : "}};\n");
      }
    }
    out += "  for (int k = 0; k < " + std::to_string(n) + "; ++k) {\n";
    if (columns) out += "    const double* c = " + table + "[k];\n";
    if (!uses_k) out += "    (void)k;\n";
    std::size_t t = 0;
    for (std::size_t li = 0; li < first.lines.size(); ++li) {
      const std::string& s = first.lines[li];
      const std::size_t start = s.find_first_not_of(' ');
      if (start == std::string::npos || s.compare(start, 2, "//") == 0) continue;  // body0's comments
      if (s[start] == '#') {
        out += s + "\n";  // #line: the first statement maps to body0's declaration
        continue;
      }
      std::string line = "  ";
      std::size_t at = 0;
      for (; t < nt && first.tokens[t].line == li; ++t) {
        const Token& tok = first.tokens[t];
        const std::string text = s.substr(tok.begin, tok.end - tok.begin);
        line += s.substr(at, tok.begin - at);
        at = tok.end;
        if (tok.kind == Token::Local) {
          line += loopLocal(text, body0);
        } else if (tok.kind == Token::Int && run.stride[t] != 0) {
          const long long stride = run.stride[t];
          const std::string term = (std::llabs(stride) == 1 ? "" : std::to_string(std::llabs(stride)) + "*") + "k";
          std::string e = tok.value == 0 ? (stride < 0 ? "-" : "") + term
                                         : std::to_string(tok.value) + (stride < 0 ? " - " : " + ") + term;
          const bool subscript =
              t > 0 && first.text(first.tokens[t - 1]) == "[" && t + 1 < nt && first.text(first.tokens[t + 1]) == "]";
          line += subscript ? e : "(" + e + ")";
        } else if (column[t] >= 0) {
          line += "c[" + std::to_string(column[t]) + "]";
        } else {
          line += text;
        }
      }
      out += line + s.substr(at) + "\n";
    }
    out += "  }\n";
    return out;
  }

  void header() {
    w_.raw("// Generated by chitin's code generator (compiler/codegen/, docs/codegen.md). Do not edit.");
    w_.raw("// Right-hand side of the equations of motion for one Model: " + std::to_string(m_.nbody) +
           " bodies, nq " + std::to_string(m_.nq) + ", nv " + std::to_string(m_.nv) + ", " +
           std::to_string(m_.ncontact) + " contact spheres.");
    w_.raw("// Same contract and Data fields as chitin::forwardDynamics (runtime/src/forward_dynamics.cpp).");
    w_.raw("#include <cmath>");
    w_.raw("");
    w_.raw("#include \"chitin/generated/abi.h\"");
    w_.raw("");
    w_.raw("static_assert(CHITIN_GENERATED_ABI_VERSION == " + std::to_string(chitin_rt_abi_version()) +
           ", \"generated for another version of chitin/generated/abi.h\");");
    w_.raw("");
  }

  // A folded value, or a read of the Model when tunable.
  S modelValue(bool tunable, const std::string& array, int index, double value, const std::string& hint) {
    // A tunable value is read where it is used (m is in scope in every function).
    (void)hint;
    if (!tunable) return S::constant(value);
    return S::variable("m." + array + "[" + std::to_string(index) + "]");
  }

  void worldValues() {
    if (o_.world_tunable) {
      for (int k = 0; k < 3; ++k) gravity_[k] = S::variable(idx("m.gravity", k));
      limit_stiffness_ = S::variable("m.joint_limit_stiffness");
      limit_damping_ = S::variable("m.joint_limit_damping");
      friction_velocity_ = S::variable("m.friction_smoothing_velocity");
    } else {
      for (int k = 0; k < 3; ++k) gravity_[k] = S::constant(m_.gravity[k]);
      limit_stiffness_ = S::constant(m_.opt.joint_limit_stiffness);
      limit_damping_ = S::constant(m_.opt.joint_limit_damping);
      friction_velocity_ = S::constant(m_.opt.friction_smoothing_velocity);
    }
  }

  // ---------------------------------------------------------------- small algebra

  Vec3S matVec(const Mat3S& r, const Vec3S& x, const std::string& hint) {
    Vec3S out;
    for (int i = 0; i < 3; ++i)
      out[i] = product3(i, Term(r[i][0], x[0]), Term(r[i][1], x[1]), Term(r[i][2], x[2]), hint + std::to_string(i));
    return out;
  }
  Vec3S matTVec(const Mat3S& r, const Vec3S& x, const std::string& hint) {
    Vec3S out;
    for (int i = 0; i < 3; ++i)
      out[i] = w_.sum({Term(r[0][i], x[0]), Term(r[1][i], x[1]), Term(r[2][i], x[2])}, hint + std::to_string(i));
    return out;
  }
  // (a x b)_i = a_j b_k - a_k b_j, as Eigen's cross() computes it (one value).
  S cross(const Vec3S& a, const Vec3S& b, int i, const std::string& hint) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    return w_.sum({Term(a[j], b[k]), Term(a[k], b[j], -1)}, hint);
  }
  // x + y and x - y as one operation each.
  S add(const S& x, const S& y, const std::string& hint) { return w_.sum({Term(x), Term(y)}, hint); }
  S sub(const S& x, const S& y, const std::string& hint) { return w_.sum({Term(x), Term(y, -1)}, hint); }
  // R x for a 3x3 R and a Vec3 destination: Eigen sums it as t0 + (t1 + t2).
  // Entry `row` of a product with a column-major 3x3 left factor (Matrix3d *
  // Matrix3d or * Vector3d): Eigen 3.4 evaluates rows 0 and 1 as one SSE2
  // packet (t0 + t1 + t2, in order) and row 2 through coeff(), a reduction
  // in halves: t0 + (t1 + t2).
  S product3(int row, const Term& t0, const Term& t1, const Term& t2, const std::string& hint) {
    if (row < 2) return w_.sum({t0, t1, t2}, hint);
    const S tail = w_.sum({t1, t2}, hint + "t");
    return w_.sum({t0, Term(tail)}, hint);
  }
  static Vec3S head(const Vec6S& x) { return {x[0], x[1], x[2]}; }
  static Vec3S tail(const Vec6S& x) { return {x[3], x[4], x[5]}; }

  // ---------------------------------------------------------------- kinematics

  // The first statement of the body's block maps to its declaration.
  void mapToDeclaration(int i) {
    if (o_.body_origin.empty() || o_.body_origin[i].file.empty() || o_.body_origin[i].line == 0) return;
    w_.mapNextLine(o_.body_origin[i].file, o_.body_origin[i].line, o_.file_name);
  }

  void placement(int i, Mat3S& r, Vec3S& p) {
    const Transform& x = m_.body_joint_placement[i];
    const bool tunable = bodyTunable(i);
    for (int c = 0; c < 3; ++c)
      for (int row = 0; row < 3; ++row) {
        double value = x.rotation(row, c);
        if (!tunable && std::fabs(value) < kRotationNoise) value = 0;
        r[row][c] = modelValue(tunable, "body_joint_placement", 12 * i + row + 3 * c, value,
                               b(i, "X" + std::to_string(row) + std::to_string(c)));
      }
    for (int k = 0; k < 3; ++k)
      p[k] = modelValue(tunable, "body_joint_placement", 12 * i + 9 + k, x.translation[k], b(i, "Xp" + std::to_string(k)));
  }

  void kinematics(int i) {
    const int parent = m_.body_parent[i];
    const JointType joint = m_.body_joint[i];
    const int qa = m_.body_q_address[i], va = m_.body_v_address[i];
    w_.raw("");
    w_.raw("  // body " + std::to_string(i) + " '" + m_.body_name[i] + "': " + jointName(joint) + " joint" +
           (parent >= 0 ? ", parent '" + m_.body_name[parent] + "'" : ", robot base"));
    mapToDeclaration(i);

    Mat3S& r = pose_r_[i];
    Vec3S& p = pose_p_[i];
    switch (joint) {
      case JointType::Free: {
        for (int k = 0; k < 3; ++k) p[k] = S::variable(idx("q", qa + k));
        // Unit quaternion (w, x, y, z), as quaternionToRotation (spatial.h) normalises it.
        const std::string qw = idx("q", qa + 3), qx = idx("q", qa + 4), qy = idx("q", qa + 5), qz = idx("q", qa + 6);
        // squaredNorm of the coefficients (x, y, z, w) in SSE2 pairs: (xx + zz) + (yy + ww).
        const S n2 = w_.define(b(i, "qn2"), "(" + qx + "*" + qx + " + " + qz + "*" + qz + ") + (" + qy + "*" + qy +
                                                " + " + qw + "*" + qw + ")");
        // As Eigen's Quaternion::normalize (divide by the norm when it is > 0) and
        // toRotationMatrix, operation for operation.
        const S norm = w_.define(b(i, "qnorm"), "std::sqrt(" + n2.name + ")");
        auto unit = [&](const std::string& c, const char* hint) {
          return w_.define(b(i, hint), n2.name + " > 0 ? " + c + " / " + norm.name + " : " + c);
        };
        const S w = unit(qw, "qw"), x = unit(qx, "qx"), y = unit(qy, "qy"), z = unit(qz, "qz");
        const S tx = w_.sum({Term(x, 2)}, b(i, "tx")), ty = w_.sum({Term(y, 2)}, b(i, "ty")),
                tz = w_.sum({Term(z, 2)}, b(i, "tz"));
        auto prod = [&](const S& a, const S& c, const char* hint) { return w_.sum({Term(a, c)}, b(i, hint)); };
        const S twx = prod(tx, w, "twx"), twy = prod(ty, w, "twy"), twz = prod(tz, w, "twz");
        const S txx = prod(tx, x, "txx"), txy = prod(ty, x, "txy"), txz = prod(tz, x, "txz");
        const S tyy = prod(ty, y, "tyy"), tyz = prod(tz, y, "tyz"), tzz = prod(tz, z, "tzz");
        const S one = S::constant(1);
        r[0][0] = sub(one, add(tyy, tzz, b(i, "s00")), b(i, "R00"));
        r[0][1] = sub(txy, twz, b(i, "R01"));
        r[0][2] = add(txz, twy, b(i, "R02"));
        r[1][0] = add(txy, twz, b(i, "R10"));
        r[1][1] = sub(one, add(txx, tzz, b(i, "s11")), b(i, "R11"));
        r[1][2] = sub(tyz, twx, b(i, "R12"));
        r[2][0] = sub(txz, twy, b(i, "R20"));
        r[2][1] = add(tyz, twx, b(i, "R21"));
        r[2][2] = sub(one, add(txx, tyy, b(i, "s22")), b(i, "R22"));
        break;
      }
      case JointType::Fixed:
        placement(i, r, p);
        break;
      case JointType::Revolute: {
        // placement * RotZ(q): mixes the first two columns only.
        Mat3S x;
        placement(i, x, p);
        const S angle = S::variable(idx("q", qa));
        const S c = w_.call("cos", angle, b(i, "cos")), s = w_.call("sin", angle, b(i, "sin"));
        for (int row = 0; row < 3; ++row) {
          const std::string rs = std::to_string(row);
          r[row][0] = w_.sum({Term(c, x[row][0]), Term(s, x[row][1])}, b(i, "R" + rs + "0"));
          r[row][1] = w_.sum({Term(s, x[row][0], -1), Term(c, x[row][1])}, b(i, "R" + rs + "1"));
          r[row][2] = x[row][2];
        }
        break;
      }
      case JointType::Prismatic: {
        Vec3S p0;
        placement(i, r, p0);
        const S d = S::variable(idx("q", qa));
        for (int k = 0; k < 3; ++k) p[k] = w_.sum({Term(p0[k]), Term(r[k][2], d)}, b(i, "p" + std::to_string(k)));
        break;
      }
    }
    for (int c = 0; c < 3; ++c)
      for (int row = 0; row < 3; ++row) keep("d.body_pose_parent", 12 * i + row + 3 * c, r[row][c]);
    for (int k = 0; k < 3; ++k) keep("d.body_pose_parent", 12 * i + 9 + k, p[k]);

    // World pose.
    if (parent < 0) {
      world_r_[i] = r;
      world_p_[i] = p;
    } else {
      const Mat3S& pr = world_r_[parent];
      const Vec3S& pp = world_p_[parent];
      // As composeWorld (forward_kinematics.cpp): R_parent R, p_parent + (R_parent p).
      for (int row = 0; row < 3; ++row)
        for (int c = 0; c < 3; ++c)
          world_r_[i][row][c] = product3(row, Term(pr[row][0], r[0][c]), Term(pr[row][1], r[1][c]), Term(pr[row][2], r[2][c]),
                                         b(i, "W" + std::to_string(row) + std::to_string(c)));
      const Vec3S rp = matVec(pr, p, b(i, "Wr"));
      for (int k = 0; k < 3; ++k) world_p_[i][k] = add(pp[k], rp[k], b(i, "Wp" + std::to_string(k)));
    }
    for (int c = 0; c < 3; ++c)
      for (int row = 0; row < 3; ++row) keep("d.body_pose_world", 12 * i + row + 3 * c, world_r_[i][row][c]);
    for (int k = 0; k < 3; ++k) keep("d.body_pose_world", 12 * i + 9 + k, world_p_[i][k]);

    // Spatial velocity and velocity-product acceleration c = v x (S qd).
    Vec6S& vel = vel_[i];
    Vec6S& bias = bias_acc_[i];
    switch (joint) {
      case JointType::Free:
        for (int k = 0; k < 6; ++k) vel[k] = S::variable(idx("v", va + k));
        bias = zeros6();
        break;
      case JointType::Fixed:
        vel = zeros6();
        bias = zeros6();
        break;
      default: {
        const int axis = m_.dof_axis[va];
        const S qd = S::variable(idx("v", va));
        const Vec6S& vp = vel_[parent];
        const Vec3S ang = matTVec(r, head(vp), b(i, "w"));
        Vec3S shifted;  // vp_linear - p x vp_angular
        for (int k = 0; k < 3; ++k)
          shifted[k] = sub(vp[3 + k], cross(p, head(vp), k, b(i, "vx" + std::to_string(k))), b(i, "vs" + std::to_string(k)));
        const Vec3S lin = matTVec(r, shifted, b(i, "vl"));
        for (int k = 0; k < 3; ++k) {
          vel[k] = ang[k];
          vel[3 + k] = lin[k];
        }
        vel[axis] = w_.sum({Term(vel[axis]), Term(qd)}, b(i, "v" + std::to_string(axis)));
        bias = zeros6();
        auto crossUnit = [&](const Vec3S& x, int k, int offset) {
          // x cross (qd e_k) into bias[offset..offset+2].
          const int j1 = (k + 1) % 3, j2 = (k + 2) % 3;
          // (x cross e_k)_j1 = x_j2, (x cross e_k)_j2 = -x_j1.
          bias[offset + j1] = w_.sum({Term(qd, x[j2])}, b(i, "c" + std::to_string(offset + j1)));
          bias[offset + j2] = w_.sum({Term(qd, x[j1], -1)}, b(i, "c" + std::to_string(offset + j2)));
          bias[offset + k] = zero();
        };
        if (axis < 3) {
          crossUnit(head(vel), axis, 0);
          crossUnit(tail(vel), axis, 3);
        } else {
          crossUnit(head(vel), axis - 3, 3);
        }
      }
    }
    for (int k = 0; k < 6; ++k) keep("d.body_velocity", 6 * i + k, vel[k]);
    for (int k = 0; k < 6; ++k) keep("d.body_bias_acceleration", 6 * i + k, bias[k]);

    // Passive joint forces and the total generalized force.
    const int ndof = m_.body_dof_count[i];
    for (int k = 0; k < ndof; ++k) {
      const int dof = va + k;
      const std::string applied = idx("d.applied_force", dof);
      if (joint == JointType::Free) {
        w_.store(idx("d.passive_force", dof), zero());
        tau_[dof] = S::variable(applied);
        keep("d.total_force", dof, tau_[dof]);
        continue;
      }
      passiveForce(i, dof, S::variable(idx("q", qa)), S::variable(idx("v", dof)));
    }
  }

  void passiveForce(int i, int dof, const S& position, const S& qd) {
    const bool tunable = dofTunable(dof);
    const std::string ds = std::to_string(dof);
    const S damping = modelValue(tunable, "dof_damping", dof, m_.dof_damping[dof], "dof" + ds + "_damping");
    const S friction = modelValue(tunable, "dof_friction", dof, m_.dof_friction[dof], "dof" + ds + "_friction");
    const S lower = modelValue(tunable, "dof_lower", dof, m_.dof_lower[dof], "dof" + ds + "_lower");
    const S upper = modelValue(tunable, "dof_upper", dof, m_.dof_upper[dof], "dof" + ds + "_upper");
    const bool has_friction = tunable || m_.dof_friction[dof] > 0;
    const bool has_lower = tunable || std::isfinite(m_.dof_lower[dof]);
    const bool has_upper = tunable || std::isfinite(m_.dof_upper[dof]);
    const S viscous = w_.sum({Term(damping, qd, -1)}, b(i, "damping_force"));
    S force = viscous;
    if (has_friction || has_lower || has_upper) {
      const std::string f = w_.freshName(b(i, "passive"));
      w_.line("double " + f + " = " + ScalarWriter::operand(viscous) + ";");
      const std::string fv = ScalarWriter::operand(friction_velocity_);
      const std::string fr = ScalarWriter::operand(friction);
      if (tunable)
        w_.line("if (" + fr + " > 0) " + f + " -= " + fr + " * std::tanh(" + qd.name + " / " + fv + ");");
      else if (has_friction)
        w_.line(f + " -= " + fr + " * std::tanh(" + qd.name + " / " + fv + ");");
      const std::string x = position.name, k = ScalarWriter::operand(limit_stiffness_),
                        c = ScalarWriter::operand(limit_damping_);
      const std::string lo = ScalarWriter::operand(lower), hi = ScalarWriter::operand(upper);
      if (has_lower && has_upper) {
        w_.line("if (" + x + " < " + lo + ") " + f + " += " + k + " * (" + lo + " - " + x + ") - " + c + " * " + qd.name + ";");
        w_.line("else if (" + x + " > " + hi + ") " + f + " += " + k + " * (" + hi + " - " + x + ") - " + c + " * " + qd.name + ";");
      } else if (has_lower) {
        w_.line("if (" + x + " < " + lo + ") " + f + " += " + k + " * (" + lo + " - " + x + ") - " + c + " * " + qd.name + ";");
      } else if (has_upper) {
        w_.line("if (" + x + " > " + hi + ") " + f + " += " + k + " * (" + hi + " - " + x + ") - " + c + " * " + qd.name + ";");
      }
      force = S::variable(f);
    }
    w_.store(idx("d.passive_force", dof), force);
    tau_[dof] = w_.sum({Term(S::variable(idx("d.applied_force", dof))), Term(force)}, b(i, "tau"));
    keep("d.total_force", dof, tau_[dof]);
  }

  // ---------------------------------------------------------------- external forces

  void externalForces() {
    for (int i = 0; i < m_.nbody; ++i)
      for (int k = 0; k < 6; ++k) ext_[i][k] = S::variable(idx("d.body_external_force", 6 * i + k));
    if (m_.ncontact > 0) return;  // the runtime's contact call fills body_external_force
    // No contact: the applied wrench (world axes) in body coordinates; most
    // are zero, which the branch skips as computeContactForces does.
    std::vector<BodyCode> code;
    for (int i = 0; i < m_.nbody; ++i) {
      const std::size_t mark = w_.mark();
      const std::string f = w_.freshName(b(i, "f"));
      const std::string wr = "d.body_applied_wrench + " + std::to_string(6 * i);
      const std::string out = "d.body_external_force + " + std::to_string(6 * i);
      w_.line("const double* " + f + "_w = " + wr + ";");
      w_.line("double* " + f + " = " + out + ";");
      w_.line("if (" + f + "_w[0] == 0 && " + f + "_w[1] == 0 && " + f + "_w[2] == 0 && " + f + "_w[3] == 0 && " + f +
              "_w[4] == 0 && " + f + "_w[5] == 0) {");
      w_.line("  " + f + "[0] = " + f + "[1] = " + f + "[2] = " + f + "[3] = " + f + "[4] = " + f + "[5] = 0;");
      w_.line("} else {");
      const Mat3S& r = world_r_[i];
      for (int half = 0; half < 2; ++half)
        for (int k = 0; k < 3; ++k) {
          std::string e;
          for (int j = 0; j < 3; ++j) {
            const S& x = r[j][k];
            if (x.isZero()) continue;
            const std::string wj = f + "_w[" + std::to_string(3 * half + j) + "]";
            const bool negative = x.known && x.value < 0;
            e += e.empty() ? (negative ? "-" : "") : (negative ? " - " : " + ");
            if (!x.known)
              e += x.name + "*" + wj;
            else if (std::fabs(x.value) == 1)
              e += wj;
            else
              e += literal(std::fabs(x.value)) + "*" + wj;
          }
          w_.line("  " + f + "[" + std::to_string(3 * half + k) + "] = " + (e.empty() ? "0" : e) + ";");
        }
      w_.line("}");
      code.push_back(bodyCode(i, w_.takeFrom(mark)));
    }
    for (const BodyRun& run : findRuns(code))
      w_.append(run.end - run.begin == 1 ? code[run.begin].text
                                         : loopCode(code, run, "kApplied" + std::to_string(code[run.begin].body)));
  }

  // ---------------------------------------------------------------- articulated bodies

  void articulatedInit(int i) {
    w_.raw("  // body " + std::to_string(i) + " '" + m_.body_name[i] + "': spatial inertia, bias force");
    const bool tunable = bodyTunable(i);
    const Mat6& inertia = m_.body_spatial_inertia[i];
    Mat6S& ia = ia_[i];
    // Every entry as the Model has it (I - m c x c x need not be exactly symmetric).
    for (int c = 0; c < 6; ++c)
      for (int r = 0; r < 6; ++r)
        ia[r][c] = modelValue(tunable, "body_spatial_inertia", 36 * i + r + 6 * c, inertia(r, c),
                              b(i, "I" + std::to_string(r) + std::to_string(c)));
    // pA = v x* (I v) - f_ext.
    const Vec6S& vel = vel_[i];
    Vec6S h;
    for (int r = 0; r < 6; ++r) {
      std::vector<Term> t;
      for (int c = 0; c < 6; ++c) t.emplace_back(ia[r][c], vel[c]);
      h[r] = w_.sum(t, b(i, "h" + std::to_string(r)));
    }
    Vec6S& pa = pa_[i];
    for (int k = 0; k < 3; ++k) {  // crossForce, then -= f_ext
      const std::string ks = std::to_string(k);
      const S c1 = cross(head(vel), head(h), k, b(i, "wxn" + ks)), c2 = cross(tail(vel), tail(h), k, b(i, "vxf" + ks));
      pa[k] = sub(add(c1, c2, b(i, "vxh" + ks)), ext_[i][k], b(i, "pA" + ks));
      const S c3 = cross(head(vel), tail(h), k, b(i, "wxf" + ks));
      pa[3 + k] = sub(c3, ext_[i][3 + k], b(i, "pA" + std::to_string(3 + k)));
    }
    for (int k = 0; k < 6; ++k) keep("d.body_articulated_bias", 6 * i + k, pa[k]);
  }

  static bool exactlySymmetric(const Mat6& a) {
    for (int c = 0; c < 6; ++c)
      for (int r = 0; r < c; ++r)
        if (a(r, c) != a(c, r)) return false;
    return true;
  }

  void articulatedHandOn(int i) {
    const int parent = m_.body_parent[i];
    if (parent < 0) return;
    w_.raw("  // body " + std::to_string(i) + " '" + m_.body_name[i] + "' hands its articulated inertia to '" +
           m_.body_name[parent] + "'");
    const int dof = m_.body_v_address[i];
    const int axis = m_.dof_axis[dof];
    Mat6S& ia = ia_[i];
    const Vec6S& pa = pa_[i];
    Vec6S& u_vec = u_vec_[i];
    for (int r = 0; r < 6; ++r) u_vec[r] = ia[r][axis];
    const S armature = modelValue(dofTunable(dof), "dof_armature", dof, m_.dof_armature[dof],
                                  "dof" + std::to_string(dof) + "_armature");
    S d = w_.sum({Term(u_vec[axis]), Term(armature)}, b(i, "D"));
    w_.store(idx("d.body_dof_D", i), d);
    // Read from its own slot: without armature D names an entry of IA, which the reduction overwrites.
    if (!d.known) d = S::variable(idx("d.body_dof_D", i));
    u_[i] = w_.sum({Term(tau_[dof]), Term(pa[axis], -1)}, b(i, "u"));
    // From here on U and u are read from their own Data slots (U was a column of
    // body_articulated_inertia, which the reduction below overwrites).
    for (int r = 0; r < 6; ++r) keep("d.body_dof_U", 6 * i + r, u_vec[r], true);
    keep("d.body_dof_u", i, u_[i]);
    d_[i] = d;

    // Ia = IA - U U^T / D,  pa = pA + Ia c + U u / D.
    Vec6S scaled;
    for (int r = 0; r < 6; ++r) scaled[r] = w_.quotient(u_vec[r], d, b(i, "Us" + std::to_string(r)));
    // Every entry on its own: U_j (U_i / D) and U_i (U_j / D) can round apart,
    // so the runtime's reduced inertia is not exactly symmetric.
    Mat6S reduced;
    for (int c = 0; c < 6; ++c)
      for (int r = 0; r < 6; ++r)
        reduced[r][c] = w_.sum({Term(ia[r][c]), Term(u_vec[c], scaled[r], -1)}, b(i, "Ia" + std::to_string(r) + std::to_string(c)));
    // Stored in Data as the runtime does: IA - U U^T / D once handed on.
    for (int cc = 0; cc < 6; ++cc)
      for (int r = 0; r < 6; ++r) {
        ia[r][cc] = reduced[r][cc];
        keep("d.body_articulated_inertia", 36 * i + r + 6 * cc, ia[r][cc]);
      }
    const S u_over_d = w_.quotient(u_[i], d, b(i, "uD"));
    const Vec6S& c = bias_acc_[i];
    Vec6S through;
    for (int r = 0; r < 6; ++r) {
      const std::string rs = std::to_string(r);
      S t = w_.sum({Term(pa[r]), Term(u_vec[r], u_over_d)}, b(i, "pb" + rs));
      // += Ia.col(0) c0 + Ia.col(1) c1 (revolute), += Ia.col(3) c3 + Ia.col(4) c4.
      if (axis == 2)
        t = add(t, w_.sum({Term(reduced[r][0], c[0]), Term(reduced[r][1], c[1])}, b(i, "pc" + rs)), b(i, "pd" + rs));
      CHITIN_ASSERT(axis == 2 || axis == 5, "codegen: joint axis is z");
      t = add(t, w_.sum({Term(reduced[r][3], c[3]), Term(reduced[r][4], c[4])}, b(i, "pe" + rs)), b(i, "pa" + rs));
      through[r] = t;
    }

    // Parent += X^T Ia X (as TransformTpl::addInertiaToParent), pA_parent += X^* pa.
    const Mat3S& rot = pose_r_[i];
    const Vec3S& p = pose_p_[i];
    auto block = [&](int r0, int c0) {
      Mat3S out;
      for (int r = 0; r < 3; ++r)
        for (int cc = 0; cc < 3; ++cc) out[r][cc] = reduced[r0 + r][c0 + cc];
      return out;
    };
    // R S R^T for symmetric S (upper triangle, mirrored) and R B R^T for any B.
    auto rotate = [&](const Mat3S& s, bool symmetric, const std::string& name) {
      Mat3S t, out;
      for (int r = 0; r < 3; ++r)
        for (int cc = 0; cc < 3; ++cc)
          t[r][cc] = product3(r, Term(rot[r][0], s[0][cc]), Term(rot[r][1], s[1][cc]), Term(rot[r][2], s[2][cc]),
                            b(i, name + "t" + std::to_string(r) + std::to_string(cc)));
      for (int r = 0; r < 3; ++r)
        for (int cc = symmetric ? r : 0; cc < 3; ++cc) {
          // rotateSymmetric writes this sum out (in order); b = t R^T is an Eigen product.
          const std::string h = b(i, name + std::to_string(r) + std::to_string(cc));
          out[r][cc] = symmetric ? w_.sum({Term(t[r][0], rot[cc][0]), Term(t[r][1], rot[cc][1]), Term(t[r][2], rot[cc][2])}, h)
                                 : product3(r, Term(t[r][0], rot[cc][0]), Term(t[r][1], rot[cc][1]), Term(t[r][2], rot[cc][2]), h);
          if (symmetric) out[cc][r] = out[r][cc];
        }
      return out;
    };
    const Mat3S a = rotate(block(0, 0), true, "ra");
    const Mat3S dd = rotate(block(3, 3), true, "rd");
    const Mat3S bb = rotate(block(0, 3), false, "rb");
    const S &px = p[0], &py = p[1], &pz = p[2];
    Mat3S tr;
    for (int j = 0; j < 3; ++j) {
      const std::string js = std::to_string(j);
      tr[0][j] = w_.sum({Term(bb[0][j]), Term(pz, dd[1][j], -1), Term(py, dd[2][j])}, b(i, "tr0" + js));
      tr[1][j] = w_.sum({Term(bb[1][j]), Term(pz, dd[0][j]), Term(px, dd[2][j], -1)}, b(i, "tr1" + js));
      tr[2][j] = w_.sum({Term(bb[2][j]), Term(py, dd[0][j], -1), Term(px, dd[1][j])}, b(i, "tr2" + js));
    }
    Mat6S& target = ia_[parent];
    const std::string pre = "b" + std::to_string(parent) + "_IA";
    // out(r, cc) += x and out(cc, r) += x, each from its own entry (the
    // parent's inertia need not be exactly symmetric).
    // Symmetric contributions keep an exactly symmetric spatial inertia
    // symmetric: then one sum serves both entries.
    const bool symmetric_parent = !bodyTunable(parent) && exactlySymmetric(m_.body_spatial_inertia[parent]);
    auto accumulate = [&](int r, int cc, std::vector<Term> t) {
      const std::vector<Term> added = t;
      t.insert(t.begin(), Term(target[cc][r]));
      target[cc][r] = w_.sum(t, pre + std::to_string(cc) + std::to_string(r));
      keep("d.body_articulated_inertia", 36 * parent + cc + 6 * r, target[cc][r]);
      if (r == cc) return;
      if (symmetric_parent) {
        target[r][cc] = target[cc][r];
        keep("d.body_articulated_inertia", 36 * parent + r + 6 * cc, target[r][cc]);
        return;
      }
      std::vector<Term> u = added;
      u.insert(u.begin(), Term(target[r][cc]));
      target[r][cc] = w_.sum(u, pre + std::to_string(r) + std::to_string(cc));
      keep("d.body_articulated_inertia", 36 * parent + r + 6 * cc, target[r][cc]);
    };
    for (int r = 0; r < 3; ++r)
      for (int j = r; j < 3; ++j) {
        const std::string rj = std::to_string(r) + std::to_string(j);
        std::vector<Term> pbt, trp;
        // (P b^T)(r, j)
        switch (r) {
          case 0: pbt = {Term(py, bb[j][2]), Term(pz, bb[j][1], -1)}; break;
          case 1: pbt = {Term(pz, bb[j][0]), Term(px, bb[j][2], -1)}; break;
          default: pbt = {Term(px, bb[j][1]), Term(py, bb[j][0], -1)}; break;
        }
        // (tr P)(r, j)
        switch (j) {
          case 0: trp = {Term(pz, tr[r][1]), Term(py, tr[r][2], -1)}; break;
          case 1: trp = {Term(px, tr[r][2]), Term(pz, tr[r][0], -1)}; break;
          default: trp = {Term(py, tr[r][0]), Term(px, tr[r][1], -1)}; break;
        }
        // tl = a + P b^T - tr P, then added to the parent's entry.
        const S tl = sub(add(a[r][j], w_.sum(pbt, b(i, "pbt" + rj)), b(i, "tla" + rj)), w_.sum(trp, b(i, "trp" + rj)),
                         b(i, "tl" + rj));
        accumulate(r, j, {Term(tl)});
      }
    for (int r = 0; r < 3; ++r)
      for (int j = 0; j < 3; ++j) accumulate(r, j + 3, {Term(tr[r][j])});
    for (int r = 0; r < 3; ++r)
      for (int j = r; j < 3; ++j) accumulate(r + 3, j + 3, {Term(dd[r][j])});

    // Force to the parent: f_lin' = R f_lin; f_ang' = R f_ang + p x f_lin'.
    const Vec3S f_lin = matVec(rot, tail(through), b(i, "fl"));
    const Vec3S f_ang = matVec(rot, head(through), b(i, "fa"));
    Vec6S& ppa = pa_[parent];
    const std::string ppre = "b" + std::to_string(parent) + "_pA";
    for (int k = 0; k < 3; ++k) {
      const S fa = add(f_ang[k], cross(p, f_lin, k, b(i, "px" + std::to_string(k))), b(i, "fA" + std::to_string(k)));
      ppa[k] = add(ppa[k], fa, ppre + std::to_string(k));
      keep("d.body_articulated_bias", 6 * parent + k, ppa[k]);
      ppa[3 + k] = w_.sum({Term(ppa[3 + k]), Term(f_lin[k])}, ppre + std::to_string(3 + k));
      keep("d.body_articulated_bias", 6 * parent + 3 + k, ppa[3 + k]);
    }
  }

  void storeArticulated(int i) {
    if (m_.body_parent[i] >= 0) return;  // links stored their reduced inertia when handing it on
    for (int c = 0; c < 6; ++c)
      for (int r = 0; r < 6; ++r) keep("d.body_articulated_inertia", 36 * i + r + 6 * c, ia_[i][r][c]);
    // pA is in Data since articulatedInit.
  }

  // ---------------------------------------------------------------- accelerations

  // x = A^-1 rhs for the symmetric positive definite 6x6 A, as Eigen 3.4's
  // A.llt().solve(rhs) computes it: LLT.h unblocked (x - sum of squares, a
  // gemv subtracted, a division by the pivot), then SolveTriangular.h
  // unrolled for a fixed 6-vector: L y = rhs with the row sums reduced in
  // halves (strided rows, scalar), L^T x = y with them reduced in SSE2 pairs.
  S seqSum(const std::vector<S>& a, const std::vector<S>& c, const std::string& hint) {
    S out = w_.sum({Term(a[0], c[0])}, hint + "_0");
    for (std::size_t k = 1; k < a.size(); ++k) out = w_.sum({Term(out), Term(a[k], c[k])}, hint + "_" + std::to_string(k));
    return out;
  }
  S halvesSum(const std::vector<S>& p, int start, int n, const std::string& hint) {
    if (n == 1) return p[start];
    const int h = n / 2;
    const S left = halvesSum(p, start, h, hint + "l"), right = halvesSum(p, start + h, n - h, hint + "r");
    return add(left, right, hint);
  }
  std::pair<S, S> packetSum(const std::vector<S>& p, int packet, int count, const std::string& hint) {
    if (count == 1) return {p[2 * packet], p[2 * packet + 1]};
    const int h = count / 2;
    const auto l = packetSum(p, packet, h, hint + "l"), r = packetSum(p, packet + h, count - h, hint + "r");
    return {add(l.first, r.first, hint + "a"), add(l.second, r.second, hint + "b")};
  }
  S vectorSum(const std::vector<S>& p, const std::string& hint) {
    const int n = static_cast<int>(p.size());
    if (n == 1) return p[0];
    const auto lanes = packetSum(p, 0, n / 2, hint);
    S out = add(lanes.first, lanes.second, hint);
    if (n % 2) out = add(out, p[n - 1], hint + "t");
    return out;
  }

  Vec6S solve6(const Mat6S& a, const Vec6S& rhs, int i) {
    Mat6S l;
    for (int k = 0; k < 6; ++k) {
      const std::string ks = std::to_string(k);
      S x = a[k][k];
      if (k > 0) {
        std::vector<S> row(l[k].begin(), l[k].begin() + k);
        x = sub(x, seqSum(row, row, b(i, "Lq" + ks)), b(i, "Lp" + ks));
      }
      // Known for a free base without links: its inertia is the body's own.
      l[k][k] = w_.call("sqrt", x, b(i, "L" + ks + ks));
      for (int r = k + 1; r < 6; ++r) {
        const std::string rk = std::to_string(r) + ks;
        S v = a[r][k];
        if (k > 0) {
          std::vector<S> lr(l[r].begin(), l[r].begin() + k), lk(l[k].begin(), l[k].begin() + k);
          v = sub(v, seqSum(lr, lk, b(i, "Lg" + rk)), b(i, "Ln" + rk));
        }
        l[r][k] = w_.quotient(v, l[k][k], b(i, "L" + rk));
      }
    }
    Vec6S y, x;
    for (int r = 0; r < 6; ++r) {  // L y = rhs
      const std::string rs = std::to_string(r);
      S t = rhs[r];
      if (r > 0) {
        std::vector<S> p;
        for (int k = 0; k < r; ++k) p.push_back(w_.sum({Term(l[r][k], y[k])}, b(i, "yp" + rs + std::to_string(k))));
        t = sub(t, halvesSum(p, 0, r, b(i, "yh" + rs)), b(i, "ys" + rs));
      }
      y[r] = w_.quotient(t, l[r][r], b(i, "y" + rs));
    }
    for (int r = 5; r >= 0; --r) {  // L^T x = y
      const std::string rs = std::to_string(r);
      S t = y[r];
      if (r < 5) {
        std::vector<S> p;
        for (int k = r + 1; k < 6; ++k) p.push_back(w_.sum({Term(l[k][r], x[k])}, b(i, "xp" + rs + std::to_string(k))));
        t = sub(t, vectorSum(p, b(i, "xh" + rs)), b(i, "xs" + rs));
      }
      x[r] = w_.quotient(t, l[r][r], b(i, "a" + rs));
    }
    return x;
  }

  void accelerations(int i) {
    const int parent = m_.body_parent[i];
    const int va = m_.body_v_address[i];
    const Mat3S& r = pose_r_[i];
    const Vec3S& p = pose_p_[i];
    Vec6S& a = acc_[i];
    w_.raw("  // body " + std::to_string(i) + " '" + m_.body_name[i] + "'");
    if (parent < 0) {
      // Gravity as an upward acceleration of the world, in body coordinates: [0; R^T (-g)].
      const Vec3S minus_g = {w_.sum({Term(gravity_[0], -1)}, "minus_g0"), w_.sum({Term(gravity_[1], -1)}, "minus_g1"),
                             w_.sum({Term(gravity_[2], -1)}, "minus_g2")};
      const Vec3S g_lin = matTVec(r, minus_g, b(i, "ag"));
      const Vec6S g_acc = {zero(), zero(), zero(), g_lin[0], g_lin[1], g_lin[2]};
      if (m_.body_joint[i] == JointType::Free) {
        Vec6S rhs;
        for (int k = 0; k < 6; ++k)
          rhs[k] = w_.sum({Term(tau_[va + k]), Term(pa_[i][k], -1)}, b(i, "rhs" + std::to_string(k)));
        a = solve6(ia_[i], rhs, i);
        for (int k = 0; k < 6; ++k)
          w_.store(idx("d.qacc", va + k), w_.sum({Term(a[k]), Term(g_acc[k], -1)}, b(i, "qdd" + std::to_string(k))));
      } else {
        a = g_acc;
      }
    } else {
      // a = X a_parent + c;  qdd = (u - U . a) / D;  a += qdd e_axis.
      const Vec6S& ap = acc_[parent];
      const Vec3S ang = matTVec(r, head(ap), b(i, "aa"));
      Vec3S shifted;
      for (int k = 0; k < 3; ++k)
        shifted[k] = sub(ap[3 + k], cross(p, head(ap), k, b(i, "ax" + std::to_string(k))), b(i, "as" + std::to_string(k)));
      const Vec3S lin = matTVec(r, shifted, b(i, "al"));
      const Vec6S& c = bias_acc_[i];
      for (int k = 0; k < 3; ++k) {
        a[k] = w_.sum({Term(ang[k]), Term(c[k])}, b(i, "a" + std::to_string(k)));
        a[3 + k] = w_.sum({Term(lin[k]), Term(c[3 + k])}, b(i, "a" + std::to_string(3 + k)));
      }
      const int axis = m_.dof_axis[va];
      // U.dot(a) as Eigen reduces six doubles in SSE2 pairs: lanes (0 + (2 + 4)) and (1 + (3 + 5)), added.
      const Vec6S& uv = u_vec_[i];
      auto lane = [&](int k, const char* hint) {
        const S inner = w_.sum({Term(uv[k + 2], a[k + 2]), Term(uv[k + 4], a[k + 4])}, b(i, std::string(hint) + "i"));
        return w_.sum({Term(uv[k], a[k]), Term(inner)}, b(i, hint));
      };
      const S dot = add(lane(0, "Ua0"), lane(1, "Ua1"), b(i, "Ua"));
      const S numerator = sub(u_[i], dot, b(i, "qddn"));
      // Divide by the stored D rather than keep D alive from the backward pass.
      const S qdd = w_.quotient(numerator, d_[i].known ? d_[i] : S::variable(idx("d.body_dof_D", i)), b(i, "qdd"));
      w_.store(idx("d.qacc", va), qdd);
      a[axis] = w_.sum({Term(a[axis]), Term(qdd)}, b(i, "a" + std::to_string(axis)));
    }
    for (int k = 0; k < 6; ++k) keep("d.body_acceleration", 6 * i + k, a[k]);
  }

  // ---------------------------------------------------------------- check

  template <typename Get>
  std::string table(int n, Get get) {
    std::string s;
    for (int k = 0; k < n; ++k) {
      if (k) s += (k % 6 == 0) ? ",\n    " : ", ";
      s += get(k);
    }
    return "{\n    " + (s.empty() ? std::string("0") : s) + "}";
  }

  void checkFunction() {
    const int nb = m_.nbody, nv = m_.nv, nc = m_.ncontact;
    auto intTable = [&](const char* name, const std::vector<int>& values) {
      w_.raw("static const int " + std::string(name) + "[] = " +
             table(static_cast<int>(values.size()), [&](int k) { return std::to_string(values[k]); }) + ";");
    };
    auto doubleTable = [&](const char* name, int n, auto get) {
      w_.raw("static const double " + std::string(name) + "[] = " + table(n, [&](int k) { return literal(get(k)); }) + ";");
    };
    w_.raw("// ---------------- what chitin_generated_check compares with the Model");
    std::vector<int> joints(nb);
    for (int i = 0; i < nb; ++i) joints[i] = static_cast<int>(m_.body_joint[i]);
    intTable("kBodyParent", m_.body_parent);
    intTable("kBodyJoint", joints);
    intTable("kBodyQAddress", m_.body_q_address);
    intTable("kBodyVAddress", m_.body_v_address);
    intTable("kDofAxis", m_.dof_axis);
    intTable("kContactBody", m_.contact_body);
    std::vector<int> body_tunable(nb), dof_tunable(nv);
    for (int i = 0; i < nb; ++i) body_tunable[i] = bodyTunable(i);
    for (int k = 0; k < nv; ++k) dof_tunable[k] = dofTunable(k);
    intTable("kBodyTunable", body_tunable);
    intTable("kDofTunable", dof_tunable);
    w_.raw("static const char* const kBodyLabel[] = " +
           table(nb, [&](int i) { return stringLiteral("body '" + m_.body_name[i] + "'"); }) + ";");
    w_.raw("static const char* const kDofLabel[] = " +
           table(nv, [&](int k) { return stringLiteral(m_.dofDescription(k)); }) + ";");
    doubleTable("kBodyMass", nb, [&](int k) { return m_.body_mass[k]; });
    doubleTable("kBodyCom", 3 * nb, [&](int k) { return m_.body_com[k / 3][k % 3]; });
    doubleTable("kBodyInertia", 9 * nb, [&](int k) { return m_.body_inertia[k / 9](k % 9 % 3, k % 9 / 3); });
    doubleTable("kBodySpatialInertia", 36 * nb,
                [&](int k) { return m_.body_spatial_inertia[k / 36](k % 36 % 6, k % 36 / 6); });
    doubleTable("kBodyPlacement", 12 * nb, [&](int k) {
      const Transform& x = m_.body_joint_placement[k / 12];
      const int e = k % 12;
      return e < 9 ? x.rotation(e % 3, e / 3) : x.translation[e - 9];
    });
    doubleTable("kDofDamping", nv, [&](int k) { return m_.dof_damping[k]; });
    doubleTable("kDofFriction", nv, [&](int k) { return m_.dof_friction[k]; });
    doubleTable("kDofArmature", nv, [&](int k) { return m_.dof_armature[k]; });
    doubleTable("kDofLower", nv, [&](int k) { return m_.dof_lower[k]; });
    doubleTable("kDofUpper", nv, [&](int k) { return m_.dof_upper[k]; });
    w_.raw("");
    w_.raw("extern \"C\" const char* chitin_generated_check(const void* model) {");
    w_.line("ChitinModelView m;");
    w_.line("chitin_rt_model_view(model, &m);");
    w_.line("if (m.nq != " + std::to_string(m_.nq) + " || m.nv != " + std::to_string(nv) +
            " || m.nbody != " + std::to_string(nb) + " || m.ncontact != " + std::to_string(nc) + ")");
    w_.line("  return \"the Model's sizes (nq, nv, bodies, contacts) differ from the ones this code was generated for; generate it again\";");
    w_.line("for (int i = 0; i < " + std::to_string(nb) + "; ++i)");
    w_.line("  if (m.body_parent[i] != kBodyParent[i] || m.body_joint[i] != kBodyJoint[i] ||");
    w_.line("      m.body_q_address[i] != kBodyQAddress[i] || m.body_v_address[i] != kBodyVAddress[i])");
    w_.line("    return \"the Model's tree (parents, joints, state layout) differs from the one this code was generated for; generate it again\";");
    w_.line("for (int k = 0; k < " + std::to_string(nv) + "; ++k)");
    w_.line("  if (m.dof_axis[k] != kDofAxis[k]) return \"the Model's joint axes differ from the ones this code was generated for; generate it again\";");
    w_.line("for (int c = 0; c < " + std::to_string(nc) + "; ++c)");
    w_.line("  if (m.contact_body[c] != kContactBody[c]) return \"the Model's contact spheres sit on other bodies than this code was generated for; generate it again\";");
    w_.line("for (int i = 0; i < " + std::to_string(nb) + "; ++i) {");
    w_.line("  if (kBodyTunable[i]) continue;");
    w_.line("  if (m.body_mass[i] != kBodyMass[i]) return chitin_rt_mismatch(kBodyLabel[i], \"mass\", m.body_mass[i], kBodyMass[i]);");
    w_.line("  for (int k = 3 * i; k < 3 * i + 3; ++k)");
    w_.line("    if (m.body_com[k] != kBodyCom[k]) return chitin_rt_mismatch(kBodyLabel[i], \"centre of mass\", m.body_com[k], kBodyCom[k]);");
    w_.line("  for (int k = 9 * i; k < 9 * i + 9; ++k)");
    w_.line("    if (m.body_inertia[k] != kBodyInertia[k]) return chitin_rt_mismatch(kBodyLabel[i], \"inertia\", m.body_inertia[k], kBodyInertia[k]);");
    w_.line("  for (int k = 36 * i; k < 36 * i + 36; ++k)");
    w_.line("    if (m.body_spatial_inertia[k] != kBodySpatialInertia[k]) return chitin_rt_mismatch(kBodyLabel[i], \"spatial inertia\", m.body_spatial_inertia[k], kBodySpatialInertia[k]);");
    w_.line("  for (int k = 12 * i; k < 12 * i + 12; ++k)");
    w_.line("    if (m.body_joint_placement[k] != kBodyPlacement[k]) return chitin_rt_mismatch(kBodyLabel[i], \"joint placement\", m.body_joint_placement[k], kBodyPlacement[k]);");
    w_.line("}");
    w_.line("for (int k = 0; k < " + std::to_string(nv) + "; ++k) {");
    w_.line("  if (kDofTunable[k]) continue;");
    w_.line("  if (m.dof_damping[k] != kDofDamping[k]) return chitin_rt_mismatch(kDofLabel[k], \"damping\", m.dof_damping[k], kDofDamping[k]);");
    w_.line("  if (m.dof_friction[k] != kDofFriction[k]) return chitin_rt_mismatch(kDofLabel[k], \"friction\", m.dof_friction[k], kDofFriction[k]);");
    w_.line("  if (m.dof_armature[k] != kDofArmature[k]) return chitin_rt_mismatch(kDofLabel[k], \"armature\", m.dof_armature[k], kDofArmature[k]);");
    w_.line("  if (m.dof_lower[k] != kDofLower[k]) return chitin_rt_mismatch(kDofLabel[k], \"lower limit\", m.dof_lower[k], kDofLower[k]);");
    w_.line("  if (m.dof_upper[k] != kDofUpper[k]) return chitin_rt_mismatch(kDofLabel[k], \"upper limit\", m.dof_upper[k], kDofUpper[k]);");
    w_.line("}");
    if (!o_.world_tunable) {
      for (int k = 0; k < 3; ++k)
        w_.line("if (m.gravity[" + std::to_string(k) + "] != " + literal(m_.gravity[k]) +
                ") return chitin_rt_mismatch(\"world\", \"gravity\", m.gravity[" + std::to_string(k) + "], " +
                literal(m_.gravity[k]) + ");");
      auto option = [&](const char* field, const char* what, double value) {
        w_.line(std::string("if (m.") + field + " != " + literal(value) + ") return chitin_rt_mismatch(\"options\", \"" +
                what + "\", m." + field + ", " + literal(value) + ");");
      };
      option("joint_limit_stiffness", "joint limit stiffness", m_.opt.joint_limit_stiffness);
      option("joint_limit_damping", "joint limit damping", m_.opt.joint_limit_damping);
      option("friction_smoothing_velocity", "friction smoothing velocity", m_.opt.friction_smoothing_velocity);
    }
    w_.line("return nullptr;");
    w_.raw("}");
  }
};

}  // namespace

GeneratedCode emitDynamics(const Model& model, const CodegenOptions& options) {
  return DynamicsEmitter(model, options).run();
}

}  // namespace chitin::codegen
