// The parser's entry points: checks, then ANTLR in two stages, then the AST.
//
// Stage 1 parses with SLL prediction and bails out at the first error: fast,
// and enough for nearly every valid file. Only if it fails does stage 2 parse
// again with full LL prediction and chitin's error strategy, which recovers
// and reports the errors.
#include "parse/parse.h"

#include <memory>
#include <new>

#include "ChitinParser.h"
#include "antlr4-runtime.h"
#include "parse/error_strategy.h"
#include "parse/internal.h"
#include "parse/lexer.h"
#include "parse/transformer.h"
#include "support/internal_error.h"

namespace chitin {
namespace {

using namespace parse_detail;
using chitin_antlr::ChitinParser;

enum class EntryRule { File, Expression };

// The generated parser, with leaf nodes of the parse tree placed in one array
// instead of one heap allocation each (ANTLR's Parser::createTerminalNode,
// which also records every leaf in the parser's tracker). Each token becomes at
// most one leaf while the parse goes well, so an array of one slot per token
// is enough; leaves made during error recovery (ErrorNodes) and anything past
// the array go through ANTLR's own consume().
class ChitinTreeParser final : public ChitinParser {
public:
  ChitinTreeParser(TokenBuffer* tokens) : ChitinParser(tokens), leaves_(new Slot[tokens->size()]), capacity_(tokens->size()) {}
  ~ChitinTreeParser() override {
    for (std::size_t i = 0; i < used_; ++i) leaf(i)->~TerminalNodeImpl();
  }

  antlr4::Token* consume() override {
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

  std::unique_ptr<Slot[]> leaves_;  // uninitialised: pages are touched only as leaves are made
  std::size_t capacity_;
  std::size_t used_ = 0;
};

template <typename Result>
std::optional<Result> parseWith(FileId file, const SourceManager& sources, DiagnosticEngine& diags,
                                EntryRule rule) {
  CHITIN_ASSERT(file < sources.size(), "parse: unknown file id");
  const SourceFile& source = sources.file(file);

  if (!checkBytes(file, source, diags)) return std::nullopt;
  PositionMap positions(file, source);  // token indexes are byte offsets (see lexer.h)
  Reporter report(diags, positions);

  try {
    ChitinErrorListener listener(report);
    TokenBuffer tokens(source.text, source.path);
    if (!checkTokens(tokens.tokens(), report)) return std::nullopt;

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

std::optional<ast::Expr> parseExpression(FileId file, const SourceManager& sources, DiagnosticEngine& diags) {
  return parseWith<ast::Expr>(file, sources, diags, EntryRule::Expression);
}

}  // namespace chitin
