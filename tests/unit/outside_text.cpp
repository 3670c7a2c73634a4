// Text from outside the host as every output gets it: one printable UTF-8 line (clean_line),
// and escaped for Markdown (markdown_inline).
#include <gtest/gtest.h>

#include <string>

#include "usvsim/outside_text.hpp"

namespace {

using usvsim::clean_line;
using usvsim::markdown_inline;

TEST(CleanLine, LineBreaksAndOtherControlsBecomeOneSpace) {
  EXPECT_EQ(clean_line("a\nb\r\nc\td\x01\x02"
                       "e"),
            "a b c d e");
  EXPECT_EQ(clean_line("\n\nleading and trailing\n\n"), "leading and trailing");
  EXPECT_EQ(clean_line("keeps  two spaces"), "keeps  two spaces");
}

TEST(CleanLine, TerminalEscapeSequencesAreRemoved) {
  EXPECT_EQ(clean_line("\x1b[31mred\x1b[0m plain"), "red plain");
  EXPECT_EQ(clean_line("\x1b[2J\x1b[1;1Hcleared"), "cleared");
  EXPECT_EQ(clean_line("title\x1b]0;pwned\x07 after"), "title after");
  EXPECT_EQ(clean_line("osc\x1b]8;;http://x\x1b\\link"), "osclink");
  EXPECT_EQ(clean_line("lone\x1b"), "lone");
}

TEST(CleanLine, C1ControlsDelAndBidiOverridesAreRemoved) {
  EXPECT_EQ(clean_line("a\xc2\x85"
                       "b\x7f"
                       "c"),
            "abc");                               // NEL, DEL
  EXPECT_EQ(clean_line("x\xe2\x80\xaey"), "xy");  // U+202E RIGHT-TO-LEFT OVERRIDE
  EXPECT_EQ(clean_line("p\xe2\x80\xa8q"), "pq");  // U+2028 LINE SEPARATOR
  EXPECT_EQ(clean_line("caf\xc3\xa9 \xe2\x80\x94 ok"), "caf\xc3\xa9 \xe2\x80\x94 ok");  // kept
}

TEST(CleanLine, BytesThatAreNotUtf8BecomeTheReplacementCharacter) {
  EXPECT_EQ(clean_line("a\xff"
                       "b"),
            "a\xef\xbf\xbd"
            "b");
  EXPECT_EQ(clean_line("\xc0\xaf"), "\xef\xbf\xbd\xef\xbf\xbd");                  // overlong '/'
  EXPECT_EQ(clean_line("\xed\xa0\x80"), "\xef\xbf\xbd\xef\xbf\xbd\xef\xbf\xbd");  // surrogate
  EXPECT_EQ(clean_line("cut \xe2\x80"), "cut \xef\xbf\xbd\xef\xbf\xbd");
}

TEST(CleanLine, LongTextIsCutAtACharacterBoundaryAndMarked) {
  const std::string s = clean_line(std::string(100, 'x') + "\xc3\xa9" + std::string(100, 'y'), 102);
  EXPECT_LE(s.size(), 102u);
  EXPECT_EQ(s, std::string(99, 'x') + "\xe2\x80\xa6");                    // 99 + 3 bytes of "…"
  EXPECT_EQ(clean_line(std::string(10, 'z'), 10), std::string(10, 'z'));  // fits: not cut
}

TEST(CleanLine, IsIdempotent) {
  const std::string raw = "x\n## h\n| a |\x1b[1m\xff\r\xc2\x85 end";
  EXPECT_EQ(clean_line(clean_line(raw)), clean_line(raw));
}

TEST(MarkdownInline, StructureCharactersAreEscaped) {
  EXPECT_EQ(markdown_inline("## h | a | *b* `c` [l](u) <b> &amp; ~s~ _u_ \\"),
            "\\#\\# h \\| a \\| \\*b\\* \\`c\\` \\[l\\](u) \\<b\\> \\&amp; \\~s\\~ \\_u\\_ \\\\");
  EXPECT_EQ(markdown_inline("plain text, 3.5 m"), "plain text, 3.5 m");
  EXPECT_EQ(markdown_inline("adrc_model _x"), "adrc_model \\_x");  // intraword: kept
}

}  // namespace
