#pragma once
// An error message as the CLI prints it: one line of printable text. Messages quote what
// the input said (a YAML key, a CSV cell, a parser's complaint about a byte), and the input
// can hold anything: newlines, control characters, bytes that are not UTF-8. Those are
// written as \xNN, so "hongsim: <message>" stays one line whatever the file contained.
#include <cstdio>
#include <limits>
#include <string>
#include <string_view>

namespace hongsim::io {

// `text` as printable text, stopping once the result holds max_chars (then "...").
inline std::string one_line(std::string_view text, std::size_t max_chars = std::numeric_limits<std::size_t>::max()) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (out.size() >= max_chars) return out.append("...");
    const auto c = static_cast<unsigned char>(text[i]);
    // Printable ASCII, or a well-formed UTF-8 sequence (a lead byte and its continuations).
    const int extra = c < 0x80 ? 0 : (c & 0xE0) == 0xC0 ? 1 : (c & 0xF0) == 0xE0 ? 2 : (c & 0xF8) == 0xF0 ? 3 : -1;
    bool ok = c >= 0x80 ? extra > 0 && c >= 0xC2 && c <= 0xF4 && i + extra < text.size() : c >= 0x20 && c != 0x7F;
    for (int k = 1; ok && k <= extra; ++k) ok = (static_cast<unsigned char>(text[i + k]) & 0xC0) == 0x80;
    if (ok) {
      const std::size_t n = 1 + (extra > 0 ? extra : 0);
      out.append(text.substr(i, n));
      i += n - 1;
    } else {
      char buf[8];
      std::snprintf(buf, sizeof(buf), "\\x%02x", c);
      out += buf;
    }
  }
  return out;
}

// Input text quoted in a message: at most about max_chars of it, as one line.
inline std::string quoted(std::string_view text, std::size_t max_chars = 80) { return one_line(text, max_chars); }

}  // namespace hongsim::io
