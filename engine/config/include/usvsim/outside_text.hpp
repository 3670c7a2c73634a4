// Text from outside the host (a controller plugin's error message, the bytes a run process or a
// shard file sends back) made safe once, where it enters, for every output it reaches: the
// Markdown report, CSV files, JSON and the terminal.
//
// clean_line() gives one line of printable UTF-8: CR, LF, tab and the other C0 controls become a
// space (runs of them one space), terminal escape sequences (ESC [ ... final byte, ESC ] ... BEL
// or ST, and ESC with one character) and the C1 controls (U+0080..U+009F), DEL, the Unicode line
// and paragraph separators and the bidirectional overrides are removed, a byte that is not
// UTF-8 becomes U+FFFD, and the text is cut (at a character boundary, marked "…") to at most
// max_bytes. Such a line can no longer start a Markdown block, end a CSV record or move the
// terminal's cursor; the writers still quote (CSV), escape (JSON) and escape (markdown_inline)
// as their format requires.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace usvsim {

[[nodiscard]] std::string clean_line(std::string_view text, size_t max_bytes = 4096);

// Text for a Markdown inline context (a table cell, a list item), after clean_line: the ASCII
// punctuation of inline structure (\ ` * _ [ ] < > | ~ & #) is backslash-escaped, so emphasis,
// code, a link, an HTML tag or entity, a table cell's end or a heading mark is shown as text;
// an underscore inside a word (adrc_model), which CommonMark never reads as emphasis, is kept.
[[nodiscard]] std::string markdown_inline(std::string_view text);

}  // namespace usvsim
