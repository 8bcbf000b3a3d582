/* The OpenSCAD 2021.01 lexer. Reentrant: all state lives in the scanner and its Driver.
 *
 * Token rules follow 2021.01 as observed with `openscad`:
 * - numbers: D+ E?, D* . D+ E?, D+ . D* E?; identifiers: $? [a-zA-Z0-9_]+. Longest match
 *   wins and a tie goes to the number, so `1e3` is a number while `2D`, `1e3x`, `0x10` are
 *   identifiers. A number too large for a double is dropped, as openscad drops it.
 * - strings: \n \t \r \\ \" \xHH (first digit 0-7; 0 gives a space), \uHHHH and \UHHHHHH
 *   (UTF-8; 0 or an invalid code point gives a space); any other backslash is dropped and the
 *   next character kept; a raw newline inside a string is dropped.
 * - `include <f>` pushes f's text in place; `use <f>` becomes a TOK_USE token.
 * - \x03 is the marker openscad puts between the main file and the -D assignments.
 * - Lines: a carriage return in whitespace also starts a line for node locations, while error
 *   messages count newlines only (openscad keeps those two counts). Text after a NUL byte is
 *   ignored (openscad reads the file as a C string).
 */
%option reentrant noyywrap nounput noinput never-interactive nodefault 8bit warn
%option prefix="scadyy"
%option extra-type="scad::grammar::Driver*"

%top{
#include <cerrno>
#include <cstdlib>
#include <string>

#include "driver.h"
#include "parser.hpp"
}

%{
using Parser = scad::grammar::Parser;
#define YY_DECL Parser::symbol_type scadyylex(yyscan_t yyscanner)
YY_DECL;

namespace {

void appendUtf8(std::string& out, unsigned long cp) {
  if (cp == 0 || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) {
    out += ' ';
  } else if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

}  // namespace

#define DRV (*yyextra)
#define YY_USER_ACTION DRV.tokenLoc = DRV.advance(yytext, yyleng);
#define LOC (DRV.tokenLoc)
%}

%x cond_string cond_comment cond_include cond_use

D [0-9]
E [Ee][+-]?{D}+
H [0-9a-fA-F]

%%

include[ \t\r\n]*"<"  { BEGIN(cond_include); DRV.includeName.clear(); }
<cond_include>{
[^\t\r\n>]+           { DRV.includeName += yytext; }
">"                   {
                        BEGIN(INITIAL);
                        std::string name = DRV.includeName;
                        DRV.pushInclude(name);
                      }
[\t\r\n]              { /* openscad stops before the newline, on the same line */
                        BEGIN(INITIAL);
                        yyless(0);
                        DRV.rewindTo(LOC);
                        DRV.lexerError("Unterminated include statement", DRV.tokenErrorLine);
                        return Parser::make_TOK_ERROR(LOC); }
<<EOF>>               { BEGIN(INITIAL);
                        DRV.lexerError("Unterminated include statement", DRV.frame().errorLine);
                        return Parser::make_TOK_ERROR(DRV.here()); }
}

use[ \t\r\n]*"<"      { BEGIN(cond_use); DRV.includeName.clear(); DRV.tokenStart = LOC; }
<cond_use>{
[^\t\r\n>]+           { DRV.includeName += yytext; }
">"                   {
                        BEGIN(INITIAL);
                        std::string resolved = DRV.resolveUse(DRV.includeName);
                        auto l = DRV.tokenStart;
                        l.lastLine = LOC.lastLine;
                        l.lastColumn = LOC.lastColumn;
                        return Parser::make_TOK_USE(resolved, l);
                      }
[\t\r\n]              { /* openscad stops before the newline, on the same line */
                        BEGIN(INITIAL);
                        yyless(0);
                        DRV.rewindTo(LOC);
                        DRV.lexerError("Unterminated use statement", DRV.tokenErrorLine);
                        return Parser::make_TOK_ERROR(LOC); }
<<EOF>>               { BEGIN(INITIAL);
                        DRV.lexerError("Unterminated use statement", DRV.frame().errorLine);
                        return Parser::make_TOK_ERROR(DRV.here()); }
}

<INITIAL><<EOF>>      {
                        if (!DRV.popInclude()) return Parser::make_TOK_EOF(DRV.here());
                      }

"module"              { return Parser::make_TOK_MODULE(LOC); }
"function"            { return Parser::make_TOK_FUNCTION(LOC); }
"if"                  { return Parser::make_TOK_IF(LOC); }
"else"                { return Parser::make_TOK_ELSE(LOC); }
"let"                 { return Parser::make_TOK_LET(LOC); }
"assert"              { return Parser::make_TOK_ASSERT(LOC); }
"echo"                { return Parser::make_TOK_ECHO(LOC); }
"for"                 { return Parser::make_TOK_FOR(LOC); }
"each"                { return Parser::make_TOK_EACH(LOC); }
"true"                { return Parser::make_TOK_TRUE(LOC); }
"false"               { return Parser::make_TOK_FALSE(LOC); }
"undef"               { return Parser::make_TOK_UNDEF(LOC); }

{D}+{E}?|{D}*\.{D}+{E}?|{D}+\.{D}*{E}? {
                        errno = 0;
                        double v = std::strtod(yytext, nullptr);
                        // Out of range upwards: openscad's conversion fails and the token
                        // vanishes. Underflow keeps the (denormal or zero) value.
                        if (!(errno == ERANGE && (v > 1 || v < -1))) {
                          return Parser::make_TOK_NUMBER(v, LOC);
                        }
                      }

"$"?[a-zA-Z0-9_]+     { return Parser::make_TOK_ID(std::string(yytext, yyleng), LOC); }

\"                    { BEGIN(cond_string); DRV.stringBuffer.clear(); DRV.tokenStart = LOC; }
<cond_string>{
\\n                   { DRV.stringBuffer += '\n'; }
\\t                   { DRV.stringBuffer += '\t'; }
\\r                   { DRV.stringBuffer += '\r'; }
\\\\                  { DRV.stringBuffer += '\\'; }
\\\"                  { DRV.stringBuffer += '"'; }
\\x[0-7]{H}           {
                        unsigned long c = std::strtoul(yytext + 2, nullptr, 16);
                        DRV.stringBuffer += c == 0 ? ' ' : static_cast<char>(c);
                      }
\\u{H}{4}|\\U{H}{6}   { appendUtf8(DRV.stringBuffer, std::strtoul(yytext + 2, nullptr, 16)); }
\\                    { /* unknown escape: the backslash goes, the next character stays */ }
[^\\\n\"]+            { DRV.stringBuffer.append(yytext, yyleng); }
\n                    { }
\"                    {
                        BEGIN(INITIAL);
                        auto l = DRV.tokenStart;
                        l.lastLine = LOC.lastLine;
                        l.lastColumn = LOC.lastColumn;
                        return Parser::make_TOK_STRING(DRV.stringBuffer, l);
                      }
<<EOF>>               { DRV.lexerError("Unterminated string", DRV.frame().errorLine);
                        return Parser::make_TOK_ERROR(DRV.here()); }
}

[\n\r\t ]+            { DRV.countCarriageReturns(yytext, yyleng); }
\/\/[^\n]*\n?         { }
"/*"                  { BEGIN(cond_comment); }
<cond_comment>{
"*/"                  { BEGIN(INITIAL); }
[^*\n]+               { }
"*"                   { }
\n                    { }
<<EOF>>               { DRV.lexerError("Unterminated comment", DRV.frame().errorLine);
                        return Parser::make_TOK_ERROR(DRV.here()); }
}

\x03                  { return Parser::make_TOK_EOT(LOC); }
"<="                  { return Parser::make_LE(LOC); }
">="                  { return Parser::make_GE(LOC); }
"=="                  { return Parser::make_EQ(LOC); }
"!="                  { return Parser::make_NE(LOC); }
"&&"                  { return Parser::make_AND(LOC); }
"||"                  { return Parser::make_OR(LOC); }

.|\n                  { return Parser::symbol_type(static_cast<unsigned char>(yytext[0]), LOC); }

%%

namespace scad::grammar {

void* Driver::scanText(const std::string& text) {
  size_t n = text.find('\0');
  if (n == std::string::npos) n = text.size();
  return scadyy_scan_bytes(text.data(), static_cast<int>(n), scanner);
}

void Driver::deleteBuffer(void* buffer) {
  scadyy_delete_buffer(static_cast<YY_BUFFER_STATE>(buffer), scanner);
}

void Driver::switchTo(void* buffer) {
  scadyy_switch_to_buffer(static_cast<YY_BUFFER_STATE>(buffer), scanner);
}

void Driver::run(const std::string& text) {
  scadyylex_init_extra(this, &scanner);
  frames.back().buffer = scanText(text);
  Parser parser(*this);
  int rc = parser.parse();
  if (rc != 0) failed = true;
  for (auto& f : frames) {
    if (f.buffer) deleteBuffer(f.buffer);
    f.buffer = nullptr;
  }
  scadyylex_destroy(scanner);
  scanner = nullptr;
}

}  // namespace scad::grammar
