// Chitin.g4: the grammar of chitin description files (.chitin).
//
// This is the one grammar of the language; compiler/parse/ generates the C++
// parser from it at build time and turns the parse tree into chitin's AST
// (compiler/ast/ast.h). Semantics live in docs/architecture.md: the grammar
// only fixes the shapes. Block kinds (ROBOT, LINK, ...) are plain identifiers;
// the schema, not the grammar, decides which ones exist.
//
// Error tokens (UNTERMINATED_STRING, UNTERMINATED_COMMENT, ERROR_CHAR) never
// reach the parser: the front end reports them with its own messages first.
// The lexer rules below are implemented by hand in compiler/parse/lexer.cpp
// for speed; tests check it against the lexer ANTLR generates from them.
grammar Chitin;

// ---------------------------------------------------------------- entry rules

file
  : statement* EOF
  ;

// One value or a comma list of values on its own (`--set PATH=VALUE`).
expressionInput
  : valueList EOF
  ;

// ----------------------------------------------------------------- statements

statement
  : INCLUDE STRING ';'                                            # includeStmt
  | CONST ID '=' expr ';'                                         # constStmt
  | TEMPLATE ID '(' paramList? ')' (':' ID)? '{' statement* '}'  # templateStmt
  | ID ID '{' statement* '}'                                      # blockStmt
  | ID ID '(' argList? ')' ';'                                    # instantiationStmt
  | ID '=' valueList ';'                                          # propertyStmt
  | valueList ';'                                                 # entryStmt
  | ';'                                                           # emptyStmt
  ;

paramList : param (',' param)* ;
param     : ID ('=' expr)? ;

argList   : arg (',' arg)* ;
arg       : (ID '=')? expr ;

// ---------------------------------------------------------------- expressions
// Alternatives are listed from the tightest to the loosest binding: '^'
// (right-associative, and tighter than unary minus: -2^2 is -(2^2)), unary
// - +, then * /, then + - (both left-associative), then the primaries.
// (One left-recursive rule rather than one rule per level: ANTLR then builds
// two parse-tree nodes for a plain value instead of six, which halves the
// parse time of big files.)

valueList : expr (',' expr)* ;

expr
  : <assoc=right> expr '^' expr                                   # powerExpr
  | op=('-' | '+') expr                                           # signExpr
  | expr op=('*' | '/') expr                                      # mulExpr
  | expr op=('+' | '-') expr                                      # addExpr
  | NUMBER ID?                                                    # numberExpr
  | STRING                                                        # stringExpr
  | (TRUE | FALSE)                                                # boolExpr
  | ID '(' (expr (',' expr)*)? ')'                                # callExpr
  | ID ('.' (ID | '*'))*                                          # referenceExpr
  | '(' ')'                                                       # emptyTupleExpr
  | '(' tupleItem (',' tupleItem)* ')'                            # tupleExpr
  ;

// `name = value` inside parentheses makes a named tuple element.
tupleItem : (ID '=')? expr ;

// --------------------------------------------------------------------- tokens

INCLUDE  : 'include' ;
CONST    : 'const' ;
TEMPLATE : 'TEMPLATE' ;
TRUE     : 'true' ;
FALSE    : 'false' ;

ID       : [A-Za-z_] [A-Za-z0-9_]* ;

// 12  0.5  .5  1e-3  2.5E+4 (no trailing dot: `12.` is an error)
NUMBER
  : DIGITS ('.' DIGITS)? EXPONENT?
  | '.' DIGITS EXPONENT?
  ;
fragment DIGITS   : [0-9]+ ;
fragment EXPONENT : [eE] [+-]? DIGITS ;

// Escapes are checked (only \" \\ \n \t are valid) and decoded by the front end.
STRING   : '"' (~["\\\r\n] | '\\' ~[\r\n])* '"' ;

LBRACE : '{' ;
RBRACE : '}' ;
LPAREN : '(' ;
RPAREN : ')' ;
SEMI   : ';' ;
COMMA  : ',' ;
DOT    : '.' ;
ASSIGN : '=' ;
COLON  : ':' ;
PLUS   : '+' ;
MINUS  : '-' ;
STAR   : '*' ;
SLASH  : '/' ;
CARET  : '^' ;

LINE_COMMENT  : '//' ~[\r\n]* -> skip ;
BLOCK_COMMENT : '/*' .*? '*/' -> skip ;
WS            : [ \t\r\n\f\uFEFF]+ -> skip ;

// Error tokens: longest match prefers the well-formed tokens above whenever
// they apply, so these match only broken input.
UNTERMINATED_STRING  : '"' (~["\\\r\n] | '\\' ~[\r\n])* '\\'? ;
UNTERMINATED_COMMENT : '/*' (~'*' | '*'+ ~[*/])* '*'* ;
ERROR_CHAR           : . ;
