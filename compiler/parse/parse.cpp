// The parser's entry points: checks, then ANTLR in two stages, then the AST.
//
// Stage 1 parses with SLL prediction and bails out at the first error: fast,
// and enough for nearly every valid file. Only if it fails does stage 2 parse
// again with full LL prediction and chitin's error strategy, which recovers
// and reports the errors.
//
// For a whole file, stage 1 first runs without a parse tree: one top-level
// statement at a time, with the AST built from the parser's rule events
// (builder.h), and each statement's rule contexts freed once it is built.
// (The tree of a big file is several times the size of its AST.) Anything
// that would be reported (a syntax error, a number out of range, an
// expression too deep) abandons that and parses again the classic way, with
// a tree and the Transformer, so that diagnostics come from one place.
//
// A big file is cut into pieces after top-level statements (checkTokens finds
// the places), and the pieces are parsed on several threads at once, each
// thread taking the next piece when it is done with one, with its own token
// window, builder and prediction cache. The AST parts are joined in order. If
// any piece fails, the whole file is parsed again the classic way.
#include "parse/parse.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <memory>
#include <mutex>
#include <new>
#include <system_error>
#include <thread>

#include "ChitinParser.h"
#include "antlr4-runtime.h"
#include "parse/builder.h"
#include "parse/error_strategy.h"
#include "parse/internal.h"
#include "parse/lexer.h"
#include "parse/parse_check.h"
#include "parse/transformer.h"
#include "support/internal_error.h"

namespace chitin {
namespace {

using namespace parse_detail;
using chitin_antlr::ChitinParser;

enum class EntryRule { File, Expression };

// The prediction of a parser whose DFA no other thread uses. ANTLR 4.9 guards
// every DFA edge lookup with one process-wide lock (a mutex and a condition
// variable, taken and released for each lookup by every parser in the
// process); with a DFA of its own a thread can read its edges without it.
// Adding states and edges still takes ANTLR's locks, which is rare once the
// DFA is warm.
class OwnDfaSimulator final : public antlr4::atn::ParserATNSimulator {
public:
  using ParserATNSimulator::ParserATNSimulator;

protected:
  antlr4::dfa::DFAState* getExistingTargetState(antlr4::dfa::DFAState* previous, std::size_t t) override {
    auto it = previous->edges.find(t);
    return it == previous->edges.end() ? nullptr : it->second;
  }
};

// The generated parser, with leaf nodes of the parse tree placed in one array
// instead of one heap allocation each (ANTLR's Parser::createTerminalNode,
// which also records every leaf in the parser's tracker). Each token becomes at
// most one leaf while the parse goes well, so an array of one slot per token
// is enough; leaves made during error recovery (ErrorNodes) and anything past
// the array go through ANTLR's own consume().
//
// Given an AstBuilder, it builds no tree at all and reports every rule it
// enters and leaves to the builder instead (the runtime reports rule events
// only while some parse listener is registered, so a silent one is).
//
// Given a Dfa, it predicts with that cache (OwnDfaSimulator) instead of the
// generated parser's shared one.
class ChitinTreeParser final : public ChitinParser {
public:
  /// A parser's prediction cache (DFA) of its own, for a second thread.
  /// ANTLR 4.9's shared cache is not safe to fill from two threads at once.
  struct Dfa {
    std::vector<antlr4::dfa::DFA> decisions;
    antlr4::atn::PredictionContextCache contexts;
  };

  ChitinTreeParser(antlr4::TokenStream* tokens, AstBuilder* builder = nullptr, Dfa* dfa = nullptr)
      : ChitinParser(tokens), builder_(builder) {
    if (dfa != nullptr) {
      const antlr4::atn::ATN& atn = getATN();
      if (dfa->decisions.empty()) {
        dfa->decisions.reserve(atn.getNumberOfDecisions());
        for (std::size_t i = 0; i < atn.getNumberOfDecisions(); ++i)
          dfa->decisions.emplace_back(atn.getDecisionState(i), i);
      }
      delete _interpreter;
      _interpreter = new OwnDfaSimulator(this, atn, dfa->decisions, dfa->contexts);
    }
    if (builder_ != nullptr) {
      setBuildParseTree(false);
      addParseListener(&silent_);
      return;
    }
    leaves_.reset(new Slot[tokens->size()]);
    capacity_ = tokens->size();
  }
  ~ChitinTreeParser() override {
    for (std::size_t i = 0; i < used_; ++i) leaf(i)->~TerminalNodeImpl();
  }

  // Rule events go to the builder. While an exception unwinds the parser
  // (stage 1 bailing out) they are dropped: the builder's result is discarded.
  void triggerEnterRuleEvent() override {
    if (builder_ == nullptr) return ChitinParser::triggerEnterRuleEvent();
    if (std::uncaught_exceptions() == 0) builder_->enter();
  }
  void triggerExitRuleEvent() override {
    if (builder_ == nullptr) return ChitinParser::triggerExitRuleEvent();
    if (std::uncaught_exceptions() == 0) builder_->exit(_ctx, _input->LT(-1));
  }

  antlr4::Token* consume() override {
    if (builder_ != nullptr) {  // no tree: no leaf either
      antlr4::Token* t = getCurrentToken();
      if (t->getType() != antlr4::Token::EOF) _input->consume();
      return t;
    }
    if (used_ == capacity_ || !_buildParseTrees || !_parseListeners.empty() || _errHandler->inErrorRecoveryMode(this))
      return ChitinParser::consume();
    // What Parser::consume does on this path, with the node in the array.
    antlr4::Token* t = getCurrentToken();
    if (t->getType() != antlr4::Token::EOF) _input->consume();
    antlr4::tree::TerminalNodeImpl* node = new (&leaves_[used_]) antlr4::tree::TerminalNodeImpl(t);
    ++used_;
    _ctx->addChild(node);
    return t;
  }

private:
  struct Slot {
    alignas(antlr4::tree::TerminalNodeImpl) unsigned char bytes[sizeof(antlr4::tree::TerminalNodeImpl)];
  };
  antlr4::tree::TerminalNodeImpl* leaf(std::size_t i) {
    return std::launder(reinterpret_cast<antlr4::tree::TerminalNodeImpl*>(&leaves_[i]));
  }

  struct Silent final : antlr4::tree::ParseTreeListener {
    void visitTerminal(antlr4::tree::TerminalNode*) override {}
    void visitErrorNode(antlr4::tree::ErrorNode*) override {}
    void enterEveryRule(antlr4::ParserRuleContext*) override {}
    void exitEveryRule(antlr4::ParserRuleContext*) override {}
  };

  AstBuilder* builder_;
  Silent silent_;
  std::unique_ptr<Slot[]> leaves_;  // uninitialised: pages are touched only as leaves are made
  std::size_t capacity_ = 0;
  std::size_t used_ = 0;
};

constexpr std::size_t kMaxReservedStatements = std::size_t{1} << 20;

// Files at least this big are parsed in pieces on several threads (when the
// machine has several cores): below it, starting a thread costs more than it saves.
constexpr std::size_t kSplitBytes = 256 * 1024;
constexpr unsigned kMaxParseThreads = 8;
// Pieces per thread. Threads take pieces in turn, so a thread on a slower core
// (a busy hyperthread sibling, a virtual CPU the host is using: on the 2-core
// VM this was measured on, one core ran at about half the speed of the other
// for seconds at a time) parses fewer pieces instead of holding the others up.
constexpr std::size_t kPiecesPerThread = 6;

// How many threads parse a file of `bytes` along `path` (ParsePath::Split:
// two, however small; ParsePath::Streaming: one, however big).
unsigned parseThreads(std::size_t bytes, ParsePath path) {
  if (path == ParsePath::Split) return 2;
  if (path == ParsePath::Streaming || bytes < kSplitBytes) return 1;
  return std::clamp(std::thread::hardware_concurrency(), 1u, kMaxParseThreads);
}

// Prediction caches for second threads, kept warm from one parse to the next.
// Each is used by one thread at a time.
class DfaPool {
public:
  std::unique_ptr<ChitinTreeParser::Dfa> take() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (free_.empty()) return std::make_unique<ChitinTreeParser::Dfa>();
    std::unique_ptr<ChitinTreeParser::Dfa> dfa = std::move(free_.back());
    free_.pop_back();
    return dfa;
  }
  void give(std::unique_ptr<ChitinTreeParser::Dfa> dfa) {
    std::lock_guard<std::mutex> lock(mutex_);
    free_.push_back(std::move(dfa));
  }

private:
  std::mutex mutex_;
  std::vector<std::unique_ptr<ChitinTreeParser::Dfa>> free_;
};

DfaPool& dfaPool() {
  static DfaPool* pool = new DfaPool;  // never destroyed: a thread may still return one at exit
  return *pool;
}

// ANTLR computes the tokens that may follow each ATN state lazily, behind a
// check of a plain flag (ATN::nextTokens). Computing them all on this thread
// before a helper thread starts means the threads only ever read them.
// (The ATN is the generated parser's, shared by all its instances.)
void computeNextTokensOnce(antlr4::TokenStream& tokens) {
  static std::once_flag once;
  std::call_once(once, [&tokens] {
    ChitinTreeParser parser(&tokens);
    const antlr4::atn::ATN& atn = parser.getATN();
    for (antlr4::atn::ATNState* state : atn.states)
      if (state != nullptr) atn.nextTokens(state);
  });
}

// Stage 1 without a parse tree (see the top of this file) on the statements
// from the window's current token up to token `stop` (or to the end of the
// file), appended to `out`. False: parse again the classic way.
bool parseStreaming(TokenWindow& tokens, const PositionMap& positions, std::vector<ast::Statement>& out,
                    std::size_t stop = static_cast<std::size_t>(-1), ChitinTreeParser::Dfa* dfa = nullptr) {
  AstBuilder builder(tokens, positions);
  ChitinTreeParser parser(&tokens, &builder, dfa);
  parser.removeErrorListeners();
  parser.getInterpreter<antlr4::atn::ParserATNSimulator>()->setPredictionMode(antlr4::atn::PredictionMode::SLL);
  parser.setErrorHandler(std::make_shared<antlr4::BailErrorStrategy>());
  try {
    // file : statement* EOF. The loop's own decision is one token of lookahead;
    // a token no statement starts with fails inside statement().
    while (tokens.LA(1) != antlr4::Token::EOF && tokens.index() < stop) {
      parser.statement();
      if (!builder.ok()) return false;
      builder.takeTopLevel(out);
      parser.getTreeTracker().reset();  // this statement's rule contexts
      tokens.discardBefore(tokens.index() - 1);  // and its tokens (but the last, LT(-1))
    }
  } catch (const antlr4::ParseCancellationException&) {
    return false;
  }
  // A part must end exactly where the next one starts.
  return stop == static_cast<std::size_t>(-1) || tokens.index() == stop;
}

// The whole file without a parse tree: in pieces on `threads` threads if it
// can be cut, else on this thread alone. nullopt: parse again the classic way.
// `top_level`: an upper bound on the number of top-level statements, and
// `splits` the places where pieces may start (both from checkTokens).
std::optional<ast::File> parseStreamingFile(const SourceFile& source, const PositionMap& positions,
                                            std::size_t top_level, const std::vector<SplitPoint>& splits,
                                            unsigned threads) {
  ast::File out;
  out.file = positions.file();
  // Reserved, not touched: pages beyond what the statements fill are never
  // faulted in, while growing by doubling would copy it all to fresh pages.
  // (Capped, so that a broken file cannot ask for a huge reservation.)
  out.statements.reserve(std::min<std::size_t>(top_level, kMaxReservedStatements));

  // Piece i starts at starts[i] (nullptr: the start of the file) and ends
  // where piece i + 1 starts; ends[i]: top-level statement ends before it.
  std::vector<const ScanState*> starts{nullptr};
  std::vector<std::size_t> ends{0};
  for (const SplitPoint& split : splits) {
    if (!split.found) continue;
    starts.push_back(&split.state);
    ends.push_back(split.ends_before);
  }
  ends.push_back(std::max(top_level, ends.back()));
  if (threads < 2 || starts.size() < 2) {
    TokenWindow window(source.text, source.path);
    if (!parseStreaming(window, positions, out.statements)) return std::nullopt;
    return out;
  }

  std::vector<std::vector<ast::Statement>> pieces(starts.size());
  std::atomic<std::size_t> next_piece{0};
  std::atomic<bool> failed{false};
  // One thread's share: the next piece not yet taken, until none is left.
  // What a piece throws stops every thread (`failed`) and is the caller's to
  // handle: a helper drops it (the classic parse, on the calling thread, meets
  // the same problem and reports it); the calling thread rethrows its own once
  // the helpers are done, so that chitin's internal errors are not hidden.
  auto work = [&](const PositionMap& own_positions) {
    std::unique_ptr<ChitinTreeParser::Dfa> dfa = dfaPool().take();
    try {
      for (std::size_t i = next_piece++; i < pieces.size() && !failed; i = next_piece++) {
        std::optional<TokenWindow> window;
        if (starts[i] == nullptr) window.emplace(source.text, source.path);
        else window.emplace(source.text, source.path, *starts[i]);
        const std::size_t stop = i + 1 < starts.size() ? starts[i + 1]->index : static_cast<std::size_t>(-1);
        pieces[i].reserve(std::min<std::size_t>(ends[i + 1] - ends[i], kMaxReservedStatements));
        if (!parseStreaming(*window, own_positions, pieces[i], stop, dfa.get())) failed = true;
      }
    } catch (...) {
      failed = true;
      dfaPool().give(std::move(dfa));
      throw;
    }
    dfaPool().give(std::move(dfa));
  };

  {
    TokenWindow tokens(source.text, source.path);
    computeNextTokensOnce(tokens);
  }
  std::vector<std::thread> helpers;
  for (unsigned t = 1; t < threads; ++t) {
    try {
      helpers.emplace_back([&] {
        try {
          PositionMap own_positions(positions.file(), source);
          work(own_positions);
        } catch (...) {
          failed = true;
        }
      });
    } catch (const std::system_error&) {
      break;  // no more threads to be had: those there are take every piece
    }
  }
  std::exception_ptr error;
  try {
    work(positions);
  } catch (...) {
    error = std::current_exception();
  }
  for (std::thread& helper : helpers) helper.join();
  if (error) std::rethrow_exception(error);
  if (failed) return std::nullopt;
  std::size_t total = 0;
  for (const auto& piece : pieces) total += piece.size();
  out.statements.reserve(total);
  for (auto& piece : pieces)
    for (ast::Statement& st : piece) out.statements.push_back(std::move(st));
  return out;
}

template <typename Result>
std::optional<Result> parseWith(FileId file, const SourceManager& sources, DiagnosticEngine& diags,
                                EntryRule rule, ParsePath path = ParsePath::Auto) {
  CHITIN_ASSERT(file < sources.size(), "parse: unknown file id");
  const SourceFile& source = sources.file(file);

  if (!checkBytes(file, source, diags)) return std::nullopt;
  PositionMap positions(file, source);  // token indexes are byte offsets (see lexer.h)
  Reporter report(diags, positions);

  try {
    ChitinErrorListener listener(report);
    std::size_t top_level = 0;
    const unsigned threads = parseThreads(source.text.size(), path);
    std::vector<SplitPoint> splits(threads > 1 ? threads * kPiecesPerThread - 1 : 0);
    for (std::size_t k = 0; k < splits.size(); ++k) splits[k].wanted = source.text.size() * (k + 1) / (splits.size() + 1);
    if (!checkTokens(source.text, report, &top_level, &splits)) return std::nullopt;
    if constexpr (std::is_same_v<Result, ast::File>) {
      if (path != ParsePath::Tree) {
        if (std::optional<ast::File> streamed =
                parseStreamingFile(source, positions, top_level, splits, threads))
          return streamed;
        if (path != ParsePath::Auto) return std::nullopt;
      }
    }
    TokenBuffer tokens(source.text, source.path);

    ChitinTreeParser parser(&tokens);
    parser.removeErrorListeners();  // stage 1 reports nothing; stage 2 reports through the strategy
    auto* simulator = parser.getInterpreter<antlr4::atn::ParserATNSimulator>();

    auto run = [&]() -> antlr4::ParserRuleContext* {
      if (rule == EntryRule::File) return parser.file();
      return parser.expressionInput();
    };
    antlr4::ParserRuleContext* tree = nullptr;
    simulator->setPredictionMode(antlr4::atn::PredictionMode::SLL);
    parser.setErrorHandler(std::make_shared<antlr4::BailErrorStrategy>());
    try {
      tree = run();
    } catch (const antlr4::ParseCancellationException&) {
      parser.reset();
      parser.addErrorListener(&listener);
      simulator->setPredictionMode(antlr4::atn::PredictionMode::LL);
      parser.setErrorHandler(std::make_shared<ChitinErrorStrategy>(report));
      tree = run();
    }
    if (report.count() > 0) return std::nullopt;

    Transformer transformer(report);
    std::optional<Result> result;
    if constexpr (std::is_same_v<Result, ast::File>) {
      result = transformer.file(static_cast<ChitinParser::FileContext*>(tree));
    } else {
      result = transformer.expressionInput(static_cast<ChitinParser::ExpressionInputContext*>(tree));
    }
    if (report.count() > 0) return std::nullopt;
    return result;
  } catch (const StopParsing&) {
    return std::nullopt;
  } catch (const InternalError&) {
    throw;
  } catch (const std::exception& e) {
    // Anything else escaping ANTLR is a bug in chitin's use of it, not a user error.
    internalError(__FILE__, __LINE__, std::string("parser failed: ") + e.what());
  }
}

}  // namespace

std::optional<ast::File> parseFile(FileId file, const SourceManager& sources, DiagnosticEngine& diags) {
  return parseWith<ast::File>(file, sources, diags, EntryRule::File);
}

std::optional<ast::File> parse_detail::parseFileVia(ParsePath path, FileId file, const SourceManager& sources,
                                                    DiagnosticEngine& diags) {
  return parseWith<ast::File>(file, sources, diags, EntryRule::File, path);
}

std::optional<ast::Expr> parseExpression(FileId file, const SourceManager& sources, DiagnosticEngine& diags) {
  return parseWith<ast::Expr>(file, sources, diags, EntryRule::Expression);
}

}  // namespace chitin
