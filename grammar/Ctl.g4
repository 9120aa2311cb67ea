// Controller scene language (.ctl).
//
// The syntax is deliberately uniform: a script is a list of statements, one per
// line (or separated by ';'). Every statement is a head word, optionally a name
// bound with '=', a list of values, and optionally a block of nested statements:
//
//     cast chief = robot { mass 40 }
//     path chief on floor {
//       accelerate 12 frames to 4.0
//     }
//
// What each head word means, which values it takes and which nested statements it
// allows is checked by the compiler (compiler/sema/forms/), as pbrt checks its
// parameter lists: an unknown or misspelt word is an error naming the word and,
// when close, the word meant. The one construct with its own syntax is the CSG
// expression of a model's `display` statement (Appendix A of the thesis).
grammar Ctl;

program : sep* (topStmt (sep+ topStmt)*)? sep* EOF ;

// A closer with nothing open: accepted here so that parsing goes on, and reported
// by the front end as "unmatched '}'".
topStmt : stmt | '}' | ')' ;

sep : NL | ';' ;

stmt
  : 'display' csg (word value*)?                       # displayStmt
  | word (binding eq='=')? value* block?               # plainStmt
  ;

binding : word ;

block : '{' sep* (stmt (sep+ stmt)*)? sep* '}' ;

value
  : number '..' number                                 # rangeValue
  | NUMBER ':' NUMBER                                  # ratioValue
  | number '%'                                         # percentValue
  | number                                             # numberValue
  | STRING                                             # stringValue
  | '(' number (',' number)* ')'                       # vectorValue
  | '->'                                               # arrowValue
  | word                                               # wordValue
  ;

number : '-'? NUMBER ;

// CSG: '+' union, '*' intersection, '-' difference; '*' binds tighter than '+'
// and '-', which associate to the left (Appendix A: head2 * (head - head5) - head3).
csg
  : csg '*' csg                                        # csgIntersect
  | csg op=('+' | '-') csg                             # csgUnionOrDiff
  | '(' csg ')'                                        # csgParen
  | word                                               # csgLeaf
  ;

word : IDENT ;

// A CSG expression alone: Appendix A model files' DISPLAY lines, whose words their
// reader (compiler/sema/appendix_a.cpp) hands to this parser, so that a display reads
// the same, with the same limits, in a script and in a model file.
csgExpression : csg EOF ;

NUMBER : DIGITS ('.' DIGITS)? EXPONENT? | '.' DIGITS EXPONENT? ;
fragment DIGITS : [0-9]+ ;
fragment EXPONENT : [eE] [+-]? DIGITS ;

IDENT : [a-zA-Z_] [a-zA-Z_0-9]* ;

STRING : '"' (~["\\\r\n] | '\\' ~[\r\n])* '"' ;

LINE_COMMENT : '//' ~[\r\n]* -> channel(HIDDEN) ;

NL : '\r'? '\n' ;

// Skipped, not hidden: no token is made for a run of blanks (a large script's
// tokens cost memory; columns come from the tokens that remain).
WS : [ \t]+ -> skip ;

// Anything else is one bad character; the lexer reports it and moves on.
BAD : . ;
