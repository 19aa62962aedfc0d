#include "ast/ast.h"

namespace chitin::ast {

const std::string Expr::kNoText;
const std::vector<std::string> Expr::kNoNames;
const std::vector<SourceRange> Expr::kNoRanges;

}  // namespace chitin::ast
