// TextCursor: the tokenizer the readers share, a position in a whole file held in memory.
//
// It reads whitespace-separated tokens, numbers as std::from_chars reads them, counts lines for error
// messages, reports progress by bytes consumed, and gives raw access for binary blocks. Every failure is a
// ParseError at the current line. Internal to src/io.
//
// Speed: the readers spend nearly all their time here (a 1M-hex .mesh is about 68 MB of short tokens), so
// blanks, line ends and the comment character are told apart by a 256-entry class table, progress costs one
// comparison per token, and plain decimal tokens ("123", "-7", "0.25") are converted on a fast path that
// gives the same values; any other token, and every failure, goes through std::from_chars as before.
#pragma once

#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <string_view>
#include <system_error>
#include <type_traits>

#include "hexdual/io/mesh_io.h"

namespace hexdual::detail {

/// `text` without the UTF-8 byte order mark some editors write at its start.
[[nodiscard]] inline std::string_view without_byte_order_mark(std::string_view text) {
  if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);
  return text;
}

class TextCursor {
 public:
  TextCursor(std::string_view text, const std::string& source, const ReadOptions& options, char comment = '\0')
      : text_(text), source_(source), options_(options), comment_(comment) {
    if (without_byte_order_mark(text_).size() != text_.size()) pos_ = 3;  // offsets stay those of the file
    for (const char c : {' ', '\t', '\r', '\f', '\v'}) class_of_[byte(c)] = kBlank;
    class_of_[byte('\n')] = kNewline;
    if (comment_ != '\0' && class_of_[byte(comment_)] == 0) class_of_[byte(comment_)] = kComment;
    // Without a progress callback the threshold is never reached.
    if (!options_.progress) next_progress_ = std::numeric_limits<std::size_t>::max();
  }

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
    // Local copies: the members would be stored and reloaded for every byte.
    std::size_t pos = pos_;
    std::size_t line = line_;
    while (pos < text_.size()) {
      const std::uint8_t kind = class_of_[byte(text_[pos])];
      if (kind == kToken) break;
      if (kind == kComment) {
        const std::size_t newline = text_.find('\n', pos);
        pos = newline == std::string_view::npos ? text_.size() : newline;
        continue;
      }
      line += kind & kNewline;  // blank or line end: no branch on which
      ++pos;
    }
    pos_ = pos;
    line_ = line;
    return pos < text_.size();
  }

  [[nodiscard]] bool at_end() { return !skip_space(); }

  /// The next token, or an empty view at the end of the text.
  std::string_view next_token() {
    if (!skip_space()) return {};
    const std::size_t begin = pos_;
    while (pos_ < text_.size() && class_of_[byte(text_[pos_])] == kToken) ++pos_;
    maybe_report_progress();
    return text_.substr(begin, pos_ - begin);
  }

  /// The next token without consuming it (lines skipped before it still count).
  std::string_view peek_token() {
    if (!skip_space()) return {};
    std::size_t end = pos_;
    while (end < text_.size() && (class_of_[byte(text_[end])] & (kBlank | kNewline)) == 0) ++end;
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
    if (skip_space()) {
      Int value{};
      if (take_plain_integer(value)) return value;
    }
    return read_integer_by_from_chars<Int>(what);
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
    if (skip_space()) {
      double value = 0;
      if (take_plain_decimal(value)) return value;
    }
    return read_double_by_from_chars(what);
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
  // The fast path of read_integer: a token of decimal digits with an optional '+' and (for a signed type)
  // '-', whose value fits in Int. Consumes it and returns true; anything else (other characters, overflow,
  // more than 19 digits) is left to std::from_chars, so the messages are the same.
  template <class Int>
  bool take_plain_integer(Int& value) {
    const char* const first = text_.data() + pos_;
    const char* const last = text_.data() + text_.size();
    const char* p = first;
    if (*p == '+') ++p;
    bool negative = false;
    if constexpr (std::is_signed_v<Int>) {
      if (p != last && *p == '-') {
        negative = true;
        ++p;
      }
    }
    std::uint64_t magnitude = 0;
    const int digit_count = scan_digits(p, last, magnitude);
    if (digit_count == 0) return false;
    p += digit_count;
    if (p != last && class_of_[byte(*p)] == kToken) return false;
    using Unsigned = std::make_unsigned_t<Int>;
    const std::uint64_t limit = std::uint64_t{std::numeric_limits<Int>::max()} + (negative ? 1 : 0);
    if (magnitude > limit) return false;
    value = static_cast<Int>(negative ? Unsigned(0) - static_cast<Unsigned>(magnitude) : static_cast<Unsigned>(magnitude));
    pos_ += static_cast<std::size_t>(p - first);
    maybe_report_progress();
    return true;
  }

  // The fast path of read_double: a token of the form [+][-]digits[.digits] with at most 19 digits in all,
  // whose digits as an integer m are at most 2^53 and whose fraction has k <= 19 digits. Then m and 10^k are
  // exact doubles and the one division m / 10^k is correctly rounded, as std::from_chars is (Clinger's fast
  // path). Anything else (exponents, more digits, "1.", ".5", nan, inf) is left to std::from_chars.
  bool take_plain_decimal(double& value) {
    const char* const first = text_.data() + pos_;
    const char* const last = text_.data() + text_.size();
    const char* p = first;
    if (*p == '+') ++p;
    const bool negative = p != last && *p == '-';
    if (negative) ++p;
    std::uint64_t digits = 0;
    const int integer_digits = scan_digits(p, last, digits);
    if (integer_digits == 0) return false;
    p += integer_digits;
    int fraction_digits = 0;
    if (p != last && *p == '.') {
      ++p;
      std::uint64_t fraction = 0;
      fraction_digits = scan_digits(p, last, fraction);
      if (fraction_digits == 0 || integer_digits + fraction_digits > max_plain_digits) return false;
      p += fraction_digits;
      digits = digits * integer_powers_of_ten[static_cast<std::size_t>(fraction_digits)] + fraction;
    }
    if (p != last && class_of_[byte(*p)] == kToken) return false;
    if (digits > (std::uint64_t{1} << 53)) return false;
    const double magnitude =
        static_cast<double>(digits) / static_cast<double>(integer_powers_of_ten[static_cast<std::size_t>(fraction_digits)]);
    value = negative ? -magnitude : magnitude;
    pos_ += static_cast<std::size_t>(p - first);
    maybe_report_progress();
    return true;
  }

  static constexpr int max_plain_digits = 19;  // 10^19 - 1 < 2^64

  static constexpr std::array<std::uint64_t, max_plain_digits + 1> integer_powers_of_ten = [] {
    std::array<std::uint64_t, max_plain_digits + 1> powers{};
    std::uint64_t power = 1;
    for (auto& entry : powers) {
      entry = power;
      power *= 10;
    }
    return powers;
  }();

  // The length of the run of decimal digits at `p` and its value; 0 when there is none or when it is longer
  // than max_plain_digits. Runs of up to 7 digits (nearly all tokens of a mesh) are read 8 bytes at a time.
  static int scan_digits(const char* p, const char* last, std::uint64_t& value) {
    if constexpr (std::endian::native == std::endian::little) {
      if (last - p >= 8) {
        std::uint64_t chunk;
        std::memcpy(&chunk, p, 8);
        // The high bit of each byte that is not a digit: below '0' the subtraction wraps, above '9' the
        // addition reaches 0x80. Bytes above the first non-digit may be wrong (a borrow), but are not used.
        const std::uint64_t below = chunk - 0x3030303030303030u;
        const std::uint64_t not_digit = (below | (chunk + 0x4646464646464646u)) & 0x8080808080808080u;
        if (not_digit != 0) {
          const int count = std::countr_zero(not_digit) / 8;
          if (count == 0) return 0;
          value = eight_digits_value(below << (8 * (8 - count)));  // the digits, with leading zero digits
          return count;
        }
      }
    }
    int count = 0;
    std::uint64_t accumulated = 0;
    for (; p != last && static_cast<unsigned char>(*p - '0') < 10; ++p) {
      if (++count > max_plain_digits) return 0;
      accumulated = accumulated * 10 + static_cast<unsigned>(*p - '0');
    }
    value = accumulated;
    return count;
  }

  // The number whose 8 decimal digits (values 0 to 9) are the bytes of `digits`, the first in the lowest byte.
  // First each byte pair becomes 10 a + b (in its lower byte); then two multiplications place the four pairs,
  // times 10^6, 10^4, 10^2 and 1, in the upper 32 bits, which hold at most 99999999.
  static std::uint64_t eight_digits_value(std::uint64_t digits) {
    const std::uint64_t pairs = digits * 10 + (digits >> 8);
    const std::uint64_t pairs_0_2 = pairs & 0x000000ff000000ffu;
    const std::uint64_t pairs_1_3 = (pairs >> 16) & 0x000000ff000000ffu;
    return (pairs_0_2 * (100 + (std::uint64_t{1000000} << 32)) + pairs_1_3 * (1 + (std::uint64_t{10000} << 32))) >> 32;
  }

  template <class Int>
  Int read_integer_by_from_chars(std::string_view what) {
    std::string_view token = expect_token(what);
    if (token.size() > 1 && token[0] == '+') token.remove_prefix(1);
    Int value{};
    const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (error == std::errc::result_out_of_range) fail(std::string(what) + " '" + printable(token) + "' is out of range");
    if (error != std::errc() || end != token.data() + token.size())
      fail("expected " + std::string(what) + " (an integer), found '" + printable(token) + "'");
    return value;
  }

  double read_double_by_from_chars(std::string_view what) {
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

  // Character classes; a token runs until a byte of any other class.
  static constexpr std::uint8_t kToken = 0;
  static constexpr std::uint8_t kNewline = 1;  // 1 so that it can be added to the line count
  static constexpr std::uint8_t kBlank = 2;
  static constexpr std::uint8_t kComment = 4;

  static std::uint8_t byte(char c) { return static_cast<std::uint8_t>(c); }

  void maybe_report_progress() {
    if (pos_ >= next_progress_) [[unlikely]] report_progress();
  }

  [[gnu::noinline]] void report_progress() {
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
  std::array<std::uint8_t, 256> class_of_{};
};

/// Case-insensitive comparison of ASCII keywords.
[[nodiscard]] inline bool iequals(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           auto lower = [](char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; };
           return lower(x) == lower(y);
         });
}

}  // namespace hexdual::detail
