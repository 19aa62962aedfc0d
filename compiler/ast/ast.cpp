#include "ast/ast.h"

namespace chitin::ast {

const std::string RareParts::kNoText;
const std::vector<std::string> RareParts::kNoNames;
const std::vector<SourceRange> RareParts::kNoRanges;
const std::vector<TemplateParam> Statement::kNoParams;
const std::vector<Argument> Statement::kNoArgs;
const std::vector<SourceRange> Statement::kNoRanges;
const std::vector<std::string> Statement::kNoNames;

}  // namespace chitin::ast
