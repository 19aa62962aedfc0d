// The hand-written tokenizer must agree with the lexer ANTLR generates from
// grammar/Chitin.g4 (the grammar stays the definition of the language).
#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>

#include "parse/lexer_check.h"

namespace chitin {
namespace {

void expectAgree(const std::string& text) {
  std::string difference;
  EXPECT_TRUE(parse_detail::tokenizersAgree(text, &difference)) << difference << "\ninput: " << text;
}

TEST(ParseLexer, AgreesOnTrickyInputs) {
  const char* cases[] = {
      "", " ", "a", "include", "includes", "TEMPLATE", "Template", "true", "truex", "const_", "_x9",
      "12", "0.5", ".5", "1e-3", "2.5E+4", "1e", "1e+", "1e+x", "12.", "1.e5", "1.5.3", "1..2", "3cm",
      "1.2kg", "9 m/s^2", "a.b.*.c", "a.*", "\"s\"", "\"a\\\"b\"", "\"\\\\\"", "\"unterminated",
      "\"ends with backslash\\", "\"line\nbreak\"", "\"x\\\ny\"", "\"tab\tinside\"", "/* c */x", "/* c",
      "/*/", "/* ** */", "/* a **/ b", "/* *", "//c\nx", "//c\r\nx", "a/b", "a/ /b", "a//b\nc",
      "{}();,.=:+-*/^", "@", "#", "[x]", "\x01", "\x7f", "caf\xc3\xa9", "\xe2\x80\x9cq\xe2\x80\x9d",
      "k = 1;\xef\xbb\xbf x = 2;", "\xf0\x9f\x90\x9c bug", "a\rb", "a\fb", "a\vb", "x = \"\xc3\xa9\\\xc3\xa9\";",
  };
  for (const char* c : cases) expectAgree(c);
}

TEST(ParseLexer, AgreesOnTheSketchAndStub) {
  for (const char* name : {"sketch.chitin", "seed_stub.chitin"}) {
    std::ifstream in(std::string(CHITIN_TEST_DATA_DIR) + "/parse/" + name, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    ASSERT_FALSE(text.str().empty());
    expectAgree(text.str());
  }
}

TEST(ParseLexer, AgreesOnRandomText) {
  const char* pieces[] = {"a", "Z_", "9", ".", "e", "E", "+", "-", "\"", "\\", "/", "*", "\n", "\r", " ",
                          "\t", "{", "}", "(", ")", ";", ",", "=", ":", "^", "@", "\xc3\xa9", "\xef\xbb\xbf",
                          "include", "TEMPLATE", "true", "//", "/*", "*/", "0.5", "1e3", "\x01"};
  std::mt19937 rng(4242);
  for (int round = 0; round < 3000; ++round) {
    std::string text;
    int n = static_cast<int>(rng() % 40);
    for (int i = 0; i < n; ++i) text += pieces[rng() % std::size(pieces)];
    std::string difference;
    ASSERT_TRUE(parse_detail::tokenizersAgree(text, &difference)) << difference << "\ninput: " << text;
  }
}

}  // namespace
}  // namespace chitin
