// TextCursor: the tokenizer the readers share, a position in a whole file held in memory.
//
// It reads whitespace-separated tokens with std::from_chars, counts lines for error messages, reports
// progress by bytes consumed, and gives raw access for binary blocks. Every failure is a ParseError at the
// current line. Internal to src/io.
#pragma once

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <system_error>
#include <type_traits>

#include "hexdual/io/mesh_io.h"

namespace hexdual::detail {

class TextCursor {
 public:
  TextCursor(std::string_view text, const std::string& source, const ReadOptions& options, char comment = '\0')
      : text_(text), source_(source), options_(options), comment_(comment) {}

  [[nodiscard]] std::size_t line() const { return line_; }
  [[nodiscard]] std::size_t position() const { return pos_; }
  [[nodiscard]] std::size_t remaining_bytes() const { return text_.size() - pos_; }
  [[nodiscard]] const std::string& source() const { return source_; }

  [[noreturn]] void fail(const std::string& message) const { throw ParseError(source_, line_, message); }
  [[noreturn]] void fail_at(std::size_t line, const std::string& message) const {
    throw ParseError(source_, line, message);
  }

  /// Skips blanks, line ends and comments; true when a token follows.
  bool skip_space() {
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (c == '\n') {
        ++line_;
        ++pos_;
      } else if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
        ++pos_;
      } else if (comment_ != '\0' && c == comment_) {
        skip_to_line_end();
      } else {
        return true;
      }
    }
    return false;
  }

  [[nodiscard]] bool at_end() { return !skip_space(); }

  /// The next token, or an empty view at the end of the text.
  std::string_view next_token() {
    if (!skip_space()) return {};
    const std::size_t begin = pos_;
    while (pos_ < text_.size() && !is_space(text_[pos_]) && !(comment_ != '\0' && text_[pos_] == comment_)) ++pos_;
    maybe_report_progress();
    return text_.substr(begin, pos_ - begin);
  }

  /// The next token without consuming it (lines skipped before it still count).
  std::string_view peek_token() {
    if (!skip_space()) return {};
    std::size_t end = pos_;
    while (end < text_.size() && !is_space(text_[end])) ++end;
    return text_.substr(pos_, end - pos_);
  }

  /// The next token; fails naming `what` at the end of the text.
  std::string_view expect_token(std::string_view what) {
    const std::string_view token = next_token();
    if (token.empty()) fail("unexpected end of file, expected " + std::string(what));
    return token;
  }

  template <class Int>
  Int read_integer(std::string_view what) {
    static_assert(std::is_integral_v<Int>);
    std::string_view token = expect_token(what);
    if (token.size() > 1 && token[0] == '+') token.remove_prefix(1);
    Int value{};
    const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (error == std::errc::result_out_of_range) fail(std::string(what) + " '" + printable(token) + "' is out of range");
    if (error != std::errc() || end != token.data() + token.size())
      fail("expected " + std::string(what) + " (an integer), found '" + printable(token) + "'");
    return value;
  }

  /// A count that the rest of the text could hold at `min_bytes_each` bytes per entry.
  std::size_t read_count(std::string_view what, std::size_t min_bytes_each) {
    const auto count = read_integer<std::int64_t>(what);
    if (count < 0) fail(std::string(what) + " is negative (" + std::to_string(count) + ")");
    check_count_fits(static_cast<std::uint64_t>(count), min_bytes_each, what);
    return static_cast<std::size_t>(count);
  }

  void check_count_fits(std::uint64_t count, std::size_t min_bytes_each, std::string_view what) const {
    if (min_bytes_each > 0 && count > remaining_bytes() / min_bytes_each)
      fail(std::string(what) + " " + std::to_string(count) + " is more than the rest of the file can hold");
  }

  double read_double(std::string_view what) {
    std::string_view token = expect_token(what);
    if (token.size() > 1 && token[0] == '+') token.remove_prefix(1);
    double value = 0;
    const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (error == std::errc::result_out_of_range) fail(std::string(what) + " '" + printable(token) + "' is out of range");
    if (error != std::errc() || end != token.data() + token.size())
      fail("expected " + std::string(what) + " (a number), found '" + printable(token) + "'");
    if (!std::isfinite(value)) fail(std::string(what) + " is not finite ('" + printable(token) + "')");
    return value;
  }

  /// Consumes the rest of the current line, including its line end; returns it without the line end.
  std::string_view rest_of_line() {
    const std::size_t begin = pos_;
    const std::size_t newline = text_.find('\n', pos_);
    const std::size_t end = newline == std::string_view::npos ? text_.size() : newline;
    pos_ = newline == std::string_view::npos ? text_.size() : newline + 1;
    std::string_view line = text_.substr(begin, end - begin);
    if (newline != std::string_view::npos) ++line_;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    return line;
  }

  void skip_to_line_end() {
    const std::size_t newline = text_.find('\n', pos_);
    pos_ = newline == std::string_view::npos ? text_.size() : newline;
  }

  /// Consumes `size` raw bytes (binary data), still counting the line ends among them.
  std::string_view take_bytes(std::size_t size, std::string_view what) {
    if (size > remaining_bytes()) fail("unexpected end of file in binary " + std::string(what));
    const std::string_view bytes = text_.substr(pos_, size);
    line_ += static_cast<std::size_t>(std::count(bytes.begin(), bytes.end(), '\n'));
    pos_ += size;
    maybe_report_progress();
    return bytes;
  }

  /// Whether the text at the current position (no blanks skipped) starts with `prefix`.
  [[nodiscard]] bool starts_with(std::string_view prefix) const { return text_.substr(pos_).starts_with(prefix); }

  /// Makes a short, printable excerpt of a token for an error message.
  static std::string printable(std::string_view token) {
    std::string out;
    for (char c : token.substr(0, 40)) out += (c >= 32 && c < 127) ? c : '?';
    if (token.size() > 40) out += "...";
    return out;
  }

  void finish_progress() const {
    if (options_.progress) options_.progress(1.0);
  }

 private:
  static bool is_space(char c) { return c == ' ' || c == '\n' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

  void maybe_report_progress() {
    if (!options_.progress || pos_ < next_progress_) return;
    options_.progress(static_cast<double>(pos_) / static_cast<double>(std::max<std::size_t>(text_.size(), 1)));
    next_progress_ = pos_ + std::max<std::size_t>(text_.size() / 100, 1);
  }

  std::string_view text_;
  const std::string& source_;
  const ReadOptions& options_;
  char comment_;
  std::size_t pos_ = 0;
  std::size_t line_ = 1;
  std::size_t next_progress_ = 0;
};

/// Case-insensitive comparison of ASCII keywords.
[[nodiscard]] inline bool iequals(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           auto lower = [](char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; };
           return lower(x) == lower(y);
         });
}

}  // namespace hexdual::detail
