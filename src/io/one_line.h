#pragma once
// An error message as the CLI prints it: one line of printable text. Messages quote what
// the input said (a YAML key, a CSV cell, a parser's complaint about a byte), and the input
// can hold anything: newlines, control characters, bytes that are not UTF-8. Those are
// written as \xNN, so "hongsim: <message>" stays one line whatever the file contained.
#include <cstdio>
#include <string>
#include <string_view>

namespace hongsim::io {

inline std::string one_line(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    // Printable ASCII, or a well-formed UTF-8 sequence (a lead byte and its continuations).
    int extra = c < 0x80 ? 0 : (c & 0xE0) == 0xC0 ? 1 : (c & 0xF0) == 0xE0 ? 2 : (c & 0xF8) == 0xF0 ? 3 : -1;
    bool ok = c >= 0x80 ? extra > 0 && c >= 0xC2 && c <= 0xF4 && i + extra < text.size() : c >= 0x20 && c != 0x7F;
    for (int k = 1; ok && k <= extra; ++k) ok = (static_cast<unsigned char>(text[i + k]) & 0xC0) == 0x80;
    if (ok) {
      out.append(text.substr(i, 1 + (extra > 0 ? extra : 0)));
      i += extra > 0 ? extra : 0;
    } else {
      char buf[8];
      std::snprintf(buf, sizeof(buf), "\\x%02x", c);
      out += buf;
    }
  }
  return out;
}

// Input text quoted in a message: the first max_bytes of it, then "...", as one line.
inline std::string quoted(std::string_view text, std::size_t max_bytes = 80) {
  if (text.size() <= max_bytes) return one_line(text);
  return one_line(text.substr(0, max_bytes)) + "...";
}

}  // namespace hongsim::io
